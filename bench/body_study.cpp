#include "bench/body_study.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "anim/check.h"
#include "anim/scene.h"

namespace ovoid::bench {

namespace {

namespace fs = std::filesystem;
using PairFrame = std::tuple<int, std::string, std::string>;

fs::path assets_dir() {
  if (const char* env = std::getenv("OVOID_ASSETS"); env && *env) return env;
  return fs::path(OVOID_SOURCE_DIR) / "assets";
}

fs::path shared_dir() {
  if (const char* env = std::getenv("OVOID_SHARED_DATA"); env && *env) return env;
  return fs::path(OVOID_SOURCE_DIR) / ".." / "shared" / "data";
}

/// The pair-frames a check reports (untimed), and the skin's triangle count.
std::set<PairFrame> pair_frames(const anim::Scene& scene, bool proxies, int& triangles,
                                int& frames) {
  std::set<PairFrame> out;
  anim::CheckOptions options;
  options.proxies = proxies;
  std::vector<std::tuple<int, int, int>> seen;  // names are known after the check
  options.observe_contacts = [&](int k, const std::vector<anim::FrameContact>& contacts) {
    for (const anim::FrameContact& c : contacts) seen.emplace_back(k, c.a, c.b);
  };
  options.observe_skin = [&](int, const std::vector<anim::SkinFrameView>& views) {
    triangles = 0;
    for (const anim::SkinFrameView& v : views) triangles += static_cast<int>(v.triangles->size());
  };
  const anim::CheckResult r = anim::check_scene(scene, options);
  frames = r.frames;
  for (const auto& [k, a, b] : seen) {
    const std::string& x = r.names[a];
    const std::string& y = r.names[b];
    out.insert({k, std::min(x, y), std::max(x, y)});
  }
  return out;
}

/// This thread's CPU time, milliseconds (the machine is shared: wall time would count the spells
/// another process holds the core, as in the pair study).
double thread_cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

/// Per-frame times (thread CPU time) of `repetitions` checks (frames 1 .. n-1 of each),
/// milliseconds.
std::vector<double> frame_times(const anim::Scene& scene, bool proxies, int repetitions) {
  std::vector<double> ms;
  for (int rep = 0; rep < repetitions; ++rep) {
    anim::CheckOptions options;
    options.proxies = proxies;
    options.progress_every = 1;
    double last = 0;
    bool started = false;
    options.progress = [&](int, int) {
      const double now = thread_cpu_ms();
      if (started) ms.push_back(now - last);
      started = true;
      last = now;
    };
    anim::check_scene(scene, options);
  }
  return ms;
}

void median_min_max(std::vector<double> v, double& median, double& lo, double& hi) {
  if (v.empty()) {
    median = lo = hi = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  lo = v.front();
  hi = v.back();
}

std::string fixed(double x, int digits) {
  if (std::isnan(x)) return "—";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

nlohmann::json number_or_null(double x) {
  return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
}

}  // namespace

double BodyRow::precision() const {
  return flagged == 0 ? std::numeric_limits<double>::quiet_NaN() : double(both) / flagged;
}
double BodyRow::recall() const {
  return on_skin == 0 ? std::numeric_limits<double>::quiet_NaN() : double(both) / on_skin;
}

BodyStudy run_body_study(int repetitions) {
  BodyStudy study;
  study.repetitions = repetitions;
  std::vector<fs::path> files = {assets_dir() / "skinned" / "demo_reach.glb"};
  for (const char* name : {"cesium_man.glb", "robot_expressive.glb", "bcn_epileptic.x"}) {
    const fs::path p = shared_dir() / name;
    if (fs::exists(p)) {
      files.push_back(p);
    } else {
      study.skipped.push_back(std::string(name) + ": not found in " + shared_dir().string() +
                              " (set OVOID_SHARED_DATA)");
      std::cerr << "ovoid bench: body: skipping " << study.skipped.back() << '\n';
    }
  }
  for (const fs::path& file : files) {
    const std::vector<anim::Scene> scenes = anim::scenes_from_clip(file.string(), "");
    for (const anim::Scene& scene : scenes) {
      BodyRow row;
      row.character = file.filename().string();
      row.animation = scene.characters.front().clip_data.name;
      std::cerr << "ovoid bench: body: " << row.character << " '" << row.animation << "'..."
                << std::flush;
      int triangles = 0, unused = 0;
      const std::set<PairFrame> ellipsoids = pair_frames(scene, true, unused, row.frames);
      const std::set<PairFrame> skin = pair_frames(scene, false, triangles, row.frames);
      row.triangles = triangles;
      row.flagged = static_cast<long>(ellipsoids.size());
      row.on_skin = static_cast<long>(skin.size());
      for (const PairFrame& p : ellipsoids) row.both += static_cast<long>(skin.count(p));
      const std::vector<double> e = frame_times(scene, true, repetitions);
      const std::vector<double> s = frame_times(scene, false, repetitions);
      median_min_max(e, row.ellipsoids_ms, row.ellipsoids_ms_min, row.ellipsoids_ms_max);
      median_min_max(s, row.skin_ms, row.skin_ms_min, row.skin_ms_max);
      std::cerr << ' ' << row.frames << " frames, " << fixed(row.ellipsoids_ms * 1e3, 1) << " µs / "
                << fixed(row.skin_ms, 3) << " ms per frame\n";
      study.rows.push_back(row);
    }
  }
  return study;
}

std::string body_markdown(const BodyStudy& study) {
  std::ostringstream md;
  md << "## The body itself: ellipsoids only against the skin\n\n"
     << "Per character and animation: the median time per frame of `ovoid check --proxies` "
        "(ellipsoids only) and of `ovoid check` (the deformed skin: certified bounding "
        "ellipsoids, then exact triangle tests), over every frame but the first of "
     << study.repetitions
     << " checks each (the once-per-check preparation left out), and the precision and recall "
        "of the ellipsoid-only answer against the skin's, by pair-frame (collisions and "
        "contacts together). The skin-level answer is the skin's by construction (it equals "
        "the brute force on every triangle pair: tests/anim/skin_data_test.cpp, "
        "skin_asset_test.cpp).\n\n"
     << "| character | animation | frames | skin triangles | ellipsoids only, µs/frame | skin, "
        "ms/frame | pair-frames flagged (ellipsoids) | on the skin | precision | recall |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const BodyRow& r : study.rows) {
    md << "| " << r.character << " | " << (r.animation.empty() ? "(unnamed)" : r.animation) << " | "
       << r.frames << " | " << r.triangles << " | " << fixed(r.ellipsoids_ms * 1e3, 1) << " | "
       << fixed(r.skin_ms, 3) << " | " << r.flagged << " | " << r.on_skin << " | "
       << fixed(r.precision(), 2) << " | " << fixed(r.recall(), 2) << " |\n";
  }
  md << "\nPrecision: of the pair-frames the ellipsoids flag, the share on the skin; recall: of "
        "the skin's pair-frames, the share the ellipsoids flag (— when there are none to "
        "share).\n";
  for (const std::string& s : study.skipped) md << "\nSkipped: " << s << '\n';
  return md.str();
}

nlohmann::json body_json(const BodyStudy& study) {
  nlohmann::json rows = nlohmann::json::array();
  for (const BodyRow& r : study.rows) {
    rows.push_back({{"character", r.character},
                    {"animation", r.animation},
                    {"frames", r.frames},
                    {"skin_triangles", r.triangles},
                    {"ellipsoids_ms_per_frame_median", number_or_null(r.ellipsoids_ms)},
                    {"ellipsoids_ms_per_frame_min", number_or_null(r.ellipsoids_ms_min)},
                    {"ellipsoids_ms_per_frame_max", number_or_null(r.ellipsoids_ms_max)},
                    {"skin_ms_per_frame_median", number_or_null(r.skin_ms)},
                    {"skin_ms_per_frame_min", number_or_null(r.skin_ms_min)},
                    {"skin_ms_per_frame_max", number_or_null(r.skin_ms_max)},
                    {"pair_frames_flagged", r.flagged},
                    {"pair_frames_on_skin", r.on_skin},
                    {"pair_frames_both", r.both},
                    {"precision", number_or_null(r.precision())},
                    {"recall", number_or_null(r.recall())}});
  }
  return {{"repetitions", study.repetitions}, {"rows", rows}, {"skipped", study.skipped}};
}

}  // namespace ovoid::bench
