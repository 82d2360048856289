// Writes the demo's skinned character and the skin collisions it must give, computed here in
// closed form without ovoid's checker:
//   demo_reach.glb            a torso and two arms, meshed capsules with blended weights, one
//                             glTF 2.0 binary (skin, inverse bind matrices, one animation)
//   demo_reach_expected.json  the colliding region pairs and their frame intervals
//   demo_swing.glb, demo_swing_expected.json  the same character crossing only between keys
//                             (see "the swing" below)
// Usage: make_demo_reach OUT_DIR   (the committed files are its output for assets/skinned)
//
// The character (metres, y up, x to its left, z forward; glTF 2.0 conventions) has six joints:
// Hips (root) → Chest → {RightUpperArm → RightForeArm, LeftUpperArm → LeftForeArm}. Its one
// mesh is three closed capsules, each a triangulated tube with hemispherical caps whose vertices
// lie on the capsule's surface or up to 2 % of its radius inside (a fixed hash per vertex, so
// that the surface has no exact rotational symmetry: the mesh is inscribed in the capsule):
//   - the torso, axis x = z = 0 from y = 0.95 to 1.50, radius 0.15, weighted to Hips below and
//     Chest above with a smoothstep blend over y in [1.1, 1.3];
//   - each arm, axis from its shoulder (±0.22, 1.45, 0) outwards along ±x for 0.58, radius 0.05,
//     weighted to the upper arm and the forearm with a smoothstep blend over [0.24, 0.36] along
//     the axis (the elbow is at 0.30).
// The animation ("reach", 30 fps, 61 frames): a rest stretch; then the right arm swings forward
// (shoulder yaw to 90°) while the left arm lowers beside the body (shoulder roll to 90°: it hangs
// 2 cm from the torso, a gap that fitted ellipsoids do not see); then the right elbow bends
// across the chest to 150° and back, so that the right forearm's end enters the torso for some
// frames; then a clean stretch.
//
// Expected results: every pair of capsules that ovoid checks (all but the upper arm and forearm
// of one arm, which are one tube) is decided by the distance of their axis segments (Ericson,
// Real-Time Collision Detection, 2005, §5.1.9, closest points of two segments) against the sum
// of the radii. Every rotation is about a world axis through the shoulders' height (y = 1.45)
// except the left shoulder's, so the right forearm's skin stays in y ∈ [1.40, 1.50], where the
// torso's skin is the Chest region's only: a crossing of the two is the pair (Chest,
// RightForeArm). The meshes are inscribed, so a capsule pair apart is a mesh pair apart; a
// capsule pair overlapping deeper than the meshes' distance inside their capsules (2 % of the
// radii plus the chordal error, below 0.0055 here) crosses on the mesh too, as neither tube can
// hold the other. Each distance must clear its threshold by
// kMargin, and the blended skin near an elbow (within 0.11 of it: linear blend skinning puts a
// vertex between its two rigid images) must stay clear of the torso; otherwise the generator
// stops. Keys are written in single precision and the closed form uses those rounded values.
// Checked independently with Blender (not in CI): assets/skinned/blender_check.py.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin = 0.008;  // metres
constexpr double kDent = 0.02;     // of a radius: how far a vertex may sit inside its capsule
constexpr int kFrames = 61;
constexpr double kFps = 30.0;

constexpr double kTorsoRadius = 0.15, kTorsoBottom = 0.95, kTorsoTop = 1.50;
constexpr double kArmRadius = 0.05, kArmLength = 0.58, kElbow = 0.30;
constexpr double kShoulderX = 0.22, kShoulderY = 1.45;

enum Joint { kHips, kChest, kRightUpperArm, kRightForeArm, kLeftUpperArm, kLeftForeArm, kJoints };
const char* const kJointNames[kJoints] = {"Hips",         "Chest",        "RightUpperArm",
                                          "RightForeArm", "LeftUpperArm", "LeftForeArm"};
const int kParent[kJoints] = {-1, kHips, kChest, kRightUpperArm, kChest, kLeftUpperArm};
const Vector3d kOffset[kJoints] = {{0, 0.9, 0},
                                   {0, 0.3, 0},
                                   {-kShoulderX, kShoulderY - 1.2, 0},
                                   {-kElbow, 0, 0},
                                   {kShoulderX, kShoulderY - 1.2, 0},
                                   {kElbow, 0, 0}};

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

/// A value moving from 0 to 1 smoothly between frames a and b.
double ramp(int k, double a, double b) {
  return smoothstep((k - a) / (b - a));
}

/// The animation's joint angles at frame k, degrees.
struct Angles {
  double right_yaw, right_elbow, left_roll;
};
Angles angles(int k) {
  const double bend = ramp(k, 24, 37) - ramp(k, 41, 54);
  return {90 * ramp(k, 8, 22), 150 * bend, 90 * ramp(k, 8, 22)};
}

/// Local rotations per joint at frame k, rounded to single precision as the file holds them.
std::vector<Quaterniond> rotations(int k) {
  const Angles a = angles(k);
  const double d = kPi / 180;
  std::vector<Quaterniond> q(kJoints, Quaterniond::Identity());
  q[kRightUpperArm] = Quaterniond(Eigen::AngleAxisd(a.right_yaw * d, Vector3d::UnitY()));
  q[kRightForeArm] = Quaterniond(Eigen::AngleAxisd(a.right_elbow * d, Vector3d::UnitY()));
  q[kLeftUpperArm] = Quaterniond(Eigen::AngleAxisd(-a.left_roll * d, Vector3d::UnitZ()));
  for (Quaterniond& r : q) {
    r = Quaterniond(float(r.w()), float(r.x()), float(r.y()), float(r.z()));
    r.normalize();
  }
  return q;
}

/// World transforms of the joints for local rotations q (translations as in kOffset).
std::vector<Eigen::Affine3d> world(const std::vector<Quaterniond>& q) {
  std::vector<Eigen::Affine3d> w(kJoints);
  for (int j = 0; j < kJoints; ++j) {
    Eigen::Affine3d local = Eigen::Affine3d::Identity();
    local.translate(kOffset[j].cast<float>().cast<double>());
    local.rotate(q[j]);
    w[j] = kParent[j] < 0 ? local : w[kParent[j]] * local;
  }
  return w;
}

/// Squared distance of segments p1q1 and p2q2 (Ericson 2005, §5.1.9, ClosestPtSegmentSegment).
double segment_distance(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2,
                        const Vector3d& q2) {
  const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const double c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
  double s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0) {
    t = 0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1) {
    t = 1;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

// --- the mesh ---

/// A value in [0, 1) fixed for each vertex number (a 32-bit integer hash, lowbias32).
double dent(unsigned x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return (x & 0xffffffU) / double(0x1000000);
}

struct Mesh {
  std::vector<Vector3d> positions;
  std::vector<std::array<int, 2>> joints;
  std::vector<std::array<double, 2>> weights;
  std::vector<std::array<int, 3>> triangles;
};

/// A closed capsule: axis from `origin` along unit `u` for `length`, radius r; (p, q, u) a
/// right-handed frame. Rings every `step` along the cylinder, `cap` rings per cap, n around.
/// weight(s) gives (joint a, joint b, weight of b) at axis coordinate s.
template <class Weight>
void add_capsule(Mesh& m, const Vector3d& origin, const Vector3d& u, const Vector3d& p,
                 const Vector3d& q, double length, double r, double step, int cap, int n,
                 Weight weight) {
  std::vector<std::pair<double, double>> rings;  // (s, ring radius)
  for (int j = 1; j <= cap; ++j) {
    const double g = j * (kPi / 2) / cap;
    rings.push_back({-r * std::cos(g), r * std::sin(g)});
  }
  const int along = static_cast<int>(std::lround(length / step));
  for (int i = 1; i <= along; ++i) rings.push_back({length * i / along, r});
  for (int j = cap - 1; j >= 1; --j) {
    const double g = j * (kPi / 2) / cap;
    rings.push_back({length + r * std::cos(g), r * std::sin(g)});
  }
  auto add_vertex = [&](double s, const Vector3d& x) {
    m.positions.push_back(x);
    int a = 0, b = 0;
    double w = 0;
    weight(s, a, b, w);
    m.joints.push_back({a, b});
    m.weights.push_back({1 - w, w});
    return static_cast<int>(m.positions.size()) - 1;
  };
  const int pole0 = add_vertex(-r, origin - r * u);
  std::vector<int> first(rings.size());
  for (size_t i = 0; i < rings.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * k / n;
      // Each vertex pulled in by up to kDent of the radius (a fixed hash): a surface without
      // exact rotational symmetry, as skin is, whose minimum-volume ellipsoid is not degenerate.
      const double in = 1 - kDent * dent(static_cast<unsigned>(m.positions.size()));
      const int v = add_vertex(
          rings[i].first,
          origin + rings[i].first * u + in * rings[i].second * (std::cos(a) * p + std::sin(a) * q));
      if (k == 0) first[i] = v;
    }
  }
  const int pole1 = add_vertex(length + r, origin + (length + r) * u);
  auto at = [&](size_t i, int k) { return first[i] + (k % n); };
  for (int k = 0; k < n; ++k) m.triangles.push_back({pole0, at(0, k + 1), at(0, k)});
  for (size_t i = 0; i + 1 < rings.size(); ++i) {
    for (int k = 0; k < n; ++k) {
      m.triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k + 1)});
      m.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i + 1, k)});
    }
  }
  const size_t last = rings.size() - 1;
  for (int k = 0; k < n; ++k) m.triangles.push_back({at(last, k), at(last, k + 1), pole1});
}

Mesh character_mesh() {
  Mesh m;
  add_capsule(m, {0, kTorsoBottom, 0}, Vector3d::UnitY(), Vector3d::UnitZ(), Vector3d::UnitX(),
              kTorsoTop - kTorsoBottom, kTorsoRadius, 0.05, 6, 24,
              [](double s, int& a, int& b, double& w) {
                a = kHips;
                b = kChest;
                w = smoothstep((kTorsoBottom + s - 1.1) / 0.2);
              });
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? -1 : 1;
    const int upper = side == 0 ? kRightUpperArm : kLeftUpperArm;
    const Vector3d u(sx, 0, 0);
    const Vector3d p = side == 0 ? Vector3d::UnitZ() : Vector3d::UnitY();
    const Vector3d q = side == 0 ? Vector3d::UnitY() : Vector3d::UnitZ();
    add_capsule(m, {sx * kShoulderX, kShoulderY, 0}, u, p, q, kArmLength, kArmRadius, 0.04, 4, 16,
                [upper](double s, int& a, int& b, double& w) {
                  a = upper;
                  b = upper + 1;
                  w = smoothstep((s - 0.24) / 0.12);
                });
  }
  return m;
}

// --- the file ---

struct Buffer {
  std::vector<std::uint8_t> bytes;
  nlohmann::json views = nlohmann::json::array(), accessors = nlohmann::json::array();

  /// Appends data as a new buffer view (4-byte aligned) and an accessor on it; returns its index.
  int add(const void* data, size_t size, int component, int count, const std::string& type,
          nlohmann::json extra = nlohmann::json::object()) {
    while (bytes.size() % 4 != 0) bytes.push_back(0);
    const size_t offset = bytes.size();
    const auto* b = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), b, b + size);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}});
    nlohmann::json a = {{"bufferView", views.size() - 1},
                        {"componentType", component},
                        {"count", count},
                        {"type", type}};
    a.update(extra);
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
  }
};

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedByte = 5121;

/// An animation: key times (seconds) and, per key, every joint's local rotation.
struct Animation {
  std::string name;
  std::vector<double> times;
  std::vector<std::vector<Quaterniond>> rotations;
};

Animation reach_animation() {
  Animation a;
  a.name = "reach";
  for (int k = 0; k < kFrames; ++k) {
    a.times.push_back(k / kFps);
    a.rotations.push_back(rotations(k));
  }
  return a;
}

std::vector<std::uint8_t> glb(const Mesh& m, const Animation& animation) {
  Buffer buf;
  std::vector<float> pos;
  std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
  for (const Vector3d& x : m.positions) {
    for (int i = 0; i < 3; ++i) {
      pos.push_back(float(x(i)));
      lo[i] = std::min(lo[i], pos.back());
      hi[i] = std::max(hi[i], pos.back());
    }
  }
  const int count = static_cast<int>(m.positions.size());
  const int a_pos =
      buf.add(pos.data(), pos.size() * 4, kFloat, count, "VEC3", {{"min", lo}, {"max", hi}});
  std::vector<std::uint8_t> joints;
  std::vector<float> weights;
  for (int v = 0; v < count; ++v) {
    const bool both = m.weights[v][1] > 0 && m.weights[v][0] > 0;
    const int only = m.weights[v][1] > 0 && !both ? m.joints[v][1] : m.joints[v][0];
    joints.insert(joints.end(), {std::uint8_t(only), std::uint8_t(both ? m.joints[v][1] : 0),
                                 std::uint8_t(0), std::uint8_t(0)});
    weights.insert(weights.end(), {both ? float(m.weights[v][0]) : 1.0f,
                                   both ? float(m.weights[v][1]) : 0.0f, 0.0f, 0.0f});
  }
  const int a_joints = buf.add(joints.data(), joints.size(), kUnsignedByte, count, "VEC4");
  const int a_weights = buf.add(weights.data(), weights.size() * 4, kFloat, count, "VEC4");
  std::vector<std::uint16_t> indices;
  for (const auto& t : m.triangles)
    for (int v : t) indices.push_back(static_cast<std::uint16_t>(v));
  const int a_indices = buf.add(indices.data(), indices.size() * 2, kUnsignedShort,
                                static_cast<int>(indices.size()), "SCALAR");
  // Inverse bind matrices: the joints carry no rotation in the bind pose, so each is the
  // translation by minus the joint's bind position (column-major, as glTF stores them).
  const std::vector<Eigen::Affine3d> bind =
      world(std::vector<Quaterniond>(kJoints, Quaterniond::Identity()));
  std::vector<float> ibm;
  for (int j = 0; j < kJoints; ++j) {
    const Eigen::Matrix4d inv = bind[j].inverse().matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(float(inv(r, c)));
  }
  const int a_ibm = buf.add(ibm.data(), ibm.size() * 4, kFloat, kJoints, "MAT4");
  std::vector<float> times;
  for (double t : animation.times) times.push_back(float(t));
  const int keys = static_cast<int>(times.size());
  const int a_times = buf.add(times.data(), times.size() * 4, kFloat, keys, "SCALAR",
                              {{"min", {times.front()}}, {"max", {times.back()}}});
  nlohmann::json samplers = nlohmann::json::array(), channels = nlohmann::json::array();
  for (int j : {kRightUpperArm, kRightForeArm, kLeftUpperArm}) {
    std::vector<float> q;
    for (int k = 0; k < keys; ++k) {
      const Quaterniond r = animation.rotations[k][j];
      q.insert(q.end(), {float(r.x()), float(r.y()), float(r.z()), float(r.w())});
    }
    const int a_q = buf.add(q.data(), q.size() * 4, kFloat, keys, "VEC4");
    samplers.push_back({{"input", a_times}, {"output", a_q}, {"interpolation", "LINEAR"}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", j}, {"path", "rotation"}}}});
  }
  while (buf.bytes.size() % 4 != 0) buf.bytes.push_back(0);

  nlohmann::json nodes = nlohmann::json::array();
  for (int j = 0; j < kJoints; ++j) {
    nlohmann::json node = {{"name", kJointNames[j]},
                           {"translation", {kOffset[j].x(), kOffset[j].y(), kOffset[j].z()}}};
    nlohmann::json children = nlohmann::json::array();
    for (int c = 0; c < kJoints; ++c)
      if (kParent[c] == j) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
  }
  nodes.push_back({{"name", "Body"}, {"mesh", 0}, {"skin", 0}});
  nlohmann::json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "ovoid assets/skinned/make_demo_reach.cpp"}}},
      {"scene", 0},
      {"scenes", {{{"name", "demo_reach"}, {"nodes", {0, kJoints}}}}},
      {"nodes", nodes},
      {"meshes",
       {{{"name", "Body"},
         {"primitives",
          {{{"attributes", {{"POSITION", a_pos}, {"JOINTS_0", a_joints}, {"WEIGHTS_0", a_weights}}},
            {"indices", a_indices},
            {"mode", 4}}}}}}},
      {"skins",
       {{{"name", "Armature"},
         {"inverseBindMatrices", a_ibm},
         {"skeleton", 0},
         {"joints", {0, 1, 2, 3, 4, 5}}}}},
      {"animations", {{{"name", animation.name}, {"samplers", samplers}, {"channels", channels}}}},
      {"buffers", {{{"byteLength", buf.bytes.size()}}}},
      {"bufferViews", buf.views},
      {"accessors", buf.accessors}};
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  std::vector<std::uint8_t> out;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(std::uint8_t(v >> (8 * i)));
  };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + buf.bytes.size()));
  u32(static_cast<std::uint32_t>(json.size()));
  u32(0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  u32(static_cast<std::uint32_t>(buf.bytes.size()));
  u32(0x004E4942);  // "BIN\0"
  out.insert(out.end(), buf.bytes.begin(), buf.bytes.end());
  return out;
}

// --- the expected results ---

struct Capsule {
  const char* name;  // the region a crossing is reported on
  int joint;         // whose frame carries the axis
  Vector3d a, b;     // axis end points in the joint's bind-relative frame
  double radius;
};

/// The checked capsules and their world axes at frame k.
std::vector<std::pair<Capsule, std::pair<Vector3d, Vector3d>>> posed(
    const std::vector<Quaterniond>& rotation) {
  const std::vector<Eigen::Affine3d> w = world(rotation);
  const std::vector<Eigen::Affine3d> bind =
      world(std::vector<Quaterniond>(kJoints, Quaterniond::Identity()));
  auto place = [&](int j, const Vector3d& x) { return Vector3d(w[j] * (bind[j].inverse() * x)); };
  const Vector3d rs(-kShoulderX, kShoulderY, 0), ls(kShoulderX, kShoulderY, 0);
  const Vector3d re(-kShoulderX - kElbow, kShoulderY, 0), le(kShoulderX + kElbow, kShoulderY, 0);
  const Vector3d rw(-kShoulderX - kArmLength, kShoulderY, 0),
      lw(kShoulderX + kArmLength, kShoulderY, 0);
  const std::vector<Capsule> caps = {
      {"Chest", kChest, {0, kTorsoBottom, 0}, {0, kTorsoTop, 0}, kTorsoRadius},
      {"RightUpperArm", kRightUpperArm, rs, re, kArmRadius},
      {"RightForeArm", kRightForeArm, re, rw, kArmRadius},
      {"LeftUpperArm", kLeftUpperArm, ls, le, kArmRadius},
      {"LeftForeArm", kLeftForeArm, le, lw, kArmRadius}};
  std::vector<std::pair<Capsule, std::pair<Vector3d, Vector3d>>> out;
  for (const Capsule& c : caps) out.push_back({c, {place(c.joint, c.a), place(c.joint, c.b)}});
  return out;
}

[[noreturn]] void fail(const std::string& what) {
  std::cerr << "make_demo_reach: " << what << "\n";
  std::exit(1);
}

std::string expected_json() {
  std::vector<int> hits;
  for (int k = 0; k < kFrames; ++k) {
    const auto caps = posed(rotations(k));
    for (size_t i = 0; i < caps.size(); ++i) {
      for (size_t j = i + 1; j < caps.size(); ++j) {
        if (kParent[caps[j].first.joint] == caps[i].first.joint && caps[i].first.joint != kChest)
          continue;  // one arm's two bones: one tube
        const double d = segment_distance(caps[i].second.first, caps[i].second.second,
                                          caps[j].second.first, caps[j].second.second);
        const double sum = caps[i].first.radius + caps[j].first.radius;
        if (std::abs(d - sum) < kMargin) {
          fail("frame " + std::to_string(k) + ": " + caps[i].first.name + " and " +
               caps[j].first.name + " are within the margin of touching");
        }
        if (d >= sum) continue;
        if (std::string(caps[i].first.name) != "Chest" ||
            std::string(caps[j].first.name) != "RightForeArm")
          fail("frame " + std::to_string(k) + ": an unplanned crossing");
        // The elbow's blended skin (within 0.11 of the elbow) stays clear of the torso.
        const Vector3d elbow = caps[j].second.first;
        if (segment_distance(caps[i].second.first, caps[i].second.second, elbow, elbow) <
            kTorsoRadius + 0.11 + kMargin)
          fail("frame " + std::to_string(k) + ": the elbow comes near the torso");
        hits.push_back(k);
      }
    }
  }
  if (hits.empty()) fail("no crossing");
  std::string intervals;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (i == 0 || hits[i] != hits[i - 1] + 1)
      intervals += std::string(i == 0 ? "" : "], ") + "[" + std::to_string(hits[i]) + ", ";
    if (i + 1 == hits.size() || hits[i + 1] != hits[i] + 1) intervals += std::to_string(hits[i]);
  }
  return "{\n  \"version\": 1,\n  \"fps\": 30,\n  \"frames\": " + std::to_string(kFrames) +
         ",\n  \"clips\": {\n    \"demo_reach\": [\n      {\"a\": \"Chest\", \"b\": "
         "\"RightForeArm\", \"intervals\": [" +
         intervals + "]]}\n    ]\n  }\n}\n";
}

// --- the swing (issue 14: a crossing only between keys) ---
//   demo_swing.glb            the same character and mesh, one animation "swing" of three keys
//                             (0, 0.5 and 1 s): the right arm forward (shoulder yaw 90°), its
//                             elbow at 100°, 190°, 100°; between the keys the forearm sweeps
//                             through the chest (the slerp passes 143.75°, where it points at
//                             the torso's axis) while at each key it is clear
//   demo_swing_expected.json  the crossing's times in closed form: "capsules" where the two
//                             capsules overlap (the skin, inscribed, can cross only there) and
//                             "deep" where they overlap deeper than the mesh's inset (the skin
//                             must cross there), each to 1e-9 s
constexpr double kSwingKeys[3] = {0.0, 0.5, 1.0};
constexpr double kSwingElbow[3] = {100, 190, 100};
constexpr double kInset = 0.0055;  // the meshes lie at most this far inside their capsules

std::vector<Quaterniond> swing_key(int key) {
  const double d = kPi / 180;
  std::vector<Quaterniond> q(kJoints, Quaterniond::Identity());
  q[kRightUpperArm] = Quaterniond(Eigen::AngleAxisd(90 * d, Vector3d::UnitY()));
  q[kRightForeArm] = Quaterniond(Eigen::AngleAxisd(kSwingElbow[key] * d, Vector3d::UnitY()));
  for (Quaterniond& r : q) {
    r = Quaterniond(float(r.w()), float(r.x()), float(r.y()), float(r.z()));
    r.normalize();
  }
  return q;
}

Animation swing_animation() {
  Animation a;
  a.name = "swing";
  for (int k = 0; k < 3; ++k) {
    a.times.push_back(kSwingKeys[k]);
    a.rotations.push_back(swing_key(k));
  }
  return a;
}

/// The swing's rotations at time t (slerp of the keys, as the file's LINEAR samplers say).
std::vector<Quaterniond> swing_at(double t) {
  const int k = t < kSwingKeys[1] ? 0 : 1;
  const double s = (t - kSwingKeys[k]) / (kSwingKeys[k + 1] - kSwingKeys[k]);
  const std::vector<Quaterniond> a = swing_key(k), b = swing_key(k + 1);
  std::vector<Quaterniond> q(kJoints);
  for (int j = 0; j < kJoints; ++j) q[j] = a[j].slerp(s, b[j]);
  return q;
}

/// Per checked capsule pair at time t: the axis distance minus the radii (< 0: overlap).
std::vector<std::pair<std::string, double>> swing_gaps(double t) {
  const auto caps = posed(swing_at(t));
  std::vector<std::pair<std::string, double>> out;
  for (size_t i = 0; i < caps.size(); ++i) {
    for (size_t j = i + 1; j < caps.size(); ++j) {
      if (kParent[caps[j].first.joint] == caps[i].first.joint && caps[i].first.joint != kChest)
        continue;
      const double d = segment_distance(caps[i].second.first, caps[i].second.second,
                                        caps[j].second.first, caps[j].second.second);
      out.push_back({std::string(caps[i].first.name) + "-" + caps[j].first.name,
                     d - caps[i].first.radius - caps[j].first.radius});
    }
  }
  return out;
}

/// The Chest-RightForeArm gap at t.
double swing_gap(double t) {
  for (const auto& g : swing_gaps(t))
    if (g.first == "Chest-RightForeArm") return g.second;
  fail("no Chest-RightForeArm pair");
}

/// Where f(t) < 0 on [0, 1], as intervals whose ends are found by bisection to 1e-9 s (a scan
/// of 1e-4 s finds the sign changes).
template <class F>
std::vector<std::pair<double, double>> negative_intervals(F f) {
  std::vector<std::pair<double, double>> out;
  auto root = [&](double lo, double hi) {
    const bool lo_negative = f(lo) < 0;
    while (hi - lo > 1e-9) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) < 0) == lo_negative ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const int steps = 10000;
  double start = f(0) < 0 ? 0.0 : -1.0;
  for (int i = 1; i <= steps; ++i) {
    const double t0 = double(i - 1) / steps, t1 = double(i) / steps;
    const bool n0 = f(t0) < 0, n1 = f(t1) < 0;
    if (!n0 && n1) start = root(t0, t1);
    if (n0 && !n1) out.push_back({start, root(t0, t1)});
  }
  if (f(1.0) < 0) out.push_back({start, 1.0});
  return out;
}

std::string swing_expected_json() {
  for (int k = 0; k < 3; ++k) {
    for (const auto& g : swing_gaps(kSwingKeys[k])) {
      if (g.second < kMargin)
        fail("swing key " + std::to_string(k) + ": " + g.first + " within the margin");
    }
  }
  for (int i = 0; i <= 10000; ++i) {
    const double t = i / 10000.0;
    for (const auto& g : swing_gaps(t)) {
      if (g.first != "Chest-RightForeArm" && g.second < kMargin)
        fail("swing at " + std::to_string(t) + " s: " + g.first + " comes near");
    }
    // The elbow's blended skin (within 0.11 of it) stays clear of the torso.
    const auto caps = posed(swing_at(t));
    const Vector3d elbow = caps[2].second.first;
    if (segment_distance(caps[0].second.first, caps[0].second.second, elbow, elbow) <
        kTorsoRadius + 0.11 + kMargin)
      fail("swing at " + std::to_string(t) + " s: the elbow comes near the torso");
  }
  const auto capsules = negative_intervals(swing_gap);
  const auto deep = negative_intervals([](double t) { return swing_gap(t) + kInset; });
  if (capsules.size() != 2 || deep.size() != 2) fail("the swing does not cross twice");
  auto list = [](const std::vector<std::pair<double, double>>& v) {
    std::string out;
    char buf[64];
    for (size_t i = 0; i < v.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s[%.9f, %.9f]", i ? ", " : "", v[i].first, v[i].second);
      out += buf;
    }
    return out;
  };
  return "{\n  \"version\": 1,\n  \"fps\": 2,\n  \"frames\": 3,\n  \"a\": \"Chest\",\n  \"b\": "
         "\"RightForeArm\",\n  \"capsules\": [" +
         list(capsules) + "],\n  \"deep\": [" + list(deep) + "]\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_demo_reach OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::string expected = expected_json();
  const std::string swing_expected = swing_expected_json();
  const Mesh mesh = character_mesh();
  const std::vector<std::uint8_t> file = glb(mesh, reach_animation());
  const std::vector<std::uint8_t> swing = glb(mesh, swing_animation());
  std::ofstream glb_out(dir + "/demo_reach.glb", std::ios::binary);
  glb_out.write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
  std::ofstream json_out(dir + "/demo_reach_expected.json");
  json_out << expected;
  std::ofstream swing_out(dir + "/demo_swing.glb", std::ios::binary);
  swing_out.write(reinterpret_cast<const char*>(swing.data()), std::streamsize(swing.size()));
  std::ofstream swing_json(dir + "/demo_swing_expected.json");
  swing_json << swing_expected;
  if (!glb_out || !json_out || !swing_out || !swing_json) fail("cannot write into " + dir);
  std::cout << "make_demo_reach: wrote " << dir << "/demo_reach.glb (" << file.size()
            << " bytes), demo_reach_expected.json, demo_swing.glb (" << swing.size()
            << " bytes) and demo_swing_expected.json\n"
            << expected << swing_expected;
  return 0;
}
