// ovoid's BVH reader (anim/bvh.h, issue 15) against an independent double-precision reference:
// this file parses the BVH text on its own (std::istringstream tokens, std::stod), builds each
// joint's world matrix from explicit elemental rotation matrices (BVH: R = R_first · R_second ·
// R_third in the order of the CHANNELS line, acting on column vectors; position channels replace
// the OFFSET's coordinates) and compares every joint's world position at every frame with
// ovoid's import_character → sample → forward_kinematics. Within 1e-12 of the body's size on the
// shared CMU and boxing clips (assimp's single-precision route was ~3e-6), and on a constructed
// file with the quirks: channel orders per joint, six channels on a non-root joint with the
// rotations first, a joint with position channels only, a CHANNELS line after a child joint, a
// byte order mark and CR-only line ends.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "anim/bvh.h"
#include "anim/clip.h"
#include "anim/import.h"
#include "anim/skeleton.h"
#include "core/error.h"
#include "tests/support/shared_data.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;

constexpr ovoid::test::TempDir kTmp{"bvh-reader"};

/// The reference: joints (End Sites named as ovoid and assimp name them) and world positions.
struct RefJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;
  int column = 0;
};

struct RefClip {
  std::vector<RefJoint> joints;
  int frames = 0;
  double frame_time = 0.0;
  std::vector<std::vector<double>> rows;
};

class RefParser {
 public:
  explicit RefParser(std::string text) {
    for (char& c : text) {
      if (c == '\r') c = '\n';  // CR, CRLF and LF all end lines; only tokens matter here
    }
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    in_.str(text);
  }

  RefClip parse() {
    RefClip clip;
    REQUIRE(word() == "HIERARCHY");
    REQUIRE(word() == "ROOT");
    joint(clip, -1);
    REQUIRE(word() == "MOTION");
    REQUIRE(word() == "Frames:");
    clip.frames = std::stoi(word());
    REQUIRE(word() == "Frame");
    REQUIRE(word() == "Time:");
    clip.frame_time = std::stod(word());
    int columns = 0;
    for (RefJoint& j : clip.joints) {  // a row lists the joints' channels in the joints' order
      j.column = columns;
      columns += static_cast<int>(j.channels.size());
    }
    for (int f = 0; f < clip.frames; ++f) {
      std::vector<double> row(columns);
      for (double& v : row) v = std::stod(word());
      clip.rows.push_back(row);
    }
    return clip;
  }

 private:
  std::string word() {
    std::string w;
    in_ >> w;
    return w;
  }

  void joint(RefClip& clip, int parent) {
    const int self = static_cast<int>(clip.joints.size());
    clip.joints.push_back({word(), parent, {}, {}, 0});
    REQUIRE(word() == "{");
    for (std::string w = word(); w != "}"; w = word()) {
      if (w == "OFFSET") {
        for (int k = 0; k < 3; ++k) clip.joints[self].offset[k] = std::stod(word());
      } else if (w == "CHANNELS") {
        const int n = std::stoi(word());
        for (int k = 0; k < n; ++k) clip.joints[self].channels.push_back(word());
      } else if (w == "JOINT") {
        joint(clip, self);
      } else {
        REQUIRE(w == "End");
        REQUIRE(word() == "Site");
        REQUIRE(word() == "{");
        RefJoint site{"EndSite_" + clip.joints[self].name, self, {}, {}, 0};
        REQUIRE(word() == "OFFSET");
        for (int k = 0; k < 3; ++k) site.offset[k] = std::stod(word());
        REQUIRE(word() == "}");
        clip.joints.push_back(site);
      }
    }
  }

  std::istringstream in_;
};

Eigen::Matrix3d elemental(char axis, double degrees) {
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  if (axis == 'X') m << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 'Y') m << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 'Z') m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}

/// World positions of every joint at frame f.
std::vector<Eigen::Vector3d> reference_positions(const RefClip& clip, int f) {
  std::vector<Eigen::Matrix3d> rotation(clip.joints.size());
  std::vector<Eigen::Vector3d> position(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const RefJoint& joint = clip.joints[j];
    Eigen::Vector3d t = joint.offset;
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      const std::string& name = joint.channels[c];
      const double v = clip.rows[f][joint.column + c];
      const int axis = name[0] - 'X';
      if (name.find("position") != std::string::npos) {
        t[axis] = v;
      } else {
        r = r * elemental(name[0], v);
      }
    }
    if (joint.parent < 0) {
      rotation[j] = r;
      position[j] = t;
    } else {
      rotation[j] = rotation[joint.parent] * r;
      position[j] = position[joint.parent] + rotation[joint.parent] * t;
    }
  }
  return position;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The largest distance between ovoid's joint positions and the reference's over every frame
/// and joint, over the body's size (the diagonal of the box of all positions over the clip).
double relative_fk_error(const std::string& path) {
  const RefClip ref = RefParser(read_text(path)).parse();
  const ovoid::anim::Character c = ovoid::anim::import_character(path);
  REQUIRE(c.skeleton.size() == static_cast<int>(ref.joints.size()));
  for (size_t j = 0; j < ref.joints.size(); ++j) {
    REQUIRE(c.skeleton.joints[j].name == ref.joints[j].name);
    REQUIRE(c.skeleton.joints[j].parent == ref.joints[j].parent);
  }
  const ovoid::anim::Clip& clip = c.clips.at(0);
  REQUIRE(clip.frame_count() == ref.frames);
  Eigen::AlignedBox3d box;
  double error = 0.0;
  for (int f = 0; f < ref.frames; ++f) {
    const std::vector<Eigen::Vector3d> want = reference_positions(ref, f);
    const ovoid::anim::Pose pose = ovoid::anim::sample(c.skeleton, clip, clip.start + f / clip.fps);
    const std::vector<Eigen::Affine3d> world = ovoid::anim::forward_kinematics(c.skeleton, pose);
    for (size_t j = 0; j < want.size(); ++j) {
      box.extend(want[j]);
      error = std::max(error, (world[j].translation() - want[j]).norm());
    }
  }
  return error / box.diagonal().norm();
}

}  // namespace

TEST_CASE("BVH forward kinematics equals a double-precision reference to 1e-12 of the size",
          "[anim][bvh][data]") {
  for (const char* name : {"cmu_01_01_forward_jumps.bvh", "cmu_131_01_mj_start_walk_stop.bvh",
                           "cmu_131_02_mj_start_walk_stop.bvh", "cmu_60_10_salsa_lead_scaled.bvh",
                           "cmu_61_10_salsa_follow_scaled.bvh", "boxing_toes.bvh"}) {
    const std::string path = ovoid::test::shared_data(name);
    const double error = relative_fk_error(path);
    CAPTURE(name, error);
    WARN(name << ": largest joint position error " << error << " of the body size");
    CHECK(error <= 1e-12);
  }
}

TEST_CASE("the BVH reader's quirks match the reference: orders, six channels, positions only",
          "[anim][bvh]") {
  // Root: positions then ZXY. Spine: six channels with the rotations first (YXZ) and the
  // positions after. Arm: a CHANNELS line after its child joint (the row still lists Arm's values
  // before Hand's). Hand: XYZ. Slide: position channels only (honoured; assimp ignored them on a
  // joint without six channels). A byte order mark and CR-only line ends.
  const std::string text =
      "\xEF\xBB\xBFHIERARCHY\rROOT Hips\r{\r OFFSET 0.1 0.2 0.3\r"
      " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r"
      " JOINT Spine\r {\r  OFFSET 0 1.25 0\r"
      "  CHANNELS 6 Yrotation Xrotation Zrotation Xposition Yposition Zposition\r"
      "  JOINT Arm\r  {\r   OFFSET 0.5 0 0\r"
      "   JOINT Hand\r   {\r    OFFSET 0.75 0 0\r    CHANNELS 3 Xrotation Yrotation Zrotation\r"
      "    End Site\r    {\r     OFFSET 0.2 0 0\r    }\r   }\r"
      "   CHANNELS 3 Zrotation Yrotation Xrotation\r  }\r }\r"
      " JOINT Slide\r {\r  OFFSET 0 -1 0\r  CHANNELS 3 Zposition Xposition Yposition\r"
      "  End Site\r  {\r   OFFSET 0 -0.5 0\r  }\r }\r}\r"
      "MOTION\rFrames: 3\rFrame Time: 0.0083333\r"
      "1.5 0.9 -2.25 10 20 30 5 -15 25 0.01 1.3 -0.02 33 -47 12.5 90 45 -30 0.3 0.1 -0.2\r"
      "1.6 0.95 -2.2 -170 89.9 179 45 45 45 0.03 1.2 0.01 -90 90 -90 0.1 0.2 0.3 0.31 0.11 -0.21\r"
      "1.7 1.0 -2.1 359 -361 720 0 0 0 0 0 0 1e-3 -1e-3 2.5e1 12 13 14 0.32 0.12 -0.22\r";
  const std::string path = kTmp.write("quirks.bvh", text);
  CHECK(relative_fk_error(path) <= 1e-12);
  const ovoid::anim::Character c = ovoid::anim::import_character(path);
  CHECK(c.clips.at(0).fps == 120.0);  // 0.0083333 is 1/120 to its digits (frame_rate_of)
  CHECK(c.clips.at(0).name == "Motion");
  // The positions of Slide (channels Z, X, Y) are read: frame 0 has Z 0.3, X 0.1, Y -0.2.
  const ovoid::anim::Pose pose = ovoid::anim::sample(c.skeleton, c.clips[0], 0.0);
  CHECK(pose[*c.skeleton.find_joint("Slide")].translation.isApprox(Eigen::Vector3d(0.1, -0.2, 0.3),
                                                                   1e-15));
  CHECK(c.is_end_site[*c.skeleton.find_joint("EndSite_Hand")]);
  CHECK_FALSE(c.is_end_site[*c.skeleton.find_joint("Hand")]);
  CHECK(c.is_bone[*c.skeleton.find_joint("Hand")]);
}

TEST_CASE("a BVH joint that lists a channel twice, or two CHANNELS lines, is an error naming it",
          "[anim][bvh]") {
  const auto bvh = [](const std::string& channels) {
    return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n " + channels +
           "\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n"
           "0 0 0\n";
  };
  const std::string twice =
      kTmp.write("twice.bvh", bvh("CHANNELS 3 Xrotation Yrotation Xrotation"));
  CHECK_THROWS_WITH(ovoid::anim::import_character(twice),
                    Catch::Contains("twice.bvh:5: field 'Hips.CHANNELS'") &&
                        Catch::Contains("'Xrotation' listed twice"));
  const std::string two_lines =
      kTmp.write("two_lines.bvh", bvh("CHANNELS 2 Xrotation Yrotation\n CHANNELS 1 Zrotation"));
  CHECK_THROWS_WITH(ovoid::anim::import_character(two_lines),
                    Catch::Contains("two_lines.bvh:6: field 'Hips.CHANNELS'") &&
                        Catch::Contains("a second CHANNELS line"));
}
