// A small BVH clip whose colliding and clean versions differ only in how far the arms swing, for
// the CLI tests of `ovoid check`, `ovoid diff` and `check --baseline` (tests/cli/).
#pragma once

#include <string>

namespace ovoid::test {

/// Hips, spine, head and two arms (BVH root position channels replace the root OFFSET). The arms
/// swing down by 110° over 5 frames, into the torso (colliding) or by 20° (clean).
inline std::string swing_clip(bool colliding) {
  std::string text =
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition "
      "Zrotation Xrotation Yrotation\n"
      " JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
      "  JOINT Head\n  {\n   OFFSET 0 50 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   End "
      "Site\n   {\n    OFFSET 0 20 0\n   }\n  }\n"
      "  JOINT LeftArm\n  {\n   OFFSET 25 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   "
      "End Site\n   {\n    OFFSET 50 0 0\n   }\n  }\n"
      "  JOINT RightArm\n  {\n   OFFSET -25 45 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n   "
      "End Site\n   {\n    OFFSET -50 0 0\n   }\n  }\n"
      " }\n}\nMOTION\nFrames: 5\nFrame Time: 0.1\n";
  for (int f = 0; f < 5; ++f) {
    // LeftArm Z rotation goes from 0 down to -110 degrees (towards the hips), RightArm mirrored.
    const double z = colliding ? -110.0 * f / 4 : -20.0 * f / 4;
    text +=
        "0 0 0 0 0 0 0 0 0 0 0 0 " + std::to_string(z) + " 0 0 " + std::to_string(-z) + " 0 0\n";
  }
  return text;
}

}  // namespace ovoid::test
