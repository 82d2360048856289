#include "anim/report_diff.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"

namespace ovoid::anim {
namespace {

using nlohmann::json;

/// A pair as a report lists it.
struct ReportPair {
  std::string a, b;
  FrameIntervals intervals;
  double depth = 0;
  int deepest_frame = -1;
};

/// One animation's report, as far as the diff needs it.
struct ParsedAnimation {
  std::string name;
  std::vector<ReportPair> collisions, contacts;
  std::map<std::string, std::set<std::string>> partners;  ///< every name, with its pair partners
  /// Partners in the skipped pairs only: what the rig decides (parent-child, rest-pose overlap,
  /// joint neighbourhoods), not the motion, so the same across a re-export that moves the bones.
  std::map<std::string, std::set<std::string>> skipped_partners;
  double tolerance = -1, fps = 0;
  int first_frame = 0, last_frame = -1;
  std::string units;
};

/// Reads the fields of one report, naming the file and the field in every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw input_error(file_, 0, field, what);
  }

  const json& member(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where + key, "missing (not an 'ovoid check' report?)");
    return *it;
  }

  std::string string(const json& object, const std::string& key, const std::string& where) const {
    const json& v = member(object, key, where);
    if (!v.is_string()) fail(where + key, "expected a string");
    return v.get<std::string>();
  }

  double number(const json& object, const std::string& key, const std::string& where,
                double fallback) const {
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return fallback;
    if (!it->is_number()) fail(where + key, "expected a number");
    return it->get<double>();
  }

  int frame(const json& v, const std::string& field) const {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 100000000)
      fail(field, "expected a frame number in 0..100000000");
    return static_cast<int>(v.get<long long>());
  }

  FrameIntervals intervals(const json& pair, const std::string& where) const {
    const json& list = member(pair, "intervals", where);
    if (!list.is_array()) fail(where + "intervals", "expected [[FIRST, LAST], ...]");
    FrameIntervals out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string field = where + "intervals[" + std::to_string(i) + "]";
      if (!list[i].is_array() || list[i].size() != 2)
        fail(field, "expected [FIRST, LAST] (inclusive frames)");
      const int first = frame(list[i][0], field + "[0]"), last = frame(list[i][1], field + "[1]");
      if (last < first) fail(field, "LAST is before FIRST");
      out.emplace_back(first, last);
    }
    return out;
  }

  std::vector<ReportPair> pairs(const json& report, const std::string& key,
                                const std::string& where, bool required) const {
    std::vector<ReportPair> out;
    const auto it = report.find(key);
    if (it == report.end()) {
      if (required) fail(where + key, "missing (not an 'ovoid check' report?)");
      return out;
    }
    if (!it->is_array()) fail(where + key, "expected an array of pairs");
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string at = where + key + "[" + std::to_string(i) + "].";
      const json& p = (*it)[i];
      if (!p.is_object()) fail(at.substr(0, at.size() - 1), "expected a pair object");
      ReportPair pair{string(p, "a", at), string(p, "b", at), {}, 0, -1};
      if (key == "collisions" || key == "contacts") {
        pair.intervals = intervals(p, at);
        pair.depth = number(p, "max_depth", at, 0);
        const auto deepest = p.find("deepest_frame");
        // -1: a pair met only between sampled frames (continuous check, `times` only).
        if (deepest != p.end() &&
            !(deepest->is_number_integer() && deepest->get<long long>() == -1))
          pair.deepest_frame = frame(*deepest, at + "deepest_frame");
      }
      out.push_back(std::move(pair));
    }
    return out;
  }

  ParsedAnimation animation(const json& report, const std::string& where) const {
    if (!report.is_object())
      fail(where.empty() ? "" : where.substr(0, where.size() - 1),
           "expected an 'ovoid check' report (a JSON object)");
    ParsedAnimation a;
    const auto name = report.find("animation");
    if (name != report.end() && name->is_string()) a.name = name->get<std::string>();
    a.collisions = pairs(report, "collisions", where, true);
    a.contacts = pairs(report, "contacts", where, false);
    a.tolerance = number(report, "tolerance", where, -1);
    a.fps = number(report, "fps", where, 0);
    a.first_frame = static_cast<int>(number(report, "first_frame", where, 0));
    a.last_frame = static_cast<int>(number(report, "last_frame", where, -1));
    const auto units = report.find("units");
    if (units != report.end() && units->is_string()) a.units = units->get<std::string>();
    auto note = [&](const std::vector<ReportPair>& list) {
      for (const ReportPair& p : list) {
        a.partners[p.a].insert(p.b);
        a.partners[p.b].insert(p.a);
      }
    };
    const std::vector<ReportPair> skipped = pairs(report, "skipped", where, false);
    note(a.collisions);
    note(a.contacts);
    note(skipped);
    note(pairs(report, "near_misses", where, false));
    for (const ReportPair& p : skipped) {
      a.skipped_partners[p.a].insert(p.b);
      a.skipped_partners[p.b].insert(p.a);
    }
    return a;
  }

  std::vector<ParsedAnimation> animations(const json& doc) const {
    if (!doc.is_object()) fail("", "expected an 'ovoid check' report (a JSON object)");
    const auto version = doc.find("version");
    if (version == doc.end() || !version->is_number_integer() || version->get<int>() != 1)
      fail("version", "expected 1 (an 'ovoid check' report)");
    std::vector<ParsedAnimation> out;
    const auto list = doc.find("animations");
    if (list == doc.end()) {
      out.push_back(animation(doc, ""));
      return out;
    }
    if (!list->is_array() || list->empty()) fail("animations", "expected an array of reports");
    for (std::size_t i = 0; i < list->size(); ++i)
      out.push_back(animation((*list)[i], "animations[" + std::to_string(i) + "]."));
    return out;
  }

 private:
  std::string file_;
};

FrameIntervals normalized(FrameIntervals v) {
  std::sort(v.begin(), v.end());
  FrameIntervals out;
  for (const auto& iv : v) {
    if (!out.empty() && iv.first <= out.back().second + 1) {
      out.back().second = std::max(out.back().second, iv.second);
    } else {
      out.push_back(iv);
    }
  }
  return out;
}

/// The frames of a not in b (both normalized).
FrameIntervals subtract(const FrameIntervals& a, const FrameIntervals& b) {
  FrameIntervals out;
  for (const auto& [first, last] : a) {
    int from = first;
    for (const auto& [cut_first, cut_last] : b) {
      if (cut_last < from || cut_first > last) continue;
      if (cut_first > from) out.emplace_back(from, cut_first - 1);
      from = std::max(from, cut_last + 1);
      if (from > last) break;
    }
    if (from <= last) out.emplace_back(from, last);
  }
  return out;
}

/// Names on one side only, matched by the Jaccard index of their partner sets: the names they
/// are paired with in the skipped pairs, which the rig decides (every parent–child pair is
/// skipped, so a bone's partners name its neighbours) — or, for a name in no skipped pair on
/// either side, in any list of the report. A match needs more than half of the partners in
/// common; the best matches are taken first.
std::vector<Rename> find_renames(const ParsedAnimation& old_a, const ParsedAnimation& new_a) {
  std::vector<std::string> old_only, new_only;
  for (const auto& entry : old_a.partners)
    if (!new_a.partners.count(entry.first)) old_only.push_back(entry.first);
  for (const auto& entry : new_a.partners)
    if (!old_a.partners.count(entry.first)) new_only.push_back(entry.first);
  std::vector<Rename> candidates;
  for (const std::string& x : old_only) {
    for (const std::string& y : new_only) {
      const auto sx = old_a.skipped_partners.find(x), sy = new_a.skipped_partners.find(y);
      const bool structural =
          sx != old_a.skipped_partners.end() || sy != new_a.skipped_partners.end();
      static const std::set<std::string> kNone;
      const std::set<std::string>& px =
          structural ? (sx != old_a.skipped_partners.end() ? sx->second : kNone)
                     : old_a.partners.at(x);
      const std::set<std::string>& py =
          structural ? (sy != new_a.skipped_partners.end() ? sy->second : kNone)
                     : new_a.partners.at(y);
      std::size_t common = 0;
      for (const std::string& p : px) common += py.count(p);
      const std::size_t all = px.size() + py.size() - common;
      const double overlap = all == 0 ? 0.0 : static_cast<double>(common) / all;
      if (overlap > 0.5) candidates.push_back({x, y, overlap});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Rename& l, const Rename& r) { return l.overlap > r.overlap; });
  std::vector<Rename> renames;
  std::set<std::string> used_old, used_new;
  for (const Rename& c : candidates) {
    if (used_old.count(c.old_name) || used_new.count(c.new_name)) continue;
    used_old.insert(c.old_name);
    used_new.insert(c.new_name);
    renames.push_back(c);
  }
  std::sort(renames.begin(), renames.end(),
            [](const Rename& l, const Rename& r) { return l.old_name < r.old_name; });
  return renames;
}

using PairKey = std::pair<std::string, std::string>;

std::map<PairKey, ReportPair> keyed(const std::vector<ReportPair>& pairs,
                                    const std::map<std::string, std::string>& rename) {
  std::map<PairKey, ReportPair> out;
  for (ReportPair p : pairs) {
    const auto a = rename.find(p.a), b = rename.find(p.b);
    if (a != rename.end()) p.a = a->second;
    if (b != rename.end()) p.b = b->second;
    if (p.b < p.a) std::swap(p.a, p.b);
    p.intervals = normalized(p.intervals);
    const PairKey key{p.a, p.b};
    auto [it, inserted] = out.emplace(key, p);
    if (!inserted) {  // a report lists a pair once; merge defensively
      it->second.intervals.insert(it->second.intervals.end(), p.intervals.begin(),
                                  p.intervals.end());
      it->second.intervals = normalized(it->second.intervals);
      if (p.depth > it->second.depth) {
        it->second.depth = p.depth;
        it->second.deepest_frame = p.deepest_frame;
      }
    }
  }
  return out;
}

std::vector<PairChange> diff_pairs(const std::vector<ReportPair>& old_pairs,
                                   const std::vector<ReportPair>& new_pairs,
                                   const std::map<std::string, std::string>& rename,
                                   double depth_tolerance) {
  const std::map<PairKey, ReportPair> olds = keyed(old_pairs, rename), news = keyed(new_pairs, {});
  std::set<PairKey> keys;
  for (const auto& entry : olds) keys.insert(entry.first);
  for (const auto& entry : news) keys.insert(entry.first);
  std::vector<PairChange> changes;
  for (const PairKey& key : keys) {
    const auto o = olds.find(key), n = news.find(key);
    PairChange c;
    c.a = key.first;
    c.b = key.second;
    if (o != olds.end()) {
      c.old_intervals = o->second.intervals;
      c.old_depth = o->second.depth;
      c.old_deepest_frame = o->second.deepest_frame;
    }
    if (n != news.end()) {
      c.new_intervals = n->second.intervals;
      c.new_depth = n->second.depth;
      c.new_deepest_frame = n->second.deepest_frame;
    }
    c.frames_added = subtract(c.new_intervals, c.old_intervals);
    c.frames_removed = subtract(c.old_intervals, c.new_intervals);
    if (o == olds.end()) {
      c.kind = PairChangeKind::New;
    } else if (n == news.end()) {
      c.kind = PairChangeKind::Fixed;
      // A fixed pair keeps the names it had (the rename maps them for matching only).
      c.a = o->second.a;
      c.b = o->second.b;
      for (const auto& entry : rename) {
        if (entry.second == c.a) c.a = entry.first;
        if (entry.second == c.b) c.b = entry.first;
      }
      if (c.b < c.a) std::swap(c.a, c.b);
    } else {
      c.kind = PairChangeKind::Changed;
      c.deeper = c.new_depth - c.old_depth > depth_tolerance;
      c.shallower = c.old_depth - c.new_depth > depth_tolerance;
      if (!c.deeper && !c.shallower && c.frames_added.empty() && c.frames_removed.empty()) continue;
    }
    changes.push_back(std::move(c));
  }
  return changes;
}

AnimationDiff diff_animation(const ParsedAnimation* old_a, const ParsedAnimation* new_a,
                             const DiffOptions& options) {
  static const ParsedAnimation kNone;
  const ParsedAnimation& o = old_a ? *old_a : kNone;
  const ParsedAnimation& n = new_a ? *new_a : kNone;
  AnimationDiff d;
  d.in_old = old_a != nullptr;
  d.in_new = new_a != nullptr;
  d.animation = new_a ? n.name : o.name;
  d.old_animation = o.name;
  d.units = new_a ? n.units : o.units;
  d.depth_tolerance = options.depth_tolerance >= 0 ? options.depth_tolerance
                      : n.tolerance >= 0           ? n.tolerance
                                                   : std::max(0.0, o.tolerance);
  if (!d.in_new) {
    d.notes.push_back("animation '" + o.name + "' is only in OLD: not compared");
    return d;
  }
  if (!d.in_old) d.notes.push_back("animation '" + n.name + "' is only in NEW: all its pairs new");
  if (d.in_old && d.in_new) {
    if (o.fps != n.fps) {
      std::ostringstream s;
      s << "the reports sample at different rates (" << o.fps << " and " << n.fps
        << " fps): frames are compared by number";
      d.notes.push_back(s.str());
    }
    if (o.first_frame != n.first_frame || o.last_frame != n.last_frame) {
      d.notes.push_back("the reports check different frames (" + std::to_string(o.first_frame) +
                        ":" + std::to_string(o.last_frame) + " and " +
                        std::to_string(n.first_frame) + ":" + std::to_string(n.last_frame) + ")");
    }
    if (!o.units.empty() && !n.units.empty() && o.units != n.units)
      d.notes.push_back("the reports' units differ ('" + o.units + "' and '" + n.units + "')");
  }
  std::map<std::string, std::string> rename;
  if (d.in_old) {
    d.renames = find_renames(o, n);
    for (const Rename& r : d.renames) rename[r.old_name] = r.new_name;
    for (const auto& entry : o.partners) {
      if (!n.partners.count(entry.first) && !rename.count(entry.first))
        d.names_only_in_old.push_back(entry.first);
    }
    std::set<std::string> renamed_to;
    for (const Rename& r : d.renames) renamed_to.insert(r.new_name);
    for (const auto& entry : n.partners) {
      if (!o.partners.count(entry.first) && !renamed_to.count(entry.first))
        d.names_only_in_new.push_back(entry.first);
    }
  }
  d.collisions = diff_pairs(o.collisions, n.collisions, rename, d.depth_tolerance);
  d.contacts = diff_pairs(o.contacts, n.contacts, rename, d.depth_tolerance);
  return d;
}

}  // namespace

bool AnimationDiff::regression() const {
  return std::any_of(collisions.begin(), collisions.end(), [](const PairChange& c) {
    return c.kind == PairChangeKind::New || (c.kind == PairChangeKind::Changed && c.deeper);
  });
}

bool AnimationDiff::empty() const {
  return collisions.empty() && contacts.empty() && renames.empty() && names_only_in_old.empty() &&
         names_only_in_new.empty() && in_old && in_new;
}

bool ReportDiff::regression() const {
  return std::any_of(animations.begin(), animations.end(),
                     [](const AnimationDiff& a) { return a.regression(); });
}

nlohmann::json read_report(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot read the report");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    throw input_error(path, 0, "",
                      "not JSON (byte " + std::to_string(e.byte) +
                          "): an 'ovoid check --json' "
                          "report is expected");
  }
}

ReportDiff diff_reports(const json& old_report, const std::string& old_file, const json& new_report,
                        const std::string& new_file, const DiffOptions& options) {
  const std::vector<ParsedAnimation> olds = Reader(old_file).animations(old_report);
  const std::vector<ParsedAnimation> news = Reader(new_file).animations(new_report);
  ReportDiff diff{old_file, new_file, {}};
  if (olds.size() == 1 && news.size() == 1) {
    diff.animations.push_back(diff_animation(&olds[0], &news[0], options));
    return diff;
  }
  std::vector<char> matched(olds.size(), 0);
  for (const ParsedAnimation& n : news) {
    const ParsedAnimation* o = nullptr;
    for (std::size_t i = 0; i < olds.size() && !o; ++i) {
      if (!matched[i] && olds[i].name == n.name) {
        matched[i] = 1;
        o = &olds[i];
      }
    }
    diff.animations.push_back(diff_animation(o, &n, options));
  }
  for (std::size_t i = 0; i < olds.size(); ++i) {
    if (!matched[i]) diff.animations.push_back(diff_animation(&olds[i], nullptr, options));
  }
  return diff;
}

}  // namespace ovoid::anim
