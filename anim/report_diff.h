// ovoid::anim report diff — two `ovoid check` JSON reports compared: which collisions and contacts
// are new, fixed or changed (`ovoid diff OLD.json NEW.json`, `ovoid check CLIP --baseline OLD`).
//
// Reports are read as anim/report.h writes them: one report, or {"animations": [report, ...]}
// for a file with several animations. Animations are matched by name ("animation"); when each
// side holds exactly one, those two are compared whatever their names (a re-export often renames
// "Take 001"). Pairs are matched by their names (a, b). A bone renamed between the reports would
// otherwise drop its pairs silently as "fixed" and bring them back as "new": names found on one
// side only are matched by the skipped pairs they are in (what the rig decides: parent-child and
// rest-pose pairs; every bone has its parent-child pair) and reported.
//
// Per pair found on both sides: frames_added / frames_removed are the sampled frames (inclusive
// intervals, as in the reports) in one side's intervals and not the other's; deeper / shallower
// when max_depth (file units) moved by more than the depth tolerance. A regression is a collision
// that is new, or deeper; `ovoid diff` exits 1 on one.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace ovoid::anim {

/// Inclusive frame intervals, sorted and disjoint.
using FrameIntervals = std::vector<std::pair<int, int>>;

enum class PairChangeKind { New, Fixed, Changed };

/// One pair whose state differs between the reports.
struct PairChange {
  PairChangeKind kind = PairChangeKind::Changed;
  std::string a, b;                     ///< names as in NEW (as in OLD for a fixed pair), a < b
  FrameIntervals old_intervals;         ///< empty for a new pair
  FrameIntervals new_intervals;         ///< empty for a fixed pair
  FrameIntervals frames_added;          ///< in NEW's intervals, not OLD's
  FrameIntervals frames_removed;        ///< in OLD's intervals, not NEW's
  double old_depth = 0, new_depth = 0;  ///< max_depth, file units (0 on the missing side)
  int old_deepest_frame = -1, new_deepest_frame = -1;
  bool deeper = false, shallower = false;  ///< beyond the depth tolerance (Changed only)
};

/// A name on one side only, matched to one on the other by the pairs they are in.
struct Rename {
  std::string old_name, new_name;
  double overlap;  ///< Jaccard index of their partner sets, in (0.5, 1]
};

struct AnimationDiff {
  std::string animation;  ///< NEW's name (OLD's when only in OLD)
  std::string old_animation;
  bool in_old = true, in_new = true;
  std::vector<PairChange> collisions, contacts;  ///< sorted by (a, b)
  std::vector<Rename> renames;
  std::vector<std::string> names_only_in_old, names_only_in_new;  ///< not matched by a rename
  std::vector<std::string> notes;  ///< e.g. the reports sample at different rates
  std::string units;               ///< NEW's
  double depth_tolerance = 0;      ///< file units, as used

  /// A new or deeper collision.
  bool regression() const;
  bool empty() const;  ///< nothing changed at all
};

struct ReportDiff {
  std::string old_file, new_file;
  std::vector<AnimationDiff> animations;  ///< NEW's order, then those only in OLD
  bool regression() const;
};

struct DiffOptions {
  /// File units a max_depth must move by to count as deeper or shallower; < 0: each report's
  /// contact tolerance ("tolerance": about 1 cm on a 1.75 m body), the depth check already allows.
  double depth_tolerance = -1;
};

/// Compares two parsed reports; old_file / new_file name them in messages. Throws InputError
/// naming the file and field ("FILE: field 'animations[1].collisions[0].intervals': ...") for a
/// document that is not an `ovoid check` report.
ReportDiff diff_reports(const nlohmann::json& old_report, const std::string& old_file,
                        const nlohmann::json& new_report, const std::string& new_file,
                        const DiffOptions& options = {});

/// Reads a report file (JSON; InputError naming the file and the parser's byte offset).
nlohmann::json read_report(const std::string& path);

/// The diff as JSON: {"version": 1, "command": "diff", "old", "new", "regression",
/// "animations": [{"animation", "old_animation", "in_old", "in_new", "regression", "units",
/// "depth_tolerance", "renames": [{"old", "new", "overlap"}], "names_only_in_old",
/// "names_only_in_new", "notes", "collisions": [CHANGE], "contacts": [CHANGE],
/// "counts": {"new_collisions", "fixed_collisions", "changed_collisions", "new_contacts",
/// "fixed_contacts", "changed_contacts"}}]} with CHANGE = {"change": "new"|"fixed"|"changed",
/// "a", "b", "old_intervals", "new_intervals", "frames_added", "frames_removed", "old_depth",
/// "new_depth", "old_deepest_frame", "new_deepest_frame", "deeper", "shallower"}.
nlohmann::json diff_json(const ReportDiff& diff);

/// The diff as text: a line per animation with the counts, the renames, and a table of the
/// changed pairs (change, a, b, frames old → new, depth old → new).
std::string diff_text(const ReportDiff& diff);

/// One line naming the regressions of an animation ("new collision LeftHand-Spine frames
/// 10-19; deeper collision ..."), empty when there is none (JUnit failure messages).
std::string regression_summary(const AnimationDiff& diff);

/// Intervals as text: "10-19,25" ("-" for none).
std::string intervals_text(const FrameIntervals& intervals);

}  // namespace ovoid::anim
