// The figures of `ovoid figures` drawn from meshes, fits and rigs (thesis figures 3 and 16–23):
// an arm with its limb ellipsoids, a human figure in one ellipsoid, the missile and the skull
// with the thesis's fitting methods, and two skulls rejected by their ellipsoids.
//
// Meshes come from the shared third-party data (FigureContext::data_dir): skull_lowres.obj,
// blub_fish_lowres.obj for the missile, cesium_man.glb and the CMU clip 131_01 for the human
// figures. Where one is absent the project's own asset stands in and the figure says so on
// stderr: the generated head (assets/meshes/head_mesh.h) for the skull, the same head stretched
// for the missile, the shipped demo clip assets/clips/demo_arm_swing.bvh for the arm, and the
// rest pose of assets/clips/demo_walk.bvh with its limb ellipsoids as a body for the clone.
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "anim/import.h"
#include "anim/mesh_import.h"
#include "anim/rig.h"
#include "app/assets.h"
#include "app/figures.h"
#include "app/render_pair.h"
#include "assets/meshes/head_mesh.h"
#include "core/classify.h"
#include "core/contact.h"
#include "core/error.h"
#include "core/fit.h"
#include "core/polyhedron.h"

namespace ovoid::cli {
namespace {

const render::Color kFree = render::state_color(render::ContactState::Free);
const render::Color kBone{0.15f, 0.15f, 0.18f};
/// Opacity of a bounding ellipsoid drawn over its mesh or bones.
constexpr float kBoundOpacity = 0.35f;
constexpr double kQuarterTurn = 1.5707963267948966;  // π/2

/// A triangle mesh in its file's units, and what it is.
struct FigureMesh {
  std::string what;  ///< the file, or the stand-in's description
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Triangle> triangles;
};

FigureMesh imported(const std::string& path) {
  anim::ImportedMesh m = anim::import_mesh(path);
  return {path, std::move(m.vertices), std::move(m.triangles)};
}

/// The generated head (cm), the skull's stand-in: 20 N² triangles.
FigureMesh head(int frequency, double stretch_z) {
  assets::HeadMesh h = assets::make_head_mesh(frequency, 20011201);
  for (Eigen::Vector3d& v : h.vertices) v.z() *= stretch_z;
  return {"", std::move(h.vertices), std::move(h.triangles)};
}

constexpr int kHeadFrequency = 24;  // 11,520 triangles, about the skull's 10,312
const char* const kSkullStandIn =
    "the project's generated head (assets/meshes/head_mesh.h, frequency 24, seed 20011201, cm)";
const char* const kMissileStandIn =
    "the project's generated head stretched 2.5x front to back (assets/meshes/head_mesh.h, "
    "frequency 16, seed 20011201)";

FigureMesh skull(const FigureContext& ctx, const char* figure) {
  if (std::optional<std::string> p = ctx.shared_file(figure, "skull_lowres.obj", kSkullStandIn))
    return imported(*p);
  FigureMesh m = head(kHeadFrequency, 1.0);
  m.what = kSkullStandIn;
  return m;
}

FigureMesh missile(const FigureContext& ctx, const char* figure) {
  if (std::optional<std::string> p =
          ctx.shared_file(figure, "blub_fish_lowres.obj", kMissileStandIn))
    return imported(*p);
  FigureMesh m = head(16, 2.5);
  m.what = kMissileStandIn;
  return m;
}

render::TriangleMesh mesh_shape(const FigureMesh& m) {
  render::TriangleMesh shape;
  shape.vertices = m.vertices;
  for (const Triangle& t : m.triangles) shape.triangles.emplace_back(t[0], t[1], t[2]);
  return shape;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o.precision(4);
  o << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return o.str();
}

/// The fits of `methods` (the MVEE computed once by fit_methods gives each its volume ratio) and
/// the MVEE itself, last.
std::vector<FitResult> fits_with_mvee(const FigureMesh& m, std::vector<FitMethod> methods) {
  methods.push_back(FitMethod::Mvee);
  return fit_methods(methods, m.vertices, m.triangles);
}

/// One mesh with one method's ellipsoid over it; the note gives its volume against the MVEE's
/// and how far its centre lies from the MVEE's (the pull of interior or dense vertices).
render::Image fit_figure(const FigureContext& ctx, const char* figure, const FigureMesh& m,
                         FitMethod method, const Eigen::Vector3d& toward_eye) {
  const std::vector<FitResult> r = fits_with_mvee(m, {method});
  const Ellipsoid& e = r[0].ellipsoid;
  const Eigen::Vector3d offset = e.center() - r[1].ellipsoid.center();
  ctx.notes << "  " << figure << ": " << m.what << ", " << m.vertices.size() << " vertices, "
            << m.triangles.size() << " triangles; " << to_string(method) << " ellipsoid radii "
            << vec(e.radii()) << ", volume " << *r[0].mvee_ratio
            << " x the MVEE's, centre offset from the MVEE's " << vec(offset) << " (mesh units)\n";
  (*ctx.details)["mesh"] = m.what;
  (*ctx.details)["method"] = to_string(method);
  (*ctx.details)["mvee_ratio"] = *r[0].mvee_ratio;
  (*ctx.details)["ellipsoids"] = nlohmann::json::array({ellipsoid_json(e)});
  render::Scene scene;
  scene.meshes.push_back(mesh_shape(m));
  scene.ellipsoids.push_back(render::shape_of(e, kFree, kBoundOpacity));
  return ctx.draw(scene, toward_eye);
}

// Figure 3: "a human arm with ellipsoid bounding volumes". The right arm (upper arm, forearm,
// hand, fingers and thumb) of a mocap clip's first frame with its segment rig's ellipsoids
// (anim/rig.h) translucent over the bones, drawn as lines between dark joint balls; seen across
// the plane of shoulder, elbow and wrist.
render::Image fig03_arm(const FigureContext& ctx) {
  const std::optional<std::string> cmu =
      ctx.shared_file("fig03", "cmu_131_01_mj_start_walk_stop.bvh",
                      "the shipped demo clip assets/clips/demo_arm_swing.bvh");
  const std::string path = cmu ? *cmu : assets_dir() + "/clips/demo_arm_swing.bvh";
  const anim::Character character = anim::import_character(path);
  const anim::Clip clip = anim::select_clip(character, "");
  const anim::Skeleton& skeleton = character.skeleton;
  const std::vector<Eigen::Affine3d> world =
      anim::forward_kinematics(skeleton, anim::sample(skeleton, clip, clip.start));
  const std::vector<std::vector<int>> children = skeleton.children();
  auto in_arm = [&](int j) {
    const std::string& name = skeleton.joints[j].name;
    const std::string child = children[j].empty() ? "" : skeleton.joints[children[j][0]].name;
    const anim::BodyPart part = anim::body_part(name, child);
    return anim::side_of(name) < 0 &&
           (part == anim::BodyPart::UpperArm || part == anim::BodyPart::ForeArm ||
            part == anim::BodyPart::Hand || part == anim::BodyPart::Finger ||
            part == anim::BodyPart::Thumb);
  };
  const double size = anim::character_size(character);
  render::Scene scene;
  std::vector<Eigen::Vector3d> chain;  // joint positions of the arm's bones, parents first
  nlohmann::json ellipsoids = nlohmann::json::array();
  std::string names;
  for (const anim::RigEllipsoid& re : anim::build_segment_rig(character).ellipsoids) {
    if (!in_arm(re.joint)) continue;
    const Ellipsoid e = anim::world_ellipsoid(world[re.joint], re);
    scene.ellipsoids.push_back(render::shape_of(e, kFree, kBoundOpacity));
    ellipsoids.push_back(ellipsoid_json(e));
    names += (names.empty() ? "" : ", ") + re.name;
    const Eigen::Vector3d p = world[re.joint].translation();
    chain.push_back(p);
    scene.ellipsoids.push_back(render::shape_of(
        Ellipsoid(p, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Constant(0.006 * size)),
        kBone));
    for (int c : children[re.joint]) {
      scene.lines.push_back({p, world[c].translation(), kBone});
      if (!in_arm(c)) {
        scene.ellipsoids.push_back(
            render::shape_of(Ellipsoid(world[c].translation(), Eigen::Quaterniond::Identity(),
                                       Eigen::Vector3d::Constant(0.004 * size)),
                             kBone));
      }
    }
  }
  if (chain.size() < 3)
    throw InputError(path + ": fig03: no right arm found (upper arm, forearm, hand joints)");
  ctx.notes << "  fig03: " << path << " frame 0, " << ellipsoids.size() << " arm ellipsoids ("
            << names << ")\n";
  (*ctx.details)["clip"] = path;
  (*ctx.details)["ellipsoids"] = ellipsoids;
  // Across the arm: the normal of the shoulder–elbow–wrist plane, tilted up a little; straight
  // arms (a degenerate plane) and planes facing up are seen from the front instead.
  Eigen::Vector3d across = (chain[1] - chain[0]).cross(chain[2] - chain[1]);
  if (across.norm() < 1e-6 * size * size || std::abs(across.normalized().y()) > 0.8)
    across = Eigen::Vector3d::UnitZ();
  across.normalize();
  if (across.z() < 0) across = -across;
  return ctx.draw(scene, across + Eigen::Vector3d(0, 0.25, 0));
}

// The body of the clone figure's stand-in: demo_walk's limb ellipsoids in the rest pose, each as
// the 170-vertex polyhedron inscribed in it (core/polyhedron.h).
FigureMesh clone_stand_in(const std::string& what) {
  const anim::Character character = anim::import_character(assets_dir() + "/clips/demo_walk.bvh");
  const std::vector<Eigen::Affine3d> world =
      anim::forward_kinematics(character.skeleton, anim::rest_pose(character.skeleton));
  FigureMesh m{what, {}, {}};
  for (const anim::RigEllipsoid& re : anim::build_segment_rig(character).ellipsoids) {
    const Polyhedron p =
        ellipsoid_polyhedron(anim::world_ellipsoid(world[re.joint], re), polyhedron_grid(170));
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const Eigen::Vector3i& t : p.triangles)
      m.triangles.push_back({base + t(0), base + t(1), base + t(2)});
  }
  return m;
}

// Figure 16: "a clone (human figure) enclosed by an ellipsoid". The whole character's mesh in its
// bind pose inside one ellipsoid: the thesis's final method (hull + area weighting), seen along
// its shortest axis with its longest axis up.
render::Image fig16_figure(const FigureContext& ctx) {
  const char* const stand_in =
      "the rest pose of the shipped demo clip assets/clips/demo_walk.bvh, its limb ellipsoids as "
      "170-vertex polyhedra";
  const std::optional<std::string> p = ctx.shared_file("fig16", "cesium_man.glb", stand_in);
  const FigureMesh m = p ? imported(*p) : clone_stand_in(stand_in);
  const std::vector<FitResult> r = fits_with_mvee(m, {FitMethod::Weighted});
  const Ellipsoid& e = r[0].ellipsoid;
  ctx.notes << "  fig16: " << m.what << ", " << m.vertices.size()
            << " vertices, all inside one weighted ellipsoid of radii " << vec(e.radii())
            << ", volume " << *r[0].mvee_ratio << " x the MVEE's\n";
  (*ctx.details)["mesh"] = m.what;
  (*ctx.details)["method"] = to_string(FitMethod::Weighted);
  (*ctx.details)["mvee_ratio"] = *r[0].mvee_ratio;
  (*ctx.details)["ellipsoids"] = nlohmann::json::array({ellipsoid_json(e)});
  render::Scene scene;
  scene.meshes.push_back(mesh_shape(m));
  scene.ellipsoids.push_back(render::shape_of(e, kFree, kBoundOpacity));
  const Eigen::Matrix3d axes = e.rotation();
  Eigen::Vector3d up = axes.col(0), toward = axes.col(2);
  if (up.y() < 0) up = -up;
  if (toward.z() < 0) toward = -toward;
  return ctx.draw(scene, toward + 0.4 * axes.col(1), up);
}

// Figures 17 and 18: "a missile": the covariance ellipsoid leaves excess space near the head, the
// hull-based one does not. Seen from the side.
const Eigen::Vector3d kMissileView(1.0, 0.35, 0.1);
render::Image fig17_covariance(const FigureContext& ctx) {
  return fit_figure(ctx, "fig17", missile(ctx, "fig17"), FitMethod::Covariance, kMissileView);
}
render::Image fig18_hull(const FigureContext& ctx) {
  return fit_figure(ctx, "fig18", missile(ctx, "fig18"), FitMethod::Hull, kMissileView);
}

// Figures 19, 20 and 22: the skull with the covariance ellipsoid (centre pulled towards the
// jaw's interior vertices), the hull one (pulled towards the dense top) and the hull with area
// weighting (tight). Seen from the side, a little in front.
const Eigen::Vector3d kSkullView(1.0, 0.2, 0.45);
render::Image fig19_skull_covariance(const FigureContext& ctx) {
  return fit_figure(ctx, "fig19", skull(ctx, "fig19"), FitMethod::Covariance, kSkullView);
}
render::Image fig20_skull_hull(const FigureContext& ctx) {
  return fit_figure(ctx, "fig20", skull(ctx, "fig20"), FitMethod::Hull, kSkullView);
}
render::Image fig22_skull_weighted(const FigureContext& ctx) {
  return fit_figure(ctx, "fig22", skull(ctx, "fig22"), FitMethod::Weighted, kSkullView);
}

/// The mesh turned by `rotation` about its vertices' mean and then moved by `translation`.
FigureMesh placed(const FigureMesh& m, const Eigen::Quaterniond& rotation,
                  const Eigen::Vector3d& translation) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : m.vertices) mean += v;
  mean /= static_cast<double>(m.vertices.size());
  FigureMesh out = m;
  for (Eigen::Vector3d& v : out.vertices) v = mean + rotation * (v - mean) + translation;
  return out;
}

/// Figure 23: the direction from the first skull to the second (mostly sideways, a little up and
/// forward, so that their boxes overlap), the bisection steps for the touching distance along
/// it, and the gap added then as a fraction of the two ellipsoids' widths along it.
const Eigen::Vector3d kSkullsApart(1.0, 0.3, 0.25);
constexpr int kSkullBisections = 60;
constexpr double kSkullGap = 0.02;

// Figure 23: "two skulls close but not colliding, rejected by their ellipsoids". Two copies of
// the skull face each other, each with its own weighted ellipsoid (fitted to the placed copy, so
// it holds every vertex exactly); the second is moved along kSkullsApart until the certified
// classify first says separated (bisection), then a further 2 % of the ellipsoids' widths apart.
// Both ellipsoids are drawn in the colour of their relation with the separating plane and the
// contact point.
render::Image fig23_two_skulls(const FigureContext& ctx) {
  const FigureMesh base = skull(ctx, "fig23");
  const FigureMesh a =
      placed(base, Eigen::Quaterniond(Eigen::AngleAxisd(kQuarterTurn, Eigen::Vector3d::UnitY())),
             Eigen::Vector3d::Zero());
  const FigureMesh b0 =
      placed(base, Eigen::Quaterniond(Eigen::AngleAxisd(-kQuarterTurn, Eigen::Vector3d::UnitY())),
             Eigen::Vector3d::Zero());
  const Ellipsoid ea = fit(FitMethod::Weighted, a.vertices, a.triangles).ellipsoid;
  const Ellipsoid eb0 = fit(FitMethod::Weighted, b0.vertices, b0.triangles).ellipsoid;
  const Eigen::Vector3d along = kSkullsApart.normalized();
  auto moved = [&](double t) {
    return Ellipsoid(eb0.center() + t * along, eb0.orientation(), eb0.radii());
  };
  // classify is separated at hi (the enclosing spheres apart) and not at lo = 0 (one centre).
  double lo = 0, hi = 2 * (ea.max_radius() + eb0.max_radius());
  for (int i = 0; i < kSkullBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (classify(ea, moved(mid)).relation == Relation::Separated ? hi : lo) = mid;
  }
  const double t = hi + kSkullGap * (ea.support(along) + eb0.support(along));
  const FigureMesh b =
      placed(base, Eigen::Quaterniond(Eigen::AngleAxisd(-kQuarterTurn, Eigen::Vector3d::UnitY())),
             t * along);
  const Ellipsoid eb = fit(FitMethod::Weighted, b.vertices, b.triangles).ellipsoid;
  const ClassifyResult c = classify(ea, eb);
  const ClassifiedPair pair = classified_pair(ea, eb, kBoundOpacity);
  if (c.relation != Relation::Separated)
    throw InputError("fig23: the placed skulls' ellipsoids are " +
                     std::string(to_string(c.relation)) + ", not separated");
  ctx.notes << "  fig23: " << base.what << " twice, centres " << (eb.center() - ea.center()).norm()
            << " units apart; certified classify: " << to_string(c.relation) << ", decided by "
            << to_string(c.decided_by) << "; contact scale s = " << pair.contact.scale << "\n";
  (*ctx.details)["mesh"] = base.what;
  (*ctx.details)["method"] = to_string(FitMethod::Weighted);
  (*ctx.details)["ellipsoids"] = nlohmann::json::array({ellipsoid_json(ea), ellipsoid_json(eb)});
  (*ctx.details)["relation"] = to_string(c.relation);
  (*ctx.details)["decided_by"] = to_string(c.decided_by);
  (*ctx.details)["contact_scale"] = pair.contact.scale;
  render::Scene scene = pair.scene;
  scene.meshes.push_back(mesh_shape(a));
  scene.meshes.push_back(mesh_shape(b));
  return ctx.draw(scene, {0.25, 0.45, 1.0});
}

}  // namespace

nlohmann::json ellipsoid_json(const Ellipsoid& e) {
  const Eigen::Quaterniond& q = e.orientation();
  const Eigen::Vector3d& c = e.center();
  const Eigen::Vector3d& r = e.radii();
  return {{"center", {c.x(), c.y(), c.z()}},
          {"rotation", {q.w(), q.x(), q.y(), q.z()}},
          {"radii", {r.x(), r.y(), r.z()}}};
}

std::optional<std::string> FigureContext::shared_file(const char* figure, const std::string& name,
                                                      const std::string& stand_in) const {
  const std::string path = data_dir + "/" + name;
  if (std::ifstream(path)) return path;
  notes << "  " << figure << ": shared mesh " << path << " is absent; stand-in: " << stand_in
        << "\n";
  (*details)["stand_in"] = stand_in;
  return std::nullopt;
}

const std::vector<Figure>& mesh_figures() {
  static const std::vector<Figure> figures = {
      {"fig03", "fig03-arm.png", "a human arm with ellipsoid bounding volumes", fig03_arm},
      {"fig16", "fig16-figure.png", "a human figure enclosed by one ellipsoid", fig16_figure},
      {"fig17", "fig17-missile-covariance.png",
       "a missile: the covariance ellipsoid, excess space near the head", fig17_covariance},
      {"fig18", "fig18-missile-hull.png", "a missile: the convex-hull ellipsoid", fig18_hull},
      {"fig19", "fig19-skull-covariance.png",
       "a skull: the covariance ellipsoid, its centre pulled towards the jaw",
       fig19_skull_covariance},
      {"fig20", "fig20-skull-hull.png",
       "a skull: the convex-hull ellipsoid, its centre pulled towards the top", fig20_skull_hull},
      {"fig22", "fig22-skull-weighted.png",
       "a skull: the convex hull with area weighting, a tight ellipsoid", fig22_skull_weighted},
      {"fig23", "fig23-two-skulls.png",
       "two skulls close but not colliding, rejected by their ellipsoids", fig23_two_skulls},
  };
  return figures;
}

}  // namespace ovoid::cli
