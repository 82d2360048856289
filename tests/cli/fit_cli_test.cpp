// `ovoid fit` as a user runs it: the table on stdout, the JSON of ../shared/DESIGN.md, each
// ellipsoid holding every vertex exactly, and errors with exit code 2 and nothing on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "anim/mesh_import.h"
#include "core/ellipsoid.h"
#include "tests/support/cli_run.h"
#include "tests/support/exact_enclosure.h"
#include "tests/support/shared_data.h"

namespace {

namespace fs = std::filesystem;

using ovoid::test::Run;
using ovoid::test::slurp;

constexpr ovoid::test::CliDir kCli{"fit_cli"};

// An irregular octahedron-like closed mesh with an interior vertex (on an inner triangle, since
// assimp drops unreferenced OBJ vertices).
const std::string kMesh =
    "v 3 0 0\nv -2 0 0\nv 0 1.5 0\nv 0 -1 0\nv 0 0 1\nv 0.5 0.2 -0.8\nv 0.1 0.1 0.1\n"
    "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\nf 7 1 3\n";

const char* const kMethodNames[] = {"covariance", "covariance-vertices", "hull",
                                    "weighted",   "hull-surface",        "mvee"};

ovoid::Ellipsoid ellipsoid_from(const nlohmann::json& m) {
  const auto& c = m.at("center");
  const auto& q = m.at("rotation");
  const auto& r = m.at("radii");
  return ovoid::Ellipsoid(Eigen::Vector3d(c[0], c[1], c[2]),
                          Eigen::Quaterniond(q[0], q[1], q[2], q[3]),
                          Eigen::Vector3d(r[0], r[1], r[2]));
}

void check_json(const nlohmann::json& doc, const std::vector<Eigen::Vector3d>& vertices,
                size_t methods) {
  CHECK(doc.at("version") == 1);
  REQUIRE(doc.at("methods").size() == methods);
  for (const nlohmann::json& m : doc.at("methods")) {
    CAPTURE(m.dump());
    const ovoid::Ellipsoid e = ellipsoid_from(m);
    CHECK(m.at("rotation")[0].get<double>() >= 0);
    CHECK(e.radii()(0) >= e.radii()(1));
    CHECK(e.radii()(1) >= e.radii()(2));
    CHECK(m.at("volume").get<double>() > 0);
    CHECK(m.at("mvee_ratio").get<double>() >= 1 - 1e-8);
    // The JSON numbers round-trip the doubles, so the ellipsoid as written holds every vertex.
    CHECK(ovoid::test::count_outside_exactly(e, vertices) == 0);
  }
}

/// The "v" lines of an OBJ text read here in double (strtod): the vertices as the file writes
/// them, independent of ovoid's readers.
std::vector<Eigen::Vector3d> obj_vertices_as_written(const std::string& text) {
  std::vector<Eigen::Vector3d> vertices;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string key, x, y, z;
    if (words >> key >> x >> y >> z && key == "v") {
      vertices.emplace_back(std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                            std::strtod(z.c_str(), nullptr));
    }
  }
  return vertices;
}

/// (x − c)ᵀ R D⁻² Rᵀ (x − c) for an ellipsoid as the JSON writes it, in double, with
/// R = P(q) / |q|² (core/ellipsoid.h's definition; no code shared with core/).
double written_level(const nlohmann::json& m, const Eigen::Vector3d& x) {
  const double w = m["rotation"][0], a = m["rotation"][1], b = m["rotation"][2],
               c = m["rotation"][3];
  const double n = w * w + a * a + b * b + c * c;
  Eigen::Matrix3d p;
  p << w * w + a * a - b * b - c * c, 2 * (a * b - w * c), 2 * (a * c + w * b), 2 * (a * b + w * c),
      w * w - a * a + b * b - c * c, 2 * (b * c - w * a), 2 * (a * c - w * b), 2 * (b * c + w * a),
      w * w - a * a - b * b + c * c;
  const Eigen::Vector3d d = x - Eigen::Vector3d(m["center"][0], m["center"][1], m["center"][2]);
  const Eigen::Vector3d y = p.transpose() * d / n;
  double level = 0;
  for (int i = 0; i < 3; ++i) {
    const double r = m["radii"][i];
    level += (y(i) / r) * (y(i) / r);
  }
  return level;
}

/// Every method of `ovoid fit --json - MESH` holds every vertex as the OBJ text writes it, in
/// double and exactly, with the ellipsoid read back from the JSON.
void check_holds_as_written(const fs::path& mesh) {
  const std::vector<Eigen::Vector3d> vertices = obj_vertices_as_written(slurp(mesh));
  REQUIRE(vertices.size() >= 4);
  const Run r = kCli.run("fit --json - " + mesh.string());
  REQUIRE(r.exit_code == 0);
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  REQUIRE(doc.at("methods").size() == 6);
  for (const nlohmann::json& m : doc.at("methods")) {
    CAPTURE(mesh.filename().string(), m.at("method").get<std::string>());
    double worst = 0;
    for (const Eigen::Vector3d& v : vertices) worst = std::max(worst, written_level(m, v));
    CAPTURE(worst - 1);
    CHECK(worst <= 1);
    CHECK(ovoid::test::count_outside_exactly(ellipsoid_from(m), vertices) == 0);
  }
}

}  // namespace

// Regression (issue 11, defect 2): assimp reads OBJ coordinates in single precision with an
// approximate parser, and the fits held those float vertices with a relative margin of 1e-9, far
// below float's 6e-8: the vertices as the file writes them came out at levels up to 1 + 2.9e-8
// (spot_cow, weighted). The mesh here has 17-digit coordinates that no float represents.
TEST_CASE("every ellipsoid as the JSON writes it holds every vertex as the OBJ writes it",
          "[cli][fit]") {
  const unsigned seed = 20261218;
  CAPTURE(seed);
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::string text;
  char line[128];
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d p(normal(random), normal(random), normal(random));
    p = p.normalized().cwiseProduct(Eigen::Vector3d(3.1, 1.7, 0.9)) +
        Eigen::Vector3d(12.3, -4.5, 0.7);
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x(), p.y(), p.z());
    text += line;
  }
  for (int i = 1; i + 2 <= n; ++i) {
    text +=
        "f " + std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "\n";
  }
  check_holds_as_written(kCli.write("seventeen_digits.obj", text));
}

TEST_CASE("every ellipsoid as written holds the shared meshes' vertices as written",
          "[cli][fit][data]") {
  const std::string file = GENERATE(as<std::string>{}, "skull_lowres.obj", "spot_cow_lowres.obj");
  check_holds_as_written(ovoid::test::shared_data(file));
}

TEST_CASE("fit prints one row per method with volumes as ratios to the MVEE", "[cli][fit]") {
  const fs::path mesh = kCli.write("mesh.obj", kMesh);
  const Run r = kCli.run("fit " + mesh.string());
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("mesh units") != std::string::npos);
  for (const char* name : kMethodNames) {
    CAPTURE(name);
    CHECK(r.out.find(std::string("\n") + name + " ") != std::string::npos);
  }
  CHECK(r.err.find("7 vertices") != std::string::npos);
}

TEST_CASE("fit --json writes the documented keys and every ellipsoid holds every vertex",
          "[cli][fit]") {
  const fs::path mesh = kCli.write("mesh.obj", kMesh);
  const std::vector<Eigen::Vector3d> vertices = ovoid::anim::import_mesh(mesh.string()).vertices;
  SECTION("all methods, JSON to stdout (no table then)") {
    const Run r = kCli.run("fit --json - " + mesh.string());
    REQUIRE(r.exit_code == 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    check_json(doc, vertices, 6);
    for (size_t i = 0; i < 6; ++i) CHECK(doc["methods"][i]["method"] == kMethodNames[i]);
  }
  SECTION("one method, JSON to a file, table on stdout") {
    const fs::path json = kCli.path() / "fit.json";
    fs::remove(json);
    const Run r = kCli.run("fit --method weighted --json " + json.string() + " " + mesh.string());
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("weighted") != std::string::npos);
    const nlohmann::json doc = nlohmann::json::parse(slurp(json));
    check_json(doc, vertices, 1);
    CHECK(doc["methods"][0]["method"] == "weighted");
  }
}

TEST_CASE("fit rejects bad input with exit code 2 and nothing on stdout", "[cli][fit]") {
  const auto fails = [](const std::string& arguments, const std::string& message) {
    CAPTURE(arguments);
    const Run r = kCli.run(arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(message) != std::string::npos);
  };
  const fs::path mesh = kCli.write("mesh.obj", kMesh);
  fails("fit " + (kCli.path() / "missing.obj").string(), "missing.obj: cannot open");
  fails("fit " + kCli.write("empty.obj", "").string(), "empty.obj: cannot read");
  fails("fit " + kCli.write("garbage.ply", "not a ply file at all\n").string(),
        "garbage.ply: cannot read");
  fails("fit " + kCli.write("garbage.3ds", std::string(500, 'x')).string(),
        "garbage.3ds: cannot read");
  fails("fit " + kCli.write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n")
                     .string(),
        "coordinate is not finite (got nan 1 0)");
  fails(
      "fit " +
          kCli.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n").string(),
      "coplanar or collinear");
  fails("fit --method fastest " + mesh.string(), "unknown method 'fastest'");
  fails("fit", "MESH");
  fails("fit --bogus " + mesh.string(), "--bogus");
}

TEST_CASE("fit --help documents the methods", "[cli][fit]") {
  const Run r = kCli.run("fit --help");
  CHECK(r.exit_code == 0);
  for (const char* name : kMethodNames) CHECK(r.out.find(name) != std::string::npos);
}

TEST_CASE("fit of a shared multi-object mesh encloses every vertex, node transforms applied",
          "[cli][fit][data]") {
  const std::string jeep = ovoid::test::shared_data("jeep_psionic.3ds");
  const Run r = kCli.run("fit --json - " + jeep);
  REQUIRE(r.exit_code == 0);
  check_json(nlohmann::json::parse(r.out), ovoid::anim::import_mesh(jeep).vertices, 6);
  const Run parts = kCli.run("fit --parts --method mvee --json - " + jeep);
  REQUIRE(parts.exit_code == 0);
  CHECK(nlohmann::json::parse(parts.out).at("parts").size() == 7);
}
