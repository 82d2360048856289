#include "anim/report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace ovoid::anim {
namespace {

using nlohmann::json;

/// Contact pairs named in the text summary (all are in the JSON).
constexpr size_t kTextContacts = 8;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json intervals_json(const PairSummary& p) {
  json frames = json::array();
  for (const auto& [first, last] : p.intervals) frames.push_back({first, last});
  return frames;
}

json seconds_json(const CheckResult& r, const PairSummary& p) {
  json seconds = json::array();
  for (const auto& [first, last] : p.intervals)
    seconds.push_back({r.time_of(first), r.time_of(last)});
  return seconds;
}

json times_json(const std::vector<std::pair<double, double>>& times) {
  json out = json::array();
  for (const auto& t : times) out.push_back({t.first, t.second});
  return out;
}

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

/// Continuous times, at most three, as "0.512-0.530,1.200 +2" (seconds).
std::string times_text(const PairSummary& p) {
  std::string text;
  const size_t shown = std::min<size_t>(p.times.size(), 3);
  for (size_t i = 0; i < shown; ++i) {
    const auto [t0, t1] = p.times[i];
    if (!text.empty()) text += ",";
    text += fixed(t0, 3) + (fixed(t0, 3) == fixed(t1, 3) ? "" : "-" + fixed(t1, 3));
  }
  if (p.times.size() > shown) text += " +" + std::to_string(p.times.size() - shown);
  return text;
}

std::string intervals_text(const PairSummary& p, bool seconds, const CheckResult& r) {
  if (p.intervals.empty()) return seconds ? times_text(p) : "between frames";
  std::string text;
  const size_t shown = std::min<size_t>(p.intervals.size(), 3);
  for (size_t i = 0; i < shown; ++i) {
    const auto [first, last] = p.intervals[i];
    if (!text.empty()) text += ",";
    if (seconds) {
      text += fixed(r.time_of(first), 3) + (first == last ? "" : "-" + fixed(r.time_of(last), 3));
    } else {
      text += std::to_string(first) + (first == last ? "" : "-" + std::to_string(last));
    }
  }
  if (p.intervals.size() > shown) text += " +" + std::to_string(p.intervals.size() - shown);
  return text;
}

std::string pad(std::string s, size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s + "  ";
}

}  // namespace

int colliding_frames(const CheckResult& result) {
  std::vector<std::pair<int, int>> all;
  for (const PairSummary& p : result.collisions)
    all.insert(all.end(), p.intervals.begin(), p.intervals.end());
  std::sort(all.begin(), all.end());
  int count = 0, covered = -1;
  for (const auto& [first, last] : all) {
    const int from = std::max(first, covered + 1);
    if (last >= from) count += last - from + 1;
    covered = std::max(covered, last);
  }
  return count;
}

json pairs_json(const CheckResult& r, const std::vector<PairSummary>& pairs) {
  json out = json::array();
  for (const PairSummary& p : pairs) {
    out.push_back({{"a", r.names[p.a]},
                   {"b", r.names[p.b]},
                   {"intervals", intervals_json(p)},
                   {"seconds", seconds_json(r, p)},
                   {"times", times_json(p.times)},
                   {"between_frames", p.intervals.empty()},
                   {"frames", p.frames},
                   {"deepest_frame", p.deepest_frame},
                   {"deepest_time", p.deepest_time},
                   {"min_scale", p.skin ? json() : json(p.min_scale)},
                   {"max_depth", p.max_depth},
                   {"contact_point", vec(p.point)},
                   {"normal", p.skin ? json() : vec(p.normal)},
                   {"level", p.skin ? "skin" : "ellipsoids"}});
  }
  return out;
}

json report_json(const CheckResult& r, const std::string& path, double clearance) {
  const json collisions = pairs_json(r, r.collisions);
  json skipped = json::array();
  for (const SkippedPair& s : r.skipped) {
    skipped.push_back({{"a", r.names[s.a]}, {"b", r.names[s.b]}, {"reason", s.reason}});
  }
  json undecided = json::array();
  for (const UndecidedPair& u : r.undecided) {
    undecided.push_back({{"a", r.names[u.a]}, {"b", r.names[u.b]}, {"times", times_json(u.times)}});
  }
  json doc = {{"version", 1},
              {"command", "check"},
              {"file", path},
              {"animation", r.animation},
              {"frames", r.frames},
              {"first_frame", r.first_frame},
              {"last_frame", r.last_frame},
              {"fps", r.fps},
              {"start_time", r.start_time},
              {"units", r.units.empty() ? "file units" : r.units},
              {"ellipsoids", r.names.size()},
              {"pairs_checked", r.pairs_considered},
              {"tolerance", r.tolerance},
              {"tolerance_origin", r.tolerance_origin},
              {"collisions", collisions},
              {"contacts", pairs_json(r, r.contacts)},
              {"skipped", skipped},
              {"continuous", r.continuous},
              {"undecided", undecided},
              {"warnings", r.warnings},
              {"totals",
               {{"colliding_pairs", r.collisions.size()},
                {"colliding_frames", colliding_frames(r)},
                {"contact_pairs", r.contacts.size()},
                {"near_miss_pairs", r.near_misses.size()},
                {"skipped_pairs", r.skipped.size()}}},
              {"stats",
               {{"candidate_pairs", r.stats.candidate_pairs},
                {"classified", r.stats.classified},
                {"reused", r.stats.reused},
                {"contacts", r.stats.contacts},
                {"seconds", r.stats.seconds},
                {"sweep",
                 {{"pair_intervals", r.sweep.pair_intervals},
                  {"decided_at_ends", r.sweep.decided_at_ends},
                  {"evaluations", r.sweep.evaluations},
                  {"undecided", r.sweep.undecided}}},
                {"skin_sweep",
                 {{"intervals", r.skin_sweep.intervals},
                  {"unswept", r.skin_sweep.unswept},
                  {"pair_intervals", r.skin_sweep.pair_intervals},
                  {"decided_at_ends", r.skin_sweep.decided_at_ends},
                  {"meeting", r.skin_sweep.meeting},
                  {"instants", r.skin_sweep.instants},
                  {"pair_tests", r.skin_sweep.pair_tests}}}}}};
  if (clearance > 0) {
    json near = json::array();
    for (const PairSummary& p : r.near_misses) {
      near.push_back({{"a", r.names[p.a]},
                      {"b", r.names[p.b]},
                      {"intervals", intervals_json(p)},
                      {"seconds", seconds_json(r, p)},
                      {"frames", p.frames},
                      {"closest_frame", p.deepest_frame},
                      {"closest_time", r.time_of(p.deepest_frame)},
                      {"min_scale", p.min_scale},
                      {"min_gap", p.max_depth}});
    }
    doc["clearance"] = clearance;
    doc["near_misses"] = near;
  }
  return doc;
}

namespace {

/// The summary line: the clip, the frames and their times, the counts, the tolerance.
void write_summary(std::ostream& out, const CheckResult& r, const std::string& path,
                   const std::string& units) {
  out << "ovoid check: " << path;
  if (!r.animation.empty()) out << " animation '" << r.animation << "'";
  out << ": frames " << r.first_frame << ":" << r.last_frame << " (" << r.frames << " at " << r.fps
      << " fps, " << fixed(r.time_of(r.first_frame), 3) << "-" << fixed(r.time_of(r.last_frame), 3)
      << " s), " << r.names.size() << " ellipsoids, " << r.pairs_considered << " pairs checked, "
      << r.skipped.size() << " skipped; tolerance " << fixed(r.tolerance, 4) << " " << units << " ("
      << r.tolerance_origin << ")\n";
}

/// The colliding pairs as a table with columns as wide as their widest entry, or that there are
/// none.
void write_collisions(std::ostream& out, const CheckResult& r, const std::string& units) {
  if (r.collisions.empty()) {
    out << (r.contacts.empty() ? "no interpenetration\n"
                               : "no collision (nothing deeper than the tolerance)\n");
    return;
  }
  const int frames = colliding_frames(r);
  out << r.collisions.size()
      << (r.collisions.size() == 1 ? " colliding pair in " : " colliding pairs in ") << frames
      << (frames == 1 ? " frame:\n" : " frames:\n");
  size_t wa = 1, wb = 1, wf = 6, ws = 7;
  for (const PairSummary& p : r.collisions) {
    wa = std::max(wa, r.names[p.a].size());
    wb = std::max(wb, r.names[p.b].size());
    wf = std::max(wf, intervals_text(p, false, r).size());
    ws = std::max(ws, intervals_text(p, true, r).size());
  }
  out << "  " << pad("a", wa) << pad("b", wb) << pad("frames", wf) << pad("seconds", ws)
      << pad("deepest", 7) << pad("min s", 8) << "depth (" << units << ")\n";
  for (const PairSummary& p : r.collisions) {
    out << "  " << pad(r.names[p.a], wa) << pad(r.names[p.b], wb)
        << pad(intervals_text(p, false, r), wf) << pad(intervals_text(p, true, r), ws)
        << pad(p.deepest_frame < 0 ? "-" : std::to_string(p.deepest_frame), 7)
        << pad(p.skin ? "skin" : fixed(p.min_scale, 4), 8) << fixed(p.max_depth, 4) << "\n";
  }
}

/// The first kTextContacts pairs in contact, on one line.
/// Continuous mode: how many pairs meet only between sampled frames, and the sweep's counters.
void write_between_frames(std::ostream& out, const CheckResult& r) {
  if (!r.continuous) return;
  int collisions = 0, contacts = 0;
  for (const PairSummary& p : r.collisions) collisions += p.intervals.empty();
  for (const PairSummary& p : r.contacts) contacts += p.intervals.empty();
  if (collisions + contacts == 0) return;
  out << "between_frames: " << collisions << (collisions == 1 ? " collision" : " collisions")
      << " and " << contacts << (contacts == 1 ? " contact" : " contacts")
      << " only between sampled frames (found by the sweep under the clip's interpolation; "
         "'between frames' above, times in seconds)\n";
}

void write_contacts(std::ostream& out, const CheckResult& r, const std::string& units) {
  if (r.contacts.empty()) return;
  out << r.contacts.size() << (r.contacts.size() == 1 ? " pair" : " pairs")
      << " in contact (touching, or at most " << fixed(r.tolerance, 4) << " " << units << " deep):";
  const size_t shown = std::min<size_t>(r.contacts.size(), kTextContacts);
  for (size_t i = 0; i < shown; ++i) {
    const PairSummary& p = r.contacts[i];
    out << (i ? ", " : " ") << r.names[p.a] << "-" << r.names[p.b] << " (";
    if (p.intervals.empty()) {
      out << "between frames, " << times_text(p) << " s)";
    } else {
      out << p.frames << (p.frames == 1 ? " frame)" : " frames)");
    }
  }
  if (r.contacts.size() > shown) out << ", +" << r.contacts.size() - shown << " more";
  out << "\n";
}

/// The pairs closer than the clearance, one a line (only when a clearance was asked for).
void write_near_misses(std::ostream& out, const CheckResult& r, double clearance,
                       const std::string& units) {
  if (!(clearance > 0)) return;
  out << r.near_misses.size() << (r.near_misses.size() == 1 ? " near miss" : " near misses")
      << " (closer than " << clearance << " " << units << ")";
  out << (r.near_misses.empty() ? "\n" : ":\n");
  for (const PairSummary& p : r.near_misses) {
    out << "  " << r.names[p.a] << "  " << r.names[p.b] << "  frames "
        << intervals_text(p, false, r) << "  closest at " << p.deepest_frame << " (gap about "
        << fixed(p.max_depth, 4) << " " << units << ")\n";
  }
}

/// The skipped pairs counted by reason (the JSON lists them).
void write_skipped(std::ostream& out, const CheckResult& r) {
  if (r.skipped.empty()) return;
  std::map<std::string, int> by_reason;
  for (const SkippedPair& s : r.skipped) ++by_reason[s.reason];
  out << "skipped pairs:";
  const char* sep = " ";
  for (const auto& [reason, count] : by_reason) {
    out << sep << count << " " << reason;
    sep = ", ";
  }
  out << " (listed in the JSON report)\n";
}

/// The text shows the load warnings, and the tunnelling ones in one line with their count and the
/// ellipsoid that moved farthest; the JSON has each of them.
void write_warnings(std::ostream& out, const CheckResult& r) {
  int tunnelling = 0;
  std::string first;
  for (const std::string& w : r.warnings) {
    if (w.rfind("possible tunnelling", 0) == 0) {
      if (tunnelling++ == 0) first = w.substr(std::string("possible tunnelling: ").size());
      continue;
    }
    out << "warning: " << w << "\n";
  }
  if (tunnelling == 1) out << "warning: possible tunnelling: " << first << "\n";
  if (tunnelling > 1) {
    out << "warning: possible tunnelling of " << tunnelling
        << " ellipsoids between sampled frames (each moved more than its smallest diameter between "
           "two frames; listed in the JSON report's warnings); check at a higher --fps\n";
  }
}

}  // namespace

nlohmann::json file_report_json(const std::vector<CheckResult>& results, const std::string& path,
                                double clearance) {
  if (results.size() == 1) return report_json(results.front(), path, clearance);
  nlohmann::json doc = {{"version", 1},
                        {"command", "check"},
                        {"file", path},
                        {"animations", nlohmann::json::array()}};
  for (const CheckResult& r : results) doc["animations"].push_back(report_json(r, path, clearance));
  return doc;
}

std::string json_line(const nlohmann::json& doc) {
  return doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string report_text(const CheckResult& r, const std::string& path, double clearance) {
  const std::string units = r.units.empty() ? "file units" : r.units;
  std::ostringstream out;
  write_summary(out, r, path, units);
  write_collisions(out, r, units);
  write_contacts(out, r, units);
  write_between_frames(out, r);
  write_near_misses(out, r, clearance, units);
  write_skipped(out, r);
  write_warnings(out, r);
  return out.str();
}

}  // namespace ovoid::anim
