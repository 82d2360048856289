// ovoid::anim::Clip — keyframed local transforms per joint, and their sampling.
//
// A clip holds, for each joint of its skeleton, up to three key tracks (translation, rotation,
// scale) with key times in seconds (assimp's ticks already converted). A joint without keys on a
// channel keeps its rest value on that channel. Sampling at time t (seconds, clamped to the keyed
// range) interpolates each track: Linear (lerp for vectors, shortest-arc slerp for rotations) or
// Step (the key at or before t). glTF's CUBICSPLINE is not represented: the importer samples such
// tracks linearly and says so in the clip's warnings.
//
// Frames: frame k is at time start + k / fps. The clip's own rate is the file's frame rate (BVH
// Frame Time) or, for key-based files, the rate its keys imply (see import.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "anim/skeleton.h"

namespace ovoid::anim {

enum class Interpolation { Linear, Step };

/// Relative error a key time may carry from the file and the importer: twice single precision's
/// unit roundoff (2^-24), since glTF stores times as floats and assimp converts ticks once more.
inline constexpr double kKeyTimeRelativeError = 0x1p-23;
/// Least distance, in frames, within which the last key counts as on a frame: the double rounding
/// of duration × rate (and what the frame count used before it accounted for single precision).
inline constexpr double kMinFrameSnap = 1e-6;

template <class Value>
struct KeyTrack {
  std::vector<double> times;  ///< seconds, strictly increasing
  std::vector<Value> values;
  Interpolation interpolation = Interpolation::Linear;
  /// > 0 when the keys are exactly uniformly spaced from times[0] (lookups are then O(1)).
  double uniform_step = 0.0;

  bool empty() const { return times.empty(); }
};

struct JointTrack {
  KeyTrack<Eigen::Vector3d> translation;
  KeyTrack<Eigen::Quaterniond> rotation;
  KeyTrack<Eigen::Vector3d> scale;
};

struct Clip {
  std::string name;
  std::vector<JointTrack> tracks;     ///< one per skeleton joint (empty tracks keep the rest value)
  double start = 0.0;                 ///< seconds: the first key time
  double duration = 0.0;              ///< seconds from start to the last key
  double fps = 30.0;                  ///< the clip's own frame rate (frames per second)
  std::vector<std::string> warnings;  ///< from loading (row counts, interpolation modes)

  /// Number of frames at `rate` frames per second covering [start, start + duration], the last
  /// key included when it lies within the rounding of key times of a frame (see clip.cpp), as a
  /// double (it may exceed int: a unit mistake in a rate or a key time).
  double frames_at(double rate) const;
  /// frames_at(rate), saturated at INT_MAX (check_scene refuses counts above 10^8).
  int frame_count(double rate) const;
  int frame_count() const { return frame_count(fps); }
};

/// Marks a track as uniformly spaced when it is (call after filling times).
template <class Value>
void detect_uniform_spacing(KeyTrack<Value>& track);

/// The local pose at time t (seconds): each joint's rest transform with its keyed channels
/// replaced by the interpolated values. Precondition: clip.tracks.size() == skeleton.size().
Pose sample(const Skeleton& skeleton, const Clip& clip, double t);

/// Joint j's local transform at time t, as sample() gives it (for posing one chain only).
LocalTransform sample_joint(const Skeleton& skeleton, const Clip& clip, int joint, double t);

/// A rotation track's slerp constants of its last key segment (the angle between the keys and
/// its sine), for sampling one joint at many instants of one segment (the sweep's poses between
/// frames): sample_joint() with a cache gives the same bits as without.
struct SlerpCache {
  size_t segment = static_cast<size_t>(-1);
  double theta = 0.0, sin_theta = 1.0;
  bool linear = false;  // the keys within an ulp of each other: lerp (as Eigen's slerp)
  bool negate = false;  // the keys on opposite hemispheres: the shorter arc
};
LocalTransform sample_joint(const Skeleton& skeleton, const Clip& clip, int joint, double t,
                            SlerpCache* cache);

/// As sample(), writing into `pose` (resized as needed) so that a frame loop allocates nothing.
void sample_into(const Skeleton& skeleton, const Clip& clip, double t, Pose& pose);

}  // namespace ovoid::anim
