#include "anim/tolerance.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

#include "anim/body_model.h"

namespace ovoid::anim {

std::optional<double> metres_per_unit(const std::string& units) {
  std::string u;
  for (char ch : units) u += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const std::map<std::string, double> known = {{"m", 1.0},
                                                      {"metre", 1.0},
                                                      {"metres", 1.0},
                                                      {"meter", 1.0},
                                                      {"meters", 1.0},
                                                      {"cm", 0.01},
                                                      {"centimetre", 0.01},
                                                      {"centimetres", 0.01},
                                                      {"centimeter", 0.01},
                                                      {"centimeters", 0.01},
                                                      {"mm", 0.001},
                                                      {"millimetre", 0.001},
                                                      {"millimetres", 0.001},
                                                      {"millimeter", 0.001},
                                                      {"millimeters", 0.001},
                                                      {"in", 0.0254},
                                                      {"inch", 0.0254},
                                                      {"inches", 0.0254},
                                                      {"ft", 0.3048},
                                                      {"foot", 0.3048},
                                                      {"feet", 0.3048}};
  const auto it = known.find(u);
  if (it == known.end()) return std::nullopt;
  return it->second;
}

Tolerance default_tolerance(const Scene& scene) {
  char text[160];
  if (const std::optional<double> metres = metres_per_unit(scene.units)) {
    const double depth = 0.01 / *metres;
    std::snprintf(text, sizeof text, "1 cm of skin compression, in the scene's units '%s'",
                  scene.units.c_str());
    return {depth, text};
  }
  // A human skeleton's stature is estimated from its own segments (body_model.h); anything else
  // is measured by the extent of its rest-pose joints.
  double size = 0.0;
  bool stature = false;
  for (const SceneCharacter& c : scene.characters) {
    double s = character_size(c.character);
    if (is_human_skeleton(c.character).human) {
      const double h = estimate_stature(c.character).height;
      if (h > 0) s = h, stature = true;
    }
    size = std::max(size, s * c.scale);
  }
  const double depth = kContactDepthFraction * size;
  std::snprintf(text, sizeof text,
                "units unknown: 1 cm on a 1.75 m body, 1/175 of the character's %s of %.6g "
                "file units",
                stature ? "estimated stature" : "size", size);
  return {depth, text};
}

}  // namespace ovoid::anim
