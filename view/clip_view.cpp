#include "view/clip_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/stock_scenes.h"
#include "render/text.h"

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

namespace {

/// Checks the whole clip (so the framing and the answers do not depend on the range) and keeps
/// the frames `kept` says.
ClipRun check_and_keep(const anim::Scene& scene, const std::function<bool(int)>& kept, bool bones,
                       anim::CheckOptions options) {
  ClipRun run;
  run.bounds = {Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  options.first_frame = 0;
  options.last_frame = -1;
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
    if (frame >= 0) {
      if (run.frame_boxes.size() <= static_cast<std::size_t>(frame))
        run.frame_boxes.resize(frame + 1, box);
      run.frame_boxes[frame] = box;
    }
    if (frame == 0) run.marker_length = kMarkerFraction * (box.max - box.min).norm();
    if (!kept(frame)) return;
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
        if (frame >= 0 && static_cast<std::size_t>(frame) < run.frame_boxes.size()) {
          run.frame_boxes[frame].min = run.frame_boxes[frame].min.cwiseMin(p);
          run.frame_boxes[frame].max = run.frame_boxes[frame].max.cwiseMax(p);
        }
      }
    }
    if (!kept(frame)) return;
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
    if (!kept(frame)) return;
    run.frames.back().contacts = contacts;
  };
  run.result = anim::check_scene(scene, options);
  return run;
}

}  // namespace

ClipRun check_clip(const anim::Scene& scene, int first, int last, bool bones, double fps) {
  anim::CheckOptions options;
  options.fps = fps;
  return check_and_keep(
      scene, [first, last](int frame) { return frame >= first && frame <= last; }, bones, options);
}

ClipRun check_clip_keeping(const anim::Scene& scene, const std::vector<int>& keep,
                           const anim::CheckOptions& base) {
  anim::CheckOptions options = base;
  options.observe = nullptr;
  options.observe_skin = nullptr;
  options.observe_contacts = nullptr;
  options.progress = nullptr;
  return check_and_keep(
      scene,
      [&keep](int frame) { return std::find(keep.begin(), keep.end(), frame) != keep.end(); },
      false, options);
}

const char* to_string(CameraFraming framing) {
  return framing == CameraFraming::Follow ? "follow" : "fixed";
}

bool clip_travels(const ClipRun& run) {
  if (run.frame_boxes.empty()) return false;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Aabb& b : run.frame_boxes) {
    const Eigen::Vector3d c = (b.min + b.max) / 2;
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Aabb& first = run.frame_boxes.front();
  return (hi - lo).maxCoeff() > (first.max - first.min).maxCoeff();
}

CameraFraming default_framing(const anim::Scene& scene, const ClipRun& run) {
  if (scene.camera.kind == anim::CameraSpec::Kind::LookAt) return CameraFraming::Fixed;
  return clip_travels(run) ? CameraFraming::Follow : CameraFraming::Fixed;
}

std::vector<Eigen::Vector3d> follow_centers(const ClipRun& run, double fps) {
  const int n = static_cast<int>(run.frame_boxes.size());
  const int h = std::max(0, static_cast<int>(std::lround(kFollowHalfWindowSeconds * fps)));
  std::vector<Eigen::Vector3d> centers(n), followed(n);
  for (int k = 0; k < n; ++k) centers[k] = (run.frame_boxes[k].min + run.frame_boxes[k].max) / 2;
  for (int k = 0; k < n; ++k) {
    // Summed afresh per frame (no running sum), so each centre is the same bytes in any run.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j = k - h; j <= k + h; ++j) sum += centers[std::clamp(j, 0, n - 1)];
    followed[k] = sum / (2 * h + 1);
  }
  return followed;
}

std::vector<double> follow_distances(const anim::Scene& scene,
                                     const std::optional<render::CameraPreset>& preset,
                                     const ClipRun& run,
                                     const std::vector<Eigen::Vector3d>& followed, double aspect) {
  const int n = static_cast<int>(run.frame_boxes.size());
  const int h =
      std::max(0, static_cast<int>(std::lround(kFollowHalfWindowSeconds * run.result.fps)));
  // d[k]: the distance that frames the box about followed[k] holding frame k's box.
  std::vector<double> d(n), peak(n), smooth(n);
  for (int k = 0; k < n; ++k) {
    const Aabb& b = run.frame_boxes[k];
    const Eigen::Vector3d half =
        (b.max - b.min) / 2 + ((b.min + b.max) / 2 - followed[k]).cwiseAbs();
    const render::Camera c =
        clip_camera(scene, preset, Aabb{followed[k] - half, followed[k] + half}, aspect);
    d[k] = (c.eye - c.target).norm();
  }
  // The moving maximum, then its moving average over the same window: every term of the average
  // at k is a maximum over a window holding k, so smooth[k] >= d[k] (frame k fits), and
  // consecutive values differ by at most (max d - min d) / (2h + 1).
  for (int k = 0; k < n; ++k) {
    peak[k] = d[k];
    for (int j = k - h; j <= k + h; ++j) peak[k] = std::max(peak[k], d[std::clamp(j, 0, n - 1)]);
  }
  for (int k = 0; k < n; ++k) {
    double sum = 0;
    for (int j = k - h; j <= k + h; ++j) sum += peak[std::clamp(j, 0, n - 1)];
    smooth[k] = sum / (2 * h + 1);
  }
  return smooth;
}

std::vector<render::Camera> frame_cameras(const anim::Scene& scene,
                                          const std::optional<render::CameraPreset>& preset,
                                          CameraFraming framing, const ClipRun& run,
                                          double aspect) {
  const bool look_at = !preset && scene.camera.kind == anim::CameraSpec::Kind::LookAt;
  if (framing == CameraFraming::Fixed || look_at || run.frame_boxes.empty()) {
    return std::vector<render::Camera>(run.frames.size(),
                                       clip_camera(scene, preset, run.bounds, aspect));
  }
  const std::vector<Eigen::Vector3d> followed = follow_centers(run, run.result.fps);
  const std::vector<double> distances = follow_distances(scene, preset, run, followed, aspect);
  const render::Camera shape = clip_camera(scene, preset, run.bounds, aspect);
  const Eigen::Vector3d toward_eye = (shape.eye - shape.target).normalized();
  std::vector<render::Camera> cameras;
  for (const ClipFrame& f : run.frames) {
    const int k = std::clamp<int>(f.frame, 0, int(followed.size()) - 1);
    cameras.push_back(render::Camera{followed[k] + distances[k] * toward_eye, followed[k], shape.up,
                                     shape.fov_y_degrees});
  }
  return cameras;
}

std::vector<render::TextLabel> frame_labels(const ClipFrame& f, const anim::CheckResult& result,
                                            const std::vector<char>& shown,
                                            const std::string& title, int image_height) {
  std::vector<render::TextLabel> labels;
  const int margin = std::max(4, image_height / 60);
  std::ostringstream caption;
  caption << title << "  ·  frame " << f.frame << "  ·  " << std::fixed << std::setprecision(3)
          << result.time_of(f.frame) << " s";
  labels.push_back({caption.str(), std::nullopt, {margin, margin}, render::kMarkerColor});
  const std::string units = result.units.empty() ? "file units" : result.units;
  int left_out = 0;
  for (int pass = 0; pass < 2; ++pass) {  // collisions first, then contacts
    for (const anim::FrameContact& c : f.contacts) {
      if (c.collision != (pass == 0) || !shown[c.a] || !shown[c.b]) continue;
      if (static_cast<int>(labels.size()) > kMaxPairLabels) {
        ++left_out;
        continue;
      }
      std::ostringstream text;
      text << result.names[c.a] << " – " << result.names[c.b] << "  " << std::setprecision(3)
           << c.contact.depth << " " << units;
      const render::Color color =
          c.collision ? render::Color{0.55f, 0.0f, 0.0f} : render::Color{0.45f, 0.28f, 0.0f};
      labels.push_back({text.str(), c.contact.point, {0, 0}, color});
    }
  }
  if (left_out > 0) {
    labels.front().text += "  ·  " + std::to_string(labels.size() - 1 + left_out) + " pairs, " +
                           std::to_string(labels.size() - 1) + " named";
  }
  return labels;
}

void label_thumbnail(render::Image& thumbnail, const ClipFrame& f,
                     const anim::CheckResult& result) {
  render::LabelStyle style;
  style.pixel_height = 11;
  const int margin = 3;
  std::ostringstream line;
  line << "frame " << f.frame << "  ·  " << std::fixed << std::setprecision(3)
       << result.time_of(f.frame) << " s";
  const render::TextBox box = render::draw_label(thumbnail, margin, margin, line.str(), style);
  const anim::FrameContact* worst = nullptr;
  for (const anim::FrameContact& c : f.contacts) {
    if (worst == nullptr || c.collision > worst->collision ||
        (c.collision == worst->collision && c.contact.depth > worst->contact.depth))
      worst = &c;
  }
  if (worst == nullptr) return;
  std::ostringstream pair;
  pair << result.names[worst->a] << " – " << result.names[worst->b] << "  " << std::setprecision(3)
       << worst->contact.depth << " " << (result.units.empty() ? "file units" : result.units);
  style.color = worst->collision ? std::array<std::uint8_t, 3>{140, 0, 0}
                                 : std::array<std::uint8_t, 3>{115, 70, 0};
  render::draw_label(thumbnail, margin, box.y + box.height + style.padding + 1, pair.str(), style);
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
