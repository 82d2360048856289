// ovoid check CLIP|SCENE [--json PATH] [--frames A:B] [--fps F] [--clearance D]
//                        [--dump-joints CSV] [--dump-ellipsoids CSV]
// Exit 0: no interpenetration; 1: interpenetration found; 2: error (nothing on stdout).
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "anim/report.h"
#include "anim/scene.h"
#include "anim/step.h"
#include "app/commands.h"
#include "core/error.h"
#include "io/options.h"
#include "io/output.h"

namespace ovoid::cli {
namespace {

double parse_number(const std::string& option, const std::string& text) {
  const std::optional<double> value = parse_finite(text);
  if (!value) throw UsageError(option + ": expected a number (got '" + text + "')");
  return *value;
}

int parse_frame(const std::string& text) {
  const std::optional<long> value = parse_integer(text, 0, std::numeric_limits<int>::max());
  if (!value)
    throw UsageError("--frames: expected A:B with frame numbers >= 0 (got '" + text + "')");
  return static_cast<int>(*value);
}

std::string csv_number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

int run_check(const Args& args) {
  ArgParser parser(
      "check",
      "CLIP|SCENE [--json PATH] [--frames A:B] [--fps F] [--clearance D] [--dump-joints CSV] "
      "[--dump-ellipsoids CSV]",
      "Steps through a clip (BVH, glTF/.glb, FBX, .dae, .x, .ase) or a scene file (.json) and\n"
      "reports the pairs of body ellipsoids that interpenetrate (overlap or touch): frame "
      "intervals,\n"
      "deepest frame, Perram-Wertheim scale s, depth in file units, contact point. Parent-child\n"
      "bones, pairs overlapping in the rest pose and the scene's ignores are skipped and listed.\n"
      "The table goes to stdout (unless --json -), progress to stderr.\n"
      "Exit 0: no interpenetration; 1: interpenetration found; 2: error.");
  parser.option("--json", "PATH", "write the JSON report ('-' for stdout)");
  parser.option("--frames", "A:B", "check frames A to B only (0-based, inclusive)");
  parser.option("--fps", "F",
                "sample at F frames per second (default: the scene's or the clip's rate)");
  parser.option("--clearance", "D", "also report pairs closer than D file units (near misses)");
  parser.option("--dump-joints", "CSV", "write frame,joint,x,y,z per joint and frame");
  parser.option("--dump-ellipsoids", "CSV", "write frame,name,cx,cy,cz,qw,qx,qy,qz,ra,rb,rc");
  parser.positional("CLIP|SCENE", 1, 1);
  if (!parser.parse(args, std::cout)) return 0;

  anim::CheckOptions options;
  if (parser.has("--frames")) {
    const std::string range = parser.value("--frames");
    const size_t colon = range.find(':');
    if (colon == std::string::npos)
      throw UsageError("--frames: expected A:B (got '" + range + "')");
    options.first_frame = parse_frame(range.substr(0, colon));
    options.last_frame = parse_frame(range.substr(colon + 1));
    if (options.last_frame < options.first_frame) throw UsageError("--frames: B must be >= A");
  }
  if (parser.has("--fps")) {
    options.fps = parse_number("--fps", parser.value("--fps"));
    if (!(options.fps > 0)) throw UsageError("--fps: must be > 0");
  }
  if (parser.has("--clearance")) {
    options.clearance = parse_number("--clearance", parser.value("--clearance"));
    if (!(options.clearance > 0)) throw UsageError("--clearance: must be > 0");
  }
  const std::string path = parser.positionals().front();
  const anim::Scene scene = anim::load_scene_or_clip(path);

  std::ostringstream joints_csv, ellipsoids_csv;
  const bool dump_joints = parser.has("--dump-joints"),
             dump_ellipsoids = parser.has("--dump-ellipsoids");
  if (dump_joints) joints_csv << "frame,joint,x,y,z\n";
  if (dump_ellipsoids) ellipsoids_csv << "frame,name,cx,cy,cz,qw,qx,qy,qz,ra,rb,rc\n";
  std::vector<std::string> ellipsoid_names;
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    for (int e = 0; e < static_cast<int>(scene.characters[c].rig.ellipsoids.size()); ++e) {
      ellipsoid_names.push_back(scene.ellipsoid_name(c, e));
    }
  }
  if (dump_joints || dump_ellipsoids) {
    options.observe = [&](int frame, const std::vector<std::vector<Eigen::Affine3d>>& joints,
                          const std::vector<Ellipsoid>& world) {
      if (dump_joints) {
        for (size_t c = 0; c < joints.size(); ++c) {
          const anim::Skeleton& skeleton = scene.characters[c].character.skeleton;
          const std::string prefix =
              scene.characters.size() == 1 ? "" : scene.characters[c].name + "/";
          for (size_t j = 0; j < joints[c].size(); ++j) {
            const Eigen::Vector3d p = joints[c][j].translation();
            joints_csv << frame << ',' << prefix << skeleton.joints[j].name << ','
                       << csv_number(p.x()) << ',' << csv_number(p.y()) << ',' << csv_number(p.z())
                       << '\n';
          }
        }
      }
      if (dump_ellipsoids) {
        for (size_t i = 0; i < world.size(); ++i) {
          const Ellipsoid& e = world[i];
          Eigen::Quaterniond q = e.orientation().normalized();
          if (q.w() < 0) q.coeffs() = -q.coeffs();
          ellipsoids_csv << frame << ',' << ellipsoid_names[i];
          for (double v : {e.center().x(), e.center().y(), e.center().z(), q.w(), q.x(), q.y(),
                           q.z(), e.radii().x(), e.radii().y(), e.radii().z()}) {
            ellipsoids_csv << ',' << csv_number(v);
          }
          ellipsoids_csv << '\n';
        }
      }
    };
  }
  options.progress_every = 2000;
  options.progress = [](int done, int total) {
    std::cerr << "ovoid check: frame " << done << " of " << total << "\n";
  };
  const anim::CheckResult result = anim::check_scene(scene, options);

  const std::string text = anim::report_text(result, path, options.clearance);
  const bool json_to_stdout = parser.value("--json") == "-";
  if (dump_joints) write_text(parser.value("--dump-joints"), joints_csv.str());
  if (dump_ellipsoids) write_text(parser.value("--dump-ellipsoids"), ellipsoids_csv.str());
  if (parser.has("--json")) {
    write_text(parser.value("--json"),
               anim::report_json(result, path, options.clearance).dump(2) + "\n");
  }
  (json_to_stdout ? std::cerr : std::cout) << text << std::flush;
  std::cerr << "ovoid check: " << result.frames << " frames in " << result.stats.seconds << " s ("
            << result.stats.classified << " pairs classified, " << result.stats.reused
            << " reused; decided by";
  for (int i = 0; i < kDeciderCount; ++i) {
    if (result.stats.decided_by[i] > 0)
      std::cerr << ' ' << to_string(static_cast<Decider>(i)) << ' ' << result.stats.decided_by[i];
  }
  std::cerr << ")\n";
  return result.collisions.empty() ? 0 : 1;
}

}  // namespace ovoid::cli
