#include "anim/check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "anim/limits.h"
#include "core/broadphase.h"
#include "core/error.h"

namespace ovoid::anim {
namespace {

/// The checked range of `options` for a scene whose longest clip has `clip_frames` frames.
std::pair<int, int> frame_range(const CheckOptions& options, int clip_frames) {
  const int first = options.first_frame;
  const int last = options.last_frame < 0 ? clip_frames - 1 : options.last_frame;
  if (first < 0 || last >= clip_frames || first > last) {
    throw InputError("--frames " + std::to_string(options.first_frame) + ":" +
                     std::to_string(last) +
                     ": outside the clip's frames 0:" + std::to_string(clip_frames - 1));
  }
  return {first, last};
}

/// The world box of each ellipsoid, grown by `margin` on every side.
void boxes_of(const std::vector<Ellipsoid>& world, double margin, std::vector<Aabb>& boxes) {
  boxes.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    boxes[i] = world[i].aabb();
    if (margin > 0) {
      boxes[i].min.array() -= margin;
      boxes[i].max.array() += margin;
    }
  }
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
  if (!scene.characters.empty()) result.animation = scene.characters.front().clip_data.name;
  ScenePoser poser(scene);
  result.names = poser.names();
  const NameOrder order(result.names);
  result.fps = check_frame_rate(scene, options.fps);
  result.start_time = scene.characters.front().clip_data.start;
  result.clip_frames = check_clip_frames(scene, result.fps);
  std::tie(result.first_frame, result.last_frame) = frame_range(options, result.clip_frames);
  result.frames = result.last_frame - result.first_frame + 1;
  for (const SceneCharacter& c : scene.characters) {
    for (const auto* list : {&c.character.warnings, &c.clip_data.warnings, &c.rig.warnings})
      result.warnings.insert(result.warnings.end(), list->begin(), list->end());
  }

  poser.pose_rest();
  const PairFilter filter(scene, poser.ellipsoids(), poser.world(), result.names);
  result.skipped = filter.skipped();
  result.pairs_considered = filter.checked_pairs();

  const size_t n = result.names.size();
  NarrowPhase narrow(n * n, options.clearance);
  PairSummaries collisions(n * n), near_misses(n * n);
  TunnelWatch tunnels(n);
  SweepAndPrune sweep;
  std::vector<Aabb> boxes;
  std::vector<FrameContact> frame_contacts;
  for (int k = result.first_frame; k <= result.last_frame; ++k) {
    poser.pose_frame(k, result.fps, static_cast<bool>(options.observe));
    const std::vector<Ellipsoid>& world = poser.world();
    tunnels.observe(k, world);
    if (options.observe) options.observe(k, poser.joints(), world);
    boxes_of(world, 0.5 * options.clearance, boxes);
    const std::vector<BoxPair>& candidates = sweep.update(boxes);
    result.stats.candidate_pairs += static_cast<long>(candidates.size());
    frame_contacts.clear();
    for (const BoxPair& pair : candidates) {
      const size_t slot = filter.slot(pair.a, pair.b);
      if (!filter.checked(pair.a, pair.b)) continue;
      const auto [a, b] = order.ordered(pair.a, pair.b);
      const PairAnswer& answer = narrow.answer(slot, k, a, b, world, poser.changed(), result.stats);
      if (answer.colliding()) {
        collisions.add(slot, a, b, k, answer.contact);
        frame_contacts.push_back({a, b, answer.relation, answer.contact});
      } else if (answer.near) {
        near_misses.add(slot, a, b, k, answer.contact);
      }
    }
    if (options.observe_contacts) {
      std::sort(frame_contacts.begin(), frame_contacts.end(),
                [&](const FrameContact& x, const FrameContact& y) {
                  return order.pair_less(x.a, x.b, y.a, y.b);
                });
      options.observe_contacts(k, frame_contacts);
    }
    if (options.progress && (k - result.first_frame + 1) % options.progress_every == 0) {
      options.progress(k - result.first_frame + 1, result.frames);
    }
  }

  result.collisions = collisions.sorted(order);
  result.near_misses = near_misses.sorted(order);
  for (PairSummary& p : result.near_misses) p.max_depth = -p.max_depth;  // the gap, file units
  for (std::string& w : tunnels.warnings(result.names, scene.units))
    result.warnings.push_back(std::move(w));
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  return result;
}

}  // namespace ovoid::anim
