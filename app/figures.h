// The pieces `ovoid figures` shares between its files: what a figure function gets (the renderer,
// the image size, where the notes go, where the shared data is) and the table row of a figure.
// figures_cmd.cpp holds the command and the figures that need only core/ (24, 25, 26, contact);
// figures_mesh.cpp the figures drawn from meshes, fits and rigs (3, 16–23); the benchmark charts
// are copied from the study's own plots (figures_cmd.cpp).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/ellipsoid.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace ovoid::cli {

struct FigureContext {
  render::Renderer& renderer;
  int width, height;
  std::optional<render::CameraPreset> camera;  ///< --camera, overriding each figure's own view
  std::ostream& notes;                         ///< stderr: what a figure found or substituted
  std::string data_dir;                        ///< --data: the shared third-party data folder
  std::string bench_dir;     ///< the folder holding the study's plots (the charts' source)
  std::string bench_source;  ///< what that folder is, for the notes
  /// What the current figure reports in the --json list beside its id and file (fits, relations).
  nlohmann::json* details;

  double aspect() const { return static_cast<double>(width) / height; }
  /// Draws the scene seen along `toward_eye` (with `up` up in the image) unless --camera names a
  /// preset.
  render::Image draw(render::Scene scene, const Eigen::Vector3d& toward_eye,
                     const Eigen::Vector3d& up = Eigen::Vector3d::UnitY()) const {
    scene.camera = camera ? render::frame_scene(scene, *camera, aspect())
                          : render::frame_scene_along(scene, toward_eye, up, aspect());
    return renderer.render(scene, width, height);
  }
  /// The path of a shared data file, or nullopt (after a note naming the figure, the missing file
  /// and `stand_in`, what is drawn instead) when it is absent.
  std::optional<std::string> shared_file(const char* figure, const std::string& name,
                                         const std::string& stand_in) const;
};

/// A figure: drawn by `make`, or (charts) written straight to its path by `write`.
struct Figure {
  const char* id;
  const char* file;
  const char* caption;
  render::Image (*make)(const FigureContext&);
  void (*write)(const FigureContext&, const std::string& path) = nullptr;
};

/// The mesh, fit and rig figures of figures_mesh.cpp, in figure order (fig03 ... fig23).
const std::vector<Figure>& mesh_figures();

/// An ellipsoid as the figures' JSON writes it: {"center", "rotation" [w, x, y, z], "radii"},
/// every double printed so that it reads back exactly.
nlohmann::json ellipsoid_json(const Ellipsoid& e);

}  // namespace ovoid::cli
