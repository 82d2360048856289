// The text table and the JSON of a report diff (anim/report_diff.h).
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "anim/report_diff.h"

namespace ovoid::anim {
namespace {

using nlohmann::json;

std::string fixed(double x, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, x);
  return buffer;
}

json intervals_json(const FrameIntervals& v) {
  json out = json::array();
  for (const auto& [first, last] : v) out.push_back({first, last});
  return out;
}

const char* kind_name(PairChangeKind k) {
  switch (k) {
    case PairChangeKind::New:
      return "new";
    case PairChangeKind::Fixed:
      return "fixed";
    case PairChangeKind::Changed:
      return "changed";
  }
  return "changed";
}

/// "new", "fixed", or what changed: "deeper, grown".
std::string change_words(const PairChange& c) {
  if (c.kind != PairChangeKind::Changed) return kind_name(c.kind);
  std::vector<std::string> words;
  if (c.deeper) words.push_back("deeper");
  if (c.shallower) words.push_back("shallower");
  if (!c.frames_added.empty()) words.push_back("grown");
  if (!c.frames_removed.empty()) words.push_back("shrunk");
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

int count(const std::vector<PairChange>& v, PairChangeKind k) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [k](const PairChange& c) { return c.kind == k; }));
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s + "  ";
}

}  // namespace

std::string intervals_text(const FrameIntervals& intervals) {
  if (intervals.empty()) return "-";
  std::string text;
  for (const auto& [first, last] : intervals) {
    if (!text.empty()) text += ",";
    text += std::to_string(first) + (first == last ? "" : "-" + std::to_string(last));
  }
  return text;
}

json diff_json(const ReportDiff& diff) {
  json animations = json::array();
  for (const AnimationDiff& a : diff.animations) {
    auto changes = [](const std::vector<PairChange>& list) {
      json out = json::array();
      for (const PairChange& c : list) {
        out.push_back({{"change", kind_name(c.kind)},
                       {"a", c.a},
                       {"b", c.b},
                       {"old_intervals", intervals_json(c.old_intervals)},
                       {"new_intervals", intervals_json(c.new_intervals)},
                       {"frames_added", intervals_json(c.frames_added)},
                       {"frames_removed", intervals_json(c.frames_removed)},
                       {"old_depth", c.kind == PairChangeKind::New ? json() : json(c.old_depth)},
                       {"new_depth", c.kind == PairChangeKind::Fixed ? json() : json(c.new_depth)},
                       {"old_deepest_frame", c.old_deepest_frame},
                       {"new_deepest_frame", c.new_deepest_frame},
                       {"deeper", c.deeper},
                       {"shallower", c.shallower}});
      }
      return out;
    };
    json renames = json::array();
    for (const Rename& r : a.renames)
      renames.push_back({{"old", r.old_name}, {"new", r.new_name}, {"overlap", r.overlap}});
    animations.push_back({{"animation", a.animation},
                          {"old_animation", a.old_animation},
                          {"in_old", a.in_old},
                          {"in_new", a.in_new},
                          {"regression", a.regression()},
                          {"units", a.units.empty() ? "file units" : a.units},
                          {"depth_tolerance", a.depth_tolerance},
                          {"renames", renames},
                          {"names_only_in_old", a.names_only_in_old},
                          {"names_only_in_new", a.names_only_in_new},
                          {"notes", a.notes},
                          {"collisions", changes(a.collisions)},
                          {"contacts", changes(a.contacts)},
                          {"counts",
                           {{"new_collisions", count(a.collisions, PairChangeKind::New)},
                            {"fixed_collisions", count(a.collisions, PairChangeKind::Fixed)},
                            {"changed_collisions", count(a.collisions, PairChangeKind::Changed)},
                            {"new_contacts", count(a.contacts, PairChangeKind::New)},
                            {"fixed_contacts", count(a.contacts, PairChangeKind::Fixed)},
                            {"changed_contacts", count(a.contacts, PairChangeKind::Changed)}}}});
  }
  return {{"version", 1},
          {"command", "diff"},
          {"old", diff.old_file},
          {"new", diff.new_file},
          {"regression", diff.regression()},
          {"animations", animations}};
}

std::string diff_text(const ReportDiff& diff) {
  std::ostringstream out;
  for (const AnimationDiff& a : diff.animations) {
    const std::string units = a.units.empty() ? "file units" : a.units;
    out << "ovoid diff: " << diff.old_file << " -> " << diff.new_file;
    if (!a.animation.empty()) out << " animation '" << a.animation << "'";
    out << ": ";
    if (a.empty()) {
      out << "no change\n";
      continue;
    }
    out << "collisions " << count(a.collisions, PairChangeKind::New) << " new, "
        << count(a.collisions, PairChangeKind::Fixed) << " fixed, "
        << count(a.collisions, PairChangeKind::Changed) << " changed; contacts "
        << count(a.contacts, PairChangeKind::New) << " new, "
        << count(a.contacts, PairChangeKind::Fixed) << " fixed, "
        << count(a.contacts, PairChangeKind::Changed) << " changed"
        << (a.regression() ? " -- REGRESSION (a new or deeper collision)" : "") << "\n";
    for (const std::string& note : a.notes) out << "  note: " << note << "\n";
    for (const Rename& r : a.renames) {
      out << "  renamed: " << r.old_name << " -> " << r.new_name
          << " (matched by the pairs it is in, " << fixed(100 * r.overlap, 0)
          << " % the same; its pairs compared under the new name)\n";
    }
    auto names = [&](const char* label, const std::vector<std::string>& list) {
      if (list.empty()) return;
      out << "  names only in " << label << ":";
      for (const std::string& n : list) out << " " << n;
      out << "\n";
    };
    names("OLD", a.names_only_in_old);
    names("NEW", a.names_only_in_new);
    std::vector<std::pair<std::string, const PairChange*>> rows;
    for (const PairChange& c : a.collisions) rows.emplace_back("collision", &c);
    for (const PairChange& c : a.contacts) rows.emplace_back("contact", &c);
    if (rows.empty()) continue;
    std::size_t wc = 6, wa = 1, wb = 1, wo = 10, wn = 10;
    auto change_of = [](const std::pair<std::string, const PairChange*>& row) {
      // "new collision", "fixed contact", "collision deeper, grown"
      return row.second->kind == PairChangeKind::Changed
                 ? row.first + " " + change_words(*row.second)
                 : change_words(*row.second) + " " + row.first;
    };
    for (const auto& row : rows) {
      wc = std::max(wc, change_of(row).size());
      wa = std::max(wa, row.second->a.size());
      wb = std::max(wb, row.second->b.size());
      wo = std::max(wo, intervals_text(row.second->old_intervals).size());
      wn = std::max(wn, intervals_text(row.second->new_intervals).size());
    }
    out << "  " << pad("change", wc) << pad("a", wa) << pad("b", wb) << pad("frames OLD", wo)
        << pad("frames NEW", wn) << pad("depth OLD", 9) << "depth NEW (" << units << ")\n";
    for (const auto& row : rows) {
      const PairChange& c = *row.second;
      out << "  " << pad(change_of(row), wc) << pad(c.a, wa) << pad(c.b, wb)
          << pad(intervals_text(c.old_intervals), wo) << pad(intervals_text(c.new_intervals), wn)
          << pad(c.kind == PairChangeKind::New ? "-" : fixed(c.old_depth, 4), 9)
          << (c.kind == PairChangeKind::Fixed ? "-" : fixed(c.new_depth, 4)) << "\n";
    }
  }
  return out.str();
}

std::string regression_summary(const AnimationDiff& a) {
  const std::string units = a.units.empty() ? "file units" : a.units;
  std::string text;
  for (const PairChange& c : a.collisions) {
    std::string item;
    if (c.kind == PairChangeKind::New) {
      item = "new collision " + c.a + "-" + c.b + " frames " + intervals_text(c.new_intervals) +
             " (depth " + fixed(c.new_depth, 4) + " " + units + ")";
    } else if (c.kind == PairChangeKind::Changed && c.deeper) {
      item = "deeper collision " + c.a + "-" + c.b + " frames " + intervals_text(c.new_intervals) +
             " (depth " + fixed(c.old_depth, 4) + " -> " + fixed(c.new_depth, 4) + " " + units +
             ")";
    } else {
      continue;
    }
    text += (text.empty() ? "" : "; ") + item;
  }
  return text;
}

}  // namespace ovoid::anim
