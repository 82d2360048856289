// `ovoid figures` for the figures drawn from meshes, fits and rigs (3, 16–23) and the benchmark
// charts, as a user runs it: each writes its file with something drawn on it, says on stderr what
// it found (and which stand-in it used when a shared mesh is absent), and its --json entry holds
// the ellipsoids drawn, so that the properties the figures claim are checked here independently:
// figure 16's ellipsoid holds every vertex of the character (exactly, in rational arithmetic),
// figure 23's two skull ellipsoids are separated (certified classify, called here).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "anim/mesh_import.h"
#include "core/classify.h"
#include "render/image.h"
#include "tests/support/cli_run.h"
#include "tests/support/exact_enclosure.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"figures-cli"};

const char* const kMeshFigures = "fig03,fig16,fig17,fig18,fig19,fig20,fig22,fig23";
const char* const kMeshFiles[] = {"fig03-arm.png",
                                  "fig16-figure.png",
                                  "fig17-missile-covariance.png",
                                  "fig18-missile-hull.png",
                                  "fig19-skull-covariance.png",
                                  "fig20-skull-hull.png",
                                  "fig22-skull-weighted.png",
                                  "fig23-two-skulls.png"};

/// The fraction of pixels that are not the white background.
double drawn_fraction(const ovoid::render::Image& image) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::array<std::uint8_t, 3> p = image.at(x, y);
      n += p[0] < 240 || p[1] < 240 || p[2] < 240 ? 1 : 0;
    }
  }
  return double(n) / (double(image.width) * image.height);
}

ovoid::Ellipsoid ellipsoid_of(const nlohmann::json& j) {
  const std::vector<double> c = j.at("center"), q = j.at("rotation"), r = j.at("radii");
  return ovoid::Ellipsoid({c[0], c[1], c[2]}, Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                          {r[0], r[1], r[2]});
}

const nlohmann::json& entry(const nlohmann::json& doc, const std::string& id) {
  for (const nlohmann::json& f : doc.at("figures")) {
    if (f.at("id") == id) return f;
  }
  FAIL("no figure " << id << " in the JSON");
  return doc;
}

/// Runs the mesh figures at 160x120 with the given --data folder; checks every file is written
/// and drawn on; returns the run and the JSON.
std::pair<Run, nlohmann::json> mesh_figures(const fs::path& data, const std::string& name) {
  const fs::path out = kCli.fresh(name), json = kCli.path() / (name + ".json");
  const Run r = kCli.run("figures --out " + out.string() + " --only " + kMeshFigures +
                         " --size 160x120 --data " + data.string() + " --json " + json.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* file : kMeshFiles) {
    CAPTURE(file);
    CHECK(r.out.find((out / file).string() + " ") != std::string::npos);
    const ovoid::render::Image image = ovoid::render::read_png((out / file).string());
    CHECK(image.width == 160);
    CHECK(image.height == 120);
    CHECK(drawn_fraction(image) > 0.03);  // not background only
  }
  return {r, nlohmann::json::parse(slurp(json))};
}

/// Figure 23's two ellipsoids, classified here: certified separated.
void check_skulls_separated(const nlohmann::json& doc, const std::string& err) {
  const nlohmann::json& f23 = entry(doc, "fig23");
  REQUIRE(f23.at("ellipsoids").size() == 2);
  const ovoid::ClassifyResult c =
      ovoid::classify(ellipsoid_of(f23["ellipsoids"][0]), ellipsoid_of(f23["ellipsoids"][1]));
  CHECK(c.relation == ovoid::Relation::Separated);
  CHECK(f23.at("relation") == "separated");
  CHECK(f23.at("decided_by") == ovoid::to_string(c.decided_by));
  CHECK(f23.at("contact_scale").get<double>() > 1.0);
  CHECK(err.find(std::string("certified classify: separated, decided by ") +
                 ovoid::to_string(c.decided_by)) != std::string::npos);
}

}  // namespace

TEST_CASE("figures 3 and 16-23 from the shared meshes: drawn, noted, fig 16 holds every vertex",
          "[cli][figures][data]") {
  const std::string cesium = ovoid::test::shared_data("cesium_man.glb");
  for (const char* f :
       {"skull_lowres.obj", "blub_fish_lowres.obj", "cmu_131_01_mj_start_walk_stop.bvh"}) {
    ovoid::test::shared_data(f);
  }
  const auto [r, doc] = mesh_figures(ovoid::test::shared_data_dir(), "shared");
  CHECK(r.err.find("stand-in") == std::string::npos);
  for (const char* id : {"fig16", "fig17", "fig18", "fig19", "fig20", "fig22"}) {
    CAPTURE(id);
    CHECK(r.err.find(std::string("  ") + id + ": ") != std::string::npos);
    // A fit is never smaller than the minimum-volume ellipsoid.
    CHECK(entry(doc, id).at("mvee_ratio").get<double>() >= 1.0);
  }
  CHECK(r.err.find("x the MVEE's") != std::string::npos);
  // Figure 16: every vertex of the character is inside its one ellipsoid, exactly.
  const nlohmann::json& f16 = entry(doc, "fig16");
  REQUIRE(f16.at("ellipsoids").size() == 1);
  const ovoid::anim::ImportedMesh man = ovoid::anim::import_mesh(cesium);
  REQUIRE(man.vertices.size() > 1000);
  CHECK(ovoid::test::count_outside_exactly(ellipsoid_of(f16["ellipsoids"][0]), man.vertices) == 0);
  // Figure 3: the arm's ellipsoids (upper arm, forearm, hand and more).
  CHECK(entry(doc, "fig03").at("ellipsoids").size() >= 3);
  check_skulls_separated(doc, r.err);
}

TEST_CASE("figures 3 and 16-23 without the shared data: the stand-ins are named and drawn",
          "[cli][figures]") {
  const fs::path empty = kCli.fresh("no-data");
  fs::create_directories(empty);
  const auto [r, doc] = mesh_figures(empty, "stand-ins");
  for (const char* id : {"fig03", "fig16", "fig17", "fig18", "fig19", "fig20", "fig22", "fig23"}) {
    CAPTURE(id);
    CHECK(r.err.find(std::string("  ") + id + ": shared mesh " + empty.string()) !=
          std::string::npos);
    CHECK(entry(doc, id).contains("stand_in"));
  }
  CHECK(r.err.find("stand-in: the project's generated head") != std::string::npos);
  CHECK(r.err.find("stand-in: the shipped demo clip assets/clips/demo_arm_swing.bvh") !=
        std::string::npos);
  CHECK(entry(doc, "fig03").at("ellipsoids").size() >= 3);
  check_skulls_separated(doc, r.err);
}

TEST_CASE("the charts are the benchmark study's plots, copied under the figures' names",
          "[cli][figures]") {
  const fs::path bench = kCli.fresh("bench"), out = kCli.fresh("charts");
  fs::create_directories(bench);
  std::ofstream(bench / "runtime_vs_error.png", std::ios::binary) << "plot one";
  std::ofstream(bench / "error_vs_epsilon.png", std::ios::binary) << "plot two";
  const Run r =
      kCli.run("figures --out " + out.string() + " --only chart1,chart2 --bench " + bench.string());
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(out / "chart1-runtime-vs-error.png") == "plot one");
  CHECK(slurp(out / "chart2-error-vs-epsilon.png") == "plot two");
  CHECK(r.err.find("chart1: runtime_vs_error.png of the study in " + bench.string()) !=
        std::string::npos);
  // A folder without the study's plots is an error before anything is written.
  fs::remove(bench / "error_vs_epsilon.png");
  const fs::path none = kCli.fresh("no-charts");
  const Run bad = kCli.run("figures --out " + none.string() + " --only chart1,chart2 --bench " +
                           bench.string());
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err.find("error_vs_epsilon.png is missing") != std::string::npos);
  CHECK_FALSE(fs::exists(none));
}
