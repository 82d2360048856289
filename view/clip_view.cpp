#include "view/clip_view.h"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/stock_scenes.h"

namespace ovoid::view {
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
    ClipFrame f{frame, world, {}, {}, {}};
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
  options.observe_skin = [&](int frame, const std::vector<anim::SkinFrameView>& skins) {
    for (const anim::SkinFrameView& v : skins) {  // the framing holds the skin too
      for (const Eigen::Vector3d& p : *v.positions) {
        run.bounds.min = run.bounds.min.cwiseMin(p);
        run.bounds.max = run.bounds.max.cwiseMax(p);
      }
    }
    if (frame < first || frame > last) return;
    std::vector<ClipSkin>& out = run.frames.back().skins;
    for (const anim::SkinFrameView& v : skins) {
      ClipSkin s;
      s.positions = *v.positions;
      s.vertex_names = *v.vertex_names;
      s.triangles.reserve(v.triangles->size());
      for (const std::array<int, 3>& t : *v.triangles) s.triangles.emplace_back(t[0], t[1], t[2]);
      out.push_back(std::move(s));
    }
  };
  options.observe_contacts = [&](int frame, const std::vector<anim::FrameContact>& contacts) {
    if (frame < first || frame > last) return;
    run.frames.back().contacts = contacts;
  };
  run.result = anim::check_scene(scene, options);
  return run;
}

namespace {

int rank(render::ContactState s) {
  return s == render::ContactState::Colliding ? 2 : s == render::ContactState::Touching ? 1 : 0;
}

}  // namespace

render::Scene frame_scene_of(const ClipFrame& f, const std::vector<char>& shown, bool bones,
                             const render::Camera& camera, double marker_length, bool ellipsoids) {
  // Name indices: the ellipsoids', then regions without an ellipsoid (appended by the check).
  std::size_t names = std::max(f.world.size(), shown.size());
  for (const anim::FrameContact& c : f.contacts)
    names = std::max(names, static_cast<std::size_t>(std::max(c.a, c.b)) + 1);
  for (const ClipSkin& s : f.skins) {
    for (int n : s.vertex_names) names = std::max(names, static_cast<std::size_t>(n + 1));
  }
  std::vector<render::ContactState> state(names, render::ContactState::Free);
  for (const anim::FrameContact& c : f.contacts) {
    // Red: a collision (deeper than the check's tolerance); amber: a contact.
    const render::ContactState s =
        c.collision ? render::ContactState::Colliding : render::ContactState::Touching;
    for (int i : {c.a, c.b}) {
      if (state[i] != render::ContactState::Colliding) state[i] = s;
    }
  }
  render::Scene scene;
  std::vector<char> on_skin(names, 0);
  for (const ClipSkin& s : f.skins) {
    // One mesh per state over the same vertices: neutral, amber, red.
    std::array<render::TriangleMesh, 3> by_state;
    const render::Color colors[3] = {render::kMeshColor,
                                     render::state_color(render::ContactState::Touching),
                                     render::state_color(render::ContactState::Colliding)};
    for (int k = 0; k < 3; ++k) {
      by_state[k].color = colors[k];
      by_state[k].opacity = bones ? kBonesOpacity : 1.0f;
    }
    for (int n : s.vertex_names) {
      if (n >= 0) on_skin[n] = 1;
    }
    for (const Eigen::Vector3i& t : s.triangles) {
      int worst = 0;
      bool on_shown = false;  // --only: the triangles on a shown region
      for (int k = 0; k < 3; ++k) {
        const int n = s.vertex_names[t(k)];
        if (n < 0) continue;
        worst = std::max(worst, rank(state[n]));
        on_shown = on_shown || (static_cast<std::size_t>(n) < shown.size() && shown[n]);
      }
      if (on_shown) by_state[worst].triangles.push_back(t);
    }
    for (render::TriangleMesh& m : by_state) {
      if (m.triangles.empty()) continue;
      m.vertices = s.positions;
      scene.meshes.push_back(std::move(m));
    }
  }
  for (std::size_t i = 0; i < f.world.size(); ++i) {
    if (!shown[i] || (on_skin[i] && !ellipsoids)) continue;
    const float opacity = on_skin[i] ? kSkinEllipsoidOpacity : bones ? kBonesOpacity : 1.0f;
    scene.ellipsoids.push_back(
        render::shape_of(f.world[i], render::state_color(state[i]), opacity));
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

}  // namespace ovoid::view
