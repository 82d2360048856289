#include "app/render_clip.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/stock_scenes.h"

namespace ovoid::cli {
namespace {

render::CameraPreset camera_preset_of(const anim::CameraSpec& spec) {
  const std::optional<render::CameraPreset> preset = render::parse_camera_preset(spec.preset);
  // load_scene accepts only anim::kCameraPresets, the same list as render's (a test asserts it).
  if (!preset) throw std::logic_error("camera preset '" + spec.preset + "' unknown to render/");
  return *preset;
}

}  // namespace

render::Camera clip_camera(const anim::Scene& scene, const std::optional<render::CameraPreset>& cli,
                           const Aabb& bounds, double aspect) {
  render::Scene box;  // a line along the box's diagonal: scene_bounds of it is the box
  box.lines.push_back({bounds.min, bounds.max, kBoneColor});
  const anim::CameraSpec& spec = scene.camera;
  if (!cli && spec.kind == anim::CameraSpec::Kind::LookAt) {
    return render::Camera{spec.position, spec.target, spec.up, spec.fov_degrees};
  }
  render::CameraPreset preset = render::CameraPreset::Iso;
  if (cli) {
    preset = *cli;
  } else if (spec.kind == anim::CameraSpec::Kind::Preset) {
    preset = camera_preset_of(spec);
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
