// The skin layer on analytic shapes: skinning, welding and input checks, the certified region
// bound, and the skin's answer (ellipsoid cull → tree → exact triangles) against the analytic
// thresholds and the brute force.
#include "anim/skin.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"

#include "anim/skin_bound.h"
#include "anim/skin_check.h"
#include "anim/skin_tree.h"
#include "testkit/skin_brute_force.h"
#include "testkit/skin_shapes.h"
#include "tests/support/exact_enclosure.h"

using ovoid::anim::Skin;
using ovoid::anim::SkinMeshInput;

namespace {

const double kPi = std::acos(-1.0);

bool contains_warning(const Skin& skin, const std::string& words) {
  for (const std::string& w : skin.warnings)
    if (w.find(words) != std::string::npos) return true;
  return false;
}

/// The hits of the checker at a pose, as region pairs.
std::vector<std::pair<int, int>> checker_hits(ovoid::anim::SkinChecker& checker,
                                              const std::vector<Eigen::Affine3d>& pose) {
  std::vector<std::pair<int, int>> hits;
  for (const ovoid::anim::SkinHit& h : ovoid::anim::check_skin_frame(checker, pose).hits)
    hits.push_back({h.a, h.b});
  return hits;
}

}  // namespace

TEST_CASE("linear blend skinning is the glTF sum of weighted joint times inverse bind",
          "[anim][skin]") {
  const ovoid::test::SkinnedShape tube = ovoid::test::bent_tube(1.0, 0.2, 12, 8);
  const Skin& skin = tube.skin;
  const std::vector<Eigen::Affine3d> pose = ovoid::test::bent_tube_pose(1.0, 0.7);
  std::vector<Eigen::Vector3d> out;
  ovoid::anim::deform(skin, pose, out);
  REQUIRE(static_cast<int>(out.size()) == skin.vertex_count());
  int blended = 0;
  for (int v = 0; v < skin.vertex_count(); ++v) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    double sum = 0;
    for (int k = skin.influence_begin[v]; k < skin.influence_begin[v + 1]; ++k) {
      const ovoid::anim::SkinInfluence& in = skin.influences[k];
      const ovoid::anim::BindSlot& slot = skin.bind_slots[in.slot];
      expected += in.weight * (pose[slot.joint] * (slot.inverse_bind * skin.bind_positions[v]));
      sum += in.weight;
    }
    blended += skin.influence_begin[v + 1] - skin.influence_begin[v] > 1;
    CHECK_THAT(sum, Catch::Matchers::WithinAbs(1.0, 1e-15));
    CHECK((out[v] - expected).norm() <= 1e-14);
  }
  CHECK(blended > 0);
  // The rest pose of a skin bound in its rest pose is the bind pose.
  const std::vector<Eigen::Vector3d> rest =
      ovoid::anim::rest_positions(skin, tube.character.skeleton);
  for (int v = 0; v < skin.vertex_count(); ++v)
    CHECK((rest[v] - skin.bind_positions[v]).norm() <= 1e-15);
}

TEST_CASE("seams are welded: equal positions and influences make one vertex", "[anim][skin]") {
  SkinMeshInput mesh;
  mesh.name = "quad";
  // Two triangles of a unit square, each with its own copies of the shared diagonal's corners.
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  mesh.weights.assign(6, {{0, 1.0}});
  const Skin skin =
      ovoid::anim::build_skin("quad.glb", {{0, Eigen::Affine3d::Identity()}}, {mesh}, 1);
  CHECK(skin.vertex_count() == 4);
  REQUIRE(skin.triangles.size() == 2);
  CHECK(skin.triangles[1][0] == skin.triangles[0][0]);
  CHECK(skin.triangles[1][1] == skin.triangles[0][2]);
  CHECK(skin.warnings.empty());
}

TEST_CASE(
    "bad skins: weights off one are reported and normalised, degenerate triangles and "
    "unweighted vertices dropped, bones without vertices allowed",
    "[anim][skin]") {
  SkinMeshInput mesh;
  mesh.name = "Body";
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}, {5, 5, 5}};
  mesh.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 0, 2}, {0, 1, 4}};
  mesh.weights = {{{0, 0.3}, {1, 0.3}}, {{0, 1.0}}, {{1, 1.0}}, {{0, 1.0}}, {}};
  // Slot 2 (joint 2) has no vertex: fine.
  const Skin skin = ovoid::anim::build_skin("bad.glb",
                                            {{0, Eigen::Affine3d::Identity()},
                                             {1, Eigen::Affine3d::Identity()},
                                             {2, Eigen::Affine3d::Identity()}},
                                            {mesh}, 3);
  CHECK(contains_warning(skin, "bad.glb: mesh 'Body': 1 vertices' weights do not sum to one"));
  CHECK(contains_warning(skin, "bad.glb: mesh 'Body': 2 degenerate triangles"));
  CHECK(contains_warning(skin, "bad.glb: mesh 'Body': 1 vertices have no joint weight"));
  REQUIRE(skin.triangles.size() == 1);  // {0, 1, 2}; {0, 1, 3} is collinear, {0, 0, 2} repeats
  CHECK_THAT(skin.influences[0].weight, Catch::Matchers::WithinAbs(0.5, 0));
  CHECK_THAT(skin.influences[1].weight, Catch::Matchers::WithinAbs(0.5, 0));
  CHECK(skin.region_of_joint[2] == -1);
  // Vertex 0's weights tie (0.5, 0.5): the lower joint dominates; the face spans joints 0 and 1
  // and belongs to both regions, which are therefore mesh-adjacent.
  CHECK(skin.dominant_joint[0] == 0);
  REQUIRE(skin.regions.size() == 2);
  CHECK(skin.regions[0].triangles == std::vector<int>{0});
  CHECK(skin.regions[1].triangles == std::vector<int>{0});
  CHECK(skin.regions[0].adjacent == std::vector<int>{1});
}

TEST_CASE("a grown region ellipsoid holds every deformed vertex exactly", "[anim][skin]") {
  // Premise (skin_bound.h): the growth factor is certified from the double levels' error bound.
  // A deliberately small ellipsoid must grow, and then hold every vertex by the exact test.
  const ovoid::test::SkinnedShape tube = ovoid::test::bent_tube(1.0, 0.2, 16, 8);
  std::vector<Eigen::Vector3d> x;
  ovoid::anim::deform(tube.skin, ovoid::test::bent_tube_pose(1.0, 1.2), x);
  for (const ovoid::anim::SkinRegion& region : tube.skin.regions) {
    const ovoid::Ellipsoid small(x[region.vertices[0]], Eigen::Quaterniond(0.9, 0.1, 0.3, -0.2),
                                 Eigen::Vector3d(0.1, 0.03, 0.02));
    const ovoid::anim::RegionBound bound = ovoid::anim::bound_region(small, region, x);
    CHECK(bound.grow > 1);
    std::vector<Eigen::Vector3d> points;
    for (int v : region.vertices) points.push_back(x[v]);
    CHECK(ovoid::test::count_outside_exactly(bound.ellipsoid, points) == 0);
  }
}

TEST_CASE(
    "two meshed spheres collide exactly when the centre distance is below the sum of the "
    "meshed radii",
    "[anim][skin]") {
  // Premise: a centrally symmetric convex polyhedron P meets its translate P + d u iff
  // d u ∈ P ⊕ (−P) = 2P, i.e. d <= 2 ρ(u) with ρ(u) the distance from the centre to P's boundary
  // along u. For uv_sphere(r, n, m): ρ = r along the pole axis (a vertex) and along azimuth 0 on
  // the equator (a vertex), and ρ = r cos(π / n) along azimuth π / n on the equator (the midpoint
  // of an equator edge). Touching counts (closed triangles), so d = 2ρ collides.
  const double r = 0.5;
  const int n = 16, m = 12;
  ovoid::test::SkinnedShape shape = ovoid::test::two_spheres(r, n, m);
  ovoid::anim::SkinChecker checker =
      ovoid::anim::prepare_skin_checker(shape.character, {}, shape.skin);
  REQUIRE(checker.pairs.size() == 1);
  const std::vector<std::pair<int, int>> both = {{0, 1}};
  const std::vector<std::pair<int, int>> none;
  SECTION("along the pole axis: exact threshold 2r, touching at the poles") {
    const double eps = std::ldexp(1.0, -40);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose({0, 0, 2 * r})) == both);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose({0, 0, 2 * r - eps})) == both);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose({0, 0, 2 * r + eps})) == none);
  }
  SECTION("along an equator vertex: 2r; between two: 2r cos(π/n)") {
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose({2 * r, 0, 0})) == both);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose({2 * r * (1 + 1e-12), 0, 0})) ==
          none);
    const double rho = r * std::cos(kPi / n);
    const Eigen::Vector3d u(std::cos(kPi / n), std::sin(kPi / n), 0);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose(2 * rho * (1 - 1e-9) * u)) == both);
    CHECK(checker_hits(checker, ovoid::test::two_spheres_pose(2 * rho * (1 + 1e-9) * u)) == none);
  }
  SECTION("the checker agrees with the brute force on random directions and distances") {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> uniform(-1, 1);
    int hit = 0, total = 0;
    for (int k = 0; k < 200; ++k, ++total) {
      Eigen::Vector3d u(uniform(rng), uniform(rng), uniform(rng));
      u.normalize();
      const double d = r * (1.9 + 0.15 * uniform(rng));
      const std::vector<Eigen::Affine3d> pose = ovoid::test::two_spheres_pose(d * u);
      const std::vector<std::pair<int, int>> got = checker_hits(checker, pose);
      CHECK(got == ovoid::test::brute_force_hits(checker.skin, checker.positions, checker.pairs));
      hit += !got.empty();
    }
    INFO("seed 12: " << hit << " of " << total << " collide");
    CHECK(hit > total / 5);
    CHECK(hit < 4 * total / 5);
  }
}

TEST_CASE("the depth of two meshed spheres is r - |r - d| up to the meshes' error",
          "[anim][skin]") {
  // Premise: the depth is the largest distance from a vertex of one sphere inside the other to
  // the other's surface. The point of A's sphere nearest B's centre is A's pole towards B, at
  // |r - d| from it, so the depth is r - |r - d|: 2r - d while d >= r (the pole tip's depth),
  // then d (B's centre inside A). The polyhedra lie inside the spheres by at most the sagitta
  // s = r (1 - cos(π / min(n, m))) and the pole fan's faces tilt the distance by cos(π / m) at
  // most, so |depth - (r - |r - d|)| <= 2 s + depth (1 - cos(π / m)).
  const double r = 0.5;
  const int n = 32, m = 24;
  ovoid::test::SkinnedShape shape = ovoid::test::two_spheres(r, n, m);
  ovoid::anim::SkinChecker checker =
      ovoid::anim::prepare_skin_checker(shape.character, {}, shape.skin);
  const double s = r * (1 - std::cos(kPi / std::min(n, m)));
  for (const double d : {0.98, 0.9, 0.7, 0.5, 0.4, 0.2}) {
    CAPTURE(d);
    const double expected = r - std::abs(r - d);
    const ovoid::anim::SkinFrameResult f =
        ovoid::anim::check_skin_frame(checker, ovoid::test::two_spheres_pose({0, 0, d}));
    REQUIRE(f.hits.size() == 1);
    CHECK(std::abs(f.hits[0].depth - expected) <= 2 * s + expected * (1 - std::cos(kPi / m)));
    // The contact point lies in both spheres (up to rounding).
    CHECK(f.hits[0].contact.norm() <= r + 1e-9);
    CHECK((f.hits[0].contact - Eigen::Vector3d(0, 0, d)).norm() <= r + 1e-9);
    // The normal, from A towards B: while d > r the deepest vertex is A's pole in B, and minus
    // B's outward normal at its closest point is +z, up to the meshes' facets (the pole fan
    // tilts it by at most π / m, the sagitta's offset a little more: 0.9 is 26°). At d <= r
    // either centre is inside the other sphere and the deepest vertex's direction is not the
    // pair's.
    CHECK(std::abs(f.hits[0].normal.norm() - 1) < 1e-12);
    if (d > r) CHECK(f.hits[0].normal.z() > 0.9);
  }
}

TEST_CASE("a skinned tube bent until its ends meet collides only there", "[anim][skin]") {
  // Premise: four segments of length L bent by the same angle at each of the three joints; at
  // 90° they are the sides of a square and the last segment's end reaches the first segment's
  // start. With radius ρ < L / 2 no other non-adjacent pair comes within 2ρ.
  const double L = 1.0, rho = 0.15;
  ovoid::test::SkinnedShape tube = ovoid::test::bent_tube(L, rho, 16, 8);
  ovoid::anim::SkinChecker checker =
      ovoid::anim::prepare_skin_checker(tube.character, {}, tube.skin);
  REQUIRE(checker.skin.regions.size() == 4);
  // Pairs T0–T2, T0–T3, T1–T3 are checked (the others are parent-child).
  REQUIRE(checker.pairs.size() == 3);
  const std::vector<std::pair<int, int>> ends = {{0, 3}};
  for (const double degrees : {0.0, 30.0, 60.0}) {
    CAPTURE(degrees);
    CHECK(checker_hits(checker, ovoid::test::bent_tube_pose(L, degrees * kPi / 180)).empty());
  }
  for (const double degrees : {90.0, 95.0}) {
    CAPTURE(degrees);
    const std::vector<Eigen::Affine3d> pose = ovoid::test::bent_tube_pose(L, degrees * kPi / 180);
    CHECK(checker_hits(checker, pose) == ends);
    CHECK(ovoid::test::brute_force_hits(checker.skin, checker.positions, checker.pairs) == ends);
  }
}

TEST_CASE("the brute force's triangle test agrees with CGAL's on random and touching pairs",
          "[anim][skin]") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> grid(-2, 2);  // small integers: many exact touchings
  auto p = [&] { return Eigen::Vector3d(grid(rng), grid(rng), grid(rng)); };
  int hits = 0, tested = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d a0 = p(), a1 = p(), a2 = p(), b0 = p(), b1 = p(), b2 = p();
    if ((a1 - a0).cross(a2 - a0).squaredNorm() == 0 || (b1 - b0).cross(b2 - b0).squaredNorm() == 0)
      continue;
    ++tested;
    // The checker's test through a two-triangle skin would be heavier; compare with the tree
    // path on a one-triangle region each.
    SkinMeshInput mesh;
    mesh.name = "pair";
    mesh.positions = {a0, a1, a2, b0, b1, b2};
    mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
    mesh.weights = {{{0, 1.0}}, {{0, 1.0}}, {{0, 1.0}}, {{1, 1.0}}, {{1, 1.0}}, {{1, 1.0}}};
    const Skin skin = ovoid::anim::build_skin(
        "pair", {{0, Eigen::Affine3d::Identity()}, {1, Eigen::Affine3d::Identity()}}, {mesh}, 2);
    if (skin.regions.size() != 2 || skin.triangles.size() != 2) continue;  // welded corners
    const std::vector<Eigen::Vector3d>& x = skin.bind_positions;
    const ovoid::anim::RegionTree ta = ovoid::anim::build_region_tree(skin, 0, x);
    const ovoid::anim::RegionTree tb = ovoid::anim::build_region_tree(skin, 1, x);
    const bool checker = ovoid::anim::intersect_regions(ta, tb, skin, x, true).intersects;
    const std::array<int, 3>&s = skin.triangles[0], &t = skin.triangles[1];
    const bool brute =
        ovoid::test::triangles_intersect(x[s[0]], x[s[1]], x[s[2]], x[t[0]], x[t[1]], x[t[2]]);
    CAPTURE(k);
    CHECK(checker == brute);
    hits += brute;
  }
  INFO("seed 7: " << hits << " of " << tested << " intersect");
  CHECK(hits > tested / 10);
  CHECK(hits < 9 * tested / 10);
}

TEST_CASE("a skin that names a missing node is a clean error naming the file", "[anim][skin]") {
  // A DirectX .x file whose mesh's SkinWeights name the frame "Ghost", which the file lacks
  // (assimp keeps the name; import_character finds no bone and warns; import_skin refuses).
  std::filesystem::create_directories(OVOID_TEST_TMP);
  const std::string path = std::string(OVOID_TEST_TMP) + "/skin_missing_node.x";
  std::ofstream(path) << R"(xof 0303txt 0032
Frame Root {
  FrameTransformMatrix { 1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0;; }
  Frame Bone {
    FrameTransformMatrix { 1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0;; }
  }
  Mesh Body {
    3; 0.0;0.0;0.0;, 1.0;0.0;0.0;, 0.0;1.0;0.0;;
    1; 3;0,1,2;;
    XSkinMeshHeader { 1; 1; 1; }
    SkinWeights {
      "Ghost"; 3; 0, 1, 2; 1.0, 1.0, 1.0;
      1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0;;
    }
  }
}
)";
  const ovoid::anim::Character character = ovoid::anim::import_character(path);
  CHECK_THROWS_AS(ovoid::anim::import_skin(path, character), ovoid::InputError);
  CHECK_THROWS_WITH(
      ovoid::anim::import_skin(path, character),
      Catch::Matchers::Contains(path) && Catch::Matchers::Contains("names the node 'Ghost'"));
}
