// The body part of `ovoid bench` (issue 12): run time against error for the character itself.
// Per skinned character and animation — the shipped assets/skinned/demo_reach.glb always, the
// shared cesium_man.glb, robot_expressive.glb (14 animations) and bcn_epileptic.x when
// ../shared/data holds them (OVOID_SHARED_DATA overrides; each absent file is skipped with a
// line) — the time per frame of the ellipsoid-only check (`ovoid check --proxies`) and of the
// skin-level check (`ovoid check`), and the precision and recall of the ellipsoid-only answer
// against the skin's, by pair-frame (a pair at a frame, collisions and contacts together, named
// as the report names it).
//
// Timing: anim::check_scene as `ovoid check` calls it, with a progress callback after every
// frame; a frame's time is the thread CPU time between its callback and the previous frame's, so
// the once-per-check preparation (reading the file's meshes, the trees, the pair filter) and frame
// 0 are left out. The figure quoted is the median over every frame of `repetitions` checks. The
// pair-frames are counted in a separate, untimed pass of each check.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ovoid::bench {

struct BodyRow {
  std::string character;  ///< the file name
  std::string animation;
  int frames = 0;
  int triangles = 0;                                                             ///< the skin's
  double ellipsoids_ms = 0.0, ellipsoids_ms_min = 0.0, ellipsoids_ms_max = 0.0;  ///< per frame
  double skin_ms = 0.0, skin_ms_min = 0.0, skin_ms_max = 0.0;                    ///< per frame
  long flagged = 0;          ///< pair-frames the ellipsoid-only check reports
  long on_skin = 0;          ///< pair-frames the skin-level check reports
  long both = 0;             ///< pair-frames in both
  double precision() const;  ///< both / flagged; NaN (written "—" / null) when flagged = 0
  double recall() const;     ///< both / on_skin; NaN when on_skin = 0
};

struct BodyStudy {
  std::vector<BodyRow> rows;
  std::vector<std::string> skipped;  ///< characters not found, each a line
  int repetitions = 0;
};

/// Runs the body study; progress on stderr.
BodyStudy run_body_study(int repetitions);

/// The summary.md section (a heading, the table, the notes).
std::string body_markdown(const BodyStudy& study);
/// The results.json "body" member.
nlohmann::json body_json(const BodyStudy& study);

}  // namespace ovoid::bench
