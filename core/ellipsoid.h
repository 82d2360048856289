// ovoid::Ellipsoid — a validated, placed ellipsoid and the per-ellipsoid data the tests reuse.
//
// An ellipsoid is given by its centre c, an orientation quaternion q (need not be unit) and its
// semi-axes r = (r0, r1, r2) > 0. Its exact definition (../shared/DESIGN.md, "Numerics") is the set
//   { x : |D^-1 R^T (x - c)| <= 1 },  D = diag(r),  R = P(q) / |q|^2,
// where P(q) is the quadratic rotation-matrix polynomial of q: R is exactly rational in the doubles
// as written, whatever |q| is. The columns of R are the ellipsoid's axes in world coordinates.
//
// The constructor validates once (finite values, semi-axes > 0, non-zero quaternion) and
// precomputes, in double, the rotation R, the scaled axes R D and D^-1 R^T (the two factors of the
// rearranged characteristic polynomial, core/characteristic.h), the bounding box and the radii
// extremes. Every stored rounded quantity has a proven error bound, stated beside it, that the
// certified classifier relies on.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/constant.h"

namespace ovoid {

struct Sphere {
  Eigen::Vector3d center;
  double radius;
};

/// Axis-aligned box, min <= max componentwise, in world coordinates.
struct Aabb {
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

class Ellipsoid {
 public:
  /// Throws InputError when a value is not finite, a semi-axis is not > 0, or q is zero.
  Ellipsoid(const Eigen::Vector3d& center, const Eigen::Quaterniond& orientation,
            const Eigen::Vector3d& radii);

  const Eigen::Vector3d& center() const { return center_; }
  /// The quaternion exactly as given (the exact definition uses it through R = P(q)/|q|^2).
  const Eigen::Quaterniond& orientation() const { return orientation_; }
  const Eigen::Vector3d& radii() const { return radii_; }

  /// R(q)/|q|^2 rounded: each entry is within kRotationEntryError of the exact value.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  /// R D (column j is axis j scaled by r_j): entries within kScaledAxisError * r_j.
  const Eigen::Matrix3d& scaled_axes() const { return scaled_axes_; }
  /// D^-1 R^T (maps world offsets to the unit-sphere frame): entries within
  /// kInverseScaledAxisError * inverse_radii()(i) of exact, row i.
  const Eigen::Matrix3d& inverse_scaled_axes() const { return inverse_scaled_axes_; }
  /// fl(1 / r_i): within u * (1/r_i) of the exact reciprocal.
  const Eigen::Vector3d& inverse_radii() const { return inverse_radii_; }

  double max_radius() const { return max_radius_; }
  double min_radius() const { return min_radius_; }
  /// True when the three semi-axes are exactly equal (the orientation then does not matter).
  bool is_sphere() const { return radii_(0) == radii_(1) && radii_(1) == radii_(2); }

  /// The sphere of radius max_radius() about the centre; it contains the ellipsoid.
  Sphere enclosing_sphere() const { return {center_, max_radius_}; }
  /// The sphere of radius min_radius() about the centre; the ellipsoid contains it.
  Sphere core_sphere() const { return {center_, min_radius_}; }

  /// Half extents of the tight axis-aligned box, h_i = sqrt(sum_j R_ij^2 r_j^2) (the support of the
  /// ellipsoid along axis i), rounded up so that the box contains the exact ellipsoid.
  const Eigen::Vector3d& box_half_extents() const { return box_half_; }
  /// The tight axis-aligned box, rounded outwards.
  Aabb aabb() const;

  /// The 4x4 quadric matrix A with X^T A X = 0 on the surface, X = (x, y, z, 1), negative inside:
  /// A = M^-T diag(1/r0^2, 1/r1^2, 1/r2^2, -1) M^-1 for M = [R c; 0 1] (thesis §4.1.2). Rounded.
  Eigen::Matrix4d quadric() const;

  /// (4/3) π r0 r1 r2, in cubed file units.
  double volume() const;

  /// Support function h(n) = max over the ellipsoid of n·x = n·c + |D R^T n|, n any direction.
  double support(const Eigen::Vector3d& n) const;

  /// |D^-1 R^T (x - c)|^2: < 1 inside, 1 on the surface, > 1 outside (rounded).
  double level(const Eigen::Vector3d& x) const;

 private:
  // Hot data first, in the order the pre-tests and the double filter read it (cache lines).
  Eigen::Vector3d center_;
  Eigen::Vector3d radii_;
  double max_radius_;
  double min_radius_;
  Eigen::Vector3d box_half_;
  Eigen::Matrix3d scaled_axes_;
  Eigen::Matrix3d inverse_scaled_axes_;
  Eigen::Vector3d inverse_radii_;
  Eigen::Matrix3d rotation_;
  Eigen::Quaterniond orientation_;
};

/// Error bounds of the stored rounded quantities, in units of the unit roundoff u = 2^-53
/// (kUnitRoundoff, core/constant.h). Derivations are in ellipsoid.cpp above the code that computes
/// each quantity.
inline constexpr double kRotationEntryError = 16 * kUnitRoundoff;      ///< absolute
inline constexpr double kScaledAxisError = 18 * kUnitRoundoff;         ///< relative to r_j
inline constexpr double kInverseScaledAxisError = 20 * kUnitRoundoff;  ///< relative to fl(1/r_i)

/// The rotation R(q)/|q|^2 computed in F from q, with every entry within 16 u_F of the exact value
/// (u_F the unit roundoff of F); the derivation is in ellipsoid.cpp. Instantiated for double.
template <class F>
void rotation_from_quaternion(const Eigen::Quaterniond& q, F r[3][3]);

}  // namespace ovoid
