// An outside project using the installed ovoid package, as the README documents it.
#include <ovoid/core/classify.h>
#include <iostream>

int main() {
  const ovoid::Ellipsoid a(Eigen::Vector3d(0, 0, 0), Eigen::Quaterniond(1, 0, 0, 0),
                           Eigen::Vector3d(1, 2, 3));
  // A unit sphere whose quaternion is not unit: the rotation is R(q)/|q|^2 either way.
  auto sphere_at = [](double x) {
    return ovoid::Ellipsoid(Eigen::Vector3d(x, 0, 0), Eigen::Quaterniond(2, 0, 0, 0),
                            Eigen::Vector3d(1, 1, 1));
  };
  const bool ok = ovoid::classify(a, sphere_at(5)).relation == ovoid::Relation::Separated &&
                  ovoid::classify(a, sphere_at(2)).relation == ovoid::Relation::Touching &&
                  ovoid::classify(a, sphere_at(1.5)).relation == ovoid::Relation::Overlapping;
  std::cout << (ok ? "separated, touching, overlapping as expected" : "WRONG") << '\n';
  return ok ? 0 : 1;
}
