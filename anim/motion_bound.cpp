#include "anim/motion_bound.h"

#include <algorithm>
#include <cmath>

namespace ovoid::anim {
namespace {

/// A bound (radians) of the angle of the shortest-arc rotation from p to q (normalised;
/// sign-insensitive), within 0.5 % of it:
/// 4 atan2(|p - q'|, |p + q'|), q' = ±q on p's side, accurate also for nearly equal keys (where
/// 2 acos(p·q) loses half the digits).
double arc_angle(const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) {
  Eigen::Vector4d a = p.coeffs().normalized(), b = q.coeffs().normalized();
  if (a.dot(b) < 0) b = -b;
  const double y = (a - b).norm(), x = (a + b).norm();
  // atan z <= z: for z = y / x <= 1/8 (about 30 degrees a key) the angle is bounded by 4 z, which
  // exceeds it by at most z² / 3 (0.5 %) of it, without the atan2 (the sweep's constructor takes
  // it for every key of every channel).
  if (y <= 0.125 * x) return 4.0 * (y / x);
  return 4.0 * std::atan2(y, x);
}

template <class Value, class Rate>
void fill_channel(const KeyTrack<Value>& track, Rate rate, std::vector<double>* steps, double start,
                  const std::vector<double>** times_out, std::vector<double>& speed) {
  *times_out = &track.times;
  speed.clear();
  const size_t n = track.times.size();
  for (size_t i = 0; i + 1 < n; ++i) {
    const double dt = track.times[i + 1] - track.times[i];
    speed.push_back(track.interpolation == Interpolation::Step
                        ? 0.0
                        : kMotionSafety * rate(track.values[i], track.values[i + 1]) / dt);
  }
  if (track.interpolation == Interpolation::Step) {
    for (size_t i = 1; i < n; ++i) steps->push_back(track.times[i] - start);
  }
}

/// The largest segment speed of `channel` over clip times (t0, t1); 0 outside the keyed range.
/// `hint`: the segment holding the previous call's t0 (the sweep's intervals march forward).
double channel_speed(const std::vector<double>* times, const std::vector<double>& speed, double t0,
                     double t1, size_t& hint) {
  if (!times || speed.empty()) return 0.0;
  const std::vector<double>& k = *times;
  if (t1 <= k.front() || t0 >= k.back()) return 0.0;
  // Segments i with [k_i, k_{i+1}] meeting (t0, t1): from the one holding t0 (the last key at
  // or before t0, or the first) to the last whose start is before t1.
  const size_t n = k.size();
  size_t i0 = hint;
  auto holds = [&](size_t i) { return i + 1 < n && k[i] <= t0 && k[i + 1] > t0; };
  if (t0 < k.front()) {
    i0 = 0;
  } else if (!holds(i0)) {
    // The next segment (t0 on the key that ended the last one: frames at the keys), else search.
    i0 = holds(i0 + 1)
             ? i0 + 1
             : static_cast<size_t>(std::upper_bound(k.begin(), k.end(), t0) - k.begin()) - 1;
  }
  hint = i0;
  double v = 0.0;
  for (size_t i = i0; i < speed.size() && k[i] < t1; ++i) v = std::max(v, speed[i]);
  return v;
}

double max_abs(const Eigen::Vector3d& v) {
  return v.cwiseAbs().maxCoeff();
}

}  // namespace

MotionBound::MotionBound(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids) {
  const size_t characters = scene.characters.size();
  starts_.resize(characters);
  joints_.resize(characters);
  joint_terms_.resize(characters);
  std::vector<std::vector<double>> max_translation(characters), world_norm(characters);
  for (size_t c = 0; c < characters; ++c) {
    const SceneCharacter& ch = scene.characters[c];
    const Skeleton& skeleton = ch.character.skeleton;
    starts_[c] = ch.clip_data.start;
    const size_t n = skeleton.joints.size();
    joints_[c].resize(n);
    joint_terms_[c].assign(4 * n, 0.0);
    max_translation[c].assign(n, 0.0);
    world_norm[c].assign(n, 0.0);
    for (size_t j = 0; j < n; ++j) {
      JointMotion& m = joints_[c][j];
      const JointTrack& track = ch.clip_data.tracks[j];
      fill_channel(
          track.rotation,
          [](const Eigen::Quaterniond& p, const Eigen::Quaterniond& q) { return arc_angle(p, q); },
          &step_times_, starts_[c], &m.rotation.times, m.rotation.speed);
      fill_channel(
          track.translation,
          [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return (q - p).norm(); },
          &step_times_, starts_[c], &m.translation.times, m.translation.speed);
      fill_channel(
          track.scale,
          [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) { return max_abs(q - p); },
          &step_times_, starts_[c], &m.scale.times, m.scale.speed);
      const LocalTransform& rest = skeleton.joints[j].rest;
      m.max_scale = max_abs(rest.scale);
      for (const Eigen::Vector3d& s : track.scale.values)
        m.max_scale = std::max(m.max_scale, max_abs(s));
      double t = track.translation.empty() ? rest.translation.norm() : 0.0;
      for (const Eigen::Vector3d& v : track.translation.values) t = std::max(t, v.norm());
      max_translation[c][j] = t;
      // G of joint j's own frame: parent's G times s_j (the root's parent is the placement).
      const int parent = skeleton.joints[j].parent;
      const double parent_norm = parent < 0 ? std::abs(ch.scale) : world_norm[c][parent];
      world_norm[c][j] = parent_norm * m.max_scale;
    }
  }
  chains_.resize(ellipsoids.size());
  for (size_t e = 0; e < ellipsoids.size(); ++e) {
    const SceneEllipsoid& se = ellipsoids[e];
    const SceneCharacter& ch = scene.characters[se.character];
    const Skeleton& skeleton = ch.character.skeleton;
    const RigEllipsoid& local = ch.rig.ellipsoids[se.ellipsoid];
    EllipsoidChain& chain = chains_[e];
    chain.character = se.character;
    double y = local.center.norm() + local.radii.cwiseAbs().maxCoeff();
    for (int j = se.joint; j >= 0; j = skeleton.joints[j].parent) {
      const int parent = skeleton.joints[j].parent;
      const double g = parent < 0 ? std::abs(ch.scale) : world_norm[se.character][parent];
      chain.links.push_back({j, g, y});
      y = max_translation[se.character][j] + joints_[se.character][j].max_scale * y;
    }
  }
  similar_.resize(characters);
  for (size_t c = 0; c < characters; ++c) {
    bool uniform = true;
    const SceneCharacter& ch = scene.characters[c];
    for (const Joint& j : ch.character.skeleton.joints)
      uniform = uniform && has_uniform_scale(j.rest);
    for (const JointTrack& t : ch.clip_data.tracks) {
      for (const Eigen::Vector3d& v : t.scale.values) {
        LocalTransform probe;
        probe.scale = v;
        uniform = uniform && has_uniform_scale(probe);
      }
    }
    similar_[c] = uniform;
    posed_similar_.push_back(uniform && ch.scale > 0 ? 1 : 0);
  }
  for (const SceneCharacter& ch : scene.characters) {
    for (const JointTrack& t : ch.clip_data.tracks) {
      max_key_step_ = std::max({max_key_step_, t.translation.uniform_step, t.rotation.uniform_step,
                                t.scale.uniform_step});
    }
  }
  std::sort(step_times_.begin(), step_times_.end());
  step_times_.erase(std::unique(step_times_.begin(), step_times_.end()), step_times_.end());
}

void MotionBound::speeds(double tau0, double tau1, std::vector<double>& out,
                         const PosedEnds* ends) const {
  loose_speeds(tau0, tau1, out);
  if (!ends) return;
  for (size_t e = 0; e < chains_.size(); ++e) tighten(static_cast<int>(e), tau1 - tau0, *ends, out);
}

void MotionBound::loose_speeds(double tau0, double tau1, std::vector<double>& out) const {
  for (size_t c = 0; c < joints_.size(); ++c) {
    const double t0 = starts_[c] + tau0, t1 = starts_[c] + tau1;
    std::vector<double>& terms = joint_terms_[c];
    const size_t n = joints_[c].size();
    for (size_t j = 0; j < n; ++j) {
      const JointMotion& m = joints_[c][j];
      // Most joints of a skeleton only turn: their other channels are static (no speeds).
      auto speed = [&](const Channel& ch) {
        return ch.speed.empty() ? 0.0 : channel_speed(ch.times, ch.speed, t0, t1, ch.hint);
      };
      const double w = speed(m.rotation), v = speed(m.translation), s = speed(m.scale);
      terms[4 * j] = v;
      terms[4 * j + 1] = w * m.max_scale + s;
      terms[4 * j + 2] = s;
      terms[4 * j + 3] = w;
    }
  }
  out.resize(chains_.size());
  link_terms_.resize(chains_.size());
  link_rotation_.resize(chains_.size());
  tightened_.assign(chains_.size(), 0);  // the rotation parts: acceleration() takes them loose
  for (size_t e = 0; e < chains_.size(); ++e) {
    const EllipsoidChain& chain = chains_[e];
    const std::vector<double>& terms = joint_terms_[chain.character];
    std::vector<double>& link = link_terms_[e];
    link.resize(chain.links.size());
    double v = 0.0;
    for (size_t m = 0; m < chain.links.size(); ++m) {
      const ChainLink& l = chain.links[m];
      link[m] = l.g * (terms[4 * l.joint] + terms[4 * l.joint + 1] * l.y);
      v += link[m];
    }
    out[e] = v * kMotionSafety;
  }
}

void MotionBound::tighten(int e, double span, const PosedEnds& ends,
                          std::vector<double>& out) const {
  const EllipsoidChain& chain = chains_[e];
  if (!posed_similar_[chain.character]) return;
  // The posed lever arms (header comment): ω_j min(G_j s_j Y_j, (L_0 + L_1) / 2 + V span).
  const std::vector<double>& terms = joint_terms_[chain.character];
  std::vector<double>& link = link_terms_[e];
  std::vector<double>& turn = link_rotation_[e];
  turn.resize(chain.links.size());
  tightened_[e] = 1;
  const double v = out[e];
  const Ellipsoid& a = (*ends.world0)[e];
  const Ellipsoid& b = (*ends.world1)[e];
  const std::vector<Eigen::Vector3d>& o0 = (*ends.pivots0)[chain.character];
  const std::vector<Eigen::Vector3d>& o1 = (*ends.pivots1)[chain.character];
  const std::vector<JointMotion>& motion = joints_[chain.character];
  double tight = 0.0;
  const double norm0 = a.center().norm(), norm1 = b.center().norm();
  for (size_t m = 0; m < chain.links.size(); ++m) {
    const ChainLink& l = chain.links[m];
    const double omega = terms[4 * l.joint + 3];
    const double w = omega * motion[l.joint].max_scale;  // ω_j s_j
    double rotation = 0.0;
    if (omega > 0) {
      const double l0 = (a.center() - o0[l.joint]).norm() + a.max_radius();
      const double l1 = (b.center() - o1[l.joint]).norm() + b.max_radius();
      // Rounding of the positions: 2^-40 of their magnitudes (|o_j| <= |c| + L), far below
      // kMotionSafety's share.
      const double round = 0x1p-39 * (norm0 + norm1 + l0 + l1);
      const double reach = 0.5 * (l0 + l1) + v * span + round;
      rotation = std::min(l.g * w * l.y, omega * reach);
    }
    link[m] = l.g * terms[4 * l.joint] + rotation + l.g * terms[4 * l.joint + 2] * l.y;
    turn[m] = rotation;
    tight += link[m];
  }
  out[e] = std::min(v, kMotionSafety * tight);
}

std::pair<size_t, size_t> MotionBound::common_link(int i, int j) const {
  const EllipsoidChain& a = chains_[i];
  const EllipsoidChain& b = chains_[j];
  // Both chains run up to a root of one skeleton, so they share a tail: walk it from the root
  // ends; its lowest joint is the common one.
  const size_t na = a.links.size(), nb = b.links.size();
  size_t shared = 0;
  while (shared < na && shared < nb &&
         a.links[na - 1 - shared].joint == b.links[nb - 1 - shared].joint)
    ++shared;
  if (shared == 0) return {na, nb};
  return {na - shared, nb - shared};
}

std::pair<double, double> MotionBound::pair_speeds(int i, int j,
                                                   const std::vector<double>& speeds) const {
  const EllipsoidChain& a = chains_[i];
  const EllipsoidChain& b = chains_[j];
  const std::pair<double, double> world{speeds[i], speeds[j]};
  if (a.character != b.character || !similar_[a.character]) return world;
  const auto [ia, ib] = common_link(i, j);
  if (ia == a.links.size()) return world;  // two roots of one skeleton
  const std::vector<double>& terms = joint_terms_[a.character];
  for (size_t m = ia; m < a.links.size(); ++m) {
    if (terms[4 * a.links[m].joint + 2] > 0) return world;  // a common scale changes
  }
  auto below = [&](int e, size_t end) {
    double v = 0.0;
    for (size_t m = 0; m < end; ++m) v += link_terms_[e][m];
    return std::min(kMotionSafety * v, speeds[e]);
  };
  return {below(i, ia), below(j, ib)};
}

double MotionBound::acceleration(int e, size_t links) const {
  const EllipsoidChain& chain = chains_[e];
  const std::vector<double>& terms = joint_terms_[chain.character];
  const std::vector<double>& link = link_terms_[e];
  const std::vector<double>& posed = link_rotation_[e];
  const bool tight = e < static_cast<int>(tightened_.size()) && tightened_[e];
  // ω_j R_j: the posed lever arms' (tighten()), else the loose bound's ω_j s_j Y_j G_j.
  auto turn = [&](size_t m) {
    const ChainLink& l = chain.links[m];
    return tight ? posed[m] : l.g * terms[4 * l.joint + 1] * l.y;
  };
  // Σ_j [W_j (|a_j| + 2 ω_j R_j) + ω_j V_{j..b}] (header comment), j over links 0..links-1 (bone
  // upwards), W_j the ω of the links above j, V_{j..b} the link terms from j down.
  // The link terms' sums from each link down, on the stack for the usual chain lengths.
  double on_stack[32];
  std::vector<double> on_heap;
  double* below = on_stack;
  if (links > 32) {
    on_heap.resize(links);
    below = on_heap.data();
  }
  double sum = 0.0;
  for (size_t m = 0; m < links; ++m) {
    sum += link[m];
    below[m] = sum;
  }
  double above = 0.0, a = 0.0;
  for (size_t m = links; m-- > 0;) {
    const ChainLink& l = chain.links[m];
    const double omega = terms[4 * l.joint + 3];
    a += above * (l.g * terms[4 * l.joint] + 2 * turn(m)) + omega * below[m];
    above += omega;
  }
  return kMotionSafety * a;
}

MotionBound::PairFrame MotionBound::pair_frame(int i, int j) const {
  const EllipsoidChain& a = chains_[i];
  const EllipsoidChain& b = chains_[j];
  PairFrame f;
  f.links_a = a.links.size();
  f.links_b = b.links.size();
  if (a.character == b.character && similar_[a.character]) {
    const auto [ia, ib] = common_link(i, j);
    bool common_scale = false;
    const std::vector<double>& terms = joint_terms_[a.character];
    for (size_t m = ia; m < a.links.size(); ++m)
      common_scale = common_scale || terms[4 * a.links[m].joint + 2] > 0;
    if (ia < a.links.size() && !common_scale) {  // as pair_speeds
      f.character = a.character;
      f.joint = a.links[ia].joint;
      f.links_a = ia;
      f.links_b = ib;
    }
  }
  f.taylor = posed_similar_[a.character] && posed_similar_[b.character];
  for (const auto& side : {std::make_pair(&a, f.links_a), std::make_pair(&b, f.links_b)}) {
    const std::vector<double>& terms = joint_terms_[side.first->character];
    for (size_t m = 0; m < side.second; ++m)
      f.taylor = f.taylor && !(terms[4 * side.first->links[m].joint + 2] > 0);
  }
  if (f.taylor) f.acceleration = acceleration(i, f.links_a) + acceleration(j, f.links_b);
  return f;
}

double MotionBound::speed_below(int i, int joint, const std::vector<double>& speeds) const {
  const EllipsoidChain& chain = chains_[i];
  if (!similar_[chain.character]) return speeds[i];
  size_t at = chain.links.size();
  for (size_t m = 0; m < chain.links.size(); ++m) {
    if (chain.links[m].joint == joint) {
      at = m;
      break;
    }
  }
  if (at == chain.links.size()) return speeds[i];
  const std::vector<double>& terms = joint_terms_[chain.character];
  for (size_t m = at; m < chain.links.size(); ++m) {
    if (terms[4 * chain.links[m].joint + 2] > 0) return speeds[i];  // a common scale changes
  }
  double v = 0.0;
  for (size_t m = 0; m < at; ++m) v += link_terms_[i][m];
  return std::min(kMotionSafety * v, speeds[i]);
}

}  // namespace ovoid::anim
