// The renderer draws what the scene says: an empty scene is background only, a colliding pair is
// red and a separated one is not, the frame holds the whole scene, the same scene gives the same
// bytes, and both context providers agree with each other and with the golden images.
#include "render/renderer.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>

#include "core/classify.h"
#include "core/contact.h"
#include "core/error.h"
#include "golden.h"
#include "render/camera.h"
#include "render/stock_scenes.h"
#include "tests/support/shared_data.h"  // kSkipExitCode

namespace {

using ovoid::Ellipsoid;
using ovoid::render::ContextProvider;
using ovoid::render::Image;
using ovoid::render::Renderer;
using ovoid::render::Scene;

constexpr int kWidth = 160, kHeight = 120;

// One renderer per provider for the whole test binary (contexts are costly to create).
Renderer& renderer(ContextProvider provider) {
  static std::map<ContextProvider, std::unique_ptr<Renderer>> renderers;
  std::unique_ptr<Renderer>& r = renderers[provider];
  if (!r) r = std::make_unique<Renderer>(ovoid::render::RenderOptions{2, provider});
  return *r;
}

Scene framed(Scene scene, ovoid::render::CameraPreset preset = ovoid::render::CameraPreset::Front) {
  scene.camera = ovoid::render::frame_scene(scene, preset, double(kWidth) / kHeight);
  return scene;
}

bool reddish(const std::array<std::uint8_t, 3>& p) {
  // Red, not amber: green and blue stay together (shading and white highlights keep them equal).
  return p[0] > p[1] + 60 && p[0] > p[2] + 60 && std::abs(int(p[1]) - int(p[2])) < 30;
}
bool bluish(const std::array<std::uint8_t, 3>& p) {
  return p[2] > p[0] + 30 && p[2] > p[1];
}

double fraction(const Image& image,
                const std::function<bool(const std::array<std::uint8_t, 3>&)>& test) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += test(image.at(x, y)) ? 1 : 0;
  }
  return double(n) / (double(image.width) * image.height);
}

const Ellipsoid kA({0, 0, 0}, Eigen::Quaterniond(1, 0, 0, 0.3), {2.0, 1.0, 1.0});
const Ellipsoid kOverlapping({2.5, 0.4, 0}, Eigen::Quaterniond(1, 0.2, 0.4, 0), {1.5, 1.0, 0.8});
const Ellipsoid kSeparated({4.5, 1.0, 0}, Eigen::Quaterniond(1, 0.2, 0.4, 0), {1.5, 1.0, 0.8});

// The pair drawn with its certified relation and contact, decided here (render decides nothing).
Scene pair_scene(const Ellipsoid& a, const Ellipsoid& b) {
  return ovoid::render::pair_scene(a, b, ovoid::classify(a, b).relation, ovoid::contact(a, b));
}

// The three golden scenes: an overlapping pair with its contact marker, a separated pair with its
// separating plane, and a translucent and a wireframe ellipsoid over a mesh with a line.
Scene golden_scene(const std::string& name) {
  if (name == "pair-overlapping") return framed(pair_scene(kA, kOverlapping));
  if (name == "pair-separated")
    return framed(pair_scene(kA, kSeparated), ovoid::render::CameraPreset::Iso);
  Scene s;
  s.meshes.push_back(ovoid::render::torus_mesh(2.0, 0.6, 32, 16));
  s.ellipsoids.push_back(ovoid::render::shape_of(
      Ellipsoid({0, 0, 1.2}, Eigen::Quaterniond(1, 0, 0, 0), {1.2, 0.9, 0.9}),
      ovoid::render::state_color(ovoid::render::ContactState::Touching), 0.5f));
  s.ellipsoids.push_back(ovoid::render::shape_of(
      Ellipsoid({2.5, 1.2, 0}, Eigen::Quaterniond(1, 0.3, 0, 0), {0.8, 0.5, 0.5}),
      ovoid::render::state_color(ovoid::render::ContactState::Free), 1.0f, true));
  s.lines.push_back({{-3, -1, 0}, {3, -1, 0}, {0.1f, 0.1f, 0.1f}});
  return framed(s, ovoid::render::CameraPreset::Iso);
}

}  // namespace

TEST_CASE("an empty scene is background only", "[render]") {
  const ContextProvider provider = GENERATE(from_range(ovoid::render::available_providers()));
  CAPTURE(ovoid::render::to_string(provider));
  Scene empty;
  empty.background = {0.2f, 0.4f, 0.6f};
  const Image image = renderer(provider).render(empty, kWidth, kHeight);
  REQUIRE(image.width == kWidth);
  REQUIRE(image.height == kHeight);
  CHECK(fraction(image, [](const auto& p) { return p[0] == 51 && p[1] == 102 && p[2] == 153; }) ==
        1.0);
}

TEST_CASE("a colliding pair is drawn red and a separated pair is not", "[render]") {
  const ContextProvider provider = GENERATE(from_range(ovoid::render::available_providers()));
  CAPTURE(ovoid::render::to_string(provider));
  REQUIRE(ovoid::classify(kA, kOverlapping).relation == ovoid::Relation::Overlapping);
  REQUIRE(ovoid::classify(kA, kSeparated).relation == ovoid::Relation::Separated);
  const Image red =
      renderer(provider).render(framed(pair_scene(kA, kOverlapping)), kWidth, kHeight);
  const Image blue = renderer(provider).render(framed(pair_scene(kA, kSeparated)), kWidth, kHeight);
  // The pair covers a good part of the frame; shading keeps the hue, only highlights go pale.
  CHECK(fraction(red, reddish) > 0.15);
  CHECK(fraction(red, bluish) == 0.0);
  CHECK(fraction(blue, bluish) > 0.10);
  CHECK(fraction(blue, reddish) == 0.0);
  // The contact marker (near-black) is drawn over the ellipsoids in both.
  const auto dark = [](const auto& p) { return p[0] < 60 && p[1] < 60 && p[2] < 60; };
  CHECK(fraction(red, dark) > 0.0005);
  CHECK(fraction(blue, dark) > 0.0005);
}

TEST_CASE("every camera preset frames the whole scene", "[render]") {
  const ovoid::render::CameraPreset preset =
      GENERATE(ovoid::render::CameraPreset::Front, ovoid::render::CameraPreset::Side,
               ovoid::render::CameraPreset::Top, ovoid::render::CameraPreset::Iso);
  CAPTURE(ovoid::render::to_string(preset));
  const Scene scene = framed(ovoid::render::ellipsoid_field(40, 7, 10.0, 1.5), preset);
  const Image image = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  // Nothing touches the border (the bounding sphere is inside the view) ...
  bool border_clear = true;
  for (int x = 0; x < kWidth; ++x) {
    for (int y : {0, kHeight - 1})
      border_clear = border_clear && image.at(x, y) == std::array<std::uint8_t, 3>{255, 255, 255};
  }
  for (int y = 0; y < kHeight; ++y) {
    for (int x : {0, kWidth - 1})
      border_clear = border_clear && image.at(x, y) == std::array<std::uint8_t, 3>{255, 255, 255};
  }
  CHECK(border_clear);
  // ... and the scene fills a fair part of the frame.
  CHECK(fraction(image, [](const auto& p) {
          return p != std::array<std::uint8_t, 3>{255, 255, 255};
        }) > 0.1);
}

TEST_CASE("the same scene renders to the same bytes", "[render]") {
  const Scene scene = golden_scene("mesh-translucent");
  const Image first = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  const Image again = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  Renderer fresh(ovoid::render::RenderOptions{2, ovoid::render::default_provider()});
  const Image other = fresh.render(scene, kWidth, kHeight);
  CHECK(first.rgb == again.rgb);
  CHECK(first.rgb == other.rgb);
  CHECK(ovoid::render::encode_png(first) == ovoid::render::encode_png(other));
}

TEST_CASE("a translucent ellipsoid shows the mesh behind it", "[render]") {
  // A grey square mesh behind a half-transparent red ellipsoid: where both are, the colour lies
  // strictly between the mesh's and the opaque ellipsoid's.
  Scene scene;
  ovoid::render::TriangleMesh wall;
  wall.vertices = {{-3, -3, -2}, {3, -3, -2}, {3, 3, -2}, {-3, 3, -2}};
  wall.triangles = {{0, 1, 2}, {0, 2, 3}};
  wall.color = {0.2f, 0.8f, 0.2f};
  scene.meshes.push_back(wall);
  const Ellipsoid ball({0, 0, 0}, Eigen::Quaterniond(1, 0, 0, 0), {1, 1, 1});
  scene.ellipsoids.push_back(ovoid::render::shape_of(ball, {0.9f, 0.1f, 0.1f}, 0.5f));
  scene.camera = ovoid::render::Camera{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30.0};
  const Image blended = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  scene.ellipsoids[0].opacity = 1.0f;
  const Image opaque = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  const auto centre = blended.at(kWidth / 2, kHeight / 2),
             solid = opaque.at(kWidth / 2, kHeight / 2);
  const auto wall_only = opaque.at(30, kHeight / 2);
  CAPTURE(int(centre[0]), int(centre[1]), int(solid[0]), int(solid[1]), int(wall_only[1]));
  CHECK(centre[1] > solid[1] + 20);      // green of the wall shows through
  CHECK(centre[0] > wall_only[0] + 20);  // red of the ellipsoid is added
}

TEST_CASE("bad sizes and non-finite scenes are input errors", "[render]") {
  Renderer& r = renderer(ovoid::render::default_provider());
  CHECK_THROWS_AS(r.render(Scene{}, 0, 10), ovoid::InputError);
  CHECK_THROWS_AS(r.render(Scene{}, 10, 9000), ovoid::InputError);
  Scene bad;
  bad.lines.push_back({{0, 0, 0}, {std::nan(""), 0, 0}, {0, 0, 0}});
  CHECK_THROWS_AS(r.render(bad, 10, 10), ovoid::InputError);
  CHECK_THROWS_AS(Renderer(ovoid::render::RenderOptions{5, ovoid::render::default_provider()}),
                  ovoid::InputError);
}

// Both providers are built and load wherever their Debian packages are installed
// (scripts/setup.sh). With fewer, there is nothing to compare: the test is skipped (exit 77,
// SKIP_RETURN_CODE), not passed.
bool both_providers_available() {
  return ovoid::render::available_providers().size() == 2;
}

TEST_CASE("OSMesa and EGL give the same images within the golden tolerance", "[render]") {
  if (!both_providers_available()) {
    std::cout << "SKIP: " << ovoid::render::available_providers().size()
              << " GL context provider(s) built and loadable here (OSMesa: "
              << ovoid::render::library_of(ContextProvider::OSMesa)
              << ", EGL: " << ovoid::render::library_of(ContextProvider::Egl)
              << "); provider agreement needs both\n";
    std::cout.flush();
    std::exit(ovoid::test::kSkipExitCode);
  }
  const std::string name =
      GENERATE(as<std::string>{}, "pair-overlapping", "pair-separated", "mesh-translucent");
  CAPTURE(name);
  const Scene scene = golden_scene(name);
  const Image osmesa = renderer(ContextProvider::OSMesa).render(scene, kWidth, kHeight);
  const Image egl = renderer(ContextProvider::Egl).render(scene, kWidth, kHeight);
  const ovoid::render::ImageComparison c =
      ovoid::render::compare_images(egl, osmesa, ovoid::render::ImageTolerance{});
  CAPTURE(c.max_channel_difference, c.differing_pixels);
  CHECK(c.same_size);
  CHECK(c.matches);
}

TEST_CASE("golden images, both context providers", "[render][golden]") {
  const std::string name =
      GENERATE(as<std::string>{}, "pair-overlapping", "pair-separated", "mesh-translucent");
  CAPTURE(name);
  const Scene scene = golden_scene(name);
  const Image first =
      renderer(ovoid::render::available_providers().front()).render(scene, kWidth, kHeight);
  ovoid::test::check_golden(first, name);
  // EGL is compared with the same golden; when goldens are being rewritten it is skipped.
  const char* update = std::getenv("OVOID_UPDATE_GOLDEN");
  if ((update == nullptr || std::string(update) != "1") && both_providers_available()) {
    ovoid::test::check_golden(renderer(ContextProvider::Egl).render(scene, kWidth, kHeight), name);
  }
}

TEST_CASE("legend swatches are painted in their colours at the top left", "[render]") {
  Scene scene;
  scene.legend = {{1.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  const Image image = renderer(ovoid::render::default_provider()).render(scene, kWidth, kHeight);
  // Side 120/16 = 7 px, gap 2 px: swatch k spans rows 2 + 9k .. 8 + 9k, columns 2..8.
  CHECK(image.at(5, 5) == std::array<std::uint8_t, 3>{255, 0, 0});
  CHECK(image.at(5, 14) == std::array<std::uint8_t, 3>{0, 0, 255});
  CHECK(image.at(2, 2) == std::array<std::uint8_t, 3>{40, 40, 40});
  CHECK(image.at(5, 22) == std::array<std::uint8_t, 3>{255, 255, 255});
  CHECK(image.at(20, 5) == std::array<std::uint8_t, 3>{255, 255, 255});
}

TEST_CASE("ellipsoids large on screen get finer spheres, meshes are drawn whole", "[render]") {
  // The same unit sphere seen from far and from near: its silhouette radius in pixels grows, and so
  // does its tessellation (render/renderer.cpp, kSphereLevels); the mesh's triangles are all sent.
  Renderer& r = renderer(ovoid::render::default_provider());
  Scene scene;
  scene.ellipsoids.push_back(ovoid::render::shape_of(
      Ellipsoid({0, 0, 0}, Eigen::Quaterniond(1, 0, 0, 0), {1, 1, 1}), {0.5f, 0.5f, 0.5f}));
  long previous = 0;
  for (double distance : {60.0, 20.0, 4.0}) {
    CAPTURE(distance);
    scene.camera = ovoid::render::Camera{{0, 0, distance}, {0, 0, 0}, {0, 1, 0}, 30.0};
    r.render(scene, 640, 480);
    CHECK(r.last_frame().triangles > previous);
    previous = r.last_frame().triangles;
  }
  Scene mesh;
  mesh.meshes.push_back(ovoid::render::torus_mesh(2.0, 0.5, 20, 10));
  r.render(framed(mesh), kWidth, kHeight);
  CHECK(r.last_frame().triangles == 400);
  CHECK(r.last_frame().supersample == 2);
}
