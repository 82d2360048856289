#include "anim/check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "anim/fork_join.h"
#include "anim/limits.h"
#include "anim/skin_stage.h"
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

namespace {

/// The result's header: names, rate, range, warnings, tolerance.
CheckResult begin_result(const Scene& scene, const CheckOptions& options,
                         const std::vector<std::string>& names) {
  CheckResult result;
  result.units = scene.units;
  result.names = names;
  result.animation = scene.characters.front().clip_data.name;
  result.fps = check_frame_rate(scene, options.fps);
  result.start_time = scene.characters.front().clip_data.start;
  result.clip_frames = check_clip_frames(scene, result.fps);
  std::tie(result.first_frame, result.last_frame) = frame_range(options, result.clip_frames);
  result.frames = result.last_frame - result.first_frame + 1;
  for (const SceneCharacter& c : scene.characters) {
    for (const auto* list : {&c.character.warnings, &c.clip_data.warnings, &c.rig.warnings})
      result.warnings.insert(result.warnings.end(), list->begin(), list->end());
  }
  if (options.tolerance >= 0) {
    result.tolerance = options.tolerance;
    result.tolerance_origin = "--tolerance";
  } else {
    const Tolerance d = default_tolerance(scene);
    result.tolerance = d.depth;
    result.tolerance_origin = d.origin;
  }
  return result;
}

/// The stages of one check and what they accumulate over its frames.
struct FrameLoop {
  FrameLoop(const Scene& scene, const CheckOptions& options, CheckResult& result, ScenePoser& poser,
            SkinStage& skin, const PairFilter& filter)
      : options(options),
        result(result),
        poser(poser),
        skin(skin),
        filter(filter),
        order(result.names),
        n(result.names.size()),
        narrow(poser.ellipsoids().size() * poser.ellipsoids().size(), options.clearance),
        collisions(n * n),
        contacts(n * n),
        near_misses(n * n),
        tunnels(poser.ellipsoids().size()),
        scene_path(scene.path),
        skin_pairs_checked(static_cast<size_t>(skin.checked_pairs())) {
    if (!options.discrete) {
      sweep = std::make_unique<SweepStage>(
          scene, poser.ellipsoids(), [&filter](int i, int j) { return filter.checked(i, j); },
          result.fps, result.start_time, name_ranks());
      // Skin pairs still sampled (skin_sweep.h): watch only their ellipsoids for tunnelling.
      std::vector<char> sampled(scene.characters.size(), 0);
      if (skin.any()) {
        skin_sweep = std::make_unique<SkinSweep>(scene, skin, order, result.fps, result.start_time);
        sampled = skin_sweep->still_sampled();
      }
      std::vector<char> watched(poser.ellipsoids().size(), 0);
      for (size_t i = 0; i < watched.size(); ++i)
        watched[i] = sampled[poser.ellipsoids()[i].character];
      tunnels.watch_only(std::move(watched));
    }
  }

  size_t slot(int a, int b) const {
    return static_cast<size_t>(std::min(a, b)) * n + static_cast<size_t>(std::max(a, b));
  }

  /// A meeting pair (a before b by name) of frame k: a collision deeper than the tolerance, else
  /// a contact.
  void meet(int k, int a, int b, Relation relation, const Contact& c, bool on_skin) {
    const bool deep = relation == Relation::Overlapping && c.depth > result.tolerance;
    PairSummaries& list = deep ? collisions : contacts;
    if (on_skin) {
      list.add_skin(slot(a, b), a, b, k, c.depth, c.point);
    } else {
      list.add(slot(a, b), a, b, k, c);
    }
    frame_contacts.push_back({a, b, relation, c, deep});
  }

  /// The candidate pairs of frame k answered on `threads` threads, each on its own contiguous
  /// part of the list with its own counters (the narrow phase writes only each pair's own cache
  /// entry), summed afterwards in thread order: the same answers and counters as one thread.
  void answer_in_parallel(int k, const std::vector<Ellipsoid>& world) {
    const int threads = pool->threads();
    std::vector<CheckStats> part_stats(threads);
    const size_t count = checked_pairs.size();
    for (const CheckedPair& p : checked_pairs) narrow.prepare(p.slot);
    pool->run([&](int t) {
      const size_t begin = count * t / threads, end = count * (t + 1) / threads;
      for (size_t i = begin; i < end; ++i) {
        const CheckedPair& p = checked_pairs[i];
        narrow.answer(p.slot, k, p.a, p.b, world, poser.changed(), part_stats[t],
                      known_contact(k, p.a, p.b));
      }
    });
    for (const CheckStats& s : part_stats) {
      result.stats.reused += s.reused;
      result.stats.classified += s.classified;
      result.stats.contacts += s.contacts;
      result.stats.contacts_known += s.contacts_known;
      for (size_t d = 0; d < s.decided_by.size(); ++d)
        result.stats.decided_by[d] += s.decided_by[d];
    }
  }

  /// Continuous: the sweep's contact of pair (a, b) at frame k, solved on the same ellipsoids
  /// in the same order (SweepStage::frame_contact), or nullptr.
  const Contact* known_contact(int k, int a, int b) const {
    return sweep && k > result.first_frame ? sweep->frame_contact(k, a, b) : nullptr;
  }

  /// Per scene ellipsoid, its name's rank: the sweep takes each pair in the report's order.
  std::vector<int> name_ranks() const {
    std::vector<int> rank(n);
    for (size_t i = 0; i < n; ++i) rank[i] = order.rank(static_cast<int>(i));
    return rank;
  }

  void ellipsoid_pairs(int k) {
    const std::vector<Ellipsoid>& world = poser.world();
    // Continuous: the sweep's pairs over the interval ending here hold the frame's (its swept
    // boxes hold the frame's boxes); only those whose frame boxes overlap are the frame's.
    const std::vector<BoxPair>* swept =
        sweep && k > result.first_frame ? sweep->frame_candidates(k) : nullptr;
    if (swept) {
      frame_candidates.clear();
      for (const BoxPair& p : *swept)
        if (boxes_overlap(boxes[p.a], boxes[p.b])) frame_candidates.push_back(p);
    }
    const std::vector<BoxPair>& candidates = swept ? frame_candidates : broad.update(boxes);
    result.stats.candidate_pairs += static_cast<long>(candidates.size());
    count_work(k, candidates.size());
    checked_pairs.clear();
    for (const BoxPair& pair : candidates) {
      if (!filter.checked(pair.a, pair.b)) continue;
      const auto [a, b] = order.ordered(pair.a, pair.b);
      checked_pairs.push_back({filter.slot(pair.a, pair.b), a, b});
    }
    const bool parallel = pool && checked_pairs.size() >= kParallelPairs;
    if (parallel) answer_in_parallel(k, world);
    for (const CheckedPair& p : checked_pairs) {
      const int a = p.a, b = p.b;
      // In parallel the answers are in the cache for frame k already; answer() returns them.
      const PairAnswer& answer = parallel ? narrow.cached(p.slot)
                                          : narrow.answer(p.slot, k, a, b, world, poser.changed(),
                                                          result.stats, known_contact(k, a, b));
      if (answer.colliding()) {
        meet(k, a, b, answer.relation, answer.contact, false);
      } else if (answer.near) {
        near_misses.add(slot(a, b), a, b, k, answer.contact);
      }
    }
  }

  void skin_pairs(int k) {
    for (const SkinPairHit& h : skin.check_frame(poser.joints(), result.stats.skin)) {
      const auto [a, b] = order.ordered(h.a, h.b);
      Contact c{};
      // From a towards b (skin_tree.h); the report writes none for a skin pair, `ovoid render`
      // draws it on the contact marker.
      c.normal = a == h.a ? h.normal : Eigen::Vector3d(-h.normal);
      c.plane.normal = Eigen::Vector3d::Zero();
      c.depth = h.depth;
      c.point = h.point;
      meet(k, a, b, Relation::Overlapping, c, true);
    }
  }

  /// Counts frame k's work (check.h, CheckOptions::max_work) and stops when it passes the cap.
  void count_work(int k, size_t candidates) {
    work += 1.0 + static_cast<double>(poser.world().size() + candidates + skin_pairs_checked);
    if (work > options.max_work) {
      std::ostringstream s;
      s << scene_path << ": at frame " << k << " of " << result.first_frame << ":"
        << result.last_frame << " the check's work passed --max-work (" << options.max_work
        << " units: 1 a frame, 1 an ellipsoid, 1 a candidate pair; docs/reliability.md); raise "
           "--max-work, lower --fps or check fewer frames with --frames A:B";
      throw InputError(s.str());
    }
  }

  void frame(int k) {
    poser.pose_frame(k, result.fps, options.observe || skin.any());
    tunnels.observe(k, poser.world());
    boxes_of(poser.world(), 0.5 * options.clearance, boxes);
    if (sweep) {
      // Without a clearance the frame's boxes are the ellipsoids' own: the sweep takes them.
      if (k > result.first_frame)
        sweep->interval(k, previous, poser.world(), &poser.similarities(),
                        options.clearance > 0 ? nullptr : &boxes);
      previous = poser.world();
    }
    if (options.observe) options.observe(k, poser.joints(), poser.world());
    frame_contacts.clear();
    ellipsoid_pairs(k);
    if (skin.any()) {
      skin_pairs(k);
      if (options.observe_skin) options.observe_skin(k, skin.views());
      if (skin_sweep) skin_sweep->frame(k, poser.joints());
    }
    if (options.observe_contacts) {
      std::sort(frame_contacts.begin(), frame_contacts.end(),
                [&](const FrameContact& x, const FrameContact& y) {
                  return order.pair_less(x.a, x.b, y.a, y.b);
                });
      options.observe_contacts(k, frame_contacts);
    }
  }

  const CheckOptions& options;
  CheckResult& result;
  ScenePoser& poser;
  SkinStage& skin;
  const PairFilter& filter;
  const NameOrder order;
  const size_t n;
  NarrowPhase narrow;
  PairSummaries collisions, contacts, near_misses;
  TunnelWatch tunnels;
  std::unique_ptr<SweepStage> sweep;
  /// Threads for big frames (CheckOptions::threads > 1), started once for the check.
  std::unique_ptr<ForkJoin> pool = options.threads > 1 ? std::make_unique<ForkJoin>(options.threads)
                                                       : nullptr;
  struct CheckedPair {
    size_t slot;
    int a, b;  // a before b by name
  };
  std::vector<CheckedPair> checked_pairs;  // this frame's candidates that the filter checks
  std::unique_ptr<SkinSweep> skin_sweep;
  std::vector<Ellipsoid> previous;
  SweepAndPrune broad;
  std::vector<BoxPair> frame_candidates;  // continuous: the frame's, from the sweep's
  std::vector<Aabb> boxes;
  std::vector<FrameContact> frame_contacts;
  const std::string scene_path;
  const size_t skin_pairs_checked;
  double work = 0;
};

/// Refuses a check whose estimated work, frames x (1 + ellipsoids + the rest pose's candidate
/// pairs + skin region pairs), is more than options.max_work: at once, before the frame loop.
void check_work_estimate(const Scene& scene, const CheckOptions& options, const CheckResult& result,
                         const std::vector<Ellipsoid>& rest, const PairFilter& filter,
                         long skin_pairs) {
  std::vector<Aabb> boxes;
  boxes_of(rest, 0.5 * options.clearance, boxes);
  SweepAndPrune sweep;
  long candidates = 0;
  for (const BoxPair& pair : sweep.update(boxes)) candidates += filter.checked(pair.a, pair.b);
  const double per_frame =
      1.0 + static_cast<double>(rest.size()) + static_cast<double>(candidates + skin_pairs);
  const double estimate = static_cast<double>(result.frames) * per_frame;
  if (!(estimate <= options.max_work)) {
    std::ostringstream s;
    s << scene.path << ": " << result.frames << " frames (" << result.first_frame << ":"
      << result.last_frame << " at " << result.fps << " fps) x " << per_frame
      << " units a frame (1 + " << rest.size() << " ellipsoids + " << candidates
      << " candidate pairs in the rest pose";
    if (skin_pairs > 0) s << " + " << skin_pairs << " skin region pairs";
    s << ") is about " << estimate << " units of work, more than --max-work (" << options.max_work
      << "; docs/reliability.md); raise --max-work, lower --fps or check fewer frames with "
         "--frames A:B";
    throw InputError(s.str());
  }
}

}  // namespace

CheckResult check_scene(const Scene& scene, const CheckOptions& options) {
  const auto start_clock = std::chrono::steady_clock::now();
  ScenePoser poser(scene);
  std::vector<std::string> names = poser.names();
  SkinStage skin(scene, names, options.proxies);
  CheckResult result = begin_result(scene, options, names);
  for (std::string& w : skin.warnings()) result.warnings.push_back(std::move(w));

  poser.pose_rest();
  const PairFilter filter(scene, poser.ellipsoids(), poser.world(), result.names, skin.on_skin());
  result.skipped = filter.skipped();
  for (const SkippedPair& s : skin.skipped()) result.skipped.push_back(s);
  const NameOrder order(result.names);
  std::sort(result.skipped.begin(), result.skipped.end(),
            [&](const SkippedPair& x, const SkippedPair& y) {
              return order.pair_less(x.a, x.b, y.a, y.b);
            });
  result.pairs_considered = filter.checked_pairs() + skin.checked_pairs();
  check_work_estimate(scene, options, result, poser.world(), filter, skin.checked_pairs());

  FrameLoop loop(scene, options, result, poser, skin, filter);
  for (int k = result.first_frame; k <= result.last_frame; ++k) {
    loop.frame(k);
    if (options.progress && (k - result.first_frame + 1) % options.progress_every == 0)
      options.progress(k - result.first_frame + 1, result.frames);
  }
  result.collisions = loop.collisions.sorted(order);
  result.contacts = loop.contacts.sorted(order);
  result.near_misses = loop.near_misses.sorted(order);
  for (PairSummary& p : result.near_misses) p.max_depth = -p.max_depth;  // the gap, file units
  const auto time_of = [&result](int frame) { return result.time_of(frame); };
  if (loop.sweep) {
    result.continuous = true;
    result.undecided = merge_sweep(*loop.sweep, order, result.tolerance, time_of, result.collisions,
                                   result.contacts);
    result.sweep = loop.sweep->stats();
    if (loop.skin_sweep) {
      merge_skin_sweep(loop.skin_sweep->hits(), order, result.tolerance, result.collisions,
                       result.contacts);
      result.skin_sweep = loop.skin_sweep->stats();
      for (std::string& w : loop.skin_sweep->warnings(result.names))
        result.warnings.push_back(std::move(w));
    }
    for (const UndecidedPair& u : result.undecided) {
      std::ostringstream w;
      w << "undecided between frames: " << result.names[u.a] << "-" << result.names[u.b] << " in "
        << u.times.size() << (u.times.size() == 1 ? " interval" : " intervals") << " from "
        << u.times.front().first << " s (more than " << kSweepMaxEvaluations
        << " poses per interval); check at a higher --fps";
      result.warnings.push_back(w.str());
    }
  } else {
    sampled_times(time_of, result.collisions);
    sampled_times(time_of, result.contacts);
  }
  sampled_times(time_of, result.near_misses);
  for (std::string& w : loop.tunnels.warnings(poser.names(), scene.units))
    result.warnings.push_back(std::move(w));
  result.stats.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  return result;
}

}  // namespace ovoid::anim
