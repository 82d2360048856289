// ovoid check PATH... [--json PATH | --json-lines PATH] [--jobs N] [--animation NAME|INDEX|all]
//                     [--list] [--frames A:B] [--fps F] [--clearance D] [--html DIR]
//                     [--dump-joints CSV] [--dump-ellipsoids CSV]
//                     [--baseline OLD.json [--depth-tolerance D]] [--junit PATH]
// Several files, a folder or --json-lines: the batch runner (app/check_batch.h); the options
// that belong to one file's run (--json, --html, --dump-*, --baseline, --junit) are refused there.
// Exit 0: no collision (touching or shallower than the tolerance: contacts); 1: a collision
// found; 2: error (nothing on stdout). With --baseline, the report is compared with OLD.json as
// `ovoid diff` does and the exit code is the diff's: 1 on a new or deeper collision.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <thread>

#include "anim/check.h"
#include "anim/report.h"
#include "anim/report_diff.h"
#include "anim/scene.h"
#include "app/check_batch.h"
#include "app/commands.h"
#include "app/diff_junit.h"
#include "core/error.h"
#include "io/junit.h"
#include "io/options.h"
#include "io/output.h"
#include "render/context.h"
#include "view/report_page.h"

namespace ovoid::cli {
namespace {

double parse_number(const std::string& option, const std::string& text) {
  const std::optional<double> value = parse_finite(text);
  if (!value) throw option_error(option, "expected a number", text);
  return *value;
}

int parse_frame(const std::string& text) {
  const std::optional<long> value = parse_integer(text, 0, std::numeric_limits<int>::max());
  if (!value) throw option_error("--frames", "expected A:B with frame numbers >= 0", text);
  return static_cast<int>(*value);
}

std::string csv_number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

/// `--list`: index, name, duration and key count of each animation of the file (of each
/// character's file, for a scene).
std::string list_animations(const std::string& path, bool is_scene) {
  std::ostringstream out;
  auto list = [&](const anim::Character& character, const std::string& label) {
    out << label << ": " << character.clips.size()
        << (character.clips.size() == 1 ? " animation" : " animations") << "\n";
    for (size_t i = 0; i < character.clips.size(); ++i) {
      const anim::Clip& clip = character.clips[i];
      char line[64];
      std::snprintf(line, sizeof line, "%.3f s", clip.duration);
      out << "  " << i << "  '" << clip.name << "'  " << line << "  " << anim::clip_keys(clip)
          << " keys\n";
    }
  };
  if (!is_scene) {
    list(anim::import_character(path), path);
    return out.str();
  }
  const anim::Scene scene = anim::load_scene(path);
  for (const anim::SceneCharacter& c : scene.characters)
    list(c.character, c.name + " (" + c.clip_path + ")");
  return out.str();
}

/// check_scene with the progress line and the --dump-* observers.
anim::CheckResult check_one(const anim::Scene& scene, anim::CheckOptions options,
                            std::ostringstream* joints_csv, std::ostringstream* ellipsoids_csv) {
  const std::vector<std::string> ellipsoid_names = anim::scene_ellipsoid_names(scene);
  if (joints_csv) *joints_csv << "frame,joint,x,y,z\n";
  if (ellipsoids_csv) *ellipsoids_csv << "frame,name,cx,cy,cz,qw,qx,qy,qz,ra,rb,rc\n";
  if (joints_csv || ellipsoids_csv) {
    options.observe = [&](int frame, const std::vector<std::vector<Eigen::Affine3d>>& joints,
                          const std::vector<Ellipsoid>& world) {
      if (joints_csv) {
        for (size_t c = 0; c < joints.size(); ++c) {
          const anim::Skeleton& skeleton = scene.characters[c].character.skeleton;
          const std::string prefix =
              scene.characters.size() == 1 ? "" : scene.characters[c].name + "/";
          for (size_t j = 0; j < joints[c].size(); ++j) {
            const Eigen::Vector3d p = joints[c][j].translation();
            *joints_csv << frame << ',' << prefix << skeleton.joints[j].name << ','
                        << csv_number(p.x()) << ',' << csv_number(p.y()) << ',' << csv_number(p.z())
                        << '\n';
          }
        }
      }
      if (ellipsoids_csv) {
        for (size_t i = 0; i < world.size(); ++i) {
          const Ellipsoid& e = world[i];
          Eigen::Quaterniond q = e.orientation().normalized();
          if (q.w() < 0) q.coeffs() = -q.coeffs();
          *ellipsoids_csv << frame << ',' << ellipsoid_names[i];
          for (double v : {e.center().x(), e.center().y(), e.center().z(), q.w(), q.x(), q.y(),
                           q.z(), e.radii().x(), e.radii().y(), e.radii().z()}) {
            *ellipsoids_csv << ',' << csv_number(v);
          }
          *ellipsoids_csv << '\n';
        }
      }
    };
  }
  options.progress_every = 2000;
  options.progress = [](int done, int total) {
    std::cerr << "ovoid check: frame " << done << " of " << total << "\n";
  };
  return anim::check_scene(scene, options);
}

void print_stats(const anim::CheckResult& result) {
  std::cerr << check_stats_text(result);
}

/// --html DIR: the review page of the run (view/report_page.h), its path on stderr. Without an
/// OpenGL context the page is written without its pictures, and stderr says why.
void write_html_page(const std::string& dir, const std::string& path,
                     const std::vector<anim::Scene>& scenes,
                     const std::vector<anim::CheckResult>& results,
                     const anim::CheckOptions& options) {
  std::vector<view::ReportSection> sections;
  for (std::size_t i = 0; i < results.size(); ++i) {
    sections.push_back(
        {anim::report_json(results[i], path, options.clearance), &scenes[i], options});
  }
  view::ReportPageOptions page_options;
  page_options.title = "ovoid check " + std::filesystem::path(path).filename().string();
  view::ReportPage page;
  try {
    page = view::write_report_page(dir, sections, page_options);
  } catch (const render::RenderError& e) {
    std::cerr << "ovoid check: no pictures on the report page (" << e.what() << ")\n";
    page_options.pictures = false;
    page = view::write_report_page(dir, sections, page_options);
  }
  std::cerr << "ovoid check: report page " << page.index << " (" << page.pairs
            << (page.pairs == 1 ? " pair, " : " pairs, ") << page.images.size() << " pictures)\n";
}

/// "3 colliding pairs: A-B frames 10-19 (depth 0.0420 cm); ..." for a JUnit failure message.
std::string collisions_summary(const anim::CheckResult& r) {
  const std::string units = r.units.empty() ? "file units" : r.units;
  std::string text = std::to_string(r.collisions.size()) +
                     (r.collisions.size() == 1 ? " colliding pair: " : " colliding pairs: ");
  for (std::size_t i = 0; i < r.collisions.size(); ++i) {
    const anim::PairSummary& p = r.collisions[i];
    anim::FrameIntervals frames(p.intervals.begin(), p.intervals.end());
    char depth[64];
    std::snprintf(depth, sizeof depth, "%.4f", p.max_depth);
    text += (i ? "; " : "") + r.names[p.a] + "-" + r.names[p.b] + " frames " +
            anim::intervals_text(frames) + " (depth " + depth + " " + units + ")";
  }
  return text;
}

/// Several files, folders or --json-lines (app/check_batch.h).
int run_batch(const ArgParser& parser, const anim::CheckOptions& options, int jobs) {
  for (const char* one : {"--json", "--html", "--dump-joints", "--dump-ellipsoids", "--baseline",
                          "--depth-tolerance", "--junit"}) {
    if (parser.has(one)) {
      throw option_error(one, std::string("only for one file") +
                                  (std::string(one) == "--json"
                                       ? ": with several files or a folder use --json-lines PATH"
                                       : ""));
    }
  }
  const std::vector<std::string> files = expand_check_paths(parser.positionals());
  if (parser.has("--list")) {
    for (const std::string& file : files)
      std::cout << list_animations(file, lower_extension(file) == ".json");
    return 0;
  }
  CheckBatchOptions batch;
  batch.check = options;
  batch.has_animation = parser.has("--animation");
  batch.animation = parser.value("--animation");
  batch.jobs = jobs;
  OutputFile lines(parser.value("--json-lines"));
  return run_check_batch(files, batch, lines.to_stdout() ? std::cerr : std::cout, lines);
}

}  // namespace

int run_check(const Args& args) {
  ArgParser parser(
      "check",
      "PATH... [--json PATH | --json-lines PATH] [--jobs N] [--animation NAME|INDEX|all] [--list] "
      "[--proxies] [--discrete] "
      "[--frames A:B] [--fps F] "
      "[--tolerance D] [--clearance D] [--max-work W] [--html DIR] [--dump-joints CSV] "
      "[--dump-ellipsoids CSV] [--baseline OLD.json [--depth-tolerance D]] [--junit PATH]",
      "Steps through a clip (BVH, glTF/.glb, FBX, .dae, .x, .ase) or a scene file (.json) and\n"
      "reports the pairs of body ellipsoids that interpenetrate: collisions (deeper than the\n"
      "tolerance) and contacts (touching or shallower), with frame intervals, deepest frame,\n"
      "Perram-Wertheim scale s, depth in file units, contact point. Parent-child bones, pairs\n"
      "overlapping in the rest pose and the scene's ignores are skipped and listed.\n"
      "Continuous by default: the ellipsoid pairs are also checked between frames, under the\n"
      "clip's own interpolation (certified sweep; 'times' in seconds); --discrete checks the\n"
      "sampled frames only. Skin pairs are checked at the sampled frames.\n"
      "The table goes to stdout (unless --json - or --json-lines -), progress to stderr.\n"
      "Several PATHs (clips, scenes, folders searched recursively for the extensions above, "
      "sorted\n"
      "by path): each file is checked as alone, on --jobs threads, and reported in input order;\n"
      "a file that cannot be checked is an error (a JSON line with 'error') and the others still\n"
      "run; exit 2 at the end if any failed.\n"
      "--baseline OLD.json: also compare the report with OLD.json as 'ovoid diff' does (new,\n"
      "fixed and changed collisions and contacts); the exit code is then the diff's.\n"
      "Exit 0: no collision (contacts only; with --baseline: no regression); 1: a collision\n"
      "found (with --baseline: a collision new or deeper than in OLD.json); 2: error.");
  parser.option("--json", "PATH", "write the JSON report ('-' for stdout)");
  parser.option("--json-lines", "PATH",
                "write one compact JSON report a line ('-' for stdout), each with its 'file', in "
                "input order; a file that cannot be checked is {\"error\", \"file\"}");
  parser.option("--jobs", "N",
                "check N files at a time, or one file's big frames (256 pairs or more) on N "
                "threads (default: the number of hardware threads); the output is the same for "
                "every N");
  parser.option("--animation", "NAME|INDEX|all",
                "which animation of a clip file to check (default: all, each reported)");
  parser.flag("--proxies",
              "answer on the ellipsoids only, also for characters with a skin (fast; level "
              "'ellipsoids')");
  parser.flag("--discrete",
              "check the sampled frames only (no sweep between frames; warns of possible "
              "tunnelling)");
  parser.flag("--list", "list the file's animations (index, name, duration, keys) and exit");
  parser.option("--frames", "A:B", "check frames A to B only (0-based, inclusive)");
  parser.option("--fps", "F",
                "sample at F frames per second (default: the scene's or the clip's rate)");
  parser.option("--tolerance", "D",
                "penetrations up to D file units deep are contacts, deeper ones collisions "
                "(default: 1 cm of skin compression, scaled by the body's size)");
  parser.option("--clearance", "D", "also report pairs closer than D file units (near misses)");
  parser.option("--max-work", "W",
                "refuse a check of more than W units of work, 1 a frame + 1 an ellipsoid + 1 a "
                "candidate pair (default 1e8, 10-40 s)");
  parser.option("--html", "DIR",
                "write a review page DIR/index.html: summary, a timeline per pair, the deepest "
                "frame's picture with the pair red, the JSON");
  parser.option("--dump-joints", "CSV", "write frame,joint,x,y,z per joint and frame");
  parser.option("--dump-ellipsoids", "CSV", "write frame,name,cx,cy,cz,qw,qx,qy,qz,ra,rb,rc");
  parser.option("--baseline", "OLD.json",
                "compare with an earlier report (as 'ovoid diff'); exit 1 only on a new or "
                "deeper collision");
  parser.option("--depth-tolerance", "D",
                "with --baseline: file units a depth must change by to count as deeper or "
                "shallower (default: the contact tolerance)");
  parser.option("--junit", "PATH",
                "write a JUnit XML report, one case per animation (failed on a collision; with "
                "--baseline on a regression)");
  parser.positional("PATH", 1, std::numeric_limits<int>::max());
  if (!parser.parse(args, std::cout)) return 0;

  anim::CheckOptions options;
  if (parser.has("--frames")) {
    const std::string range = parser.value("--frames");
    const size_t colon = range.find(':');
    if (colon == std::string::npos) throw option_error("--frames", "expected A:B", range);
    options.first_frame = parse_frame(range.substr(0, colon));
    options.last_frame = parse_frame(range.substr(colon + 1));
    if (options.last_frame < options.first_frame)
      throw option_error("--frames", "B must be >= A", parser.value("--frames"));
  }
  if (parser.has("--fps")) {
    options.fps = parse_number("--fps", parser.value("--fps"));
    if (!(options.fps > 0)) throw option_error("--fps", "must be > 0", parser.value("--fps"));
  }
  options.proxies = parser.has("--proxies");
  options.discrete = parser.has("--discrete");
  if (parser.has("--tolerance")) {
    options.tolerance = parse_number("--tolerance", parser.value("--tolerance"));
    if (!(options.tolerance >= 0))
      throw option_error("--tolerance", "must be >= 0", parser.value("--tolerance"));
  }
  if (parser.has("--clearance")) {
    options.clearance = parse_number("--clearance", parser.value("--clearance"));
    if (!(options.clearance > 0))
      throw option_error("--clearance", "must be > 0", parser.value("--clearance"));
  }
  if (parser.has("--max-work")) {
    options.max_work = parse_number("--max-work", parser.value("--max-work"));
    if (!(options.max_work >= 1))
      throw option_error("--max-work", "must be >= 1", parser.value("--max-work"));
  }
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (parser.has("--jobs")) {
    const std::optional<long> value = parse_integer(parser.value("--jobs"), 1, 1024);
    if (!value)
      throw option_error("--jobs", "expected a whole number from 1 to 1024",
                         parser.value("--jobs"));
    jobs = static_cast<int>(*value);
  }
  const std::vector<std::string>& paths = parser.positionals();
  std::error_code folder_error;
  if (paths.size() > 1 || parser.has("--json-lines") ||
      std::filesystem::is_directory(paths.front(), folder_error))
    return run_batch(parser, options, jobs);
  const std::string path = paths.front();
  // One file: --jobs threads share each big frame's candidate pairs (check.h, threads).
  options.threads = jobs;
  anim::DiffOptions diff_options;
  diff_options.depth_tolerance = read_depth_tolerance(parser);
  if (parser.has("--depth-tolerance") && !parser.has("--baseline"))
    throw option_error("--depth-tolerance", "only with --baseline OLD.json");
  nlohmann::json baseline;
  const std::string baseline_path = parser.value("--baseline");
  if (parser.has("--baseline")) {
    baseline = anim::read_report(parser.required("--baseline"));
    anim::diff_reports(baseline, baseline_path, baseline, baseline_path);  // validates it now
  }
  const bool is_scene = lower_extension(path) == ".json";
  if (is_scene && parser.has("--animation")) {
    throw option_error("--animation", path +
                                          " is a scene file: name each character's animation in it "
                                          "('animation')");
  }
  if (parser.has("--list")) {
    std::cout << list_animations(path, is_scene);
    return 0;
  }
  const std::vector<anim::Scene> scenes =
      is_scene ? std::vector<anim::Scene>{anim::load_scene(path)}
               : anim::scenes_from_clip(path, parser.value("--animation"));
  const bool dump_joints = parser.has("--dump-joints"),
             dump_ellipsoids = parser.has("--dump-ellipsoids");
  if ((dump_joints || dump_ellipsoids) && scenes.size() > 1) {
    throw option_error(dump_joints ? "--dump-joints" : "--dump-ellipsoids",
                       path + " has " + std::to_string(scenes.size()) +
                           " animations: choose one with --animation");
  }
  // Outputs are opened before anything is computed or printed: one that cannot be written is an
  // error while stdout is still empty.
  OutputFile json_out(parser.value("--json")), joints_out(parser.value("--dump-joints")),
      ellipsoids_out(parser.value("--dump-ellipsoids")), junit_out(parser.value("--junit"));
  std::vector<anim::CheckResult> results;
  std::ostringstream joints_csv, ellipsoids_csv;
  try {
    for (const anim::Scene& scene : scenes) {
      results.push_back(check_one(scene, options, dump_joints ? &joints_csv : nullptr,
                                  dump_ellipsoids ? &ellipsoids_csv : nullptr));
    }
  } catch (...) {  // a bad frame range or rate: no output file is left behind
    for (OutputFile* out : {&json_out, &joints_out, &ellipsoids_out, &junit_out}) out->discard();
    throw;
  }

  const bool json_to_stdout = parser.value("--json") == "-";
  joints_out.write(joints_csv.str());
  ellipsoids_out.write(ellipsoids_csv.str());
  // One report, or {"animations": [...]} for several animations of one file.
  const nlohmann::json doc = anim::file_report_json(results, path, options.clearance);
  json_out.write(doc.dump(2) + "\n");
  std::ostream& text_out = json_to_stdout ? std::cerr : std::cout;
  if (parser.has("--html")) write_html_page(parser.value("--html"), path, scenes, results, options);
  bool collided = false;
  JUnitSuite suite{"ovoid check", {}};
  for (const anim::CheckResult& result : results) {
    text_out << anim::report_text(result, path, options.clearance) << std::flush;
    print_stats(result);
    collided |= !result.collisions.empty();
    JUnitCase c{"ovoid.check",
                path + (results.size() > 1 ? " animation '" + result.animation + "'" : ""),
                result.stats.seconds,
                !result.collisions.empty(),
                "collision",
                "",
                ""};
    if (c.failed) {
      c.failure_message = collisions_summary(result);
      c.failure_text = anim::report_text(result, path, options.clearance);
    }
    suite.cases.push_back(c);
  }
  if (!parser.has("--baseline")) {
    junit_out.write(junit_xml({suite}));
    return collided ? 1 : 0;
  }
  const anim::ReportDiff diff =
      anim::diff_reports(baseline, baseline_path, doc, path, diff_options);
  text_out << anim::diff_text(diff) << std::flush;
  JUnitSuite regressions = diff_junit(diff, "ovoid check --baseline", "ovoid.check", path);
  // The cases keep the check's timings; the failures are the diff's.
  for (std::size_t i = 0; i < regressions.cases.size() && i < suite.cases.size(); ++i)
    regressions.cases[i].seconds = suite.cases[i].seconds;
  junit_out.write(junit_xml({regressions}));
  return diff.regression() ? 1 : 0;
}

}  // namespace ovoid::cli
