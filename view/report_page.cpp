#include "view/report_page.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "core/contact.h"
#include "core/error.h"
#include "render/image.h"
#include "render/renderer.h"
#include "view/clip_view.h"

namespace ovoid::view {
namespace {

using nlohmann::json;

constexpr const char* kCollisionColor = "#d81a1a";  // render::state_color(Colliding)
constexpr const char* kContactColor = "#f2a61a";    // render::state_color(Touching)

std::string fixed(double value, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

std::string number(double value) {
  std::ostringstream s;
  s << std::setprecision(4) << value;
  return s.str();
}

double number_or(const json& doc, const char* key, double fallback) {
  const auto it = doc.find(key);
  return it != doc.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string string_or(const json& doc, const char* key, const std::string& fallback) {
  const auto it = doc.find(key);
  return it != doc.end() && it->is_string() ? it->get<std::string>() : fallback;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw InputError(path + ": cannot write the report page");
}

/// "3–7, 12" for the sampled intervals.
std::string intervals_text(const json& pair) {
  std::ostringstream s;
  const char* sep = "";
  for (const json& i : pair.value("intervals", json::array())) {
    if (!i.is_array() || i.size() != 2) continue;
    const long a = i[0].get<long>(), b = i[1].get<long>();
    s << sep << a;
    if (b != a) s << "–" << b;
    sep = ", ";
  }
  return s.str();
}

/// One reported pair and where it is on the page.
struct Row {
  const json* pair;
  bool collision;
  int number;           ///< 1-based row of the section's table
  std::string picture;  ///< file name, empty when not drawn
};

/// Draws the deepest frame of each chosen row (only that pair red) into DIR; fills Row::picture.
void draw_pictures(render::Renderer& renderer, const std::string& dir, int section,
                   const ReportSection& s, std::vector<Row>& rows, const ReportPageOptions& o,
                   std::vector<std::string>& images) {
  std::vector<Row*> chosen;
  for (Row& r : rows) chosen.push_back(&r);
  std::stable_sort(chosen.begin(), chosen.end(), [](const Row* x, const Row* y) {
    if (x->collision != y->collision) return x->collision;
    return number_or(*x->pair, "max_depth", 0) > number_or(*y->pair, "max_depth", 0);
  });
  if (static_cast<int>(chosen.size()) > o.max_pictures) chosen.resize(o.max_pictures);
  if (chosen.empty()) return;
  std::vector<int> frames;
  for (const Row* r : chosen) frames.push_back(r->pair->value("deepest_frame", 0));
  const ClipRun run = check_clip_keeping(*s.scene, frames, s.options);
  const double aspect = static_cast<double>(o.width) / o.height;
  const std::vector<render::Camera> cameras =
      frame_cameras(*s.scene, std::nullopt, default_framing(*s.scene, run), run, aspect);
  const std::vector<std::string>& names = run.result.names;
  const std::vector<char> shown(names.size(), 1);
  const std::string title = std::filesystem::path(s.report.value("file", "")).filename().string();
  for (Row* r : chosen) {
    const int frame = r->pair->value("deepest_frame", 0);
    const auto f = std::find_if(run.frames.begin(), run.frames.end(),
                                [frame](const ClipFrame& c) { return c.frame == frame; });
    const auto ia = std::find(names.begin(), names.end(), r->pair->value("a", ""));
    const auto ib = std::find(names.begin(), names.end(), r->pair->value("b", ""));
    if (f == run.frames.end() || ia == names.end() || ib == names.end()) continue;
    const int a = static_cast<int>(ia - names.begin()), b = static_cast<int>(ib - names.begin());
    ClipFrame one = *f;
    // Only this pair red: its own contact of the frame, else the report's point and normal.
    const auto c =
        std::find_if(f->contacts.begin(), f->contacts.end(), [a, b](const anim::FrameContact& k) {
          return (k.a == a && k.b == b) || (k.a == b && k.b == a);
        });
    anim::FrameContact mine;
    if (c != f->contacts.end()) {
      mine = *c;
    } else {
      mine.a = std::min(a, b);
      mine.b = std::max(a, b);
      const json& point = r->pair->value("contact_point", json());
      const json& normal = r->pair->value("normal", json());
      if (point.is_array() && point.size() == 3)
        mine.contact.point = {point[0].get<double>(), point[1].get<double>(),
                              point[2].get<double>()};
      mine.contact.normal = normal.is_array() && normal.size() == 3
                                ? Eigen::Vector3d(normal[0].get<double>(), normal[1].get<double>(),
                                                  normal[2].get<double>())
                                : Eigen::Vector3d::UnitY();
      mine.contact.depth = number_or(*r->pair, "max_depth", 0);
    }
    mine.collision = true;
    one.contacts = {mine};
    render::Scene scene =
        frame_scene_of(one, shown, false, cameras[f - run.frames.begin()], run.marker_length);
    scene.labels = frame_labels(one, run.result, shown, title, o.height);
    r->picture =
        "report-" + std::to_string(section) + "-pair-" + std::to_string(r->number) + ".png";
    const std::string path = (std::filesystem::path(dir) / r->picture).string();
    render::write_png(path, renderer.render(scene, o.width, o.height));
    images.push_back(path);
  }
}

std::string summary_html(const json& report, const std::vector<Row>& rows) {
  const std::string units = string_or(report, "units", "file units");
  const double fps = number_or(report, "fps", 0);
  const long frames = report.value("frames", 0L);
  std::map<std::string, int> levels, reasons;
  for (const Row& r : rows) ++levels[string_or(*r.pair, "level", "ellipsoids")];
  for (const json& k : report.value("skipped", json::array()))
    ++reasons[string_or(k, "reason", "?")];
  const json totals = report.value("totals", json::object());
  std::ostringstream h;
  h << "<table class=\"summary\">\n";
  h << "<tr><th>Collisions</th><td class=\"collisions\">"
    << report.value("collisions", json::array()).size() << " pairs, "
    << totals.value("colliding_frames", 0L) << " colliding frames</td></tr>\n";
  h << "<tr><th>Contacts</th><td class=\"contacts\">"
    << report.value("contacts", json::array()).size()
    << " pairs (touching, or shallower than the tolerance)</td></tr>\n";
  h << "<tr><th>Tolerance</th><td>" << number(number_or(report, "tolerance", 0)) << " "
    << escape_markup(units) << " (" << escape_markup(string_or(report, "tolerance_origin", "given"))
    << ")</td></tr>\n";
  h << "<tr><th>Answered on</th><td>";
  if (levels.empty()) h << "no pair reported";
  const char* sep = "";
  for (const auto& [level, count] : levels) {
    h << sep << count << (count == 1 ? " pair" : " pairs") << " on the "
      << (level == "skin" ? "deformed skin" : "ellipsoids of the body model");
    sep = ", ";
  }
  h << "</td></tr>\n";
  h << "<tr><th>Frames</th><td>" << frames << " frames (" << report.value("first_frame", 0L) << "–"
    << report.value("last_frame", 0L) << ") at " << number(fps) << " fps, "
    << fixed(fps > 0 ? frames / fps : 0.0, 3) << " s; " << report.value("ellipsoids", 0L)
    << " ellipsoids, " << report.value("pairs_checked", 0L) << " pairs checked</td></tr>\n";
  h << "<tr><th>Skipped</th><td class=\"skipped\">" << report.value("skipped", json::array()).size()
    << " pairs";
  sep = ": ";
  for (const auto& [reason, count] : reasons) {
    h << sep << count << " " << escape_markup(reason);
    sep = "; ";
  }
  h << "</td></tr>\n";
  const json warnings = report.value("warnings", json::array());
  if (!warnings.empty()) {
    h << "<tr><th>Warnings</th><td><ul>";
    for (const json& w : warnings)
      h << "<li>" << escape_markup(w.is_string() ? w.get<std::string>() : w.dump()) << "</li>";
    h << "</ul></td></tr>\n";
  }
  h << "</table>\n";
  if (!report.value("skipped", json::array()).empty()) {
    h << "<details><summary>Skipped pairs and why</summary>\n<table class=\"skipped-pairs\">"
         "<tr><th>a</th><th>b</th><th>reason</th></tr>\n";
    for (const json& k : report["skipped"]) {
      h << "<tr><td>" << escape_markup(string_or(k, "a", "")) << "</td><td>"
        << escape_markup(string_or(k, "b", "")) << "</td><td>"
        << escape_markup(string_or(k, "reason", "")) << "</td></tr>\n";
    }
    h << "</table></details>\n";
  }
  return h.str();
}

const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;margin:1.5em;color:#222;max-width:75em}
h1{font-size:1.5em}h2{font-size:1.2em;border-bottom:1px solid #ccc;padding-bottom:.2em}
table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #ddd;padding:.25em .5em;
text-align:left;vertical-align:middle;font-size:.9em}table.summary th{background:#f4f4f4}
tr.collision td.kind{color:#a00;font-weight:bold}tr.contact td.kind{color:#8a5a00}
figure{display:flex;gap:1em;align-items:flex-start;margin:1em 0}figure img{border:1px solid #ccc}
pre{background:#f7f7f7;border:1px solid #e3e3e3;padding:.5em;font-size:.75em;overflow:auto;
max-height:30em;margin:0}figcaption{font-weight:bold;margin-bottom:.3em}
svg.timeline{display:block}.legend span{display:inline-block;width:.9em;height:.9em;
vertical-align:middle;margin:0 .3em 0 1em})";

}  // namespace

std::string timeline_svg(const json& pair, double start, double duration, double fps,
                         const std::string& color, int width) {
  const int height = 22, bar = 12;
  const double span = duration > 0 ? duration : 1.0;
  const auto x_of = [&](double t) { return std::clamp((t - start) / span, 0.0, 1.0) * width; };
  std::ostringstream s;
  s << "<svg class=\"timeline\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width
    << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height << "\">"
    << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << bar
    << "\" fill=\"#eef1f5\"/>";
  const double step = fps > 0 ? 1.0 / fps : 0.0;
  for (const json& i : pair.value("intervals", json::array())) {
    if (!i.is_array() || i.size() != 2) continue;
    const double t0 = start + (i[0].get<double>() - 0) * step;
    const double t1 = start + (i[1].get<double>() + 1) * step;
    const double x0 = x_of(t0), x1 = std::max(x_of(t1), x0 + 1.0);
    s << "<rect class=\"sampled\" x=\"" << fixed(x0, 2) << "\" y=\"0\" width=\""
      << fixed(x1 - x0, 2) << "\" height=\"" << bar << "\" fill=\"" << color << "\"><title>frames "
      << i[0].get<long>() << "–" << i[1].get<long>() << "</title></rect>";
  }
  const auto times = pair.find("times");
  if (times != pair.end() && times->is_array()) {
    for (const json& i : *times) {
      if (!i.is_array() || i.size() != 2 || !i[0].is_number() || !i[1].is_number()) continue;
      const double x0 = x_of(i[0].get<double>());
      const double x1 = std::max(x_of(i[1].get<double>()), x0 + 1.0);
      s << "<rect class=\"continuous\" x=\"" << fixed(x0, 2) << "\" y=\"" << bar + 3
        << "\" width=\"" << fixed(x1 - x0, 2) << "\" height=\"" << height - bar - 4
        << "\" fill=\"#333\"><title>" << fixed(i[0].get<double>(), 4) << "–"
        << fixed(i[1].get<double>(), 4) << " s (continuous)</title></rect>";
    }
  }
  s << "</svg>";
  return s.str();
}

ReportPage write_report_page(const std::string& dir, const std::vector<ReportSection>& sections,
                             const ReportPageOptions& o) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir))
    throw InputError(dir + ": cannot create the report folder (" + error.message() + ")");
  ReportPage page;
  page.index = (std::filesystem::path(dir) / "index.html").string();
  std::unique_ptr<render::Renderer> renderer;
  std::ostringstream body;
  int section = 0;
  for (const ReportSection& s : sections) {
    ++section;
    const json& report = s.report;
    std::vector<Row> rows;
    for (const char* key : {"collisions", "contacts"}) {
      const auto list = report.find(key);
      if (list == report.end() || !list->is_array()) continue;
      for (const json& p : *list)
        rows.push_back(
            {&p, std::string(key) == "collisions", static_cast<int>(rows.size()) + 1, ""});
    }
    if (o.pictures && s.scene != nullptr && !rows.empty()) {
      if (!renderer) renderer = std::make_unique<render::Renderer>();
      draw_pictures(*renderer, dir, section, s, rows, o, page.images);
    }
    const std::string json_name = "report-" + std::to_string(section) + ".json";
    write_file((std::filesystem::path(dir) / json_name).string(), report.dump(2) + "\n");

    const double fps = number_or(report, "fps", 0);
    const double start =
        number_or(report, "start_time", 0) + report.value("first_frame", 0L) / (fps > 0 ? fps : 1);
    const double duration = fps > 0 ? report.value("frames", 0L) / fps : 0.0;
    const std::string id = "report-" + std::to_string(section);
    body << "<section class=\"report\" id=\"" << id << "\">\n<h2>"
         << escape_markup(string_or(report, "file", "?"));
    if (!string_or(report, "animation", "").empty())
      body << " — " << escape_markup(string_or(report, "animation", ""));
    body << "</h2>\n" << summary_html(report, rows);
    body << "<p class=\"legend\">Timeline over " << fixed(duration, 3) << " s:"
         << "<span style=\"background:" << kCollisionColor << "\"></span>collision (frames)"
         << "<span style=\"background:" << kContactColor << "\"></span>contact (frames)"
         << "<span style=\"background:#333;height:.4em\"></span>continuous, between frames</p>\n";
    body << "<table class=\"pairs\"><thead><tr><th>#</th><th>Pair</th><th>Kind</th>"
            "<th>Frames</th><th>Deepest</th><th>Depth</th><th>Scale</th><th>Level</th>"
            "<th>Timeline 0–"
         << fixed(duration, 2) << " s</th></tr></thead><tbody>\n";
    const std::string units = string_or(report, "units", "file units");
    for (const Row& r : rows) {
      const json& p = *r.pair;
      const std::string a = string_or(p, "a", ""), b = string_or(p, "b", "");
      body << "<tr class=\"pair " << (r.collision ? "collision" : "contact") << "\" data-a=\""
           << escape_markup(a) << "\" data-b=\"" << escape_markup(b) << "\"><td>" << r.number
           << "</td><td>";
      if (!r.picture.empty()) body << "<a href=\"#" << id << "-pair-" << r.number << "\">";
      body << escape_markup(a) << " – " << escape_markup(b);
      if (!r.picture.empty()) body << "</a>";
      body << "</td><td class=\"kind\">" << (r.collision ? "collision" : "contact") << "</td><td>"
           << intervals_text(p) << "</td><td>frame " << p.value("deepest_frame", 0L) << ", "
           << fixed(number_or(p, "deepest_time", 0), 3) << " s</td><td>"
           << number(number_or(p, "max_depth", 0)) << " " << escape_markup(units) << "</td><td>"
           << (p.contains("min_scale") && p["min_scale"].is_number()
                   ? number(p["min_scale"].get<double>())
                   : std::string("—"))
           << "</td><td>" << escape_markup(string_or(p, "level", "ellipsoids")) << "</td><td>"
           << timeline_svg(p, start, duration, fps, r.collision ? kCollisionColor : kContactColor)
           << "</td></tr>\n";
    }
    if (rows.empty()) body << "<tr><td colspan=\"9\">no collision and no contact</td></tr>\n";
    body << "</tbody></table>\n";
    int drawn = 0;
    for (const Row& r : rows) {
      if (r.picture.empty()) continue;
      ++drawn;
      const json& p = *r.pair;
      body << "<figure id=\"" << id << "-pair-" << r.number << "\"><div><figcaption>" << r.number
           << ". " << escape_markup(string_or(p, "a", "")) << " – "
           << escape_markup(string_or(p, "b", "")) << ", deepest at frame "
           << p.value("deepest_frame", 0L) << " (" << fixed(number_or(p, "deepest_time", 0), 3)
           << " s), " << number(number_or(p, "max_depth", 0)) << " " << escape_markup(units)
           << "</figcaption><img src=\"" << escape_markup(r.picture) << "\" width=\"" << o.width
           << "\" height=\"" << o.height << "\" alt=\"frame " << p.value("deepest_frame", 0L)
           << ", the pair in red\"></div><pre class=\"json\">" << escape_markup(p.dump(2))
           << "</pre></figure>\n";
    }
    if (drawn < static_cast<int>(rows.size()) && s.scene != nullptr && o.pictures)
      body << "<p>Pictures of the " << drawn << " deepest of the " << rows.size()
           << " pairs.</p>\n";
    body << "<details><summary>JSON report (<a href=\"" << json_name << "\">" << json_name
         << "</a>)</summary><pre class=\"report-json\">" << escape_markup(report.dump(2))
         << "</pre></details>\n</section>\n";
    page.pairs += static_cast<int>(rows.size());
  }
  std::ostringstream html;
  html
      << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << escape_markup(o.title) << "</title>\n<style>\n"
      << kStyle << "\n</style>\n</head>\n<body>\n<h1>" << escape_markup(o.title) << "</h1>\n<p>"
      << sections.size() << (sections.size() == 1 ? " report" : " reports")
      << ". Red: a collision (deeper than the tolerance); amber: a contact. Each picture shows the "
         "pair's deepest frame with only that pair red.</p>\n"
      << body.str() << "</body>\n</html>\n";
  write_file(page.index, html.str());
  return page;
}

}  // namespace ovoid::view
