#include "app/render_clip.h"

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "render/stock_scenes.h"

namespace ovoid::cli {
namespace {

Eigen::Vector3d json_vector(const nlohmann::json& v, const std::string& file,
                            const std::string& key) {
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
      !v[2].is_number()) {
    throw InputError(file + ": camera." + key + ": expected [x, y, z]");
  }
  const Eigen::Vector3d x(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  if (!x.allFinite()) throw InputError(file + ": camera." + key + ": not finite");
  return x;
}

}  // namespace

render::Camera clip_camera(const anim::Scene& scene, const std::optional<render::CameraPreset>& cli,
                           const Aabb& bounds, double aspect) {
  render::Scene box;  // a line along the box's diagonal: scene_bounds of it is the box
  box.lines.push_back({bounds.min, bounds.max, kBoneColor});
  const nlohmann::json& spec = scene.camera;
  if (!cli && spec.contains("position")) {
    render::Camera camera;
    camera.eye = json_vector(spec["position"], scene.path, "position");
    if (!spec.contains("target")) throw InputError(scene.path + ": camera.target: missing");
    camera.target = json_vector(spec["target"], scene.path, "target");
    camera.up =
        spec.contains("up") ? json_vector(spec["up"], scene.path, "up") : Eigen::Vector3d::UnitY();
    if (spec.contains("fov")) {
      if (!spec["fov"].is_number() || !(spec["fov"].get<double>() > 0) ||
          !(spec["fov"].get<double>() < 180))
        throw InputError(scene.path + ": camera.fov: expected degrees in (0, 180)");
      camera.fov_y_degrees = spec["fov"].get<double>();
    }
    if ((camera.eye - camera.target).norm() == 0)
      throw InputError(scene.path + ": camera: position and target coincide");
    return camera;
  }
  render::CameraPreset preset = render::CameraPreset::Iso;
  if (cli) {
    preset = *cli;
  } else if (spec.contains("preset")) {
    const std::optional<render::CameraPreset> named =
        spec["preset"].is_string() ? render::parse_camera_preset(spec["preset"].get<std::string>())
                                   : std::nullopt;
    if (!named) {
      throw InputError(scene.path + ": camera.preset: expected one of " +
                       std::string(render::camera_preset_names()));
    }
    preset = *named;
  }
  return render::frame_scene(box, preset, aspect);
}

/// Checks the whole clip (so the framing and the answers do not depend on the range) and keeps
/// the frames in [first, last].
ClipRun check_clip(const anim::Scene& scene, int first, int last, bool bones, double fps) {
  ClipRun run;
  run.bounds = {Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  anim::CheckOptions options;
  options.fps = fps;
  options.observe = [&](int frame, const std::vector<std::vector<Eigen::Affine3d>>& joints,
                        const std::vector<Ellipsoid>& world) {
    Aabb box = {Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
    for (const Ellipsoid& e : world) {
      const Aabb b = e.aabb();
      box.min = box.min.cwiseMin(b.min);
      box.max = box.max.cwiseMax(b.max);
    }
    run.bounds.min = run.bounds.min.cwiseMin(box.min);
    run.bounds.max = run.bounds.max.cwiseMax(box.max);
    if (frame == 0) run.marker_length = kMarkerFraction * (box.max - box.min).norm();
    if (frame < first || frame > last) return;
    ClipFrame f{frame, world, {}, {}};
    if (bones) {
      for (std::size_t c = 0; c < joints.size(); ++c) {
        const anim::Skeleton& skeleton = scene.characters[c].character.skeleton;
        for (std::size_t j = 0; j < joints[c].size(); ++j) {
          const int parent = skeleton.joints[j].parent;
          if (parent < 0) continue;
          f.bones.push_back(
              {joints[c][parent].translation(), joints[c][j].translation(), kBoneColor});
        }
      }
    }
    run.frames.push_back(std::move(f));
  };
  options.observe_contacts = [&](int frame, const std::vector<anim::FrameContact>& contacts) {
    if (frame < first || frame > last) return;
    run.frames.back().contacts = contacts;
  };
  run.result = anim::check_scene(scene, options);
  return run;
}

render::Scene frame_scene_of(const ClipFrame& f, const std::vector<char>& shown, bool bones,
                             const render::Camera& camera, double marker_length) {
  std::vector<render::ContactState> state(f.world.size(), render::ContactState::Free);
  for (const anim::FrameContact& c : f.contacts) {
    // Red: a collision (deeper than the check's tolerance); amber: a contact.
    const render::ContactState s =
        c.collision ? render::ContactState::Colliding : render::ContactState::Touching;
    for (int i : {c.a, c.b}) {
      if (state[i] != render::ContactState::Colliding) state[i] = s;
    }
  }
  render::Scene scene;
  for (std::size_t i = 0; i < f.world.size(); ++i) {
    if (!shown[i]) continue;
    scene.ellipsoids.push_back(
        render::shape_of(f.world[i], render::state_color(state[i]), bones ? kBonesOpacity : 1.0f));
  }
  for (const anim::FrameContact& c : f.contacts) {
    if (!shown[c.a] || !shown[c.b]) continue;
    scene.markers.push_back(
        {c.contact.point, c.contact.normal, marker_length, render::kMarkerColor});
  }
  if (bones) scene.lines = f.bones;
  scene.camera = camera;
  return scene;
}

}  // namespace ovoid::cli
