// ovoid::anim report — the check result as a text table and as JSON (DESIGN.md, "The CLI").
//
// JSON (version 1; every key documented in docs/anim.md):
//   { "version": 1, "command": "check", "file": PATH, "animation": NAME, "frames": N,
//     "first_frame": A, "start_time": SECONDS (clip time of frame 0),
//     "last_frame": B, "fps": F, "units": U, "ellipsoids": E, "pairs_checked": P,
//     "collisions": [ { "a": NAME, "b": NAME, "intervals": [[FIRST, LAST], ...],
//                       "seconds": [[T0, T1], ...], "frames": K, "deepest_frame": D,
//                       "deepest_time": T, "min_scale": S, "max_depth": DEPTH,
//                       "contact_point": [x, y, z], "normal": [x, y, z] } ],
//     "near_misses": [ { "a", "b", "intervals", "seconds", "frames", "closest_frame",
//                        "closest_time", "min_scale", "min_gap" } ]   (only with a clearance)
//     "clearance": D (only with a clearance),
//     "skipped": [ { "a": NAME, "b": NAME, "reason": WHY } ], "warnings": [ TEXT ],
//     "totals": { "colliding_pairs", "colliding_frames", "near_miss_pairs", "skipped_pairs" },
//     "stats": { "candidate_pairs", "classified", "reused", "contacts", "seconds" } }
// Frames are 0-based and intervals inclusive; pairs have a < b in byte order and are sorted; the
// order of everything is deterministic ("stats.seconds" is the only value that varies by run).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "anim/check.h"

namespace ovoid::anim {

/// The JSON report of `result` for the checked file `path`.
nlohmann::json report_json(const CheckResult& result, const std::string& path, double clearance);

/// The document `ovoid check --json` writes for one file: report_json of its one result, or, for
/// several animations of one file, {"version": 1, "command": "check", "file": PATH,
/// "animations": [report_json of each, in file order]}. Shared by the CLI and the Python module.
nlohmann::json file_report_json(const std::vector<CheckResult>& results, const std::string& path,
                                double clearance);

/// `doc` as one line of `ovoid check --json-lines` (newline not included): compact JSON, as
/// Python's json.dumps(doc, separators=(",", ":"), ensure_ascii=False) writes it; bytes of a
/// string that are not UTF-8 (a file name) become U+FFFD. Shared by the CLI and ovoid.batch.
std::string json_line(const nlohmann::json& doc);

/// The text summary: a header line, a table of colliding pairs (and near misses), the skipped
/// pairs counted by reason, the warnings.
std::string report_text(const CheckResult& result, const std::string& path, double clearance);

/// Frames in at least one collision interval.
int colliding_frames(const CheckResult& result);

}  // namespace ovoid::anim
