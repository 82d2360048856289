#include "anim/clip.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ovoid::anim {
namespace {

/// Index i of the key interval [times[i], times[i+1]] holding t, and the fraction along it.
/// t is clamped to the keyed range.
template <class Value>
void locate(const KeyTrack<Value>& track, double t, size_t& i, double& u) {
  const size_t n = track.times.size();
  if (n == 1 || t <= track.times.front()) {
    i = 0;
    u = 0.0;
    return;
  }
  if (t >= track.times.back()) {
    i = n - 1;
    u = 0.0;
    return;
  }
  if (track.uniform_step > 0.0) {
    const double x = (t - track.times.front()) / track.uniform_step;
    // Sampling at the keys' own rate lands on a key up to rounding: snap to it (within 1e-9 of a
    // frame) so that no interpolation is done for it.
    const double nearest = std::round(x);
    if (std::abs(x - nearest) < 1e-9) {
      i = static_cast<size_t>(nearest);
      u = 0.0;
      return;
    }
    i = std::min(static_cast<size_t>(x), n - 2);
    // Correct the guess by at most one key either way (rounding of x).
    while (i > 0 && track.times[i] > t) --i;
    while (i + 2 < n && track.times[i + 1] <= t) ++i;
  } else {
    i = static_cast<size_t>(std::upper_bound(track.times.begin(), track.times.end(), t) -
                            track.times.begin()) -
        1;
  }
  const double t0 = track.times[i], t1 = track.times[i + 1];
  u = (t - t0) / (t1 - t0);
}

Eigen::Vector3d interpolate(const KeyTrack<Eigen::Vector3d>& track, double t) {
  size_t i;
  double u;
  locate(track, t, i, u);
  if (u == 0.0 || track.interpolation == Interpolation::Step) return track.values[i];
  return (1.0 - u) * track.values[i] + u * track.values[i + 1];
}

Eigen::Quaterniond interpolate(const KeyTrack<Eigen::Quaterniond>& track, double t,
                               SlerpCache* cache) {
  size_t i;
  double u;
  locate(track, t, i, u);
  if (u == 0.0 || track.interpolation == Interpolation::Step) return track.values[i];
  // Eigen's slerp takes the shorter arc (it flips the sign of the second quaternion when the dot
  // product is negative).
  const Eigen::Quaterniond& q0 = track.values[i];
  const Eigen::Quaterniond& q1 = track.values[i + 1];
  if (!cache) return q0.slerp(u, q1);
  // Eigen's QuaternionBase::slerp (Geometry/Quaternion.h) step for step, its angle and sine kept
  // for the segment: the same bits.
  if (cache->segment != i) {
    const double one = 1.0 - Eigen::NumTraits<double>::epsilon();
    const double d = q0.dot(q1);
    const double abs_d = std::abs(d);
    cache->segment = i;
    cache->linear = abs_d >= one;
    cache->negate = d < 0.0;
    if (!cache->linear) {
      cache->theta = std::acos(abs_d);
      cache->sin_theta = std::sin(cache->theta);
    }
  }
  double scale0, scale1;
  if (cache->linear) {
    scale0 = 1.0 - u;
    scale1 = u;
  } else {
    scale0 = std::sin((1.0 - u) * cache->theta) / cache->sin_theta;
    scale1 = std::sin(u * cache->theta) / cache->sin_theta;
  }
  if (cache->negate) scale1 = -scale1;
  return Eigen::Quaterniond(scale0 * q0.coeffs() + scale1 * q1.coeffs());
}

}  // namespace

// The last key must be a frame. A duration meant to be exactly n / rate often arrives a little
// short or long: glTF stores key times in single precision (robot_expressive's Dance: 81 keys at
// 24 fps end at 3.3333333f s, 79.999998 frames), and assimp's tick conversions round too. So the
// frame position of the last key is rounded to the nearest frame when it lies within the rounding
// those times can carry (kKeyTimeRelativeError of the magnitudes of the first and last key, in
// frames at this rate, and never less than kMinFrameSnap); otherwise the frames are those that
// start no later than the last key (floor), as before. Rounding up can only add a frame at the
// last key's time, which samples the last key.
double Clip::frames_at(double rate) const {
  const double position = duration * rate;
  const double end = start + duration;
  const double slack =
      std::max(kMinFrameSnap, rate * kKeyTimeRelativeError * (std::abs(start) + std::abs(end)));
  const double nearest = std::round(position);
  const double whole = std::abs(position - nearest) <= slack ? nearest : std::floor(position);
  return whole + 1;
}

int Clip::frame_count(double rate) const {
  const double frames = frames_at(rate);
  return frames < 2147483647.0 ? static_cast<int>(frames) : 2147483647;
}

template <class Value>
void detect_uniform_spacing(KeyTrack<Value>& track) {
  track.uniform_step = 0.0;
  const size_t n = track.times.size();
  if (n < 3) return;
  const double step = (track.times.back() - track.times.front()) / static_cast<double>(n - 1);
  if (!(step > 0.0)) return;
  for (size_t k = 0; k < n; ++k) {
    const double expected = track.times.front() + step * static_cast<double>(k);
    if (std::abs(track.times[k] - expected) > 1e-9 * std::max(1.0, std::abs(expected))) return;
  }
  track.uniform_step = step;
}
template void detect_uniform_spacing(KeyTrack<Eigen::Vector3d>&);
template void detect_uniform_spacing(KeyTrack<Eigen::Quaterniond>&);

LocalTransform sample_joint(const Skeleton& skeleton, const Clip& clip, int joint, double t,
                            SlerpCache* cache) {
  LocalTransform local = skeleton.joints[joint].rest;
  const JointTrack& track = clip.tracks[joint];
  if (!track.translation.empty()) local.translation = interpolate(track.translation, t);
  if (!track.rotation.empty()) local.rotation = interpolate(track.rotation, t, cache).normalized();
  if (!track.scale.empty()) local.scale = interpolate(track.scale, t);
  return local;
}

LocalTransform sample_joint(const Skeleton& skeleton, const Clip& clip, int joint, double t) {
  return sample_joint(skeleton, clip, joint, t, nullptr);
}

void sample_into(const Skeleton& skeleton, const Clip& clip, double t, Pose& pose) {
  assert(clip.tracks.size() == skeleton.joints.size());
  pose.resize(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j)
    pose[j] = sample_joint(skeleton, clip, static_cast<int>(j), t);
}

Pose sample(const Skeleton& skeleton, const Clip& clip, double t) {
  Pose pose;
  sample_into(skeleton, clip, t, pose);
  return pose;
}

}  // namespace ovoid::anim
