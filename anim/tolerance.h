// ovoid::anim tolerance — how deep a penetration must be to count as a collision.
//
// A real body is soft: skin and muscle compress where limbs meet (an arm hanging against the
// chest, the thighs of a standing person), so a shallow interpenetration of body proxies is a
// contact, not an animation error. Penetrations deeper than the tolerance D are collisions (exit
// 1); touching pairs and shallower penetrations are contacts (reported, exit 0).
//
// The default is 1 cm of compression on a 1.75 m body (kContactDepthFraction of the stature):
// no published value of contact compression depth was found (../shared/BODY.md §4); the nearest
// measured proxy, the spreading of the hips when sitting (3.4 cm mean in ANSUR II men), bounds it
// from above, and 1 cm keeps a hand pressed into a hip a contact while a hand through a torso
// (several cm) is a collision. When the scene's units are known (m, cm, mm, in, ft) D is 1 cm in
// those units; otherwise D = kContactDepthFraction × the largest character's size (the extent of
// its rest-pose joints, times its placement scale), and the report says which.
#pragma once

#include <optional>
#include <string>

#include "anim/scene.h"

namespace ovoid::anim {

/// The default tolerance as a fraction of a character's stature: 1 cm on a 1.75 m body.
inline constexpr double kContactDepthFraction = 0.01 / 1.75;

struct Tolerance {
  double depth = 0.0;  ///< file units
  std::string origin;  ///< how it was chosen, for the report
};

/// Metres per unit for a units label ("m", "cm", "mm", "in", "ft" and their long names), or
/// nullopt for an unknown or empty label.
std::optional<double> metres_per_unit(const std::string& units);

/// The default tolerance of a scene (see above). Precondition: the scene has characters.
Tolerance default_tolerance(const Scene& scene);

}  // namespace ovoid::anim
