// ovoid::render::Renderer — draws a Scene off screen into an 8-bit RGB image.
//
// Pipeline (OpenGL 3.3 core, one GlContext per Renderer, render/context.h):
// - a framebuffer object of (width · s) × (height · s) pixels, s the supersampling factor, colour
//   RGBA8 and depth 24 bits;
// - opaque geometry first with depth testing: meshes, solid ellipsoids (one tessellated unit
//   sphere instanced per ellipsoid, transform c + R D x, normals by R D^-1), wireframe ellipsoids
//   and lines; then translucent ellipsoids, meshes and planes sorted far to near (by the view
//   depth of their centres) with depth writes off, back faces before front faces; then contact
//   markers (ball + arrow), over a cleared depth buffer when the scene asks for it;
// - Phong shading with one headlight above and left of the eye, both faces lit;
// - the s × s blocks averaged on the CPU with round-to-nearest, which is the anti-aliasing.
// Determinism: everything is sorted by stable keys and the averaging is integer arithmetic, so the
// same scene gives the same bytes on the same machine and driver (llvmpipe here).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "render/context.h"
#include "render/image.h"
#include "render/scene.h"

namespace ovoid::render {

struct RenderOptions {
  int supersample = 2;  ///< s in 1..4: s × s samples per pixel
  /// Which context provider; absent = default_provider() ($OVOID_GL_CONTEXT or OSMesa).
  std::optional<ContextProvider> provider;
};

/// What the last render() submitted (diagnostics for benchmarks and tests).
struct FrameStats {
  long triangles = 0;  ///< triangles submitted (all instances and passes; culled ones included)
  long lines = 0;      ///< line segments
  int draw_calls = 0;
  int supersample = 1;  ///< s: the framebuffer was (width s) × (height s)
};

/// Paints the scene's labels (Scene::labels) over an image of it, width × height, through the
/// camera render() uses: render() of a scene equals render() of it without labels followed by
/// this, so a caller can keep the image without words too (the contact sheet's thumbnails).
void paint_scene_labels(Image& image, const Scene& scene);

class Renderer {
 public:
  /// Creates the context and the GL objects; throws RenderError, or InputError for options out of
  /// range.
  explicit Renderer(const RenderOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the scene at width × height pixels (each 1..8192). Throws InputError for a bad size
  /// or a scene value that cannot be drawn (non-finite coordinates), RenderError on a GL error.
  Image render(const Scene& scene, int width, int height);

  /// The GL implementation and the provider, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5
  /// (Core Profile) Mesa 22.3.6, osmesa".
  const std::string& description() const;
  ContextProvider provider() const;
  /// Counts of the last render() call.
  const FrameStats& last_frame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ovoid::render
