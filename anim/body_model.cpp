#include "anim/body_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

namespace ovoid::anim {
namespace {

// Fractions of the stature H (BODY.md; [A] ANSUR II men's means, [W] Winter 2009 Fig 4.1,
// u unverified). Only the cross-sections and the hand's and foot's own lengths are /H; the other
// lengths along a segment are fractions of that segment.
constexpr double kLegFraction = 0.245 + 0.246;  // [W] thigh + shank
constexpr double kArmFraction = 0.186 + 0.146;  // [W] upper arm + forearm
constexpr double kHeadTopAboveJoint = 0.09;     // u: vertex above a head joint at the skull base
constexpr double kLimbAxial = 0.6;              // semi-axis / L of a one-piece limb (BODY §4)
constexpr double kHalfAxial = 0.35;             // semi-axis / L of each of a two-piece limb

struct Side {
  std::optional<int> clavicle, upper_arm, forearm, hand, thigh, shin, foot, toe;
};

/// What the model reads off the rest pose once.
struct Layout {
  std::vector<Eigen::Affine3d> world;
  std::vector<BodyPart> part;
  std::vector<int> side;
  std::vector<std::vector<int>> children;
  std::optional<int> head, neck, torso;
  Side left, right;
  Eigen::Vector3d up = Eigen::Vector3d::UnitY(), lateral = Eigen::Vector3d::UnitX();
  double scale_hint = 1.0;  // the largest rest-pose extent, for "zero length"
};

Eigen::Vector3d position(const Layout& l, int j) {
  return l.world[j].translation();
}

/// Children of j, looking through children that sit on j (CMU's lhand on LeftWrist).
std::vector<int> real_children(const Layout& l, int j) {
  std::vector<int> out, pending = l.children[j];
  while (!pending.empty()) {
    const int c = pending.back();
    pending.pop_back();
    if ((position(l, c) - position(l, j)).norm() <= kMinSegmentFraction * l.scale_hint) {
      pending.insert(pending.end(), l.children[c].begin(), l.children[c].end());
    } else {
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The farthest descendant position of j (end sites included), skipping eyes; nullopt without.
std::optional<Eigen::Vector3d> farthest_descendant(const Layout& l, int j) {
  std::optional<Eigen::Vector3d> best;
  double far = kMinSegmentFraction * l.scale_hint;
  std::vector<int> pending = l.children[j];
  while (!pending.empty()) {
    const int c = pending.back();
    pending.pop_back();
    if (l.part[c] == BodyPart::Eye) continue;
    const double d = (position(l, c) - position(l, j)).norm();
    if (d > far) far = d, best = position(l, c);
    pending.insert(pending.end(), l.children[c].begin(), l.children[c].end());
  }
  return best;
}

/// The end of j's segment: its nearest real child's position (the first by index).
std::optional<Eigen::Vector3d> segment_end(const Layout& l, int j) {
  const std::vector<int> c = real_children(l, j);
  if (c.empty()) return std::nullopt;
  return position(l, c.front());
}

Layout read_layout(const Character& character) {
  const Skeleton& skeleton = character.skeleton;
  Layout l;
  l.world = forward_kinematics(skeleton, rest_pose(skeleton));
  l.children = skeleton.children();
  l.scale_hint = character_size(character);
  const int n = skeleton.size();
  l.part.assign(n, BodyPart::Other);
  l.side.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    const std::string child = l.children[j].empty() ? "" : skeleton.joints[l.children[j][0]].name;
    l.part[j] =
        character.is_end_site[j] ? BodyPart::Other : body_part(skeleton.joints[j].name, child);
    l.side[j] = side_of(skeleton.joints[j].name);
  }
  // The first joint (parents first: the most proximal) of each part and side.
  auto first = [&](BodyPart p, int side) -> std::optional<int> {
    for (int j = 0; j < n; ++j) {
      if (l.part[j] == p && l.side[j] == side && !character.is_end_site[j]) return j;
    }
    return std::nullopt;
  };
  l.head = first(BodyPart::Head, 0);
  l.neck = first(BodyPart::Neck, 0);
  for (BodyPart p : {BodyPart::Pelvis, BodyPart::Spine, BodyPart::Chest}) {
    if (!l.torso) l.torso = first(p, 0);
  }
  for (int s : {1, -1}) {
    Side& side = s > 0 ? l.left : l.right;
    side.clavicle = first(BodyPart::Clavicle, s);
    side.upper_arm = first(BodyPart::UpperArm, s);
    side.forearm = first(BodyPart::ForeArm, s);
    side.hand = first(BodyPart::Hand, s);
    side.thigh = first(BodyPart::Thigh, s);
    side.shin = first(BodyPart::Shin, s);
    side.foot = first(BodyPart::Foot, s);
    side.toe = first(BodyPart::Toe, s);
  }
  // Up: from the hip joints to the shoulder joints; left: from the right side to the left.
  if (l.left.thigh && l.right.thigh && l.left.upper_arm && l.right.upper_arm) {
    const Eigen::Vector3d hips = 0.5 * (position(l, *l.left.thigh) + position(l, *l.right.thigh));
    const Eigen::Vector3d shoulders =
        0.5 * (position(l, *l.left.upper_arm) + position(l, *l.right.upper_arm));
    if ((shoulders - hips).norm() > 0) l.up = (shoulders - hips).normalized();
    Eigen::Vector3d left = position(l, *l.left.thigh) - position(l, *l.right.thigh) +
                           position(l, *l.left.upper_arm) - position(l, *l.right.upper_arm);
    left -= left.dot(l.up) * l.up;
    if (left.norm() > 0) l.lateral = left.normalized();
  }
  return l;
}

std::string lower_name(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double distance(const Layout& l, std::optional<int> a, std::optional<int> b) {
  return a && b ? (position(l, *a) - position(l, *b)).norm() : 0.0;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !(x > 0); }), v.end());
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

StatureEstimate stature_of(const Layout& l) {
  StatureEstimate s;
  double legs = 0.0, arms = 0.0;
  int n_legs = 0, n_arms = 0;
  for (const Side* side : {&l.left, &l.right}) {
    const double leg = distance(l, side->thigh, side->shin) + distance(l, side->shin, side->foot);
    if (side->thigh && side->shin && side->foot && leg > 0) legs += leg, ++n_legs;
    const double arm =
        distance(l, side->upper_arm, side->forearm) + distance(l, side->forearm, side->hand);
    if (side->upper_arm && side->forearm && side->hand && arm > 0) arms += arm, ++n_arms;
  }
  if (n_legs) s.from_legs = legs / n_legs / kLegFraction;
  if (n_arms) s.from_arms = arms / n_arms / kArmFraction;
  if (l.head) {
    // The head top: the head joint and the end of its own segment, at least kHeadTopAboveJoint H
    // above the joint (H from the legs or arms).
    const double h0 = s.from_legs > 0 ? s.from_legs : s.from_arms;
    double top = position(l, *l.head).dot(l.up) + kHeadTopAboveJoint * h0;
    if (const std::optional<Eigen::Vector3d> end = farthest_descendant(l, *l.head)) {
      top = std::max(top, end->dot(l.up));
    }
    double floor = INFINITY;
    for (const Side* side : {&l.left, &l.right}) {
      for (const std::optional<int>& j : {side->foot, side->toe}) {
        if (!j) continue;
        floor = std::min(floor, position(l, *j).dot(l.up));
        if (const std::optional<Eigen::Vector3d> end = farthest_descendant(l, *j)) {
          floor = std::min(floor, end->dot(l.up));
        }
      }
    }
    if (std::isfinite(floor) && top > floor) s.from_extent = top - floor;
  }
  s.height = median({s.from_legs, s.from_arms, s.from_extent});
  return s;
}

/// Collects the ellipsoids, converting world rest-pose pieces into their joint's frame.
class Builder {
 public:
  Builder(const Character& character, const Layout& layout, double height,
          const BodyMeasurements& m)
      : count_(character.skeleton.joints.size(), 0),
        character_(character),
        l_(layout),
        h_(height),
        m_(m) {}

  /// A piece centred at `center` (world, rest pose) on `joint`, first semi-axis `half` along
  /// `axis`, cross semi-axes (wide, deep) given as fractions of H, the wide one along `wide_hint`
  /// made orthogonal to the axis.
  void add(int joint, BodyPart part, const Eigen::Vector3d& center, Eigen::Vector3d axis,
           double half, double wide, double deep, const Eigen::Vector3d& wide_hint) {
    if (!(axis.norm() > 0) || !(half > 0)) return;
    axis.normalize();
    Eigen::Vector3d w = wide_hint - wide_hint.dot(axis) * axis;
    if (w.norm() < 1e-3) w = axis.unitOrthogonal();
    w.normalize();
    Eigen::Matrix3d frame;
    frame << axis, w, axis.cross(w);
    const Eigen::Matrix3d linear = l_.world[joint].linear();
    const double s = std::cbrt(std::abs(linear.determinant()));
    if (!(s > 0)) return;
    const double girth = m_.girth_scale * lookup(m_.part_girth_scale, to_string(part)) *
                         lookup(m_.bone_girth_scale, character_.skeleton.joints[joint].name);
    RigEllipsoid e;
    const std::string& bone = character_.skeleton.joints[joint].name;
    const int k = count_[joint]++;
    e.name = k == 0 ? bone : bone + "#" + std::to_string(k);
    e.joint = joint;
    e.part = part;
    e.center = l_.world[joint].inverse() * center;
    e.rotation = Eigen::Quaterniond((linear / s).transpose() * frame).normalized();
    e.radii = Eigen::Vector3d(half, girth * wide * h_, girth * deep * h_) / s;
    rig.ellipsoids.push_back(e);
  }

  /// A limb piece over the fraction [t0, t1] of the segment from joint to `end`.
  void limb(int joint, BodyPart part, const Eigen::Vector3d& end, double t0, double t1,
            double axial, double wide, double deep) {
    const Eigen::Vector3d start = position(l_, joint);
    const double length = (end - start).norm();
    add(joint, part, start + 0.5 * (t0 + t1) * (end - start), end - start, axial * length, wide,
        deep, l_.lateral);
  }

  Rig rig;
  std::vector<int> count_;  ///< ellipsoids per joint so far

 private:
  static double lookup(const std::vector<std::pair<std::string, double>>& table,
                       const std::string& key) {
    for (const auto& [name, value] : table) {
      if (name == key) return value;
    }
    return 1.0;
  }
  const Character& character_;
  const Layout& l_;
  double h_;
  const BodyMeasurements& m_;
};

/// The spine chain from the trunk's root to the first neck joint (or the head), parents first.
std::vector<int> spine_chain(const Character& character, const Layout& l) {
  std::vector<int> chain;
  const std::optional<int> top = l.neck ? l.neck : l.head;
  if (!top) return chain;
  for (int j = character.skeleton.joints[*top].parent; j >= 0;
       j = character.skeleton.joints[j].parent) {
    chain.push_back(j);
  }
  std::reverse(chain.begin(), chain.end());
  // Synthetic roots above the trunk ("$dummy_root", FBX's RootNode) are not the pelvis.
  while (chain.size() > 1 && !character.is_bone[chain.front()]) chain.erase(chain.begin());
  return chain;
}

/// The ball of a side's foot (the toe joint, else the foot's farthest end); nullopt without a foot.
std::optional<Eigen::Vector3d> foot_ball(const Layout& l, const Side& s) {
  if (!s.foot) return std::nullopt;
  if (s.toe) return position(l, *s.toe);
  return farthest_descendant(l, *s.foot);
}

/// The body's forward direction in the rest pose: left × up (a right-handed frame), unless the
/// feet point the other way (a skeleton whose "left" joints are on its right: mirrored data or
/// a screen-left naming), when the feet decide. On every shared skeleton the two agree (cosine
/// >= 0.995).
Eigen::Vector3d body_forward(const Layout& l) {
  Eigen::Vector3d forward = l.lateral.cross(l.up).normalized();
  Eigen::Vector3d feet = Eigen::Vector3d::Zero();
  for (const Side* side : {&l.left, &l.right}) {
    const std::optional<Eigen::Vector3d> ball = foot_ball(l, *side);
    if (!ball) continue;
    Eigen::Vector3d f = *ball - position(l, *side->foot);
    f -= f.dot(l.up) * l.up;
    if (f.norm() > kMinSegmentFraction * l.scale_hint) feet += f.normalized();
  }
  if (feet.dot(forward) < 0) forward = -forward;
  return forward;
}

void add_torso(const Character& character, const Layout& l, double h, Builder& b) {
  const std::vector<int> chain = spine_chain(character, l);
  if (chain.empty() || !l.left.thigh || !l.right.thigh || !l.left.upper_arm || !l.right.upper_arm)
    return;
  const Eigen::Vector3d p = 0.5 * (position(l, *l.left.thigh) + position(l, *l.right.thigh));
  const Eigen::Vector3d shoulders =
      0.5 * (position(l, *l.left.upper_arm) + position(l, *l.right.upper_arm));
  const double t = (shoulders - p).dot(l.up);
  if (!(t > 0)) return;
  // The spine bone that bends the piece centred at c: the last chain joint at or below c (not the
  // root, which carries the pelvis).
  auto carrier = [&](const Eigen::Vector3d& c) {
    int best = chain.size() > 1 ? chain[1] : chain[0];
    for (size_t i = 1; i < chain.size(); ++i) {
      if ((position(l, chain[i]) - c).dot(l.up) <= 0) best = chain[i];
    }
    return best;
  };
  // Lateral semi-axes: ANSUR's fractions of H, but never wider than the skeleton's own frame
  // lets them be. A hanging arm's axis passes through the shoulder joint, a half-width s from the
  // trunk's axis: the thorax, abdomen and pelvis end at s minus the radius of the arm's piece at
  // their level (upper arm, proximal forearm, distal forearm), so arms at rest touch the trunk,
  // as real ones do (BODY.md §4: bideltoid − chest breadth − biceps diameter ≈ 0). The pelvis
  // ends at most one thigh half-width (.049 H) outside the hip joints (the trochanters).
  const double s =
      0.5 * (position(l, *l.left.upper_arm) - position(l, *l.right.upper_arm)).dot(l.lateral) / h;
  const double hips =
      0.5 * (position(l, *l.left.thigh) - position(l, *l.right.thigh)).dot(l.lateral) / h;
  auto within = [](double ansur, double frame) { return std::clamp(frame, 0.5 * ansur, ansur); };
  // The pelvis in two pieces, front and back: the hip joints lie nearer the front of the body
  // than its back. The front piece is centred on the hip joints (the trochanters, the hips' widest
  // breadth, beside them) and ends at the front of the pelvis: the hip joint centre is 22 % of
  // the distance D between the anterior superior iliac spines behind them and 14 % of D inside
  // each (Bell, Brand & Pedersen 1989, Human Movement Science 8: 3–16), so with the hip joints
  // 2 hips H apart, D = 2 hips H / 0.72 and the spines 0.22 D ahead of them, under 9.7 mm of
  // skin (.0055 H; Mantovani, Ng & Lamontagne 2016, Gait & Posture 44: 48–54). The back piece,
  // the buttocks, spans from the hip joints' depth to ANSUR II's buttock depth (.140 H front to
  // back, BODY.md §2) behind that front, 0.7 of the hips' breadth (an estimate: the buttocks
  // round off behind the trochanters; no source gives that breadth).
  const Eigen::Vector3d forward = body_forward(l);
  const double pelvis_wide = within(0.099, std::min(hips + 0.049, s - 0.021));
  // (Hip joints 14–20 cm apart on adults give .030–.041 H; a skeleton outside that is clamped.)
  const double front = std::clamp(2 * hips * 0.22 / (1 - 2 * 0.14) + 0.0055, 0.025, 0.045);
  const double back = 0.140 - front, buttocks = 0.5 * back;
  b.add(chain[0], BodyPart::Pelvis, p, l.up, 0.21 * t, pelvis_wide, front, l.lateral);
  b.add(chain[0], BodyPart::Pelvis, p - buttocks * h * forward, l.up, 0.21 * t, 0.7 * pelvis_wide,
        buttocks, l.lateral);
  const Eigen::Vector3d abdomen = p + 0.29 * t * l.up;
  b.add(carrier(abdomen), BodyPart::Spine, abdomen, l.up, 0.17 * t, within(0.093, s - 0.028), 0.068,
        l.lateral);
  const Eigen::Vector3d thorax = p + (1.0 - 0.314) * t * l.up;
  b.add(carrier(thorax), BodyPart::Chest, thorax, l.up, 0.314 * t, within(0.082, s - 0.032), 0.072,
        l.lateral);
}

void add_head_and_neck(const Character& character, const Layout& l, double h, Builder& b) {
  const Skeleton& skeleton = character.skeleton;
  for (int j = 0; j < skeleton.size(); ++j) {
    if (l.part[j] != BodyPart::Neck || !character.is_bone[j]) continue;
    if (const std::optional<Eigen::Vector3d> end = segment_end(l, j)) {
      b.limb(j, BodyPart::Neck, *end, 0.0, 1.0, 0.5, 0.036, 0.036);
    }
  }
  if (!l.head) return;
  const Eigen::Vector3d at = position(l, *l.head);
  Eigen::Vector3d axis = l.up;
  double top = kHeadTopAboveJoint * h;
  if (const std::optional<Eigen::Vector3d> end = farthest_descendant(l, *l.head)) {
    if ((*end - at).dot(l.up) > 0.5 * (*end - at).norm()) axis = (*end - at).normalized();
    top = std::max(top, (*end - at).norm());
  }
  b.add(*l.head, BodyPart::Head, at + (top - 0.065 * h) * axis, axis, 0.065 * h, 0.044, 0.057,
        l.lateral);
}

void add_arm(const Character& character, const Layout& l, const Side& s, double h, Builder& b) {
  if (s.clavicle && s.upper_arm) {
    b.limb(*s.clavicle, BodyPart::Clavicle, position(l, *s.upper_arm), 0, 1, 0.5, 0.025, 0.025);
  }
  if (s.upper_arm && s.forearm) {
    b.limb(*s.upper_arm, BodyPart::UpperArm, position(l, *s.forearm), 0, 1, kLimbAxial, 0.032,
           0.032);
  }
  if (!s.forearm || !s.hand) return;
  const Eigen::Vector3d wrist = position(l, *s.hand);
  b.limb(*s.forearm, BodyPart::ForeArm, wrist, 0.0, 0.5, kHalfAxial, 0.028, 0.028);
  b.limb(*s.forearm, BodyPart::ForeArm, wrist, 0.5, 1.0, kHalfAxial, 0.021, 0.021);
  // The hand: its axis towards the farthest finger end, else the forearm's direction.
  Eigen::Vector3d axis = (wrist - position(l, *s.forearm)).normalized();
  if (const std::optional<Eigen::Vector3d> end = farthest_descendant(l, *s.hand)) {
    axis = (*end - wrist).normalized();
  }
  // Palm thickness across the direction (up or left–right) the hand is most orthogonal to, as
  // palms face down in a T- or A-pose and inwards with the arms hanging.
  const Eigen::Vector3d thick =
      std::abs(axis.dot(l.up)) < std::abs(axis.dot(l.lateral)) ? l.up : l.lateral;
  const Eigen::Vector3d breadth = axis.cross(thick);
  b.add(*s.hand, BodyPart::Hand, wrist + 0.030 * h * axis, axis, 0.030 * h, 0.025, 0.012, breadth);
  // Fingers on the first finger bone below the wrist (the middle finger where named), thumb on
  // the first thumb bone.
  std::optional<int> finger, thumb;
  for (int j = *s.hand + 1; j < character.skeleton.size(); ++j) {
    if (!character.is_bone[j] || !character.skeleton.is_ancestor(*s.hand, j)) continue;
    const bool middle =
        lower_name(character.skeleton.joints[j].name).find("mid") != std::string::npos;
    const int parent = character.skeleton.joints[j].parent;
    const bool base = parent < 0 || l.part[parent] != BodyPart::Finger;
    if (l.part[j] == BodyPart::Finger && base && (!finger || middle)) {
      if (!finger ||
          lower_name(character.skeleton.joints[*finger].name).find("mid") == std::string::npos) {
        finger = j;
      }
    }
    if (l.part[j] == BodyPart::Thumb && !thumb) thumb = j;
  }
  const Eigen::Vector3d knuckles = wrist + 0.058 * h * axis;
  b.add(finger ? *finger : *s.hand, BodyPart::Finger, knuckles + 0.026 * h * axis, axis, 0.028 * h,
        0.022, 0.008, breadth);
  if (thumb) {
    if (const std::optional<Eigen::Vector3d> end = farthest_descendant(l, *thumb)) {
      const Eigen::Vector3d base = position(l, *thumb);
      const Eigen::Vector3d dir = (*end - base).normalized();
      b.add(*thumb, BodyPart::Thumb, base + 0.02 * h * dir, dir, 0.022 * h, 0.010, 0.010, breadth);
    }
  }
}

void add_leg(const Layout& l, const Side& s, double h, Builder& b) {
  if (s.thigh && s.shin) {
    const Eigen::Vector3d knee = position(l, *s.shin);
    // Two thighs side by side fit between the hip joints with 20 % to spare (u: the inner thighs
    // touch and compress; a full-width medial side makes every stride a collision).
    double hips = 0.049;
    if (l.left.thigh && l.right.thigh) {
      hips = 0.5 * (position(l, *l.left.thigh) - position(l, *l.right.thigh)).dot(l.lateral) / h;
    }
    b.limb(*s.thigh, BodyPart::Thigh, knee, 0.0, 0.5, kHalfAxial,
           std::clamp(0.8 * hips, 0.5 * 0.049, 0.049), 0.064);
    b.limb(*s.thigh, BodyPart::Thigh, knee, 0.5, 1.0, kHalfAxial, 0.040, 0.044);
  }
  if (!s.shin || !s.foot) return;
  const Eigen::Vector3d ankle = position(l, *s.foot);
  b.limb(*s.shin, BodyPart::Shin, ankle, 0.0, 0.5, kHalfAxial, 0.036, 0.036);
  b.limb(*s.shin, BodyPart::Shin, ankle, 0.5, 1.0, kHalfAxial, 0.026, 0.026);
  // The foot from the heel to the ball.
  const std::optional<Eigen::Vector3d> ball = foot_ball(l, s);
  if (!ball) return;
  Eigen::Vector3d forward = *ball - ankle;
  forward -= forward.dot(l.up) * l.up;
  if (!(forward.norm() > 0)) return;
  forward.normalize();
  const Eigen::Vector3d heel = ankle + (*ball - ankle).dot(l.up) * l.up - 0.038 * h * forward;
  b.add(*s.foot, BodyPart::Foot, 0.5 * (heel + *ball), *ball - heel, 0.55 * (*ball - heel).norm(),
        0.025, 0.020, l.lateral);
  if (s.toe) {
    std::optional<Eigen::Vector3d> tip = farthest_descendant(l, *s.toe);
    if (!tip) tip = *ball + 0.04 * h * forward;
    b.add(*s.toe, BodyPart::Toe, 0.5 * (*ball + *tip), *tip - *ball, 0.55 * (*tip - *ball).norm(),
          0.027, 0.012, l.lateral);
  }
}

}  // namespace

HumanCheck is_human_skeleton(const Character& character) {
  const Layout l = read_layout(character);
  HumanCheck h;
  auto need = [&](bool found, const char* what) {
    if (found) {
      ++h.parts_found;
    } else {
      h.missing += (h.missing.empty() ? "" : ", ") + std::string(what);
    }
  };
  need(l.head.has_value(), "head");
  need(l.torso.has_value(), "trunk (pelvis, spine or chest)");
  need(l.left.upper_arm.has_value(), "left upper arm");
  need(l.right.upper_arm.has_value(), "right upper arm");
  need(l.left.forearm.has_value(), "left forearm");
  need(l.right.forearm.has_value(), "right forearm");
  need(l.left.thigh.has_value(), "left thigh");
  need(l.right.thigh.has_value(), "right thigh");
  need(l.left.shin.has_value(), "left shin");
  need(l.right.shin.has_value(), "right shin");
  h.human = h.parts_found == kHumanParts;
  return h;
}

StatureEstimate estimate_stature(const Character& character) {
  return stature_of(read_layout(character));
}

BodyModel build_body_model(const Character& character, const BodyMeasurements& measurements) {
  BodyModel model;
  model.human = is_human_skeleton(character);
  const Layout l = read_layout(character);
  if (model.human.human) {
    model.stature = stature_of(l);
    model.height = measurements.height > 0 ? measurements.height : model.stature.height;
  }
  if (!model.human.human || !(model.height > 0)) {
    model.rig = build_segment_rig(character);
    model.rig.warnings.push_back(
        "not a human skeleton (" + std::to_string(model.human.parts_found) + " of " +
        std::to_string(kHumanParts) + " human parts; missing: " + model.human.missing +
        "): the generic segment rig, sized by the skeleton's extent, not a body");
    return model;
  }
  const double h = model.height;
  Builder b(character, l, h, measurements);
  add_torso(character, l, h, b);
  add_head_and_neck(character, l, h, b);
  add_arm(character, l, l.left, h, b);
  add_arm(character, l, l.right, h, b);
  add_leg(l, l.left, h, b);
  add_leg(l, l.right, h, b);
  // Bones of no human part (props, tails) keep the generic segment ellipsoid.
  for (const RigEllipsoid& e : build_segment_rig(character).ellipsoids) {
    if (l.part[e.joint] == BodyPart::Other && b.count_[e.joint] == 0) {
      b.rig.ellipsoids.push_back(e);
      ++b.count_[e.joint];
    }
  }
  model.rig = std::move(b.rig);
  model.rig.body_model = true;
  return model;
}

}  // namespace ovoid::anim
