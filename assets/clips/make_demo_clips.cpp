// Writes the demo's humanoid clips and scenes, and the results they must give, computed here
// without ovoid's classifier:
//   demo_arm_swing.bvh/.json  the right arm swings inward and back: its forearm enters the torso
//   demo_clap.bvh/.json       both arms reach forward and swing together: the hands meet
//   demo_walk.bvh/.json       a walk cycle with no contact
//   demo_expected.json        per clip the colliding pairs and their frame intervals
// Usage: make_demo_clips OUT_DIR   (the committed files are its output for assets/clips)
//
// The humanoid (cm, y up, x to its left, z forward) carries one ellipsoid per bone, spelled out
// in the scenes. Its shapes are chosen so that every pair's state in every frame is decided by a
// closed-form test:
//   - spheres (upper arms, hands) against spheres: |c1 - c2| <= r1 + r2;
//   - a sphere against an ellipsoid: the distance from the centre to the ellipsoid (the root of
//     Σ (r_i p_i / (r_i² + t))² = 1, a monotone equation in t, solved by bisection) <= r;
//   - the forearm against the torso: the forearm's ellipsoid is the torso's scaled by k = 0.3 and
//     stays aligned with it (the elbow undoes the shoulder's rotation), and c + kE meets E iff
//     c ∈ (1 + k)E, i.e. |D⁻¹ Rᵀ c| <= 1 + k;
//   - any other pair must be proved apart by disjoint tight boxes or enclosing spheres (or proved
//     overlapping by core spheres, for the rest pose); if neither proof applies the generator
//     stops, so the expected results never rest on ovoid's own classifier.
// Each decisive value must clear its threshold by 1e-4 (relative): the BVH angles are written
// with 6 decimals and read by assimp in single precision.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Bone {
  std::string name;
  int parent;
  Vector3d offset;
  Vector3d center;            // ellipsoid centre in the bone frame
  Vector3d radii;             // axes aligned with the bone frame
  Vector3d end;               // End Site offset (zero when the bone has children)
  std::string order = "ZXY";  // the BVH rotation channel order
};

constexpr double kForearmScale = 0.3;
const Vector3d kTorsoRadii(15, 30, 10);

std::vector<Bone> humanoid() {
  const Vector3d none = Vector3d::Zero();
  const Vector3d fore = kForearmScale * kTorsoRadii;
  return {
      {"Hips", -1, {0, 100, 0}, {0, 0, 0}, {16, 12, 11}, none},
      {"Spine", 0, {0, 10, 0}, {0, 25, 0}, kTorsoRadii, none},
      {"Head", 1, {0, 60, 0}, {0, 12, 0}, {9, 12, 10}, {0, 24, 0}},
      {"RightArm", 1, {-23, 50, 0}, {0, -12, 0}, {5, 5, 5}, none, "YXZ"},
      {"RightForeArm", 3, {0, -24, 0}, {0, -11, 0}, fore, none},
      {"RightHand", 4, {0, -22, 0}, {0, -4.5, 0}, {4.5, 4.5, 4.5}, {0, -9, 0}},
      {"LeftArm", 1, {23, 50, 0}, {0, -12, 0}, {5, 5, 5}, none, "YXZ"},
      {"LeftForeArm", 6, {0, -24, 0}, {0, -11, 0}, fore, none},
      {"LeftHand", 7, {0, -22, 0}, {0, -4.5, 0}, {4.5, 4.5, 4.5}, {0, -9, 0}},
      {"RightUpLeg", 0, {-10, -5, 0}, {0, -22.5, 0}, {6.5, 24, 6.5}, none},
      {"RightLeg", 9, {0, -45, 0}, {0, -22.5, 0}, {5, 23, 5}, none},
      {"RightFoot", 10, {0, -45, 0}, {0, -3, 6}, {4.5, 4, 11}, {0, -5, 15}},
      {"LeftUpLeg", 0, {10, -5, 0}, {0, -22.5, 0}, {6.5, 24, 6.5}, none},
      {"LeftLeg", 12, {0, -45, 0}, {0, -22.5, 0}, {5, 23, 5}, none},
      {"LeftFoot", 13, {0, -45, 0}, {0, -3, 6}, {4.5, 4, 11}, {0, -5, 15}},
  };
}

/// Per frame, per bone: Euler angles in degrees about x, y, z, composed in the bone's channel order
/// (BVH "Zrotation Xrotation Yrotation" is R = Rz Rx Ry). The arms use Y X Z, so that a yaw swings
/// an arm that points forward (the file mixes rotation orders, as CMU's 3ds Max exports do).
/// Values are rounded to what the BVH text holds.
using Frame = std::vector<Vector3d>;

double rounded(double degrees) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", degrees);
  return std::atof(text);
}

int axis_index(char axis) {
  return axis - 'X';
}

Matrix3d rotation(const std::string& order, const Vector3d& xyz) {
  const double d = M_PI / 180;
  Matrix3d r = Matrix3d::Identity();
  for (char axis : order) {
    r = r * Eigen::AngleAxisd(xyz(axis_index(axis)) * d, Vector3d::Unit(axis_index(axis)))
                .toRotationMatrix();
  }
  return r;
}

struct Placed {
  Vector3d center;
  Matrix3d axes;  // columns: the ellipsoid's axes in the world
  Vector3d radii;
  bool sphere() const { return radii(0) == radii(1) && radii(1) == radii(2); }
};

std::vector<Placed> pose(const std::vector<Bone>& bones, const Frame& frame) {
  std::vector<Matrix3d> r(bones.size());
  std::vector<Vector3d> t(bones.size());
  std::vector<Placed> placed;
  for (size_t j = 0; j < bones.size(); ++j) {
    const Matrix3d local = rotation(bones[j].order, frame[j]);
    if (bones[j].parent < 0) {
      r[j] = local;
      t[j] = bones[j].offset;
    } else {
      r[j] = r[bones[j].parent] * local;
      t[j] = t[bones[j].parent] + r[bones[j].parent] * bones[j].offset;
    }
    placed.push_back({t[j] + r[j] * bones[j].center, r[j], bones[j].radii});
  }
  return placed;
}

[[noreturn]] void fail(const std::string& why) {
  std::cerr << "make_demo_clips: " << why << "\n";
  std::exit(1);
}

/// value compared with threshold: true when value <= threshold, with the decisive margin checked.
bool at_most(double value, double threshold, const std::string& what) {
  if (std::abs(value - threshold) <= 1e-4 * std::abs(threshold))
    fail(what + ": too close to tangency");
  return value <= threshold;
}

/// Distance from point p to the ellipsoid (0 inside).
double point_distance(const Placed& e, const Vector3d& world_point) {
  const Vector3d p = e.axes.transpose() * (world_point - e.center);
  const Vector3d r = e.radii;
  auto level = [&](double t) {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += std::pow(r(i) * p(i) / (r(i) * r(i) + t), 2);
    return s;
  };
  if (level(0) <= 1) return 0.0;
  double lo = 0, hi = p.norm() * r.maxCoeff() + 1;
  for (int i = 0; i < 200; ++i) {  // bisection: level decreases in t
    const double mid = 0.5 * (lo + hi);
    (level(mid) > 1 ? lo : hi) = mid;
  }
  Vector3d x;
  for (int i = 0; i < 3; ++i) x(i) = r(i) * r(i) * p(i) / (r(i) * r(i) + hi);
  return (p - x).norm();
}

Vector3d box_half(const Placed& e) {
  Vector3d h;
  for (int i = 0; i < 3; ++i) {
    double s = 0;
    for (int j = 0; j < 3; ++j) s += std::pow(e.axes(i, j) * e.radii(j), 2);
    h(i) = std::sqrt(s);
  }
  return h;
}

/// The pair's state: true when the ellipsoids meet. Stops when no closed-form test decides.
bool collide(const Placed& a, const Placed& b, const std::string& what) {
  if (a.sphere() && b.sphere())
    return at_most((a.center - b.center).norm(), a.radii(0) + b.radii(0), what);
  if (a.sphere()) return at_most(point_distance(b, a.center), a.radii(0), what);
  if (b.sphere()) return at_most(point_distance(a, b.center), b.radii(0), what);
  const double k = b.radii(0) / a.radii(0);
  if ((b.radii - k * a.radii).norm() < 1e-12 * b.radii.norm() && (a.axes - b.axes).norm() < 1e-5) {
    const Vector3d u = (a.axes.transpose() * (b.center - a.center)).cwiseQuotient(a.radii);
    return at_most(u.norm(), 1 + k, what);
  }
  const Vector3d d = (a.center - b.center).cwiseAbs(), h = box_half(a) + box_half(b);
  if ((d.array() > h.array() * (1 + 1e-4)).any()) return false;
  if ((a.center - b.center).norm() > (a.radii.maxCoeff() + b.radii.maxCoeff()) * (1 + 1e-4))
    return false;
  if ((a.center - b.center).norm() < (a.radii.minCoeff() + b.radii.minCoeff()) * (1 - 1e-4))
    return true;
  fail(what + ": no closed-form test decides this pair; change the rig or the motion");
}

struct Clip {
  std::string name;
  std::vector<Frame> frames;
};

constexpr int kFrames = 61;  // 2 s at 30 fps
constexpr double kFps = 30;

Frame rest() {
  return Frame(humanoid().size(), Vector3d::Zero());
}

int bone(const std::string& name) {
  const std::vector<Bone> bones = humanoid();
  for (size_t j = 0; j < bones.size(); ++j) {
    if (bones[j].name == name) return static_cast<int>(j);
  }
  fail("no bone " + name);
}

/// 0 → 1 → 0 over the clip, linear in time.
double tent(int k) {
  return 1.0 - std::abs(k - (kFrames - 1) / 2.0) / ((kFrames - 1) / 2.0);
}

Clip arm_swing() {
  Clip clip{"demo_arm_swing", {}};
  for (int k = 0; k < kFrames; ++k) {
    Frame f = rest();
    const double phi = rounded(30.0 * tent(k));
    f[bone("RightArm")] = {0, 0, phi};       // inward (towards +x) about z
    f[bone("RightForeArm")] = {0, 0, -phi};  // the forearm stays upright
    clip.frames.push_back(f);
  }
  return clip;
}

Clip clap() {
  Clip clip{"demo_clap", {}};
  for (int k = 0; k < kFrames; ++k) {
    Frame f = rest();
    const double psi = rounded(26.0 * tent(k));
    // Arms straight forward (x -90: the arm's -y turns to +z), then swung in about y (R = Ry Rx).
    f[bone("RightArm")] = {-90, psi, 0};
    f[bone("LeftArm")] = {-90, -psi, 0};
    clip.frames.push_back(f);
  }
  return clip;
}

Clip walk() {
  Clip clip{"demo_walk", {}};
  for (int k = 0; k < kFrames; ++k) {
    Frame f = rest();
    const double w = 2 * M_PI * k / (kFrames - 1);
    const double swing = rounded(20 * std::sin(w)), knee = rounded(15 * (1 - std::cos(w)));
    f[bone("RightUpLeg")] = {swing, 0, 0};
    f[bone("LeftUpLeg")] = {-swing, 0, 0};
    f[bone("RightLeg")] = {knee, 0, 0};
    f[bone("LeftLeg")] = {rounded(15 * (1 + std::cos(w))), 0, 0};
    f[bone("RightArm")] = {rounded(-0.6 * swing), 0, 0};
    f[bone("LeftArm")] = {rounded(0.6 * swing), 0, 0};
    f[bone("Hips")] = {0, rounded(5 * std::sin(w)), 0};
    clip.frames.push_back(f);
  }
  return clip;
}

std::string bvh(const Clip& clip) {
  const std::vector<Bone> bones = humanoid();
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(6);
  out << "HIERARCHY\n";
  std::function<void(int, int)> write = [&](int j, int depth) {
    const std::string pad(2 * depth, ' ');
    out << pad << (j == 0 ? "ROOT " : "JOINT ") << bones[j].name << "\n" << pad << "{\n";
    out << pad << "  OFFSET " << bones[j].offset.x() << " " << bones[j].offset.y() << " "
        << bones[j].offset.z() << "\n";
    out << pad << "  CHANNELS " << (j == 0 ? "6 Xposition Yposition Zposition" : "3");
    for (char axis : bones[j].order) out << " " << axis << "rotation";
    out << "\n";
    bool child = false;
    for (size_t c = 0; c < bones.size(); ++c) {
      if (bones[c].parent == j) {
        write(static_cast<int>(c), depth + 1);
        child = true;
      }
    }
    if (!child) {
      out << pad << "  End Site\n"
          << pad << "  {\n"
          << pad << "    OFFSET " << bones[j].end.x() << " " << bones[j].end.y() << " "
          << bones[j].end.z() << "\n"
          << pad << "  }\n";
    }
    out << pad << "}\n";
  };
  write(0, 0);
  out.precision(10);
  out << "MOTION\nFrames: " << clip.frames.size() << "\nFrame Time: " << 1.0 / kFps << "\n";
  out.precision(6);
  // Channel order follows the hierarchy's depth-first order.
  std::vector<int> order;
  std::function<void(int)> visit = [&](int j) {
    order.push_back(j);
    for (size_t c = 0; c < bones.size(); ++c) {
      if (bones[c].parent == j) visit(static_cast<int>(c));
    }
  };
  visit(0);
  for (const Frame& f : clip.frames) {
    const char* sep = "";
    for (int j : order) {
      if (j == 0)
        out << bones[0].offset.x() << " " << bones[0].offset.y() << " " << bones[0].offset.z()
            << " ";
      for (char axis : bones[j].order) {
        out << sep << f[j](axis_index(axis));
        sep = " ";
      }
    }
    out << "\n";
  }
  return out.str();
}

std::string scene(const Clip& clip) {
  const std::vector<Bone> bones = humanoid();
  std::ostringstream out;
  out << "{\n  \"version\": 1,\n  \"units\": \"cm\",\n  \"characters\": [\n    {\n      \"name\": "
         "\"humanoid\",\n"
      << "      \"clip\": \"" << clip.name
      << ".bvh\",\n      \"generate_rig\": false,\n      \"ellipsoids\": {\n";
  for (size_t j = 0; j < bones.size(); ++j) {
    const Bone& b = bones[j];
    out << "        \"" << b.name << "\": { \"center\": [" << b.center.x() << ", " << b.center.y()
        << ", " << b.center.z() << "], \"rotation\": [1, 0, 0, 0], \"radii\": [" << b.radii.x()
        << ", " << b.radii.y() << ", " << b.radii.z() << "] }" << (j + 1 < bones.size() ? "," : "")
        << "\n";
  }
  out << "      }\n    }\n  ],\n  \"camera\": { \"preset\": \"front\" }\n}\n";
  return out.str();
}

/// The expected collisions of a clip: pairs (a < b by name) with their frame intervals.
std::string expected(const Clip& clip) {
  const std::vector<Bone> bones = humanoid();
  const int n = static_cast<int>(bones.size());
  // Pairs never checked: parent-child (every bone carries an ellipsoid) and the rest pose's.
  std::set<std::pair<int, int>> skipped;
  const std::vector<Placed> rest_pose = pose(bones, rest());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (bones[i].parent == j || bones[j].parent == i ||
          collide(rest_pose[i], rest_pose[j], "rest " + bones[i].name + "/" + bones[j].name)) {
        skipped.insert({i, j});
      }
    }
  }
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<int, int>>> intervals;
  for (int k = 0; k < static_cast<int>(clip.frames.size()); ++k) {
    const std::vector<Placed> placed = pose(bones, clip.frames[k]);
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (skipped.count({i, j})) continue;
        const std::string what =
            clip.name + " frame " + std::to_string(k) + " " + bones[i].name + "/" + bones[j].name;
        if (!collide(placed[i], placed[j], what)) continue;
        const auto key = std::minmax(bones[i].name, bones[j].name);
        auto& list = intervals[key];
        if (!list.empty() && list.back().second == k - 1) {
          list.back().second = k;
        } else {
          list.push_back({k, k});
        }
      }
    }
  }
  std::ostringstream out;
  out << "    \"" << clip.name << "\": [";
  const char* sep = "";
  for (const auto& [pair, list] : intervals) {
    out << sep << "\n      {\"a\": \"" << pair.first << "\", \"b\": \"" << pair.second
        << "\", \"intervals\": [";
    for (size_t i = 0; i < list.size(); ++i)
      out << (i ? ", " : "") << "[" << list[i].first << ", " << list[i].second << "]";
    out << "]}";
    sep = ",";
  }
  out << (intervals.empty() ? "]" : "\n    ]");
  return out.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!(out << text)) fail("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_demo_clips OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::string all = "{\n  \"version\": 1,\n  \"fps\": 30,\n  \"clips\": {\n";
  const char* sep = "";
  for (const Clip& clip : {arm_swing(), clap(), walk()}) {
    write(dir + "/" + clip.name + ".bvh", bvh(clip));
    write(dir + "/" + clip.name + ".json", scene(clip));
    all += sep + expected(clip);
    sep = ",\n";
  }
  all += "\n  }\n}\n";
  write(dir + "/demo_expected.json", all);
  std::cout << all;
  return 0;
}
