// The pose stage alone: world ellipsoids from sampling, forward kinematics and placement.
#include "anim/pose.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/error.h"
#include "tests/support/scene_builder.h"

namespace {

using namespace ovoid::anim;
using ovoid::test::CharacterBuilder;

constexpr double kFps = 10.0;

/// A two-joint arm: Shoulder at (1, 2, 3) turning about z by 0.2 k rad at frame k, Elbow 2 along
/// x from it; one ellipsoid on each, off-centre in the joint frame.
SceneCharacter arm(double rest_scale) {
  CharacterBuilder b("arm");
  const int shoulder = b.joint("Shoulder", -1, {1, 2, 3});
  const int elbow = b.joint("Elbow", shoulder, {2, 0, 0});
  b.ellipsoid("Upper", shoulder, {1, 0, 0}, {1, 0.3, 0.2})
      .ellipsoid("Fore", elbow, {0.5, 0.1, 0}, {0.5, 0.2, 0.2})
      .rotate_z(shoulder, 5, kFps, [](int k) { return 0.2 * k; });
  SceneCharacter c = b.build();
  c.character.skeleton.joints[elbow].rest.scale = Eigen::Vector3d::Constant(rest_scale);
  return c;
}

}  // namespace

TEST_CASE("posing frame k places each ellipsoid by the hand-computed joint transform",
          "[anim][pose]") {
  SceneCharacter c = arm(1.0);
  c.translation = {10, 0, 0};
  c.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()));
  const Scene scene = ovoid::test::scene_of({c});
  ScenePoser poser(scene);
  for (int k = 0; k < 5; ++k) {
    CAPTURE(k);
    poser.pose_frame(k, kFps, true);
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Matrix3d ry = c.rotation.toRotationMatrix();
    const Eigen::Vector3d shoulder = Eigen::Vector3d(10, 0, 0) + ry * Eigen::Vector3d(1, 2, 3);
    const Eigen::Vector3d upper = shoulder + ry * rz * Eigen::Vector3d(1, 0, 0);
    const Eigen::Vector3d fore = shoulder + ry * rz * Eigen::Vector3d(2.5, 0.1, 0);
    REQUIRE(poser.world().size() == 2);
    CHECK((poser.world()[0].center() - upper).norm() < 1e-12);
    CHECK((poser.world()[1].center() - fore).norm() < 1e-12);
    CHECK((poser.joints()[0][1].translation() - (shoulder + ry * rz * Eigen::Vector3d(2, 0, 0)))
              .norm() < 1e-12);
    // The ellipsoid's axes turn with the joint: its first axis is the rotated x axis.
    const Eigen::Matrix3d axes = poser.world()[0].orientation().normalized().toRotationMatrix();
    CHECK((axes.col(0) - ry * rz.col(0)).norm() < 1e-12);
  }
}

TEST_CASE("similarity and affine posing agree, and changed() flags only moved ellipsoids",
          "[anim][pose]") {
  // A non-uniform rest scale on the elbow forces the affine path; the same arm with a uniform
  // scale takes the similarity path. With scale (2, 2, 2) written both ways they must agree.
  SceneCharacter similar = arm(2.0);
  SceneCharacter affine = arm(2.0);
  affine.character.skeleton.joints[1].rest.scale = {2.0, 2.0, 2.0 * (1 + 1e-9)};
  const Scene s1 = ovoid::test::scene_of({similar}), s2 = ovoid::test::scene_of({affine});
  ScenePoser p1(s1), p2(s2);
  for (int k = 0; k < 5; ++k) {
    p1.pose_frame(k, kFps, false);
    p2.pose_frame(k, kFps, false);
    for (size_t i = 0; i < 2; ++i) {
      CAPTURE(k, i);
      CHECK((p1.world()[i].center() - p2.world()[i].center()).norm() < 1e-8);
      CHECK((p1.world()[i].radii() - p2.world()[i].radii()).norm() < 1e-8);
    }
    CHECK(p1.world()[1].radii().isApprox(Eigen::Vector3d(1.0, 0.4, 0.4), 1e-12));
  }
  // Past the last key the clip holds its pose: nothing moves from frame 5 to frame 6.
  p1.pose_frame(5, kFps, false);
  p1.pose_frame(6, kFps, false);
  CHECK(p1.changed() == std::vector<char>{0, 0});
  p1.pose_frame(2, kFps, false);
  CHECK(p1.changed() == std::vector<char>{1, 1});
}

TEST_CASE("a world pose that overflows is an error naming the frame and the ellipsoid",
          "[anim][pose]") {
  SceneCharacter c = arm(1.0);
  c.scale = 1e308;  // the shoulder at (1, 2, 3) · 1e308: the centres overflow
  const Scene scene = ovoid::test::scene_of({c});
  ScenePoser poser(scene);
  try {
    poser.pose_frame(3, kFps, false);
    FAIL("no error");
  } catch (const ovoid::InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Catch::Matchers::Contains("frame 3"));
    CHECK_THAT(what, Catch::Matchers::Contains("ellipsoid 'Upper'"));
  }
}

TEST_CASE("a scene without ellipsoids is refused before anything is posed", "[anim][pose]") {
  CharacterBuilder b("empty");
  b.joint("Root", -1, {0, 0, 0});
  CHECK_THROWS_WITH(ScenePoser(ovoid::test::scene_of({b.build()})),
                    Catch::Matchers::Contains("no ellipsoids to check"));
}

TEST_CASE("a chain poser's joints are the whole pose's bit for bit, at any instant and order",
          "[anim][pose]") {
  // Between frames the sweeps pose only the chains they need (ChainPoser); their certificates at
  // the frames assume the transforms the frame loop computed, so the two must agree exactly.
  for (const double elbow_scale : {2.0, -1.0}) {  // -1: a non-uniform scale, the affine path
    SceneCharacter c = arm(2.0);
    if (elbow_scale < 0) c.character.skeleton.joints[1].rest.scale = {2.0, 1.5, 2.0};
    c.translation = {10, 0, 0};
    c.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()));
    c.scale = 1.5;
    const Scene scene = ovoid::test::scene_of({c});
    const SceneCharacter& ch = scene.characters[0];
    const Skeleton& skeleton = ch.character.skeleton;
    ChainPoser chains(ch);
    CHECK(chains.similar() == (elbow_scale > 0));
    // Instants between keys, repeated and out of order (the cache is per joint, last instant).
    for (const double tau : {0.037, 0.21, 0.037, 0.4999, 0.0, 0.21}) {
      CAPTURE(elbow_scale, tau);
      const Pose pose = sample(skeleton, ch.clip_data, ch.clip_data.start + tau);
      // The elbow first (posing its parent on the way), then the shoulder, the elbow again.
      for (const int j : {1, 0, 1}) {
        if (chains.similar()) {
          std::vector<Similarity> whole;
          forward_kinematics_similarity(skeleton, pose, ch.placement_similarity(), whole);
          const Similarity& s = chains.similarity(j, tau);
          CHECK(s.translation == whole[j].translation);
          CHECK(s.rotation.coeffs() == whole[j].rotation.coeffs());
          CHECK(s.scale == whole[j].scale);
        } else {
          const std::vector<Eigen::Affine3d> whole =
              forward_kinematics(skeleton, pose, ch.placement());
          CHECK(chains.affine(j, tau).matrix() == whole[j].matrix());
        }
      }
    }
  }
}

TEST_CASE("a rotation sampled with a slerp cache is the uncached sample bit for bit",
          "[anim][pose]") {
  // Keys: a general turn, two equal keys (Eigen's lerp branch), a key on the opposite hemisphere
  // of its neighbour (the shorter arc, negated), a half turn; sampled at instants in every
  // segment, in an order that leaves and revisits segments, through one cache.
  CharacterBuilder b("j");
  const int joint = b.joint("J", -1, Eigen::Vector3d::Zero());
  b.ellipsoid("E", joint, Eigen::Vector3d::Zero(), {1, 1, 1});
  SceneCharacter c = b.build();
  KeyTrack<Eigen::Quaterniond>& track = c.clip_data.tracks[joint].rotation;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 0.5, 2).normalized()));
  Eigen::Quaterniond q2 = q1;
  q2.coeffs() = -q1.coeffs();  // the same rotation on the other hemisphere of q1... then q3 apart
  const Eigen::Quaterniond q3(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0, 1, 0)));
  const Eigen::Quaterniond q4(Eigen::AngleAxisd(3.1, Eigen::Vector3d(1, 0, 0)));
  track.times = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
  track.values = {q0, q1, q1, q2, q3, q4};
  c.clip_data.duration = 5.0;
  const Skeleton& skeleton = c.character.skeleton;
  SlerpCache cache;
  int compared = 0;
  for (const double t : {0.25, 0.75, 1.5, 2.5, 0.5, 3.3, 3.9, 4.01, 4.99, 2.25, 0.1, 3.5}) {
    CAPTURE(t);
    const LocalTransform plain = sample_joint(skeleton, c.clip_data, joint, t);
    const LocalTransform cached = sample_joint(skeleton, c.clip_data, joint, t, &cache);
    CHECK(cached.rotation.coeffs() == plain.rotation.coeffs());
    ++compared;
  }
  CHECK(compared == 12);
}
