// `ovoid fit` as a user runs it: the table on stdout, the JSON of ../shared/DESIGN.md, each
// ellipsoid holding every vertex exactly, and errors with exit code 2 and nothing on stdout.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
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

fs::path temp_dir() {
  return ovoid::test::process_temp_dir("fit_cli");
}
fs::path write_file(const std::string& name, const std::string& text) {
  return ovoid::test::write_text_file(temp_dir(), name, text);
}
Run run_ovoid(const std::string& arguments) {
  return ovoid::test::run_ovoid(temp_dir(), arguments);
}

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

}  // namespace

TEST_CASE("fit prints one row per method with volumes as ratios to the MVEE", "[cli][fit]") {
  const fs::path mesh = write_file("mesh.obj", kMesh);
  const Run r = run_ovoid("fit " + mesh.string());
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
  const fs::path mesh = write_file("mesh.obj", kMesh);
  const std::vector<Eigen::Vector3d> vertices = ovoid::anim::import_mesh(mesh.string()).vertices;
  SECTION("all methods, JSON to stdout (no table then)") {
    const Run r = run_ovoid("fit --json - " + mesh.string());
    REQUIRE(r.exit_code == 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    check_json(doc, vertices, 6);
    for (size_t i = 0; i < 6; ++i) CHECK(doc["methods"][i]["method"] == kMethodNames[i]);
  }
  SECTION("one method, JSON to a file, table on stdout") {
    const fs::path json = temp_dir() / "fit.json";
    fs::remove(json);
    const Run r = run_ovoid("fit --method weighted --json " + json.string() + " " + mesh.string());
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
    const Run r = run_ovoid(arguments);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(message) != std::string::npos);
  };
  const fs::path mesh = write_file("mesh.obj", kMesh);
  fails("fit " + (temp_dir() / "missing.obj").string(), "missing.obj: cannot open");
  fails("fit " + write_file("empty.obj", "").string(), "empty.obj: cannot read");
  fails("fit " + write_file("garbage.ply", "not a ply file at all\n").string(),
        "garbage.ply: cannot read");
  fails("fit " + write_file("garbage.3ds", std::string(500, 'x')).string(),
        "garbage.3ds: cannot read");
  fails("fit " + write_file("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n")
                     .string(),
        "coordinate is not finite (got nan 1 0)");
  fails(
      "fit " +
          write_file("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n").string(),
      "coplanar or collinear");
  fails("fit --method fastest " + mesh.string(), "unknown method 'fastest'");
  fails("fit", "MESH");
  fails("fit --bogus " + mesh.string(), "--bogus");
}

TEST_CASE("fit --help documents the methods", "[cli][fit]") {
  const Run r = run_ovoid("fit --help");
  CHECK(r.exit_code == 0);
  for (const char* name : kMethodNames) CHECK(r.out.find(name) != std::string::npos);
}

TEST_CASE("fit of a shared multi-object mesh encloses every vertex, node transforms applied",
          "[cli][fit][data]") {
  const std::string jeep = ovoid::test::shared_data("jeep_psionic.3ds");
  const Run r = run_ovoid("fit --json - " + jeep);
  REQUIRE(r.exit_code == 0);
  check_json(nlohmann::json::parse(r.out), ovoid::anim::import_mesh(jeep).vertices, 6);
  const Run parts = run_ovoid("fit --parts --method mvee --json - " + jeep);
  REQUIRE(parts.exit_code == 0);
  CHECK(nlohmann::json::parse(parts.out).at("parts").size() == 7);
}
