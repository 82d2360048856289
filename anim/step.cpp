#include "anim/step.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include "core/broadphase.h"
#include "core/classify.h"
#include "core/contact.h"
#include "core/error.h"

namespace ovoid::anim {
namespace {

enum SkipReason : char { kNone = 0, kSameBone, kParentChild, kRestOverlap, kIgnored };

const char* reason_text(char r) {
  switch (r) {
    case kSameBone:
      return "same bone";
    case kParentChild:
      return "parent-child";
    case kRestOverlap:
      return "overlapping in the rest pose";
    case kIgnored:
      return "ignored by the scene";
    default:
      return "";
  }
}

struct Body {
  int character;
  int ellipsoid;
  int joint;
};

/// The cached answer of one pair at one frame.
struct PairCache {
  int frame = -2;
  Relation relation = Relation::Separated;
  bool near = false;
  Contact contact{};
};

/// Running summary of one pair.
struct Accumulator {
  PairSummary summary;
  int last = -2;
  bool deepest_is_min = true;  // collisions: least s; near misses: least s too (closest)

  void add(int frame, const Contact& c) {
    if (frame == last + 1 && !summary.intervals.empty()) {
      summary.intervals.back().second = frame;
    } else {
      summary.intervals.push_back({frame, frame});
    }
    last = frame;
    ++summary.frames;
    if (summary.deepest_frame < 0 || c.scale < summary.min_scale) {
      summary.deepest_frame = frame;
      summary.min_scale = c.scale;
      summary.max_depth = c.depth;
      summary.point = c.point;
      summary.normal = c.normal;
    }
  }
};

/// The ellipsoid grown to contain its neighbourhood of radius delta: radii × (1 + delta / r_min).
/// Its support exceeds the original's by |D R^T n| delta / r_min >= delta in every direction n.
Ellipsoid grown(const Ellipsoid& e, double delta) {
  return Ellipsoid(e.center(), e.orientation(), e.radii() * (1.0 + delta / e.min_radius()));
}

/// More frames than this in one check are refused (at 8 µs a frame, 10^8 frames take 13 minutes;
/// a clip of 10^9 frames is a unit mistake, e.g. --fps in frames per millisecond).
constexpr double kMaxFrames = 1e8;

/// More ellipsoids than these are refused: the pair table is quadratic in the scene's ellipsoids
/// (a byte a pair), and every pair of one character is classified in the rest pose and may be
/// listed as skipped (10,000 ellipsoids on one bone took 53 s and 15 GB: docs/reliability.md).
constexpr int kMaxEllipsoids = 10000;
constexpr int kMaxCharacterEllipsoids = 2000;

/// world_ellipsoid, with the scene, frame and ellipsoid named when the placed values are not
/// valid (a clip value or a placement so large that the world pose overflows).
template <class Transform>
Ellipsoid placed(const std::string& scene, int frame, const std::string& name,
                 const Transform& transform, const RigEllipsoid& local) {
  try {
    return world_ellipsoid(transform, local);
  } catch (const InputError& e) {
    const std::string where = frame < 0 ? "rest pose" : "frame " + std::to_string(frame);
    throw InputError(scene + ": " + where + ": ellipsoid '" + name + "': " + e.what() +
                     " (the clip's values or the scene's placement overflow)");
  }
}

bool same_pose(const Ellipsoid& p, const Ellipsoid& q) {
  return p.center() == q.center() && p.orientation().coeffs() == q.orientation().coeffs();
}

}  // namespace

double check_frame_rate(const Scene& scene, double fps_option) {
  if (scene.characters.empty()) throw InputError(scene.path + ": no characters");
  const double fps = fps_option > 0  ? fps_option
                     : scene.fps > 0 ? scene.fps
                                     : scene.characters.front().clip_data.fps;
  if (!(fps > 0) || !std::isfinite(fps)) throw InputError("--fps: must be > 0");
  return fps;
}

int check_clip_frames(const Scene& scene, double fps) {
  int frames = 0;
  for (const SceneCharacter& c : scene.characters) {
    if (!(c.clip_data.frames_at(fps) <= kMaxFrames)) {
      std::ostringstream s;
      s << scene.path << ": character '" << c.name << "': " << c.clip_data.duration << " s at "
        << fps << " fps is " << c.clip_data.frames_at(fps) << " frames, more than ovoid checks ("
        << kMaxFrames << "); lower --fps or the scene's fps";
      throw InputError(s.str());
    }
    frames = std::max(frames, c.clip_data.frame_count(fps));
  }
  return frames;
}

CheckResult check_scene(const Scene& scene, const CheckOptions& options) {
  const auto start_clock = std::chrono::steady_clock::now();
  CheckResult result;
  result.units = scene.units;

  // Bodies and names.
  std::vector<Body> bodies;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const Rig& rig = scene.characters[c].rig;
    for (int e = 0; e < static_cast<int>(rig.ellipsoids.size()); ++e) {
      bodies.push_back({c, e, rig.ellipsoids[e].joint});
      result.names.push_back(scene.ellipsoid_name(c, e));
    }
  }
  const int n = static_cast<int>(bodies.size());
  if (n > kMaxEllipsoids) {
    throw InputError(scene.path + ": " + std::to_string(n) +
                     " ellipsoids, more than ovoid checks in one scene (" +
                     std::to_string(kMaxEllipsoids) +
                     "): every pair is classified once in the rest pose");
  }
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    const size_t count = scene.characters[c].rig.ellipsoids.size();
    if (count > static_cast<size_t>(kMaxCharacterEllipsoids)) {
      throw InputError(scene.path + ": character '" + scene.characters[c].name +
                       "': " + std::to_string(count) +
                       " ellipsoids, more than ovoid checks on one character (" +
                       std::to_string(kMaxCharacterEllipsoids) + ")");
    }
  }
  if (n == 0) {
    throw InputError(scene.path +
                     ": no ellipsoids to check (no skin, no meshes, no animated joints, no "
                     "ellipsoids in the scene)");
  }
  // Name ranks, so that ordering a pair by its names costs no string comparison in the loop.
  std::vector<int> rank(n);
  {
    std::vector<int> by_name(n);
    std::iota(by_name.begin(), by_name.end(), 0);
    std::sort(by_name.begin(), by_name.end(),
              [&](int i, int j) { return result.names[i] < result.names[j]; });
    for (int r = 0; r < n; ++r) rank[by_name[r]] = r;
  }
  auto ordered = [&](int i, int j) {
    return rank[i] < rank[j] ? std::make_pair(i, j) : std::make_pair(j, i);
  };

  // Frame rate and range.
  const double fps = check_frame_rate(scene, options.fps);
  result.fps = fps;
  result.start_time = scene.characters.front().clip_data.start;
  result.clip_frames = check_clip_frames(scene, fps);
  result.first_frame = options.first_frame;
  result.last_frame = options.last_frame < 0 ? result.clip_frames - 1 : options.last_frame;
  if (result.first_frame < 0 || result.last_frame >= result.clip_frames ||
      result.first_frame > result.last_frame) {
    throw InputError("--frames " + std::to_string(options.first_frame) + ":" +
                     std::to_string(result.last_frame) +
                     ": outside the clip's frames 0:" + std::to_string(result.clip_frames - 1));
  }
  result.frames = result.last_frame - result.first_frame + 1;
  for (const SceneCharacter& c : scene.characters) {
    for (const std::string& w : c.character.warnings) result.warnings.push_back(w);
    for (const std::string& w : c.clip_data.warnings) result.warnings.push_back(w);
    for (const std::string& w : c.rig.warnings) result.warnings.push_back(w);
  }

  // Pairs the scene never needs, decided once.
  std::vector<char> skip(static_cast<size_t>(n) * n, kNone);
  auto at = [n](int i, int j) { return static_cast<size_t>(std::min(i, j)) * n + std::max(i, j); };
  std::vector<std::vector<int>> carrier_parent(scene.characters.size());
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const Skeleton& skeleton = scene.characters[c].character.skeleton;
    std::vector<char> carries(skeleton.joints.size(), 0);
    for (const RigEllipsoid& e : scene.characters[c].rig.ellipsoids) carries[e.joint] = 1;
    std::vector<int>& up = carrier_parent[c];
    up.assign(skeleton.joints.size(), -1);
    for (int j = 0; j < skeleton.size(); ++j) {
      for (int p = skeleton.joints[j].parent; p >= 0; p = skeleton.joints[p].parent) {
        if (carries[p]) {
          up[j] = p;
          break;
        }
      }
    }
  }
  std::vector<Ellipsoid> world;
  world.reserve(n);
  std::vector<std::vector<Eigen::Affine3d>> joints(scene.characters.size());
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const SceneCharacter& ch = scene.characters[c];
    joints[c] =
        forward_kinematics(ch.character.skeleton, rest_pose(ch.character.skeleton), ch.placement());
  }
  for (const Body& b : bodies) {
    world.push_back(placed(scene.path, -1, result.names[world.size()], joints[b.character][b.joint],
                           scene.characters[b.character].rig.ellipsoids[b.ellipsoid]));
  }
  std::vector<char> animated_character(scene.characters.size(), 0);
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    for (const JointTrack& t : scene.characters[c].clip_data.tracks) {
      if (!t.translation.empty() || !t.rotation.empty() || !t.scale.empty())
        animated_character[c] = 1;
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const Body &p = bodies[i], &q = bodies[j];
      if (p.character != q.character) continue;
      char reason = kNone;
      const std::vector<int>& up = carrier_parent[p.character];
      // A file without animation (static objects) is checked as it stands: only ellipsoids of
      // one bone are skipped there, since its one frame is its rest pose.
      const bool animated = animated_character[p.character];
      if (p.joint == q.joint) {
        reason = kSameBone;
      } else if (animated && (up[p.joint] == q.joint || up[q.joint] == p.joint)) {
        reason = kParentChild;
      } else if (animated && collides(classify(world[i], world[j]).relation)) {
        reason = kRestOverlap;
      }
      skip[at(i, j)] = reason;
    }
  }
  std::map<std::string, int> index_of;
  for (int i = 0; i < n; ++i) index_of[result.names[i]] = i;
  for (const std::array<std::string, 2>& pair : scene.ignore) {
    const int i = index_of.at(pair[0]), j = index_of.at(pair[1]);
    if (i != j && skip[at(i, j)] == kNone) skip[at(i, j)] = kIgnored;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (skip[at(i, j)] == kNone) {
        ++result.pairs_considered;
        continue;
      }
      const auto [a, b] = ordered(i, j);
      result.skipped.push_back({a, b, reason_text(skip[at(i, j)])});
    }
  }

  // The frame loop.
  std::vector<PairCache> cache(static_cast<size_t>(n) * n);
  std::vector<int> collision_slot(static_cast<size_t>(n) * n, -1), near_slot(cache.size(), -1);
  std::vector<Accumulator> collisions, near_misses;
  std::vector<char> changed(n, 1);
  std::vector<Aabb> boxes(n);
  std::vector<Eigen::Vector3d> previous_center(n);
  std::vector<int> tunnel_count(n, 0), tunnel_first(n, -1);
  std::vector<double> tunnel_max(n, 0.0);
  std::vector<Pose> poses(scene.characters.size());
  SweepAndPrune sweep;
  const double half_clearance = 0.5 * options.clearance;
  // Characters whose every joint scale is uniform (rest and keys) are posed with similarities,
  // the others with affine matrices.
  std::vector<char> similar(scene.characters.size(), 1);
  std::vector<std::vector<Similarity>> similarities(scene.characters.size());
  std::vector<Similarity> roots(scene.characters.size());
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const SceneCharacter& ch = scene.characters[c];
    for (const Joint& j : ch.character.skeleton.joints) similar[c] &= has_uniform_scale(j.rest);
    for (const JointTrack& t : ch.clip_data.tracks) {
      for (const Eigen::Vector3d& v : t.scale.values) {
        LocalTransform probe;
        probe.scale = v;
        similar[c] &= has_uniform_scale(probe);
      }
    }
    roots[c] = Similarity{ch.rotation.normalized(), ch.translation, ch.scale};
  }
  std::vector<FrameContact> frame_contacts;
  for (int k = result.first_frame; k <= result.last_frame; ++k) {
    frame_contacts.clear();
    for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
      const SceneCharacter& ch = scene.characters[c];
      sample_into(ch.character.skeleton, ch.clip_data, ch.clip_data.start + k / fps, poses[c]);
      if (similar[c]) {
        forward_kinematics_similarity(ch.character.skeleton, poses[c], roots[c], similarities[c]);
        if (options.observe) {
          for (size_t j = 0; j < similarities[c].size(); ++j)
            joints[c][j] = similarities[c][j].affine();
        }
      } else {
        joints[c] = forward_kinematics(ch.character.skeleton, poses[c], ch.placement());
      }
    }
    for (int i = 0; i < n; ++i) {
      const Body& b = bodies[i];
      const RigEllipsoid& local = scene.characters[b.character].rig.ellipsoids[b.ellipsoid];
      Ellipsoid e =
          similar[b.character]
              ? placed(scene.path, k, result.names[i], similarities[b.character][b.joint], local)
              : placed(scene.path, k, result.names[i], joints[b.character][b.joint], local);
      if (k > result.first_frame) {
        const double moved = (e.center() - previous_center[i]).norm();
        if (moved > 2.0 * e.min_radius()) {
          if (tunnel_count[i]++ == 0) tunnel_first[i] = k - 1;
          tunnel_max[i] = std::max(tunnel_max[i], moved);
        }
      }
      previous_center[i] = e.center();
      changed[i] = k == result.first_frame || !same_pose(e, world[i]);
      world[i] = e;
      Aabb box = e.aabb();
      if (half_clearance > 0) {
        box.min.array() -= half_clearance;
        box.max.array() += half_clearance;
      }
      boxes[i] = box;
    }
    if (options.observe) options.observe(k, joints, world);

    const std::vector<BoxPair>& candidates = sweep.update(boxes);
    result.stats.candidate_pairs += static_cast<long>(candidates.size());
    for (const BoxPair& pair : candidates) {
      const size_t slot = at(pair.a, pair.b);
      if (skip[slot] != kNone) continue;
      PairCache& entry = cache[slot];
      if (entry.frame == k - 1 && !changed[pair.a] && !changed[pair.b]) {
        ++result.stats.reused;
      } else {
        ++result.stats.classified;
        const ClassifyResult answer = classify(world[pair.a], world[pair.b]);
        entry.relation = answer.relation;
        ++result.stats.decided_by[static_cast<int>(answer.decided_by)];
        entry.near = false;
        const bool colliding = collides(entry.relation);
        if (!colliding && half_clearance > 0) {
          entry.near = collides(
              classify(grown(world[pair.a], half_clearance), grown(world[pair.b], half_clearance))
                  .relation);
        }
        if (colliding || entry.near) {
          const auto [a, b] = ordered(pair.a, pair.b);
          entry.contact = contact(world[a], world[b]);
          ++result.stats.contacts;
        }
      }
      entry.frame = k;
      const bool colliding = collides(entry.relation);
      if (!colliding && !entry.near) continue;
      std::vector<int>& slots = colliding ? collision_slot : near_slot;
      std::vector<Accumulator>& list = colliding ? collisions : near_misses;
      if (slots[slot] < 0) {
        slots[slot] = static_cast<int>(list.size());
        list.emplace_back();
        const auto [a, b] = ordered(pair.a, pair.b);
        list.back().summary.a = a;
        list.back().summary.b = b;
      }
      list[slots[slot]].add(k, entry.contact);
      if (colliding && options.observe_contacts) {
        const auto [a, b] = ordered(pair.a, pair.b);
        frame_contacts.push_back({a, b, entry.relation, entry.contact});
      }
    }
    if (options.observe_contacts) {
      std::sort(frame_contacts.begin(), frame_contacts.end(),
                [&](const FrameContact& x, const FrameContact& y) {
                  return std::tie(rank[x.a], rank[x.b]) < std::tie(rank[y.a], rank[y.b]);
                });
      options.observe_contacts(k, frame_contacts);
    }
    if (options.progress && (k - result.first_frame + 1) % options.progress_every == 0) {
      options.progress(k - result.first_frame + 1, result.frames);
    }
  }

  auto by_names = [&](const auto& x, const auto& y) {
    return std::tie(result.names[x.a], result.names[x.b]) <
           std::tie(result.names[y.a], result.names[y.b]);
  };
  for (Accumulator& acc : collisions) result.collisions.push_back(acc.summary);
  for (Accumulator& acc : near_misses) {
    acc.summary.max_depth = -acc.summary.max_depth;  // the gap estimate, file units
    result.near_misses.push_back(acc.summary);
  }
  std::sort(result.collisions.begin(), result.collisions.end(), by_names);
  std::sort(result.near_misses.begin(), result.near_misses.end(), by_names);
  std::sort(result.skipped.begin(), result.skipped.end(), by_names);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int i, int j) { return result.names[i] < result.names[j]; });
  for (int i : order) {
    if (tunnel_count[i] == 0) continue;
    std::ostringstream w;
    w << "possible tunnelling: " << result.names[i]
      << " moved more than its smallest diameter between " << tunnel_count[i]
      << " pairs of consecutive frames (first " << tunnel_first[i] << " to " << tunnel_first[i] + 1
      << ", up to " << tunnel_max[i] << " " << (scene.units.empty() ? "file units" : scene.units)
      << "); check at a higher --fps";
    result.warnings.push_back(w.str());
  }
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  return result;
}

}  // namespace ovoid::anim
