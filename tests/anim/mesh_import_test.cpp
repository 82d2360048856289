// anim::import_mesh (assimp): triangulation, node transforms, welding and clear errors on small
// files written here; and, on the shared meshes ([data]), every fit method's exact enclosure of
// every vertex with the volume ratios to the MVEE written to the test log.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "anim/mesh_import.h"
#include "core/error.h"
#include "core/fit.h"
#include "tests/support/exact_enclosure.h"
#include "tests/support/shared_data.h"
#include "tests/support/small_gltf.h"
#include "tests/support/temp_files.h"

// assimp 5.2's STL reader leaks two objects (2,464 bytes) when it throws on the truncated facet of
// "garbage.stl" below: a third-party leak, seen under -fsanitize=address. LeakSanitizer reads this
// hook (it has no effect without the sanitizer) and ignores leaks allocated inside libassimp only.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libassimp.so";
}

namespace {

namespace fs = std::filesystem;

constexpr ovoid::test::TempDir kTmp{"mesh_import"};

// A glTF 2.0 file with one tetrahedron mesh placed twice: under a parent node translated by
// (10, 0, 0) with a child scaled by 2, and by a root node translated by (0, 5, 0).
std::string tetrahedron_gltf() {
  const float positions[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  const uint16_t indices[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string bytes(sizeof positions + sizeof indices, '\0');
  std::memcpy(&bytes[0], positions, sizeof positions);
  std::memcpy(&bytes[sizeof positions], indices, sizeof indices);
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 2]}],
  "nodes": [{"name": "parent", "translation": [10, 0, 0], "children": [1]},
            {"name": "child", "mesh": 0, "scale": [2, 2, 2]},
            {"name": "other", "mesh": 0, "translation": [0, 5, 0]}],
  "meshes": [{"name": "tetra", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
         ovoid::test::base64(bytes) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
                {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
}

// An ASCII STL cube of side 2: 12 facets with their own corners (36), i.e. 8 distinct vertices.
std::string cube_stl() {
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const auto corner = [](int i) {
    return std::to_string(i & 1 ? 1 : -1) + " " + std::to_string(i & 2 ? 1 : -1) + " " +
           std::to_string(i & 4 ? 1 : -1);
  };
  std::string s = "solid cube\n";
  for (const auto& q : quads) {
    for (const auto& tri :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += " facet normal 0 0 0\n  outer loop\n";
      for (int v : tri) s += "   vertex " + corner(v) + "\n";
      s += "  endloop\n endfacet\n";
    }
  }
  return s + "endsolid cube\n";
}

void check_every_method_encloses(const ovoid::anim::ImportedMesh& mesh, bool print) {
  const std::vector<ovoid::FitMethod> all(std::begin(ovoid::kAllFitMethods),
                                          std::end(ovoid::kAllFitMethods));
  const std::vector<ovoid::FitResult> results =
      ovoid::fit_methods(all, mesh.vertices, mesh.triangles);
  if (print) {
    std::cout << mesh.name << ": " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
              << " triangles\n";
  }
  for (const ovoid::FitResult& r : results) {
    CAPTURE(mesh.name, ovoid::to_string(r.method));
    CHECK(ovoid::test::count_outside_exactly(r.ellipsoid, mesh.vertices) == 0);
    REQUIRE(r.mvee_ratio);
    CHECK(*r.mvee_ratio >= 1 - 1e-8);
    if (print) {
      std::cout << "  " << std::left << std::setw(20) << ovoid::to_string(r.method) << " volume "
                << std::setw(12) << r.volume << " mvee_ratio " << std::fixed << std::setprecision(4)
                << *r.mvee_ratio << std::defaultfloat << std::setprecision(6)
                << "  outside before grow " << r.outside_before_grow << "  " << r.milliseconds
                << " ms\n";
    }
  }
}

}  // namespace

TEST_CASE("import_mesh triangulates polygons and welds corners", "[anim][mesh]") {
  SECTION("OBJ quads") {
    const fs::path p = kTmp.write(
        "cube.obj",
        "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
        "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n");
    const ovoid::anim::ImportedMesh m = ovoid::anim::import_mesh(p.string());
    CHECK(m.vertices.size() == 8);
    CHECK(m.triangles.size() == 12);
  }
  SECTION("STL facets with their own corners") {
    const ovoid::anim::ImportedMesh m =
        ovoid::anim::import_mesh(kTmp.write("cube.stl", cube_stl()).string());
    CHECK(m.vertices.size() == 8);
    CHECK(m.triangles.size() == 12);
    CHECK(m.corners_welded == 28);
  }
  SECTION("ASCII PLY") {
    const ovoid::anim::ImportedMesh m = ovoid::anim::import_mesh(
        kTmp.write("tetra.ply",
                   "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float "
                   "y\nproperty float z\n"
                   "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                   "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
            .string());
    CHECK(m.vertices.size() == 4);
    CHECK(m.triangles.size() == 4);
  }
}

TEST_CASE("import_mesh applies node transforms; import_mesh_parts keeps placements apart",
          "[anim][mesh]") {
  const fs::path p = kTmp.write("tetra.gltf", tetrahedron_gltf());
  const ovoid::anim::ImportedMesh merged = ovoid::anim::import_mesh(p.string());
  REQUIRE(merged.vertices.size() == 8);
  CHECK(merged.triangles.size() == 8);
  // The child placement: 10 e_x + 2 v; the other: 5 e_y + v.
  const auto has = [&](const Eigen::Vector3d& x) {
    for (const Eigen::Vector3d& v : merged.vertices) {
      if ((v - x).norm() < 1e-12) return true;
    }
    return false;
  };
  CHECK(has({10, 0, 0}));
  CHECK(has({12, 0, 0}));
  CHECK(has({10, 0, 2}));
  CHECK(has({0, 5, 0}));
  CHECK(has({0, 6, 0}));
  CHECK(has({1, 5, 0}));

  const std::vector<ovoid::anim::ImportedMesh> parts = ovoid::anim::import_mesh_parts(p.string());
  REQUIRE(parts.size() == 2);
  CHECK(parts[0].name == "child/tetra");
  CHECK(parts[1].name == "other/tetra");
  for (const ovoid::anim::ImportedMesh& part : parts) {
    CHECK(part.vertices.size() == 4);
    CHECK(part.triangles.size() == 4);
  }
  check_every_method_encloses(merged, false);
}

TEST_CASE("import_mesh reads a Collada node's transform", "[anim][mesh]") {
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tetra" name="tetra"><mesh>
      <source id="tetra-pos">
        <float_array id="tetra-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
        <technique_common><accessor source="#tetra-pos-array" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common>
      </source>
      <vertices id="tetra-vtx"><input semantic="POSITION" source="#tetra-pos"/></vertices>
      <triangles count="4"><input semantic="VERTEX" source="#tetra-vtx" offset="0"/>
        <p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="placed" name="placed"><translate>10 0 0</translate><scale>3 3 3</scale>
      <instance_geometry url="#tetra"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  const ovoid::anim::ImportedMesh m =
      ovoid::anim::import_mesh(kTmp.write("tetra.dae", dae).string());
  REQUIRE(m.vertices.size() == 4);
  CHECK(m.triangles.size() == 4);
  Eigen::Vector3d lo = m.vertices[0], hi = m.vertices[0];
  for (const Eigen::Vector3d& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  CHECK((lo - Eigen::Vector3d(10, 0, 0)).norm() < 1e-6);
  CHECK((hi - Eigen::Vector3d(13, 3, 3)).norm() < 1e-6);
}

TEST_CASE("import_mesh rejects bad files with a message naming the file", "[anim][mesh]") {
  const auto rejects = [](const fs::path& p, const std::string& what) {
    CAPTURE(p.string(), what);
    CHECK_THROWS_WITH(ovoid::anim::import_mesh(p.string()),
                      Catch::StartsWith(p.string() + ": ") && Catch::Contains(what));
  };
  rejects(kTmp.write("x", "").parent_path() / "missing.obj", "cannot open");
  rejects(kTmp.write("empty.obj", ""), "cannot read");
  rejects(kTmp.write("empty.ply", ""), "cannot read");
  rejects(kTmp.write("garbage.ply", "garbage, not a ply header\n"), "cannot read");
  rejects(kTmp.write("garbage.3ds", std::string(300, '\x7f')), "cannot read");
  rejects(kTmp.write("garbage.stl", "solid x\n facet normal\n vertex 1 2\n"), "cannot read");
  rejects(kTmp.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"), "no triangles");
  rejects(kTmp.write("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 nan\nf 1 2 3\nf 1 2 4\n"),
          "coordinate is not finite (got 0 0 nan)");
  rejects(kTmp.write("nan.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
                     "y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 "
                     "0\nnan 0 0\n0 1 0\n3 0 1 2\n"),
          "coordinate is not finite (got nan 0 0)");
  rejects(kTmp.write("points.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n"),
          "no triangles");
  CHECK_THROWS_AS(ovoid::anim::import_mesh(kTmp.write("empty.obj", "").string()),
                  ovoid::InputError);
}

TEST_CASE("every method encloses every vertex of the shared meshes exactly", "[anim][mesh][data]") {
  // Vertex and triangle counts as listed in ../shared/data/SOURCES.md (after welding for the
  // formats that split corners: the skull's OBJ has 5154 vertices and 10312 triangles).
  const auto file = GENERATE(as<std::string>{}, "skull_lowres.obj", "blub_fish_lowres.obj",
                             "fels_rock.3ds", "spot_cow_lowres.obj", "jeep_psionic.3ds");
  CAPTURE(file);
  const ovoid::anim::ImportedMesh mesh = ovoid::anim::import_mesh(ovoid::test::shared_data(file));
  if (file == "skull_lowres.obj") {
    CHECK(mesh.vertices.size() == 5154);
    CHECK(mesh.triangles.size() == 10312);
  }
  if (file == "fels_rock.3ds") CHECK(mesh.triangles.size() == 768);
  if (file == "jeep_psionic.3ds") {
    CHECK(mesh.triangles.size() == 2032);
    CHECK(ovoid::anim::import_mesh_parts(ovoid::test::shared_data(file)).size() == 7);
  }
  check_every_method_encloses(mesh, true);
}

TEST_CASE("the other shared formats load as triangle meshes", "[anim][mesh][data]") {
  const auto file = GENERATE(as<std::string>{}, "wuson.ply", "bcn_epileptic.x",
                             "motion_capture_rom.ase", "cesium_man.glb", "robot_expressive.glb");
  CAPTURE(file);
  const ovoid::anim::ImportedMesh mesh = ovoid::anim::import_mesh(ovoid::test::shared_data(file));
  std::cout << file << ": " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
            << " triangles\n";
  CHECK(mesh.triangles.size() > 100);
  const ovoid::FitResult mvee = ovoid::fit_mvee(mesh.vertices);
  CHECK(mvee.converged);
  CHECK(ovoid::test::count_outside_exactly(mvee.ellipsoid, mesh.vertices) == 0);
}
