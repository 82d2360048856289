// Forward kinematics: the similarity path (uniform scales) equals the affine path, and world
// ellipsoids placed either way agree.
#include <catch2/catch.hpp>
#include <iostream>
#include <random>

#include "anim/rig.h"
#include "anim/skeleton.h"

TEST_CASE("similarity forward kinematics equals the affine one for uniform scales",
          "[anim][skeleton]") {
  const unsigned seed = 5150;
  std::cout << "skeleton_test seed " << seed << "\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.5, 2.0);
  ovoid::anim::Skeleton skeleton;
  for (int j = 0; j < 40; ++j) {
    ovoid::anim::Joint joint;
    joint.name = "j" + std::to_string(j);
    joint.parent = j == 0 ? -1 : static_cast<int>(rng() % j);
    skeleton.joints.push_back(joint);
  }
  ovoid::anim::Pose pose(skeleton.joints.size());
  for (ovoid::anim::LocalTransform& t : pose) {
    t.translation = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 10;
    t.rotation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    t.scale = Eigen::Vector3d::Constant(s(rng));
  }
  const ovoid::anim::Similarity root{Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5),
                                     Eigen::Vector3d(3, -2, 1), 1.5};
  std::vector<ovoid::anim::Similarity> sim;
  ovoid::anim::forward_kinematics_similarity(skeleton, pose, root, sim);
  const std::vector<Eigen::Affine3d> affine =
      ovoid::anim::forward_kinematics(skeleton, pose, root.affine());
  const ovoid::anim::RigEllipsoid e{
      "e", 0, {1, 2, 3}, Eigen::Quaterniond(0.9, 0.1, 0.3, -0.2).normalized(), {4, 2, 1}};
  for (int j = 0; j < skeleton.size(); ++j) {
    CAPTURE(j);
    const double size = 1 + affine[j].translation().norm();
    CHECK((sim[j].affine().matrix() - affine[j].matrix()).norm() < 1e-12 * size * 100);
    const ovoid::Ellipsoid a = ovoid::anim::world_ellipsoid(sim[j], e),
                           b = ovoid::anim::world_ellipsoid(affine[j], e);
    CHECK((a.center() - b.center()).norm() < 1e-10 * size);
    CHECK((a.radii() - b.radii()).norm() < 1e-10 * a.radii().norm());
    CHECK((a.rotation() * a.radii().asDiagonal() * a.rotation().transpose() -
           b.rotation() * b.radii().asDiagonal() * b.rotation().transpose())
              .norm() < 1e-9 * a.radii().norm());
  }
}

TEST_CASE("a non-uniform joint scale places the ellipsoid as the image of the bone-space one",
          "[anim][rig]") {
  // A joint scaled by (2, 1, 1): the unit sphere at its origin becomes the ellipsoid with radii
  // (2, 1, 1) along the world axes; rotated by 90° about z first, the long axis is world x still
  // (the scale acts in the joint's frame after its rotation: W = R S).
  Eigen::Affine3d w = Eigen::Affine3d::Identity();
  w.linear() = Eigen::Vector3d(2, 1, 1).asDiagonal();
  const ovoid::anim::RigEllipsoid sphere{
      "s", 0, {0, 0, 0}, Eigen::Quaterniond::Identity(), {1, 1, 1}};
  const ovoid::Ellipsoid e = ovoid::anim::world_ellipsoid(w, sphere);
  CHECK(std::abs(e.radii().maxCoeff() - 2) < 1e-12);
  CHECK(std::abs(e.radii().minCoeff() - 1) < 1e-12);
  CHECK(e.level(Eigen::Vector3d(2, 0, 0)) == Approx(1.0));
  CHECK(e.level(Eigen::Vector3d(0, 1, 0)) == Approx(1.0));
}
