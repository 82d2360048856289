// The skin layer on the shared skinned characters (../shared/data; skipped when absent): the
// certified bound at every frame, and the checker's pairs against the brute force.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "anim/check.h"
#include "anim/rig.h"
#include "anim/scene.h"
#include "anim/skin.h"
#include "anim/skin_check.h"
#include "testkit/skin_brute_force.h"
#include "tests/support/exact_enclosure.h"
#include "tests/support/shared_data.h"

namespace {

struct Loaded {
  ovoid::anim::Character character;
  ovoid::anim::Rig rig;
  ovoid::anim::SkinChecker checker;
};

Loaded load(const std::string& name) {
  const std::string path = ovoid::test::shared_data(name);
  Loaded l;
  l.character = ovoid::anim::import_character(path);
  l.rig = ovoid::anim::build_rig(l.character, ovoid::anim::RigKind::Auto);
  l.checker = ovoid::anim::prepare_skin_checker(l.character, l.rig,
                                                ovoid::anim::import_skin(path, l.character));
  return l;
}

/// Joint world transforms of frame k of a clip at its own rate.
std::vector<Eigen::Affine3d> frame_pose(const ovoid::anim::Character& c,
                                        const ovoid::anim::Clip& clip, int k) {
  const double t = clip.start + k / clip.fps;
  return ovoid::anim::forward_kinematics(c.skeleton, ovoid::anim::sample(c.skeleton, clip, t));
}

}  // namespace

TEST_CASE("the shared characters' skins load: welded, all influences, regions",
          "[anim][skin][data]") {
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x");
  CAPTURE(name);
  const Loaded l = load(name);
  const ovoid::anim::Skin& skin = l.checker.skin;
  std::cout << name << ": " << skin.vertex_count() << " vertices, " << skin.triangles.size()
            << " triangles, " << skin.regions.size() << " regions, " << l.checker.pairs.size()
            << " pairs checked, " << l.checker.skipped.size() << " skipped, "
            << l.character.clips.size() << " animations\n";
  std::map<std::string, int> reasons;
  for (const ovoid::anim::SkinSkippedPair& p : l.checker.skipped) ++reasons[p.reason];
  for (const auto& [reason, count] : reasons)
    std::cout << "  skipped, " << reason << ": " << count << "\n";
  for (const std::string& w : skin.warnings) std::cout << "  warning: " << w << "\n";
  CHECK(skin.triangles.size() > 1000);
  CHECK(!skin.regions.empty());
  CHECK(!l.checker.pairs.empty());
}

TEST_CASE(
    "every deformed vertex is inside its region's certified ellipsoid at every frame of "
    "every shared skinned clip (exact)",
    "[anim][skin][data]") {
  // Premise: bound_region's growth is certified (skin_bound.h). Checked here by rational
  // arithmetic (tests/support/exact_enclosure.h), which shares no code with core/. A vertex whose
  // double level is below 0.5 is inside without the exact test: the level's relative error is at
  // most 256 u r_max / r_min (core/enclose.h), below 1e-9 for every aspect bound_region allows.
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x");
  CAPTURE(name);
  Loaded l = load(name);
  long exact = 0, vertices = 0, grown = 0, frames = 0;
  for (const ovoid::anim::Clip& clip : l.character.clips) {
    for (int k = 0; k < clip.frame_count(); ++k) {
      ++frames;
      const ovoid::anim::SkinFrameResult f =
          ovoid::anim::check_skin_frame(l.checker, frame_pose(l.character, clip, k), false);
      grown += f.stats.grown;
      for (size_t r = 0; r < l.checker.skin.regions.size(); ++r) {
        const ovoid::Ellipsoid& e = l.checker.world[r];
        const ovoid::test::ExactEllipsoid exact_e(e);
        int outside = 0;
        for (int v : l.checker.skin.regions[r].vertices) {
          ++vertices;
          const Eigen::Vector3d& x = l.checker.positions[v];
          if (e.level(x) < 0.5) continue;
          ++exact;
          outside += exact_e.contains(x) ? 0 : 1;
        }
        CAPTURE(clip.name, k, r);
        REQUIRE(outside == 0);
      }
    }
  }
  std::cout << name << ": " << frames << " frames, " << vertices << " region vertices (" << exact
            << " tested exactly), " << grown << " region ellipsoids grown\n";
  CHECK(grown > 0);  // the bind-pose fits alone do not bound the deformed skin
}

TEST_CASE(
    "the checker's skin pairs are the brute force's on every animation of the shared "
    "characters",
    "[anim][skin][data]") {
  // The brute force tests every triangle pair of every checked region pair with its own exact
  // triangle test (testkit/skin_brute_force.h); the checker culls by certified ellipsoids and
  // trees. Frames: every frame of Cesium Man, every 10th of the robot's 14 animations (the brute
  // force costs ~0.3–0.6 s a frame on the build machine).
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x");
  // OVOID_SKIN_BRUTE_STEP=1 checks every frame of every animation (a few minutes).
  const char* step_env = std::getenv("OVOID_SKIN_BRUTE_STEP");
  const int step = step_env != nullptr         ? std::max(1, std::atoi(step_env))
                   : name == "cesium_man.glb"  ? ovoid::test::kSanitizerStride
                   : name == "bcn_epileptic.x" ? 20 * ovoid::test::kSanitizerStride
                                               : 10 * ovoid::test::kSanitizerStride;
  CAPTURE(name, step);
  Loaded l = load(name);
  // The pairs never checked, by their definitions.
  const ovoid::test::BruteForceSkin pairs =
      ovoid::test::brute_force_pairs(l.character, l.checker.skin);
  CHECK(pairs.checked == l.checker.pairs);
  REQUIRE(pairs.skipped.size() == l.checker.skipped.size());
  for (size_t k = 0; k < pairs.skipped.size(); ++k) {
    CHECK(pairs.skipped[k].first.first == l.checker.skipped[k].a);
    CHECK(pairs.skipped[k].first.second == l.checker.skipped[k].b);
    CHECK(pairs.skipped[k].second == l.checker.skipped[k].reason);
  }
  long frames = 0, pair_frames = 0;
  double checker_s = 0, brute_s = 0;
  for (const ovoid::anim::Clip& clip : l.character.clips) {
    for (int k = 0; k < clip.frame_count(); k += step) {
      ++frames;
      const auto t0 = std::chrono::steady_clock::now();
      const ovoid::anim::SkinFrameResult f =
          ovoid::anim::check_skin_frame(l.checker, frame_pose(l.character, clip, k), false);
      const auto t1 = std::chrono::steady_clock::now();
      std::vector<std::pair<int, int>> got;
      for (const ovoid::anim::SkinHit& h : f.hits) got.push_back({h.a, h.b});
      const std::vector<std::pair<int, int>> brute =
          ovoid::test::brute_force_hits(l.checker.skin, l.checker.positions, pairs.checked);
      const auto t2 = std::chrono::steady_clock::now();
      checker_s += std::chrono::duration<double>(t1 - t0).count();
      brute_s += std::chrono::duration<double>(t2 - t1).count();
      CAPTURE(clip.name, k);
      CHECK(got == brute);
      pair_frames += static_cast<long>(brute.size());
    }
  }
  std::cout << name << ": " << frames << " frames (every " << step << "th), " << pair_frames
            << " intersecting pair-frames; checker " << 1e3 * checker_s / frames
            << " ms/frame, brute force " << 1e3 * brute_s / frames << " ms/frame\n";
  // The sanitizer run's sparse frames may all be clean; the Release run's must not be.
  if (ovoid::test::kSanitizerStride == 1) CHECK(pair_frames > 0);
}

TEST_CASE("report: precision and recall of the ellipsoid-only answer against the skin's",
          "[anim][skin][data]") {
  // The measurement of issue 12's table, printed: per animation, the pair-frames that the
  // ellipsoid-only answer (check_scene with proxies) and the default check (the skin stage) flag,
  // against the skin's own answer (check_skin_frame's intersecting region pairs), by bone name.
  // The property asserted: the default check's answer is the skin's (precision = recall = 1).
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x");
  CAPTURE(name);
  Loaded l = load(name);
  ovoid::anim::Scene scene = ovoid::anim::scene_from_clip(ovoid::test::shared_data(name));
  std::cout << name << "\n  animation | frames | skin pair-frames | ellipsoids: flagged | precision"
            << " | recall | check: flagged | precision | recall\n";
  using Key = std::tuple<int, std::string, std::string>;
  auto ratio = [](long part, size_t whole) {
    return whole == 0 ? std::string("-") : std::to_string(double(part) / whole).substr(0, 4);
  };
  for (const ovoid::anim::Clip& clip : l.character.clips) {
    CAPTURE(clip.name);
    scene.characters[0].clip_data = clip;
    scene.fps = clip.fps;
    auto flagged_by = [&](bool proxies, int& frames) {
      std::set<Key> flagged;
      ovoid::anim::CheckOptions options;
      options.proxies = proxies;
      // Frame answers only (observe_contacts): the sweep between frames is not measured here.
      options.discrete = true;
      std::vector<std::string> names;
      options.observe_contacts = [&](int frame,
                                     const std::vector<ovoid::anim::FrameContact>& contacts) {
        for (const ovoid::anim::FrameContact& c : contacts)
          flagged.insert({frame, names[c.a], names[c.b]});
      };
      names = ovoid::anim::scene_ellipsoid_names(scene);
      // The skin stage may name regions without an ellipsoid after the ellipsoids.
      ovoid::anim::CheckOptions probe_options;
      probe_options.discrete = true;  // the names only: no sweep between frames
      const ovoid::anim::CheckResult probe = ovoid::anim::check_scene(scene, probe_options);
      names = probe.names;
      const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, options);
      frames = r.frames;
      return flagged;
    };
    int frames = 0;
    const std::set<Key> ellipsoids = flagged_by(true, frames), check = flagged_by(false, frames);
    std::set<Key> skin;
    for (int k = 0; k < frames; ++k) {
      const ovoid::anim::SkinFrameResult f =
          ovoid::anim::check_skin_frame(l.checker, frame_pose(l.character, clip, k), false);
      for (const ovoid::anim::SkinHit& h : f.hits) {
        std::string a = l.character.skeleton.joints[l.checker.skin.regions[h.a].joint].name;
        std::string b = l.character.skeleton.joints[l.checker.skin.regions[h.b].joint].name;
        if (b < a) std::swap(a, b);
        skin.insert({k, a, b});
      }
    }
    long e_both = 0, c_both = 0;
    for (const Key& k : ellipsoids) e_both += skin.count(k);
    for (const Key& k : check) c_both += skin.count(k);
    std::cout << "  " << clip.name << " | " << frames << " | " << skin.size() << " | "
              << ellipsoids.size() << " | " << ratio(e_both, ellipsoids.size()) << " | "
              << ratio(e_both, skin.size()) << " | " << check.size() << " | "
              << ratio(c_both, check.size()) << " | " << ratio(c_both, skin.size()) << "\n";
    CHECK(check == skin);
  }
}

TEST_CASE("static multi-object files are confirmed on their triangles as the brute force says",
          "[anim][skin][data]") {
  // A file without animation is checked as it stands (its one frame is its rest pose): only
  // mesh-adjacent parts are skipped, and every other pair of parts is decided on the triangles.
  const std::string name =
      GENERATE(as<std::string>{}, "jeep_psionic.3ds", "fels_rock.3ds", "bcn_epileptic.x");
  CAPTURE(name);
  const std::string path = ovoid::test::shared_data(name);
  const ovoid::anim::Character character = ovoid::anim::import_character(path);
  const ovoid::anim::Rig rig = ovoid::anim::build_rig(character, ovoid::anim::RigKind::Auto);
  const bool animated = !character.clips.empty();
  ovoid::anim::SkinChecker checker = ovoid::anim::prepare_skin_checker(
      character, rig, ovoid::anim::import_skin(path, character), animated);
  const ovoid::anim::SkinFrameResult f = ovoid::anim::check_skin_frame(
      checker, ovoid::anim::forward_kinematics(character.skeleton,
                                               ovoid::anim::rest_pose(character.skeleton)));
  std::vector<std::pair<int, int>> got;
  for (const ovoid::anim::SkinHit& h : f.hits) got.push_back({h.a, h.b});
  CHECK(got == ovoid::test::brute_force_hits(checker.skin, checker.positions, checker.pairs));
  std::cout << name << ": " << checker.skin.triangles.size() << " triangles, "
            << checker.skin.regions.size() << " parts, " << checker.pairs.size()
            << " pairs checked, " << got.size() << " intersecting in the file's pose\n";
}

TEST_CASE(
    "the checker's skin pairs are the brute force's in random poses of the shared "
    "characters",
    "[anim][skin][data]") {
  // Random poses cross the skin far more than the clips do (limbs through the body), so this
  // exercises deep and grazing crossings alike: every joint's rest rotation composed with a
  // random rotation of up to 70° about a random axis (std::mt19937, seed printed).
  const std::string name =
      GENERATE(as<std::string>{}, "cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x");
  const unsigned seed = 2024;
  CAPTURE(name, seed);
  Loaded l = load(name);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  const int poses = ovoid::test::kSanitizerStride > 1 ? 4 : 12;
  int with_hits = 0;
  long pair_frames = 0;
  for (int k = 0; k < poses; ++k) {
    ovoid::anim::Pose pose = ovoid::anim::rest_pose(l.character.skeleton);
    for (ovoid::anim::LocalTransform& t : pose) {
      Eigen::Vector3d axis(uniform(rng), uniform(rng), uniform(rng));
      const double angle = 1.22 * uniform(rng);
      if (axis.norm() > 1e-3)
        t.rotation = t.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
    }
    const ovoid::anim::SkinFrameResult f = ovoid::anim::check_skin_frame(
        l.checker, ovoid::anim::forward_kinematics(l.character.skeleton, pose), false);
    std::vector<std::pair<int, int>> got;
    for (const ovoid::anim::SkinHit& h : f.hits) got.push_back({h.a, h.b});
    CAPTURE(k);
    CHECK(got ==
          ovoid::test::brute_force_hits(l.checker.skin, l.checker.positions, l.checker.pairs));
    with_hits += !got.empty();
    pair_frames += static_cast<long>(got.size());
  }
  std::cout << name << ": seed " << seed << ", " << with_hits << " of " << poses
            << " random poses cross the skin (" << pair_frames << " pairs)\n";
  CHECK(with_hits > 0);
}

TEST_CASE("ovoid check's report on a skinned character is the brute force's, frame by frame",
          "[anim][skin][data]") {
  // The product path end to end — scene_from_clip, the pair filter, the frame loop with its skin
  // stage, the summaries — against the brute force on the same deformed skin: every pair-frame
  // the report lists (collisions and contacts together) and no other.
  const std::string path = ovoid::test::shared_data("cesium_man.glb");
  const ovoid::anim::Scene scene = ovoid::anim::scenes_from_clip(path, "").front();
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, {});
  std::set<std::tuple<int, std::string, std::string>> reported;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const ovoid::anim::PairSummary& p : *list) {
      CHECK(p.skin);
      for (const auto& [first, last] : p.intervals)
        for (int k = first; k <= last; ++k) reported.insert({k, r.names[p.a], r.names[p.b]});
    }
  }
  Loaded l = load("cesium_man.glb");
  const ovoid::test::BruteForceSkin pairs =
      ovoid::test::brute_force_pairs(l.character, l.checker.skin);
  const ovoid::anim::Clip& clip = scene.characters.front().clip_data;
  std::set<std::tuple<int, std::string, std::string>> brute;
  // Under the sanitizers every kSanitizerStride-th frame (the report's other frames dropped).
  const int stride = ovoid::test::kSanitizerStride;
  for (auto it = reported.begin(); it != reported.end();)
    it = (std::get<0>(*it) - r.first_frame) % stride != 0 ? reported.erase(it) : std::next(it);
  for (int k = r.first_frame; k <= r.last_frame; k += stride) {
    ovoid::anim::check_skin_frame(l.checker, frame_pose(l.character, clip, k), false);
    for (const auto& [a, b] :
         ovoid::test::brute_force_hits(l.checker.skin, l.checker.positions, pairs.checked)) {
      const auto& joints = l.character.skeleton.joints;
      const std::string x = joints[l.checker.skin.regions[a].joint].name,
                        y = joints[l.checker.skin.regions[b].joint].name;
      brute.insert({k, std::min(x, y), std::max(x, y)});
    }
  }
  CHECK(reported.size() > 0);
  CHECK(reported == brute);
}

TEST_CASE(
    "two skinned characters in one scene: their pairs are decided on both skins, as the brute "
    "force says",
    "[anim][skin][data]") {
  // Two Cesium Men 0.4 m apart side by side: their swinging arms cross in some frames. The report's
  // cross-character pairs (collisions and contacts, level skin) against the brute force on the
  // two deformed skins: every region pair, every triangle pair whose exact boxes overlap
  // (testkit's own triangle test; no ellipsoid, no tree).
  const std::string path = ovoid::test::shared_data("cesium_man.glb");
  const std::filesystem::path dir = std::filesystem::path(OVOID_TEST_CACHE) / "two_skins";
  std::filesystem::create_directories(dir);
  const double dx = 0.4;
  {
    std::ofstream scene(dir / "scene.json");
    scene << "{\"version\": 1, \"characters\": [{\"name\": \"a\", \"clip\": \"" << path
          << "\"}, {\"name\": \"b\", \"clip\": \"" << path
          << "\", \"placement\": {\"translation\": [" << dx << ", 0, 0]}}]}";
  }
  const ovoid::anim::Scene scene = ovoid::anim::load_scene((dir / "scene.json").string());
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, {});
  const int stride = 2;  // also under the sanitizers: the arms cross in a few frames only
  std::set<std::tuple<int, std::string, std::string>> reported;
  for (const auto* list : {&r.collisions, &r.contacts}) {
    for (const ovoid::anim::PairSummary& p : *list) {
      const std::string &x = r.names[p.a], &y = r.names[p.b];
      if (x.substr(0, 2) == y.substr(0, 2)) continue;  // one character's own pair
      CHECK(p.skin);
      for (const auto& [first, last] : p.intervals)
        for (int k = first; k <= last; ++k)
          if ((k - r.first_frame) % stride == 0) reported.insert({k, x, y});
    }
  }
  Loaded a = load("cesium_man.glb");
  ovoid::anim::SkinChecker b = a.checker;
  const ovoid::anim::Clip& clip = scene.characters.front().clip_data;
  const auto& joints = a.character.skeleton.joints;
  const Eigen::Affine3d placement(Eigen::Translation3d(dx, 0, 0));
  std::set<std::tuple<int, std::string, std::string>> brute;
  for (int k = r.first_frame; k <= r.last_frame; k += stride) {
    const std::vector<Eigen::Affine3d> pose = frame_pose(a.character, clip, k);
    std::vector<Eigen::Affine3d> moved;
    for (const Eigen::Affine3d& m : pose) moved.push_back(placement * m);
    ovoid::anim::check_skin_frame(a.checker, pose, false);
    ovoid::anim::check_skin_frame(b, moved, false);
    const int n = static_cast<int>(a.checker.skin.regions.size());
    for (int ra = 0; ra < n; ++ra) {
      for (int rb = 0; rb < n; ++rb) {
        if (!ovoid::test::regions_intersect_brute_force(a.checker.skin, a.checker.positions, ra,
                                                        b.skin, b.positions, rb))
          continue;
        brute.insert({k, "a/" + joints[a.checker.skin.regions[ra].joint].name,
                      "b/" + joints[b.skin.regions[rb].joint].name});
      }
    }
  }
  std::cout << "two Cesium Men " << dx << " m apart: " << brute.size()
            << " cross-character pair-frames on the skins (every " << stride << "th frame)\n";
  CHECK(brute.size() > 0);
  CHECK(reported == brute);
}

TEST_CASE("check's observe_skin gives every frame's deformed skin and each vertex's region name",
          "[anim][skin][data]") {
  // What `ovoid render` draws: the skin the skin stage checked, named as the report names it.
  const std::string path = ovoid::test::shared_data("cesium_man.glb");
  const ovoid::anim::Scene scene = ovoid::anim::scenes_from_clip(path, "").front();
  Loaded l = load("cesium_man.glb");
  const ovoid::anim::Clip& clip = scene.characters.front().clip_data;
  std::vector<std::string> names;  // the result's, known after the check: checked at the end
  std::vector<int> observed;
  std::vector<std::vector<int>> vertex_names;
  double worst = 0;
  ovoid::anim::CheckOptions options;
  options.observe_skin = [&](int k, const std::vector<ovoid::anim::SkinFrameView>& views) {
    observed.push_back(k);
    REQUIRE(views.size() == 1);
    const ovoid::anim::SkinFrameView& v = views.front();
    CHECK(v.character == 0);
    REQUIRE(v.positions->size() == l.checker.skin.bind_positions.size());
    CHECK(*v.triangles == l.checker.skin.triangles);
    vertex_names.push_back(*v.vertex_names);
    ovoid::anim::check_skin_frame(l.checker, frame_pose(l.character, clip, k), false);
    for (std::size_t i = 0; i < v.positions->size(); ++i)
      worst = std::max(worst, ((*v.positions)[i] - l.checker.positions[i]).norm());
  };
  const ovoid::anim::CheckResult r = ovoid::anim::check_scene(scene, options);
  names = r.names;
  CHECK(static_cast<int>(observed.size()) == r.frames);
  CHECK(worst < 1e-9);
  const auto& joints = l.character.skeleton.joints;
  long wrong = 0;
  for (const std::vector<int>& vn : vertex_names) {
    for (const std::array<int, 3>& t : l.checker.skin.triangles) {
      for (int v : t) {
        wrong += vn[v] < 0 || vn[v] >= static_cast<int>(names.size()) ||
                 names[vn[v]] != joints[l.checker.skin.dominant_joint[v]].name;
      }
    }
  }
  CHECK(wrong == 0);
  // --proxies answers on the ellipsoids: no skin to observe.
  options.proxies = true;
  observed.clear();
  ovoid::anim::check_scene(scene, options);
  CHECK(observed.empty());
}
