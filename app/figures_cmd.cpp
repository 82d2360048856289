// ovoid figures --out DIR [--only IDS] [--size WxH] [--camera NAME] [--data DIR] [--bench DIR]
// — the thesis's figures.
//
// Each figure is one function from a FigureContext to an image and one table row (app/figures.h);
// the file is named after the figure (fig24-ellipsoids.png ...). Here: the figures that need only
// core/ — 24 (ten thousand ellipsoids), 25 (polyhedra of 6, 50 and 170 vertices), 26 (enclosing
// and core spheres) and a contact figure (certified relation, contact point, normal, separating
// plane) — and the benchmark charts; figures 3 and 16–23 (meshes, fits, rigs) are in
// figures_mesh.cpp.
//
// The charts (thesis charts 1–2, redone as ovoid's benchmark plots) are the benchmark study's own
// gnuplot plots (bench/study_report.h, write_plots), copied under the figures' names: from an
// `ovoid bench` output folder given by --bench, else from a quick study (`ovoid bench --quick`,
// about 5 s) run into a temporary folder. They keep the study's size (1100x750).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/figures.h"
#include "app/render_options.h"
#include "app/render_pair.h"
#include "core/classify.h"
#include "core/ellipsoid.h"
#include "core/error.h"
#include "core/polyhedron.h"
#include "io/options.h"
#include "io/output.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/stock_scenes.h"

namespace ovoid::cli {
namespace {

namespace fs = std::filesystem;

const render::Color kFree = render::state_color(render::ContactState::Free);
const render::Color kTouching = render::state_color(render::ContactState::Touching);
const render::Color kColliding = render::state_color(render::ContactState::Colliding);

// Figure 24: "ten thousand ellipsoids in 3-D space". The shared random field, each ellipsoid
// coloured by whether it collides with another (certified classify on the pairs whose boxes
// overlap, found by sweeping the boxes along x).
render::Image fig24_ellipsoids(const FigureContext& ctx) {
  constexpr int kCount = 10000;
  const std::vector<Ellipsoid> ellipsoids = render::random_ellipsoids(kCount, 24, 120.0, 2.0);
  render::Scene scene = render::ellipsoid_field(kCount, 24, 120.0, 2.0);
  std::vector<int> order(kCount);
  for (int i = 0; i < kCount; ++i) order[i] = i;
  std::vector<Aabb> boxes;
  for (const Ellipsoid& e : ellipsoids) boxes.push_back(e.aabb());
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return boxes[a].min.x() < boxes[b].min.x() || (boxes[a].min.x() == boxes[b].min.x() && a < b);
  });
  std::vector<int> state(kCount, 0);  // 0 free, 1 touching, 2 colliding
  long candidates = 0, colliding_pairs = 0;
  for (int i = 0; i < kCount; ++i) {
    const int a = order[i];
    for (int j = i + 1; j < kCount && boxes[order[j]].min.x() <= boxes[a].max.x(); ++j) {
      const int b = order[j];
      if ((boxes[a].min.array() > boxes[b].max.array()).any() ||
          (boxes[b].min.array() > boxes[a].max.array()).any()) {
        continue;
      }
      ++candidates;
      const Relation r = classify(ellipsoids[a], ellipsoids[b]).relation;
      if (r == Relation::Separated) continue;
      ++colliding_pairs;
      const int s = r == Relation::Overlapping ? 2 : 1;
      state[a] = std::max(state[a], s);
      state[b] = std::max(state[b], s);
    }
  }
  const long colliding = std::count_if(state.begin(), state.end(), [](int s) { return s > 0; });
  for (int i = 0; i < kCount; ++i) {
    scene.ellipsoids[i].color = state[i] == 2 ? kColliding : state[i] == 1 ? kTouching : kFree;
  }
  scene.legend = {kFree, kColliding};
  scene.legend_labels = {"free", "colliding (certified overlap with another)"};
  ctx.notes << "  fig24: " << kCount << " ellipsoids, " << candidates << " box-overlapping pairs, "
            << colliding_pairs << " colliding pairs, " << colliding
            << " ellipsoids in contact (red)\n";
  return ctx.draw(scene, {1.0, 0.8, 1.2});
}

// The ellipsoid of figures 25 and 26.
const Ellipsoid kFigureEllipsoid({0, 0, 0},
                                 Eigen::Quaterniond(Eigen::AngleAxisd(0.35,
                                                                      Eigen::Vector3d::UnitZ())),
                                 {2.0, 1.2, 1.0});

// Figure 25: polyhedra with 6, 50 and 170 vertices approximating the same ellipsoid (thesis
// §5.2.1, core/polyhedron.h), left to right, flat shaded with their edges drawn.
render::Image fig25_polyhedra(const FigureContext& ctx) {
  render::Scene scene;
  const int counts[] = {6, 50, 170};
  for (int k = 0; k < 3; ++k) {
    const Ellipsoid placed(kFigureEllipsoid.center() + Eigen::Vector3d(5.0 * (k - 1), 0, 0),
                           kFigureEllipsoid.orientation(), kFigureEllipsoid.radii());
    // Polyhedra put their poles on the ellipsoid's third axis; turn it towards +y (up in the
    // image).
    const Ellipsoid upright(
        placed.center(),
        kFigureEllipsoid.orientation() *
            Eigen::Quaterniond(Eigen::AngleAxisd(-1.5707963267948966, Eigen::Vector3d::UnitX())),
        Eigen::Vector3d(2.0, 1.0, 1.2));
    const Polyhedron p = ellipsoid_polyhedron(upright, polyhedron_grid(counts[k]));
    render::TriangleMesh mesh{p.vertices, p.triangles, kFree, 1.0f, true};
    for (const Eigen::Vector3i& t : p.triangles) {
      for (int e = 0; e < 3; ++e) {
        const int a = t(e), b = t((e + 1) % 3);
        if (a < b) scene.lines.push_back({p.vertices[a], p.vertices[b], {0.15f, 0.2f, 0.3f}});
      }
    }
    scene.labels.push_back({std::to_string(p.vertices.size()) + " vertices",
                            Eigen::Vector3d(placed.center() - Eigen::Vector3d(1.2, 2.4, 0)),
                            {0, 0},
                            render::kMarkerColor});
    scene.meshes.push_back(std::move(mesh));
    ctx.notes << "  fig25: " << p.vertices.size() << " vertices, " << p.triangles.size()
              << " triangles\n";
  }
  return ctx.draw(scene, {0.15, 0.45, 1.0});
}

// Figure 26: an ellipsoid (translucent) with its enclosing sphere (radius = longest semi-axis,
// wireframe) and its core sphere (radius = shortest semi-axis, solid inside).
render::Image fig26_spheres(const FigureContext& ctx) {
  const Ellipsoid e(
      {0, 0, 0},
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 0.3, 1).normalized())),
      {3.0, 1.6, 1.0});
  const Sphere enclosing = e.enclosing_sphere(), core = e.core_sphere();
  render::Scene scene;
  scene.ellipsoids.push_back(render::shape_of(e, kFree, 0.45f));
  scene.ellipsoids.push_back(
      render::shape_of(Ellipsoid(enclosing.center, Eigen::Quaterniond::Identity(),
                                 Eigen::Vector3d::Constant(enclosing.radius)),
                       {0.35f, 0.4f, 0.5f}, 1.0f, true));
  scene.ellipsoids.push_back(render::shape_of(Ellipsoid(core.center, Eigen::Quaterniond::Identity(),
                                                        Eigen::Vector3d::Constant(core.radius)),
                                              kTouching));
  scene.legend = {kFree, {0.35f, 0.4f, 0.5f}, kTouching};
  std::ostringstream radii, outer, inner;
  radii << "ellipsoid, semi-axes " << e.radii().x() << ", " << e.radii().y() << ", "
        << e.radii().z();
  outer << "enclosing sphere, radius " << enclosing.radius << " (wireframe)";
  inner << "core sphere, radius " << core.radius;
  scene.legend_labels = {radii.str(), outer.str(), inner.str()};
  return ctx.draw(scene, {0.3, 0.5, 1.0});
}

// The contact figure: a separated pair with its separating plane (left) and an overlapping pair,
// translucent (right), each with the Perram–Wertheim contact point and normal (core/contact.h).
render::Image contact_pair(const FigureContext& ctx) {
  const Eigen::Quaterniond qa(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
  const ClassifiedPair separated =
      classified_pair(Ellipsoid({-4.5, 0, 0}, qa, {2.0, 1.0, 0.9}),
                      Ellipsoid({-0.6, 1.2, 0.3}, qb, {1.4, 0.9, 0.7}));
  const ClassifiedPair overlapping =
      classified_pair(Ellipsoid({4.0, 0, 0}, qa, {2.0, 1.0, 0.9}),
                      Ellipsoid({6.6, 1.0, 0.3}, qb, {1.4, 0.9, 0.7}), 0.5f);
  ctx.notes << "  contact: left " << to_string(separated.relation) << " (scale "
            << separated.contact.scale << "), right " << to_string(overlapping.relation)
            << " (scale " << overlapping.contact.scale << ", depth " << overlapping.contact.depth
            << " units)\n";
  render::Scene scene = render::merged(separated.scene, overlapping.scene);
  scene.legend_labels = {to_string(separated.relation), to_string(overlapping.relation)};
  return ctx.draw(scene, {0.55, 0.45, 1.0});
}

// The benchmark charts: the study's plots copied from ctx.bench_dir (checked before any figure is
// drawn, see run_figures).
void copy_plot(const FigureContext& ctx, const char* id, const std::string& name,
               const std::string& path) {
  const fs::path from = fs::path(ctx.bench_dir) / name;
  std::error_code ec;
  fs::copy_file(from, path, fs::copy_options::overwrite_existing, ec);
  if (ec) throw InputError(path + ": cannot copy " + from.string() + ": " + ec.message());
  ctx.notes << "  " << id << ": " << name << " of " << ctx.bench_source << "\n";
}
void chart1_runtime(const FigureContext& ctx, const std::string& path) {
  copy_plot(ctx, "chart1", "runtime_vs_error.png", path);
}
void chart2_epsilon(const FigureContext& ctx, const std::string& path) {
  copy_plot(ctx, "chart2", "error_vs_epsilon.png", path);
}

const Figure kFigures[] = {
    {"fig24", "fig24-ellipsoids.png", "ten thousand ellipsoids in 3-D space, those in contact red",
     fig24_ellipsoids},
    {"fig25", "fig25-polyhedra.png",
     "polyhedra with 6, 50 and 170 vertices approximating one ellipsoid", fig25_polyhedra},
    {"fig26", "fig26-spheres.png", "an ellipsoid with its enclosing and core spheres",
     fig26_spheres},
    {"contact", "contact-pair.png", "separating plane, contact points and normals of two pairs",
     contact_pair},
    {"chart1", "chart1-runtime-vs-error.png",
     "benchmark: run time against error rate, one point per method", nullptr, chart1_runtime},
    {"chart2", "chart2-error-vs-epsilon.png",
     "benchmark: error rate against epsilon on the near-tangent set", nullptr, chart2_epsilon},
};

bool is_chart(const Figure& f) {
  return f.write != nullptr;
}

/// Every figure in figure order: 3, 16–23 (figures_mesh.cpp), 24–26, contact, the charts.
std::vector<const Figure*> all_figures() {
  std::vector<const Figure*> all;
  for (const Figure& f : mesh_figures()) all.push_back(&f);
  for (const Figure& f : kFigures) all.push_back(&f);
  return all;
}

std::string figure_ids() {
  std::string ids;
  for (const Figure* f : all_figures()) ids += (ids.empty() ? "" : ", ") + std::string(f->id);
  return ids;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// The study program `ovoid bench` runs, or "" when it was not built.
std::string study_program() {
  for (const fs::path& p : bench_study_candidates()) {
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

/// A temporary folder removed (with what it holds) when this goes out of scope.
struct TemporaryDir {
  std::string path;
  ~TemporaryDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

/// Runs the quick study into dir; throws InputError naming its log on failure.
void run_quick_study(const std::string& program, const std::string& dir) {
  const std::string log = dir + "/study.log";
  const std::string command = shell_quote(program) + " --quick --out " + shell_quote(dir) + " > " +
                              shell_quote(dir + "/summary.txt") + " 2> " + shell_quote(log);
  if (std::system(command.c_str()) != 0)
    throw InputError(program + ": the quick benchmark study failed; see " + log);
}

}  // namespace

int run_figures(const Args& args) {
  ArgParser parser(
      "figures",
      "--out DIR [--only IDS] [--size WxH] [--camera NAME] [--data DIR] [--bench DIR] "
      "[--json PATH]",
      "Draws the thesis's figures into DIR, one PNG each named after its figure:\n"
      "  " +
          figure_ids() +
          ".\n"
          "Figures 3 and 16-23 use the shared meshes and clips in --data (skull, fish, "
          "cesium_man,\n"
          "CMU 131_01); where one is absent the project's own asset stands in and stderr says so.\n"
          "The charts are the benchmark study's plots: from --bench DIR, else from a quick study\n"
          "(ovoid bench --quick, about 4 s of CPU time); without the study program they are\n"
          "left out of the default list (and naming them is an error).\n"
          "Prints 'FILE caption' per figure on stdout; notes on stderr.");
  parser.option("--out", "DIR", "output folder (created; required)");
  parser.option("--only", "IDS", "comma-separated figure ids (default all)");
  parser.option("--data", "DIR",
                "the shared third-party data (default $OVOID_SHARED_DATA, else ../shared/data "
                "beside the source tree)");
  parser.option("--bench", "DIR",
                "an 'ovoid bench' output folder whose plots become the charts (default: run a "
                "quick study)");
  parser.option("--json", "PATH", "also write the list of figures as JSON ('-' for stdout)");
  declare_draw_options(parser, 800, 600, "each figure's own view");
  if (!parser.parse(args, std::cout)) return 0;
  if (!parser.has("--out")) throw UsageError("missing --out DIR (see 'ovoid figures --help')");
  const DrawOptions draw = read_draw_options(parser, 800, 600);
  if (draw.framing) throw UsageError("option '--camera': follow and fixed are for a clip");

  const std::vector<const Figure*> all = all_figures();
  std::vector<const Figure*> chosen;
  if (parser.has("--only")) {
    std::stringstream list(parser.value("--only"));
    std::string id;
    while (std::getline(list, id, ',')) {
      const Figure* found = nullptr;
      for (const Figure* f : all) found = id == f->id ? f : found;
      if (found == nullptr)
        throw UsageError("option '--only': unknown figure '" + id + "' (" + figure_ids() + ")");
      if (std::find(chosen.begin(), chosen.end(), found) == chosen.end()) chosen.push_back(found);
    }
  } else {
    chosen = all;
  }

  std::string data_dir = parser.value("--data");
  if (data_dir.empty()) {
    const char* env = std::getenv("OVOID_SHARED_DATA");
    data_dir = env && *env ? std::string(env)
                           : (fs::path(OVOID_SOURCE_ASSETS) / ".." / ".." / "shared" / "data")
                                 .lexically_normal()
                                 .string();
  }

  // The charts' source, settled before anything is drawn.
  const bool charts =
      std::any_of(chosen.begin(), chosen.end(), [](const Figure* f) { return is_chart(*f); });
  std::string bench_dir, bench_source;
  TemporaryDir study_dir;
  std::string program;
  if (charts && parser.has("--bench")) {
    bench_dir = parser.value("--bench");
    bench_source = "the study in " + bench_dir;
    for (const char* name : {"runtime_vs_error.png", "error_vs_epsilon.png"}) {
      if (!fs::is_regular_file(fs::path(bench_dir) / name))
        throw InputError("option '--bench': " + (fs::path(bench_dir) / name).string() +
                         " is missing (write it with 'ovoid bench --out " + bench_dir + "')");
    }
  } else if (charts) {
    program = study_program();
    if (program.empty() && parser.has("--only"))
      throw InputError(
          "the charts need the benchmark program ovoid_bench_study (configure with "
          "-DOVOID_BUILD_BENCH=ON) or an 'ovoid bench' output folder given by --bench DIR");
    if (program.empty()) {
      std::cerr << "ovoid figures: chart1, chart2 left out: the benchmark program "
                   "ovoid_bench_study was not built (or give --bench DIR)\n";
      chosen.erase(std::remove_if(chosen.begin(), chosen.end(),
                                  [](const Figure* f) { return is_chart(*f); }),
                   chosen.end());
    }
  }

  const std::string out_dir = parser.value("--out");
  make_output_dir(out_dir);
  if (!program.empty()) {
    std::string pattern = (fs::temp_directory_path() / "ovoid-figures-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw InputError(pattern + ": cannot create a temporary folder: " + std::strerror(errno));
    study_dir.path = pattern;
    std::cerr << "ovoid figures: running the quick benchmark study for the charts (" << program
              << " --quick)\n";
    run_quick_study(program, study_dir.path);
    bench_dir = study_dir.path;
    bench_source = "a quick study ('ovoid bench --quick', run now)";
  }

  render::Renderer renderer(draw.render);
  nlohmann::json details;
  FigureContext ctx{renderer, draw.width, draw.height,  draw.camera, std::cerr,
                    data_dir, bench_dir,  bench_source, &details};
  std::cerr << "ovoid figures: " << chosen.size() << " figures of " << draw.width << "x"
            << draw.height << " pixels (" << renderer.description() << ")\n";
  nlohmann::json figures = nlohmann::json::array();
  std::ostringstream lines;
  for (const Figure* f : chosen) {
    const std::string path = out_dir + "/" + f->file;
    details = nlohmann::json::object();
    if (f->make != nullptr) {
      render::write_png(path, f->make(ctx));
    } else {
      f->write(ctx, path);
    }
    lines << path << ' ' << f->caption << '\n';
    nlohmann::json entry = {{"id", f->id}, {"file", path}, {"caption", f->caption}};
    entry.update(details);
    figures.push_back(entry);
  }
  if (parser.value("--json") != "-") std::cout << lines.str() << std::flush;
  if (parser.has("--json")) {
    const nlohmann::json doc = {{"version", 1},
                                {"command", "figures"},
                                {"width", draw.width},
                                {"height", draw.height},
                                {"renderer", renderer.description()},
                                {"data", data_dir},
                                {"figures", figures}};
    write_text(parser.value("--json"), doc.dump(2) + "\n");
  }
  return 0;
}

}  // namespace ovoid::cli
