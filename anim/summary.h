// ovoid::anim summary stage — what happened to each pair over the checked frames.
//
// PairSummaries collects, per pair, the frames it was reported at as inclusive intervals (frames
// arrive in increasing order), and its deepest frame: the least Perram–Wertheim scale s (for a
// near miss, the closest frame), with the depth and contact point there. TunnelWatch notes the
// ellipsoids whose centre moved more than their smallest diameter between two consecutive frames
// (possible tunnelling: the sampled frames can miss a collision between them).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "anim/pose.h"
#include "core/contact.h"
#include "core/ellipsoid.h"

namespace ovoid::anim {

/// What happened to one pair over the checked frames.
struct PairSummary {
  int a = -1, b = -1;  ///< scene ellipsoid indices, names[a] < names[b] (byte order)
  std::vector<std::pair<int, int>> intervals;  ///< inclusive frame intervals, ascending
  int frames = 0;                              ///< frames in the intervals
  int deepest_frame = -1;  ///< collisions: least s; near misses: the closest frame
  double min_scale = 0.0;  ///< the Perram–Wertheim s there (dimensionless)
  double max_depth = 0.0;  ///< collisions: depth there, file units; near misses: the gap
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< contact point there, world, file units
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< from a towards b
  bool skin = false;  ///< decided on the deformed skin (no scale s; deepest = largest depth)
  /// Seconds: the instants of contact as closed intervals, ascending — continuous (between
  /// frames too, sweep.h) unless --discrete, where they are the frame intervals' times.
  std::vector<std::pair<double, double>> times;
  /// Seconds: the deepest instant (continuous: may lie between frames; deepest_frame is then the
  /// deepest sampled frame, or -1 when no sampled frame meets).
  double deepest_time = 0.0;

  /// Adds frame k (> every frame added before) with the pair's contact there.
  void add(int k, const Contact& c);
  /// Adds frame k of a skin pair: its depth (file units) and a point of the crossing.
  void add_skin(int k, double depth, const Eigen::Vector3d& point);
};

/// One PairSummary per pair that was ever added, indexed by pair slot.
class PairSummaries {
 public:
  explicit PairSummaries(size_t pairs) : index_(pairs, -1) {}
  /// Adds frame k for pair (a, b), a before b by name, whose index is `slot`.
  void add(size_t slot, int a, int b, int k, const Contact& c);
  /// The same for a skin pair (PairSummary::add_skin).
  void add_skin(size_t slot, int a, int b, int k, double depth, const Eigen::Vector3d& point);
  /// The summaries sorted by names (NameOrder).
  std::vector<PairSummary> sorted(const NameOrder& order) const;

 private:
  PairSummary& entry(size_t slot, int a, int b);
  std::vector<int> index_;
  std::vector<PairSummary> list_;
};

class TunnelWatch {
 public:
  explicit TunnelWatch(size_t ellipsoids)
      : previous_(ellipsoids),
        count_(ellipsoids, 0),
        first_(ellipsoids, -1),
        max_(ellipsoids, 0.0) {}
  /// Frame k's world ellipsoids; the first call only records the centres.
  void observe(int k, const std::vector<Ellipsoid>& world);
  /// Watch only the ellipsoids marked (continuous mode: those whose pairs stay sampled, on a
  /// skin); by default every one.
  void watch_only(std::vector<char> watched) { watched_ = std::move(watched); }
  /// One warning per ellipsoid that moved too far, in name order.
  std::vector<std::string> warnings(const std::vector<std::string>& names,
                                    const std::string& units) const;

 private:
  bool started_ = false;
  std::vector<char> watched_;
  std::vector<Eigen::Vector3d> previous_;
  std::vector<int> count_, first_;
  std::vector<double> max_;
};

}  // namespace ovoid::anim
