// ovoid::anim::build_body_model — ellipsoids sized like a human body, for skeletons without a mesh
// (BVH, and glTF/FBX without a skin).
//
// What is computed: for a human skeleton (is_human_skeleton), a rig whose ellipsoids follow a
// mean adult body. Lengths along a segment come from the skeleton's OWN segments (joint to joint
// in the rest pose); cross-sections are fractions of the stature H, from the ANSUR II survey
// (Gordon et al. 2014, NATICK/TR-15/007; the per-subject ratios /H of /work/shared/BODY.md §2 and
// the semi-axes of §4, men's means). Everything is in file units: the same skeleton scaled by k
// gives every centre and radius times k, whatever the units (cm, m, inches, CMU's 1/0.45 inch).
//
// Stature (estimate_stature): the median of three estimates, each robust to a different quirk:
//   legs    (hip→knee + knee→ankle) / 0.491  [W] Drillis & Contini via Winter 2009 Fig 4.1:
//           thigh .245 H + shank .246 H, joint centre to joint centre, the mean of both legs;
//   arms    (shoulder→elbow + elbow→wrist) / 0.332  [W] upper arm .186 H + forearm .146 H;
//   extent  lowest foot/toe point to the head top along the trunk's up direction, the head top
//           being the head joint plus max(its own segment, 0.09 H_legs) — a lower bound of H when
//           the toes sit above the floor.
// With one chain odd (CMU's short humeri, a head end site below the vertex) the median follows the
// other two. BodyMeasurements::height replaces the estimate.
//
// Ellipsoids (first semi-axis along the segment, second left–right, third front–back where the
// part has a front; "#k" names a bone's k-th extra ellipsoid as elsewhere):
//   head     1 on the head joint: lateral .044 H, front–back .057 H, vertical .065 H [A §4], its
//            top at the head top;
//   neck     1 per neck bone: r .036 H [A neck circ./2π], along the bone;
//   torso    3, placed along the trunk from P (between the hip joints) to the shoulder joints'
//            level (length T, ≈ .288 H [W]): pelvis centred on P (lateral .099, front–back .070,
//            vertical .21 T ≈ .061 H), abdomen (.093, .068, .17 T), thorax (.082, .072, .314 T:
//            suprasternale to the 10th rib is .181 H of .288 H [A]); the pelvis rides the trunk's
//            root bone, abdomen and thorax the spine bone below their centre. Their breadths are
//            ANSUR's, but no wider than the skeleton's own frame allows: a hanging arm passes
//            through the shoulder joint, so thorax / abdomen / pelvis end at the shoulder joints'
//            half-width minus the upper arm's / proximal forearm's / distal forearm's radius
//            (arms at rest touch the trunk, BODY.md §4), the pelvis also at most .049 H outside
//            the hip joints; never below half of ANSUR's breadth;
//   clavicle 1: r .025 H (u: the trapezius over the clavicle);
//   arms     upper arm 1 (r .032 H, semi-axis 0.6 L: [A] flexed biceps, an upper bound); forearm 2
//            (r .028 H and .021 H, each 0.35 L over its half: tapering to the wrist, .016 H);
//   hand     palm 1 on the wrist bone (.025 H breadth, .012 H thick u, .030 H long) and fingers 1
//            on the first finger bone or the hand (.022 H, .008 H u, .028 H), thumb 1 on a thumb
//            bone (r .010 H u): hand length .110 H, breadth .050 H [A];
//   legs     thigh 2 (proximal: lateral .049 H = hip breadth / 4, at most 0.8 of the hip joints'
//            half-distance so that two thighs side by side fit between the hip joints (u), front–
//            back .064 H keeping the max girth; distal .040 / .044 H, lower-thigh circ. [A]);
//            shank 2 (r .036 H calf, .026 H tapering to the ankle's .021 H);
//   feet     foot 1 from the heel (.038 H behind the ankle at the ball's height, u) to the ball
//            (the toe joint): lateral .025 H (an ellipsoid is widest at its middle, the foot at
//            the ball: [A] .029 H there), thick .020 H [A §4]; toe 1 (.027 H, .012 H).
// Bones of no listed part (a prop, a tail) get the generic segment ellipsoid (rig.h); hip-side
// bones (CMU's LHipJoint), zero-length joints and spine bones between the torso pieces get none.
#pragma once

#include <string>
#include <vector>

#include "anim/import.h"
#include "anim/rig.h"

namespace ovoid::anim {

/// Whether a skeleton has the human parts the body model sizes from: a head, a trunk (pelvis,
/// spine or chest joint) and, on each side, an upper arm, forearm, thigh and shin — the 10 parts
/// body_part() recognises (rig.h). A quadruped, a robot arm or a prop rig misses some.
struct HumanCheck {
  bool human = false;
  int parts_found = 0;  ///< of kHumanParts
  std::string missing;  ///< "left forearm, right shin" (empty when human)
};
inline constexpr int kHumanParts = 10;
HumanCheck is_human_skeleton(const Character& character);

/// The stature estimate (file units) and its three ingredients (0 when unavailable).
struct StatureEstimate {
  double height = 0.0;
  double from_legs = 0.0;
  double from_arms = 0.0;
  double from_extent = 0.0;
};
/// Precondition: is_human_skeleton(character).human (else every field may be 0).
StatureEstimate estimate_stature(const Character& character);

struct BodyModel {
  Rig rig;  ///< rig.body_model: true for the body model, false for the generic fallback
  HumanCheck human;
  StatureEstimate stature;
  double height = 0.0;  ///< the stature used (measurements.height or the estimate), file units
};

/// The body model of a character; the generic segment rig (build_segment_rig) and a warning in
/// rig.warnings when the skeleton is not human.
BodyModel build_body_model(const Character& character, const BodyMeasurements& measurements = {});

}  // namespace ovoid::anim
