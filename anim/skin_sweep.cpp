#include "anim/skin_sweep.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "anim/clip.h"
#include "anim/motion_bound.h"
#include "anim/pair_filter.h"
#include "anim/rig.h"
#include "anim/skin.h"
#include "anim/skin_bound.h"
#include "anim/skin_check.h"
#include "anim/skin_tree.h"
#include "anim/sweep.h"
#include "core/classify.h"
#include "core/constant.h"
#include "core/enclose.h"

namespace ovoid::anim {
namespace {

/// Seconds: instants this close to a frame are the frame (already checked there).
constexpr double kFrameGap = 1e-9;

/// Per joint: a lower bound, over the whole clip, of the least singular value of the joint's
/// world map's linear part — the placement's scale times, down the chain, each joint's least
/// scale factor over its rest and keys (a lerp between keys stays between them; rotations keep
/// lengths).
std::vector<double> least_scales(const SceneCharacter& ch) {
  const Skeleton& skeleton = ch.character.skeleton;
  std::vector<double> out(skeleton.joints.size());
  for (size_t j = 0; j < skeleton.joints.size(); ++j) {
    const KeyTrack<Eigen::Vector3d>& keys = ch.clip_data.tracks[j].scale;
    double s = keys.values.empty() ? skeleton.joints[j].rest.scale.cwiseAbs().minCoeff()
                                   : std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : keys.values) s = std::min(s, v.cwiseAbs().minCoeff());
    const int parent = skeleton.joints[j].parent;
    out[j] = (parent < 0 ? std::abs(ch.scale) : out[parent]) * s;
  }
  return out;
}

Ellipsoid scaled(const Ellipsoid& e, double k) {
  return Ellipsoid(e.center(), e.orientation(), e.radii() * k);
}

}  // namespace

struct SkinSweep::Impl {
  struct Swept {
    int stage = -1;                    // index into the stage's characters
    int scene = -1;                    // the scene character
    std::vector<RigEllipsoid> bounds;  // per region: its ellipsoid, smaller axes floored
    std::vector<int> bound_speed;      // per region: index into speeds
    std::vector<int> joint_speed;      // per joint: index into speeds (-1: no bind slot)
    std::vector<int> lca;              // per region: the lowest common joint of its influences
    std::vector<std::vector<int>> region_joints;  // per region: the joints influencing it
    std::vector<double> k0, k1;                   // per region at the last two frames
    std::vector<double> rho;  // per region: a lower bound of P_r's least semi-axis, any time
    std::vector<Eigen::Vector3d> scratch;  // the skin deformed at an instant
    Pose pose;
    double pose_tau = std::numeric_limits<double>::quiet_NaN();
    std::vector<Similarity> similarities;  // at pose_tau, when similar
    double joints_tau = std::numeric_limits<double>::quiet_NaN();
    std::vector<Eigen::Affine3d> joints;  // at joints_tau
    // Per joint: its world transform posed up its chain only (placed_bound); whether the
    // character is posed with similarities (every scale uniform, as ScenePoser).
    ChainPoser chains;
  };

  Impl(const Scene& s, SkinStage& st, const NameOrder& o, double f, double start)
      : scene(s), stage(st), order(o), fps(f), start_time(start) {}

  /// Samples and poses the character at offset tau (cached: the last offset posed).
  void pose_at(Swept& w, double tau) {
    if (w.pose_tau == tau) return;
    const SceneCharacter& ch = scene.characters[w.scene];
    sample_into(ch.character.skeleton, ch.clip_data, ch.clip_data.start + tau, w.pose);
    if (w.chains.similar()) {
      forward_kinematics_similarity(ch.character.skeleton, w.pose, ch.placement_similarity(),
                                    w.similarities);
    } else {
      w.joints = forward_kinematics(ch.character.skeleton, w.pose, ch.placement());
    }
    w.pose_tau = tau;
    w.joints_tau = w.chains.similar() ? std::numeric_limits<double>::quiet_NaN() : tau;
  }

  /// The joints' world transforms at offset tau (for deforming the skin).
  const std::vector<Eigen::Affine3d>& joints_at(Swept& w, double tau) {
    pose_at(w, tau);
    if (w.joints_tau != tau) {
      w.joints.resize(w.similarities.size());
      for (size_t j = 0; j < w.similarities.size(); ++j) w.joints[j] = w.similarities[j].affine();
      w.joints_tau = tau;
    }
    return w.joints;
  }

  /// Joint j's world transform at offset tau: the whole pose's when it is at tau, else posed up
  /// j's chain only (cached per joint for the last offset) with the composition of
  /// forward_kinematics_similarity / forward_kinematics, so the same transform bit for bit. A
  /// sweep between frames places two regions at each instant: their chains, not every joint.
  const Similarity& similar_joint(Swept& w, int j, double tau) {
    if (w.pose_tau == tau) return w.similarities[j];
    return w.chains.similarity(j, tau);
  }
  const Eigen::Affine3d& affine_joint(Swept& w, int j, double tau) {
    if (w.pose_tau == tau && w.joints_tau == tau) return w.joints[j];
    return w.chains.affine(j, tau);
  }

  /// Region r's ellipsoid P_r placed at offset tau.
  Ellipsoid placed_bound(Swept& w, int r, double tau) {
    const int j = w.bounds[r].joint;
    return w.chains.similar() ? world_ellipsoid(similar_joint(w, j, tau), w.bounds[r])
                              : world_ellipsoid(affine_joint(w, j, tau), w.bounds[r]);
  }

  void record_frame(Swept& w, const std::vector<Eigen::Affine3d>& joints) {
    const SkinChecker& c = SkinSweep::checker(stage, w.stage);
    std::swap(w.k0, w.k1);
    w.k1.resize(w.bounds.size());
    for (size_t r = 0; r < w.bounds.size(); ++r) {
      const Ellipsoid p = world_ellipsoid(joints[w.bounds[r].joint], w.bounds[r]);
      double level = 0;
      for (int v : c.skin.regions[r].vertices) level = std::max(level, p.level(c.positions[v]));
      // As bound_region (skin_bound.h): the exact level is at most level (1 + b).
      w.k1[r] = std::sqrt(level * (1 + level_error_bound(p))) * (1 + 8 * kUnitRoundoff);
    }
  }

  void sweep_interval(Swept& w, int k, const std::set<std::pair<int, int>>& hits0,
                      const std::set<std::pair<int, int>>& hits1);

  const Scene& scene;
  SkinStage& stage;
  const NameOrder& order;
  double fps, start_time;
  std::unique_ptr<Scene> bound_scene;
  std::unique_ptr<MotionBound> bound;
  std::vector<Swept> swept;
  std::vector<char> still_sampled;
  std::vector<double> speeds;
  int last_frame = INT_MIN;
  std::set<std::pair<int, int>> frame_hits0, frame_hits1;  // name pairs hitting at the frames
  std::map<std::pair<int, int>, SkinBetweenHit> hits;
  SkinSweepStats stats;
  double first_unswept = -1;  // seconds
  BoundObserver observer;
};

SkinSweep::SkinSweep(const Scene& scene, SkinStage& stage, const NameOrder& order, double fps,
                     double start_time)
    : impl_(std::make_unique<Impl>(scene, stage, order, fps, start_time)) {
  Impl& m = *impl_;
  m.still_sampled.assign(scene.characters.size(), 0);
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    m.still_sampled[c] = c < stage.on_skin().size() && stage.on_skin()[c];
  }
  m.bound_scene = std::make_unique<Scene>(scene);
  std::vector<SceneEllipsoid> synthetic;
  for (int x = 0; x < characters_of(stage); ++x) {
    const int c = scene_of(stage, x);
    const SceneCharacter& ch = scene.characters[c];
    if (!is_animated(ch)) continue;
    const SkinChecker& checker = SkinSweep::checker(stage, x);
    const Skin& skin = checker.skin;
    Impl::Swept w;
    w.stage = x;
    w.scene = c;
    w.chains = ChainPoser(ch);
    std::vector<RigEllipsoid>& rig = m.bound_scene->characters[c].rig.ellipsoids;
    rig.clear();
    const std::vector<double> least = least_scales(ch);
    for (const RigEllipsoid& b : checker.bounds) {
      RigEllipsoid e = b;
      e.radii = e.radii.cwiseMax(e.radii.maxCoeff() / kMaxBoundAspect);
      w.rho.push_back(least[e.joint] * e.radii.minCoeff() * (1 - 1e-9));
      w.bounds.push_back(e);
      w.bound_speed.push_back(static_cast<int>(synthetic.size()));
      synthetic.push_back({c, static_cast<int>(rig.size()), e.joint});
      rig.push_back(e);
    }
    // Per joint: the farthest skinned point of its frame from its origin (bind positions through
    // each of its inverse bind matrices).
    const int joints = static_cast<int>(ch.character.skeleton.joints.size());
    std::vector<double> reach(joints, -1.0);
    for (int v = 0; v < skin.vertex_count(); ++v) {
      for (int i = skin.influence_begin[v]; i < skin.influence_begin[v + 1]; ++i) {
        const BindSlot& slot = skin.bind_slots[skin.influences[i].slot];
        reach[slot.joint] =
            std::max(reach[slot.joint], (slot.inverse_bind * skin.bind_positions[v]).norm());
      }
    }
    w.joint_speed.assign(joints, -1);
    for (int j = 0; j < joints; ++j) {
      if (reach[j] < 0) continue;
      RigEllipsoid e;
      e.name = ch.character.skeleton.joints[j].name;
      e.joint = j;
      e.radii = Eigen::Vector3d::Constant(std::max(reach[j], 1e-12));
      w.joint_speed[j] = static_cast<int>(synthetic.size());
      synthetic.push_back({c, static_cast<int>(rig.size()), j});
      rig.push_back(e);
    }
    // Per region: its influencing joints and their lowest common joint with the region's own.
    const Skeleton& skeleton = ch.character.skeleton;
    auto common = [&](int x, int y) {
      std::set<int> up;
      for (int j = x; j >= 0; j = skeleton.joints[j].parent) up.insert(j);
      for (int j = y; j >= 0; j = skeleton.joints[j].parent)
        if (up.count(j)) return j;
      return -1;
    };
    for (size_t r = 0; r < skin.regions.size(); ++r) {
      std::set<int> influencing;
      for (int v : skin.regions[r].vertices) {
        for (int i = skin.influence_begin[v]; i < skin.influence_begin[v + 1]; ++i)
          influencing.insert(skin.bind_slots[skin.influences[i].slot].joint);
      }
      int lca = w.bounds[r].joint;
      for (int j : influencing) lca = lca < 0 ? -1 : common(lca, j);
      w.lca.push_back(lca);
      w.region_joints.emplace_back(influencing.begin(), influencing.end());
    }
    m.swept.push_back(std::move(w));
    m.still_sampled[c] = 0;
  }
  // Pairs across two skinned characters stay sampled.
  for (const SkinStage::CrossPair& p : stage.cross_) {
    m.still_sampled[scene_of(stage, p.x)] = 1;
    m.still_sampled[scene_of(stage, p.y)] = 1;
  }
  if (!m.swept.empty()) m.bound = std::make_unique<MotionBound>(*m.bound_scene, synthetic);
}

SkinSweep::~SkinSweep() = default;

std::vector<char> SkinSweep::still_sampled() const {
  return impl_->still_sampled;
}

const SkinSweepStats& SkinSweep::stats() const {
  return impl_->stats;
}

void SkinSweep::frame(int k, const std::vector<std::vector<Eigen::Affine3d>>& joints) {
  Impl& m = *impl_;
  if (m.swept.empty()) return;
  std::swap(m.frame_hits0, m.frame_hits1);
  m.frame_hits1.clear();
  for (const SkinPairHit& h : m.stage.hits_) m.frame_hits1.insert(m.order.ordered(h.a, h.b));
  for (Impl::Swept& w : m.swept) m.record_frame(w, joints[w.scene]);
  if (m.last_frame == k - 1) {
    const double tau0 = (k - 1) / m.fps, tau1 = k / m.fps;
    const std::vector<double>& steps = m.bound->step_times();
    const auto jump = std::upper_bound(steps.begin(), steps.end(), tau0);
    if (jump != steps.end() && *jump <= tau1) {
      // A STEP jump inside: the motion is not continuous there; the skin stays sampled.
      m.stats.unswept += static_cast<long>(m.swept.size());
      if (m.first_unswept < 0) m.first_unswept = m.start_time + tau0;
    } else {
      m.bound->speeds(tau0, tau1, m.speeds);
      for (Impl::Swept& w : m.swept) m.sweep_interval(w, k, m.frame_hits0, m.frame_hits1);
    }
  }
  m.last_frame = k;
}

void SkinSweep::Impl::sweep_interval(Swept& w, int k, const std::set<std::pair<int, int>>& hits0,
                                     const std::set<std::pair<int, int>>& hits1) {
  ++stats.intervals;
  SkinChecker& c = SkinSweep::checker(stage, w.stage);
  const std::vector<int>& name_of = SkinSweep::names_of(stage, w.stage);
  const std::vector<char>& ignored = SkinSweep::ignored_of(stage, w.stage);
  const Skin& skin = c.skin;
  const double tau0 = (k - 1) / fps, tau1 = k / fps, dt = tau1 - tau0;
  const size_t regions = w.bounds.size();
  // Per region: the factor K_r over the interval and the speed bound of F_r's points.
  // Speeds relative to the frame of the region's lowest common joint L_r (MotionBound::
  // speed_below): the joints at and above it move the region's joint and every influencing joint
  // by one similarity of constant scale, which changes no level (world speeds otherwise).
  std::vector<double> factor(regions), spread(regions);
  std::vector<double> relative(w.joint_speed.size(), 0.0);
  for (size_t r = 0; r < regions; ++r) {
    const int lca = w.lca[r];
    for (int j : w.region_joints[r])
      relative[j] = bound->speed_below(w.joint_speed[j], lca, speeds);
    double vertex_speed = 0;
    for (int v : skin.regions[r].vertices) {
      double s = 0;
      for (int i = skin.influence_begin[v]; i < skin.influence_begin[v + 1]; ++i) {
        const SkinInfluence& in = skin.influences[i];
        s += std::abs(in.weight) * relative[skin.bind_slots[in.slot].joint];
      }
      vertex_speed = std::max(vertex_speed, s);
    }
    const double vp = bound->speed_below(w.bound_speed[r], lca, speeds);
    const double kend = std::max(w.k0[r], w.k1[r]);
    const double carried = vertex_speed + (kend + std::abs(kend - 1)) * vp;
    const double rho = w.rho[r];
    factor[r] = (0.5 * (w.k0[r] + w.k1[r]) + carried * dt / (2 * rho)) * (1 + 1e-9);
    // F_r's points move at most this times P_r's speed (in any frame).
    spread[r] = (factor[r] + std::abs(factor[r] - 1)) * (1 + 1e-9);
  }
  auto placed = [&](int r, double tau) { return scaled(placed_bound(w, r, tau), factor[r]); };
  if (observer) {
    observer(w.scene, tau0, tau1, [&](int r, double tau) { return placed(r, tau); });
  }
  std::vector<Ellipsoid> f0, f1;
  f0.reserve(regions);
  f1.reserve(regions);
  for (size_t r = 0; r < regions; ++r) f0.push_back(placed(static_cast<int>(r), tau0));
  for (size_t r = 0; r < regions; ++r) f1.push_back(placed(static_cast<int>(r), tau1));

  // The bounding ellipsoids' meeting intervals strictly between the frames, per checked pair.
  struct Test {
    int pair = -1;  // index into c.pairs
    double m0 = 0, m1 = 0;
  };
  std::vector<Test> tests;
  std::vector<double> instants;
  std::vector<std::pair<double, int>> wanted;  // (instant, test): each test at its own instants
  for (size_t p = 0; p < c.pairs.size(); ++p) {
    if (ignored[p]) continue;
    const int a = c.pairs[p].first, b = c.pairs[p].second;
    ++stats.pair_intervals;
    // The pair's speeds relative to its regions' joints' lowest common joint (pair_speeds).
    const std::pair<double, double> v =
        bound->pair_speeds(w.bound_speed[a], w.bound_speed[b], speeds);
    const double va = spread[a] * v.first, vb = spread[b] * v.second;
    SweepEvidence e0 = centre_line_evidence(f0[a], f0[b]);
    SweepEvidence e1 = centre_line_evidence(f1[a], f1[b]);
    if (e0.state == SweepState::Separated && e1.state == SweepState::Separated &&
        tau0 + e0.radius(va, vb) >= tau1 - e1.radius(va, vb)) {
      ++stats.decided_at_ends;
      continue;
    }
    e0 = contact_evidence(f0[a], f0[b]);
    e1 = contact_evidence(f1[a], f1[b]);
    const SweepOutcome out =
        sweep_pair([&](double tau) { return std::make_pair(placed(a, tau), placed(b, tau)); }, tau0,
                   tau1, e0, e1, va, vb);
    if (out.evaluations == 0 && out.meeting.empty() && out.undecided.empty())
      ++stats.decided_at_ends;
    std::vector<std::pair<double, double>> meeting = out.meeting;
    meeting.insert(meeting.end(), out.undecided.begin(), out.undecided.end());
    bool met = false;
    for (const auto& iv : meeting) {
      const double m0 = std::max(iv.first, tau0), m1 = std::min(iv.second, tau1);
      if (!(m1 > tau0 + kFrameGap && m0 < tau1 - kFrameGap)) continue;
      met = true;
      tests.push_back({static_cast<int>(p), m0, m1});
      std::vector<double> at = {m0, m1};
      if (out.deepest_time >= m0 && out.deepest_time <= m1) at.push_back(out.deepest_time);
      for (int i = 1; i <= kSkinSweepSamples; ++i)
        at.push_back(m0 + (m1 - m0) * i / (kSkinSweepSamples + 1));
      for (double t : at) {
        if (t > tau0 + kFrameGap && t < tau1 - kFrameGap) {
          instants.push_back(t);
          wanted.push_back({t, static_cast<int>(tests.size()) - 1});
        }
      }
    }
    stats.meeting += met;
  }
  if (tests.empty()) return;
  std::sort(instants.begin(), instants.end());
  instants.erase(std::unique(instants.begin(), instants.end()), instants.end());
  std::sort(wanted.begin(), wanted.end());
  size_t next = 0;

  // The skin at each instant: deformed, the tested pairs' trees refitted, exact triangle tests.
  struct Seen {
    double tau;
    bool hit;
    double depth;
    Eigen::Vector3d point, normal;
  };
  std::map<int, std::vector<Seen>> seen;  // per pair index
  std::vector<int> refitted(regions, -1), bounded(regions, -1);
  std::vector<std::optional<Ellipsoid>> culling(regions);
  for (size_t n = 0; n < instants.size(); ++n) {
    const double tau = instants[n];
    bool deformed = false;
    for (; next < wanted.size() && wanted[next].first < tau; ++next) {
    }
    for (size_t at = next; at < wanted.size() && wanted[at].first == tau; ++at) {
      const Test& t = tests[wanted[at].second];
      if (!deformed) {
        deform(skin, joints_at(w, tau), w.scratch);
        ++stats.instants;
        deformed = true;
      }
      const int a = c.pairs[t.pair].first, b = c.pairs[t.pair].second;
      std::vector<Seen>& list = seen[t.pair];
      if (!list.empty() && list.back().tau == tau) continue;  // two meeting pieces hold it
      // First the frames' cull: the regions' certified ellipsoids at this instant (skin_bound.h).
      for (int r : {a, b}) {
        if (bounded[r] != static_cast<int>(n)) {
          culling[r] = bound_region(placed_bound(w, r, tau), skin.regions[r], w.scratch).ellipsoid;
          bounded[r] = static_cast<int>(n);
        }
      }
      if (classify(*culling[a], *culling[b]).relation == Relation::Separated) {
        list.push_back({tau, false, 0, {}, {}});
        continue;
      }
      for (int r : {a, b}) {
        if (refitted[r] != static_cast<int>(n)) {
          refit(c.trees[r], skin, w.scratch);
          refitted[r] = static_cast<int>(n);
        }
      }
      ++stats.pair_tests;
      const SkinPairResult result = intersect_regions(c.trees[a], c.trees[b], skin, w.scratch);
      list.push_back({tau, result.intersects, result.depth, result.contact, result.normal});
    }
  }
  // The frame check refits the trees it needs again (its serial has moved on; mark them stale).
  for (size_t r = 0; r < regions; ++r) {
    if (refitted[r] >= 0) c.refitted_at[r] = -1;
  }

  // Runs of consecutive evaluated instants (the two frames included) at which the skin meets.
  for (auto& item : seen) {
    const int ra = c.pairs[item.first].first, rb = c.pairs[item.first].second;
    const std::pair<int, int> names = order.ordered(name_of[ra], name_of[rb]);
    const bool flip = names.first != name_of[ra];
    std::vector<Seen> all;
    all.push_back({tau0, hits0.count(names) > 0, 0, {}, {}});
    all.insert(all.end(), item.second.begin(), item.second.end());
    all.push_back({tau1, hits1.count(names) > 0, 0, {}, {}});
    for (size_t i = 0; i < all.size();) {
      if (!all[i].hit) {
        ++i;
        continue;
      }
      size_t j = i;
      bool between = false;
      double depth = 0;
      const Seen* deepest = nullptr;
      for (; j < all.size() && all[j].hit; ++j) {
        if (j == 0 || j + 1 == all.size()) continue;  // a frame
        between = true;
        if (!deepest || all[j].depth > depth) {
          deepest = &all[j];
          depth = all[j].depth;
        }
      }
      if (between) {
        SkinBetweenHit& h = hits[names];
        h.a = names.first;
        h.b = names.second;
        SkinBetweenHit::Run run;
        run.t0 = start_time + all[i].tau;
        run.t1 = start_time + all[j - 1].tau;
        run.depth = depth;
        run.deepest_time = start_time + deepest->tau;
        run.point = deepest->point;
        run.normal = flip ? Eigen::Vector3d(-deepest->normal) : deepest->normal;
        h.runs.push_back(run);
      }
      i = j;
    }
  }
}

void SkinSweep::observe_bounds(BoundObserver observer) {
  impl_->observer = std::move(observer);
}

std::vector<SkinBetweenHit> SkinSweep::hits() const {
  std::vector<SkinBetweenHit> out;
  for (const auto& item : impl_->hits) out.push_back(item.second);
  std::sort(out.begin(), out.end(), [this](const SkinBetweenHit& x, const SkinBetweenHit& y) {
    return impl_->order.pair_less(x.a, x.b, y.a, y.b);
  });
  return out;
}

std::vector<std::string> SkinSweep::warnings(const std::vector<std::string>& names) const {
  (void)names;
  std::vector<std::string> out;
  const Impl& m = *impl_;
  if (m.stats.unswept > 0) {
    std::ostringstream s;
    s << "skin pairs sampled only (not swept) across " << m.stats.unswept
      << (m.stats.unswept == 1 ? " interval" : " intervals")
      << " with a STEP key inside, the first from " << m.first_unswept << " s";
    out.push_back(s.str());
  }
  return out;
}

void merge_skin_sweep(const std::vector<SkinBetweenHit>& hits, const NameOrder& order,
                      double tolerance, std::vector<PairSummary>& collisions,
                      std::vector<PairSummary>& contacts) {
  auto find = [](std::vector<PairSummary>& list, int a, int b) -> PairSummary* {
    for (PairSummary& p : list) {
      if (p.skin && p.a == a && p.b == b) return &p;
    }
    return nullptr;
  };
  for (const SkinBetweenHit& h : hits) {
    for (const SkinBetweenHit::Run& run : h.runs) {
      // Deep: deeper than the tolerance at an instant between frames, or joined to a sampled
      // collision frame (as the ellipsoids' episodes, sweep_merge.cpp).
      bool deep = run.depth > tolerance;
      if (const PairSummary* c = find(collisions, h.a, h.b)) {
        for (const auto& t : c->times) deep |= t.first <= run.t1 && t.second >= run.t0;
      }
      std::vector<PairSummary>& list = deep ? collisions : contacts;
      PairSummary* p = find(list, h.a, h.b);
      if (!p) {
        PairSummary fresh;
        fresh.a = h.a;
        fresh.b = h.b;
        fresh.skin = true;
        fresh.deepest_frame = -1;
        fresh.max_depth = -1;
        list.push_back(fresh);
        p = &list.back();
      }
      p->times.push_back({run.t0, run.t1});
      if (run.depth > p->max_depth) {
        p->max_depth = run.depth;
        p->deepest_time = run.deepest_time;
        p->point = run.point;
        p->normal = run.normal;
      }
    }
  }
  auto by_name = [&](const PairSummary& x, const PairSummary& y) {
    return order.pair_less(x.a, x.b, y.a, y.b);
  };
  for (std::vector<PairSummary>* list : {&collisions, &contacts}) {
    for (PairSummary& p : *list) {
      if (!p.skin) continue;
      std::sort(p.times.begin(), p.times.end());
      std::vector<std::pair<double, double>> merged;
      for (const auto& t : p.times) {
        if (!merged.empty() && t.first <= merged.back().second) {
          merged.back().second = std::max(merged.back().second, t.second);
        } else {
          merged.push_back(t);
        }
      }
      p.times = std::move(merged);
    }
    std::sort(list->begin(), list->end(), by_name);
  }
}

}  // namespace ovoid::anim
