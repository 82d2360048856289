#include "render/renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

#include "core/constant.h"
#include "core/error.h"
#include "render/camera.h"
#include "render/gl_functions.h"
#include "render/shaders.h"
#include "render/tessellation.h"
#include "render/view.h"

namespace ovoid::render {
namespace {

constexpr int kMaxImageSide = 8192;
// Levels of detail of the instanced unit sphere: (slices, stacks) and the largest on-screen radius
// (framebuffer pixels, i.e. after supersampling) each is used up to. An n-gon silhouette of radius
// r pixels strays from the true outline by r (1 - cos(π/n)); the limits keep that under one pixel:
// 16 slices to 50 px, 24 to 115 px, 40 beyond (1 px at 325 px, 2 px at 650 px).
struct SphereLevel {
  int slices, stacks;
  double max_pixel_radius;
};
constexpr SphereLevel kSphereLevels[] = {{16, 8, 50.0}, {24, 12, 115.0}, {40, 20, 1e300}};
constexpr int kSphereLevelCount = 3;

// Per-instance data, as the vertex shader reads it: model (column-major 4×4), normal matrix
// (column-major 3×3), colour with opacity.
struct Instance {
  std::array<float, 16> model;
  std::array<float, 9> normal;
  std::array<float, 4> color;
};
static_assert(sizeof(Instance) == 29 * sizeof(float), "instance data must be tightly packed");

struct ShadedVertex {
  std::array<float, 3> position, normal;
};
struct LineVertex {
  std::array<float, 3> position, color;
};

Instance make_instance(const Eigen::Matrix3d& linear, const Eigen::Vector3d& translation,
                       const Eigen::Matrix3d& normal_matrix, Color color, float opacity) {
  Instance in{};
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      in.model[4 * c + r] = static_cast<float>(linear(r, c));
      in.normal[3 * c + r] = static_cast<float>(normal_matrix(r, c));
    }
  }
  for (int r = 0; r < 3; ++r) in.model[12 + r] = static_cast<float>(translation(r));
  in.model[15] = 1.0f;
  in.color = {color.r, color.g, color.b, opacity};
  return in;
}

Instance ellipsoid_instance(const EllipsoidShape& e) {
  const Eigen::Matrix3d linear = e.rotation * e.radii.asDiagonal();
  const Eigen::Matrix3d normal = e.rotation * e.radii.cwiseInverse().asDiagonal();
  return make_instance(linear, e.center, normal, e.color, e.opacity);
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<GlContext> context;
  GlFunctions gl;
  std::string description;
  int supersample = 2;
  float max_line_width = 1.0f;

  GLuint shaded_program = 0, line_program = 0, resolve_program = 0;
  GLint shaded_view_projection = -1, shaded_eye = -1, shaded_light = -1, line_view_projection = -1;
  GLint resolve_source = -1;

  // A static shape: its vertex and index buffers and a VAO that also reads the instance buffer.
  struct Shape {
    GLuint vao = 0, vertices = 0, indices = 0;
    GLsizei index_count = 0;
  };
  std::array<Shape, kSphereLevelCount> spheres;  // by level of detail, coarse to fine
  Shape arrow, square, mesh;                     // mesh: buffers refilled per draw
  GLuint instance_buffer = 0;
  GLuint line_vao = 0, line_buffer = 0;
  std::vector<Eigen::Vector3f> sphere_wire;

  // Drawing target: colour texture and depth renderbuffer at (width s) × (height s); resolve
  // target: a colour renderbuffer at width × height (used when s > 1).
  GLuint framebuffer = 0, color_texture = 0, depth_buffer = 0;
  GLuint resolve_framebuffer = 0, resolve_buffer = 0, resolve_vao = 0;
  int fb_width = 0, fb_height = 0;
  FrameStats stats;

  explicit Impl(const RenderOptions& options) {
    if (options.supersample < 1 || options.supersample > 4) {
      throw InputError("render options: field 'supersample' must be 1..4 (got " +
                       std::to_string(options.supersample) + ")");
    }
    supersample = options.supersample;
    context = create_context(options.provider.value_or(default_provider()));
    gl = load_gl_functions(*context);
    description = std::string(reinterpret_cast<const char*>(gl.GetString(GL_RENDERER))) +
                  ", OpenGL " + reinterpret_cast<const char*>(gl.GetString(GL_VERSION)) + ", " +
                  to_string(context->provider());
    GLfloat widths[2] = {1.0f, 1.0f};
    gl.GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, widths);
    max_line_width = widths[1];

    shaded_program = link_program(kShadedVertex, kShadedFragment);
    shaded_view_projection = gl.GetUniformLocation(shaded_program, "view_projection");
    shaded_eye = gl.GetUniformLocation(shaded_program, "eye");
    shaded_light = gl.GetUniformLocation(shaded_program, "light_direction");
    line_program = link_program(kLineVertex, kLineFragment);
    line_view_projection = gl.GetUniformLocation(line_program, "view_projection");
    const std::string resolve_source_text =
        "#version 330 core\n#define FACTOR " + std::to_string(supersample) + kResolveFragment;
    resolve_program = link_program(kResolveVertex, resolve_source_text.c_str());
    resolve_source = gl.GetUniformLocation(resolve_program, "source");

    gl.GenBuffers(1, &instance_buffer);
    for (int k = 0; k < kSphereLevelCount; ++k) {
      spheres[k] = make_shape(unit_sphere(kSphereLevels[k].slices, kSphereLevels[k].stacks));
    }
    arrow = make_shape(unit_arrow(16));
    square = make_shape(unit_square());
    mesh = make_shape(ShapeMesh{});
    sphere_wire = unit_sphere_wire(7, 12, 48);

    gl.GenVertexArrays(1, &line_vao);
    gl.GenBuffers(1, &line_buffer);
    gl.BindVertexArray(line_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, line_buffer);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                           reinterpret_cast<void*>(offsetof(LineVertex, color)));
    gl.BindVertexArray(0);
    gl.GenFramebuffers(1, &framebuffer);
    gl.GenTextures(1, &color_texture);
    gl.GenRenderbuffers(1, &depth_buffer);
    gl.GenFramebuffers(1, &resolve_framebuffer);
    gl.GenRenderbuffers(1, &resolve_buffer);
    gl.GenVertexArrays(1, &resolve_vao);
    check_error("setting up the renderer");
  }

  // Destroying the context frees every object made in it (no context shares objects with it), so
  // nothing is deleted one by one and nothing has to be made current here, which also keeps
  // destruction safe at process exit after a GL library's own exit handlers have run.
  ~Impl() = default;

  void check_error(const char* what) {
    const GLenum error = gl.GetError();
    if (error != GL_NO_ERROR) {
      throw RenderError(std::string("OpenGL error ") + std::to_string(error) + " while " + what);
    }
  }

  GLuint compile(GLenum type, const char* source) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
      throw RenderError(std::string("shader compilation failed: ") + log);
    }
    return shader;
  }

  GLuint link_program(const char* vertex_source, const char* fragment_source) {
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source);
    const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source);
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, vertex);
    gl.AttachShader(program, fragment);
    gl.LinkProgram(program);
    gl.DeleteShader(vertex);
    gl.DeleteShader(fragment);
    GLint ok = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[2048] = {};
      gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
      throw RenderError(std::string("shader linking failed: ") + log);
    }
    return program;
  }

  // Vertex attributes 0–1 from the shape's buffer, 2–9 per instance from instance_buffer.
  Shape make_shape(const ShapeMesh& m) {
    Shape s;
    gl.GenVertexArrays(1, &s.vao);
    gl.GenBuffers(1, &s.vertices);
    gl.GenBuffers(1, &s.indices);
    gl.BindVertexArray(s.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, s.vertices);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(ShadedVertex),
                           reinterpret_cast<void*>(offsetof(ShadedVertex, normal)));
    gl.BindBuffer(GL_ARRAY_BUFFER, instance_buffer);
    const auto attribute = [this](GLuint location, GLint size, std::size_t offset) {
      gl.EnableVertexAttribArray(location);
      gl.VertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Instance),
                             reinterpret_cast<void*>(offset));
      gl.VertexAttribDivisor(location, 1);
    };
    for (GLuint c = 0; c < 4; ++c) attribute(2 + c, 4, offsetof(Instance, model) + 16 * c);
    for (GLuint c = 0; c < 3; ++c) attribute(6 + c, 3, offsetof(Instance, normal) + 12 * c);
    attribute(9, 4, offsetof(Instance, color));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.indices);
    gl.BindVertexArray(0);
    upload_shape(s, m);
    return s;
  }

  void upload_shape(Shape& s, const ShapeMesh& m) {
    std::vector<ShadedVertex> vertices(m.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      vertices[i].position = {m.positions[i].x(), m.positions[i].y(), m.positions[i].z()};
      vertices[i].normal = {m.normals[i].x(), m.normals[i].y(), m.normals[i].z()};
    }
    gl.BindVertexArray(s.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, s.vertices);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ShadedVertex)),
                  vertices.data(), GL_STATIC_DRAW);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                  static_cast<GLsizeiptr>(m.indices.size() * sizeof(unsigned)), m.indices.data(),
                  GL_STATIC_DRAW);
    gl.BindVertexArray(0);
    s.index_count = static_cast<GLsizei>(m.indices.size());
  }

  void draw(const Shape& s, const std::vector<Instance>& instances) {
    if (instances.empty() || s.index_count == 0) return;
    gl.BindBuffer(GL_ARRAY_BUFFER, instance_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)),
                  instances.data(), GL_STREAM_DRAW);
    gl.BindVertexArray(s.vao);
    gl.DrawElementsInstanced(GL_TRIANGLES, s.index_count, GL_UNSIGNED_INT, nullptr,
                             static_cast<GLsizei>(instances.size()));
    stats.triangles += static_cast<long>(s.index_count / 3) * static_cast<long>(instances.size());
    ++stats.draw_calls;
    gl.BindVertexArray(0);
  }

  // Draws a closed or open surface translucently: back faces first, then front faces, so a
  // convex shape blends correctly with itself.
  void draw_translucent(const Shape& s, const std::vector<Instance>& instances) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_FRONT);
    draw(s, instances);
    gl.CullFace(GL_BACK);
    draw(s, instances);
    gl.Disable(GL_CULL_FACE);
  }

  void upload_mesh(const TriangleMesh& m) {
    ShapeMesh shape;
    if (m.flat) {
      for (const Eigen::Vector3i& t : m.triangles) {
        const Eigen::Vector3d& a = m.vertices[t(0)];
        const Eigen::Vector3d n = unit_or_z((m.vertices[t(1)] - a).cross(m.vertices[t(2)] - a));
        for (int k = 0; k < 3; ++k) {
          shape.positions.push_back(m.vertices[t(k)].cast<float>());
          shape.normals.push_back(n.cast<float>());
          shape.indices.push_back(static_cast<unsigned>(shape.indices.size()));
        }
      }
    } else {
      // Smooth normals: the area-weighted sum of the incident faces' normals.
      std::vector<Eigen::Vector3d> normals(m.vertices.size(), Eigen::Vector3d::Zero());
      for (const Eigen::Vector3i& t : m.triangles) {
        const Eigen::Vector3d& a = m.vertices[t(0)];
        const Eigen::Vector3d n = (m.vertices[t(1)] - a).cross(m.vertices[t(2)] - a);
        for (int k = 0; k < 3; ++k) normals[t(k)] += n;
      }
      for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        shape.positions.push_back(m.vertices[i].cast<float>());
        shape.normals.push_back(unit_or_z(normals[i]).cast<float>());
      }
      for (const Eigen::Vector3i& t : m.triangles) {
        for (int k = 0; k < 3; ++k) shape.indices.push_back(static_cast<unsigned>(t(k)));
      }
    }
    upload_shape(mesh, shape);
  }

  void resize(int width, int height) {
    if (width == fb_width && height == fb_height) return;
    const int s = supersample;
    gl.BindTexture(GL_TEXTURE_2D, color_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width * s, height * s, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_buffer);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width * s, height * s);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_texture, 0);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer);
    const bool complete = gl.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_buffer);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                               resolve_buffer);
    if (!complete || gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw RenderError("the framebuffer objects are incomplete at " + std::to_string(width) + "x" +
                        std::to_string(height) + " x " + std::to_string(s));
    }
    fb_width = width;
    fb_height = height;
  }

  Image render(const Scene& scene, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
      throw InputError("render size: " + std::to_string(width) + "x" + std::to_string(height) +
                       " is outside 1x1..8192x8192 pixels");
    }
    validate_scene(scene);
    context->make_current();
    stats = FrameStats{0, 0, 0, supersample};
    const int s = supersample;
    resize(width, height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl.Viewport(0, 0, width * s, height * s);
    gl.ClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);

    const double aspect = static_cast<double>(width) / height;
    const Camera camera =
        scene.camera ? *scene.camera : frame_scene(scene, CameraPreset::Iso, aspect);
    const ViewSetup view = setup_view(camera, scene_bounds(scene), aspect);
    const std::array<float, 16> view_projection = to_gl(view.view_projection);
    gl.UseProgram(shaded_program);
    gl.UniformMatrix4fv(shaded_view_projection, 1, GL_FALSE, view_projection.data());
    gl.Uniform3f(shaded_eye, float(view.eye.x()), float(view.eye.y()), float(view.eye.z()));
    gl.Uniform3f(shaded_light, float(view.light_direction.x()), float(view.light_direction.y()),
                 float(view.light_direction.z()));
    // Pixels per world unit at unit depth, in the framebuffer.
    const double pixel_scale = 0.5 * height * s / std::tan(camera.fov_y_degrees * kPi / 360);
    const auto level_of = [&](const EllipsoidShape& e) {
      const double radius = e.radii.maxCoeff();
      const double depth = -(view.view.block<1, 3>(2, 0).dot(e.center) + view.view(2, 3)) - radius;
      const double pixels = depth > 0 ? pixel_scale * radius / depth : 1e300;
      int k = 0;
      while (pixels > kSphereLevels[k].max_pixel_radius) ++k;
      return k;
    };
    const Instance identity = make_instance(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                            Eigen::Matrix3d::Identity(), kMeshColor, 1.0f);

    // Opaque meshes and solid ellipsoids.
    for (const TriangleMesh& m : scene.meshes) {
      if (m.opacity < 1.0f || m.triangles.empty()) continue;
      upload_mesh(m);
      Instance in = identity;
      in.color = {m.color.r, m.color.g, m.color.b, 1.0f};
      draw(mesh, {in});
    }
    std::array<std::vector<Instance>, kSphereLevelCount> opaque;
    for (const EllipsoidShape& e : scene.ellipsoids) {
      if (!e.wireframe && e.opacity >= 1.0f) opaque[level_of(e)].push_back(ellipsoid_instance(e));
    }
    // Closed convex shapes: their back faces are hidden, so they are culled (half the triangles).
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    for (int k = 0; k < kSphereLevelCount; ++k) draw(spheres[k], opaque[k]);
    if (!scene.markers_on_top) draw_markers(scene);
    gl.Disable(GL_CULL_FACE);

    // Wireframes and lines.
    std::vector<LineVertex> lines;
    for (const EllipsoidShape& e : scene.ellipsoids) {
      if (!e.wireframe) continue;
      const Eigen::Matrix3d linear = e.rotation * e.radii.asDiagonal();
      for (const Eigen::Vector3f& p : sphere_wire) {
        const Eigen::Vector3d w = e.center + linear * p.cast<double>();
        lines.push_back(
            {{float(w.x()), float(w.y()), float(w.z())}, {e.color.r, e.color.g, e.color.b}});
      }
    }
    for (const LineSegment& l : scene.lines) {
      lines.push_back(
          {{float(l.a.x()), float(l.a.y()), float(l.a.z())}, {l.color.r, l.color.g, l.color.b}});
      lines.push_back(
          {{float(l.b.x()), float(l.b.y()), float(l.b.z())}, {l.color.r, l.color.g, l.color.b}});
    }
    if (!lines.empty()) {
      gl.UseProgram(line_program);
      gl.UniformMatrix4fv(line_view_projection, 1, GL_FALSE, view_projection.data());
      gl.LineWidth(std::min(static_cast<float>(s), max_line_width));
      gl.BindVertexArray(line_vao);
      gl.BindBuffer(GL_ARRAY_BUFFER, line_buffer);
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(LineVertex)),
                    lines.data(), GL_STREAM_DRAW);
      gl.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
      stats.lines += static_cast<long>(lines.size() / 2);
      ++stats.draw_calls;
      gl.BindVertexArray(0);
      gl.UseProgram(shaded_program);
    }

    draw_translucent_items(scene, view, level_of);

    if (scene.markers_on_top && !scene.markers.empty()) {
      gl.Clear(GL_DEPTH_BUFFER_BIT);
      gl.Enable(GL_CULL_FACE);
      gl.CullFace(GL_BACK);
      draw_markers(scene);
      gl.Disable(GL_CULL_FACE);
    }
    check_error("rendering");
    Image image = read_back(width, height);
    paint_legend(image, scene.legend, scene.legend_labels);
    paint_labels(image, scene.labels, view.view_projection);
    return image;
  }

  void draw_markers(const Scene& scene) {
    std::vector<Instance> balls, arrows;
    for (const ContactMarker& k : scene.markers) {
      const Eigen::Matrix3d frame = frame_along(unit_or_z(k.normal));
      const double ball = k.length / 8;
      balls.push_back(make_instance(ball * Eigen::Matrix3d::Identity(), k.point,
                                    Eigen::Matrix3d::Identity(), k.color, 1.0f));
      arrows.push_back(make_instance(k.length * frame, k.point, frame, k.color, 1.0f));
    }
    draw(spheres[kSphereLevelCount - 1], balls);
    draw(arrow, arrows);
  }

  template <class LevelOf>
  void draw_translucent_items(const Scene& scene, const ViewSetup& view, const LevelOf& level_of) {
    enum class Kind { Ellipsoid, Mesh, Plane };
    struct Item {
      double depth;  // distance in front of the eye; drawn largest first
      Kind kind;
      std::size_t index;
    };
    std::vector<Item> items;
    const auto view_depth = [&view](const Eigen::Vector3d& p) {
      return -(view.view.block<1, 3>(2, 0).dot(p) + view.view(2, 3));
    };
    for (std::size_t i = 0; i < scene.ellipsoids.size(); ++i) {
      const EllipsoidShape& e = scene.ellipsoids[i];
      if (!e.wireframe && e.opacity < 1.0f)
        items.push_back({view_depth(e.center), Kind::Ellipsoid, i});
    }
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      const TriangleMesh& m = scene.meshes[i];
      if (m.opacity >= 1.0f || m.vertices.empty()) continue;
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const Eigen::Vector3d& v : m.vertices) mean += v;
      items.push_back({view_depth(mean / double(m.vertices.size())), Kind::Mesh, i});
    }
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
      items.push_back({view_depth(scene.planes[i].near), Kind::Plane, i});
    }
    if (items.empty()) return;
    std::stable_sort(items.begin(), items.end(),
                     [](const Item& a, const Item& b) { return a.depth > b.depth; });

    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.DepthMask(GL_FALSE);
    for (const Item& item : items) {
      if (item.kind == Kind::Ellipsoid) {
        const EllipsoidShape& e = scene.ellipsoids[item.index];
        draw_translucent(spheres[level_of(e)], {ellipsoid_instance(e)});
      } else if (item.kind == Kind::Mesh) {
        const TriangleMesh& m = scene.meshes[item.index];
        upload_mesh(m);
        draw_translucent(mesh, {make_instance(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                                              Eigen::Matrix3d::Identity(), m.color, m.opacity)});
      } else {
        const PlaneShape& p = scene.planes[item.index];
        const double norm = p.normal.norm();
        const Eigen::Vector3d n = p.normal / norm;
        const Eigen::Vector3d center = p.near - (n.dot(p.near) - p.offset / norm) * n;
        const Eigen::Matrix3d frame = frame_along(n);
        Eigen::Matrix3d linear = frame;
        linear.col(0) *= p.half_size;
        linear.col(1) *= p.half_size;
        draw(square, {make_instance(linear, center, frame, p.color, p.opacity)});
      }
    }
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
  }

  // Averages each s × s block on the GPU (when s > 1) and reads the width × height result back,
  // bottom row first in GL, into the top-row-first RGB image.
  Image read_back(int width, int height) {
    if (supersample > 1) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer);
      gl.Viewport(0, 0, width, height);
      gl.Disable(GL_DEPTH_TEST);
      gl.Disable(GL_BLEND);
      gl.UseProgram(resolve_program);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, color_texture);
      gl.Uniform1i(resolve_source, 0);
      gl.BindVertexArray(resolve_vao);
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
      gl.BindVertexArray(0);
      gl.BindTexture(GL_TEXTURE_2D, 0);
    }
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    check_error("reading the framebuffer");
    Image image{width, height,
                std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* in = rgba.data() + static_cast<std::size_t>(height - 1 - y) * width * 4;
      std::uint8_t* out = image.rgb.data() + static_cast<std::size_t>(y) * width * 3;
      for (int x = 0; x < width; ++x) {
        out[3 * x] = in[4 * x];
        out[3 * x + 1] = in[4 * x + 1];
        out[3 * x + 2] = in[4 * x + 2];
      }
    }
    return image;
  }
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;
Image Renderer::render(const Scene& scene, int width, int height) {
  return impl_->render(scene, width, height);
}
const std::string& Renderer::description() const {
  return impl_->description;
}
ContextProvider Renderer::provider() const {
  return impl_->context->provider();
}
const FrameStats& Renderer::last_frame() const {
  return impl_->stats;
}

void paint_scene_labels(Image& image, const Scene& scene) {
  if (scene.labels.empty() || image.width < 1 || image.height < 1) return;
  const double aspect = static_cast<double>(image.width) / image.height;
  const Camera camera =
      scene.camera ? *scene.camera : frame_scene(scene, CameraPreset::Iso, aspect);
  paint_labels(image, scene.labels,
               setup_view(camera, scene_bounds(scene), aspect).view_projection);
}

}  // namespace ovoid::render
