// The two constructions of the characteristic quartic agree, and the filtered construction's
// error bounds contain the exact coefficients.
#include "core/characteristic.h"

#include <gmpxx.h>

#include <catch2/catch.hpp>

#include "core/classify.h"
#include "core/exact.h"
#include "tests/core/sets.h"

namespace ovoid {
namespace {

mpq_class to_rational(const Dyadic& x) {
  mpq_class r(x.mantissa());
  if (x.exponent() >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(x.exponent()));
  } else {
    mpq_div_2exp(r.get_mpq_t(), r.get_mpq_t(), static_cast<mp_bitcnt_t>(-x.exponent()));
  }
  return r;
}

// A long double as a rational, exactly: its 64-bit significand splits into two doubles.
mpq_class to_rational(long double x) {
  const double hi = static_cast<double>(x);
  const double lo = static_cast<double>(x - static_cast<long double>(hi));
  return mpq_class(hi) + mpq_class(lo);
}

}  // namespace

TEST_CASE("det(λA + B) of diagonal matrices is the product of the diagonal pencils", "[characteristic]") {
  const Eigen::Vector4d a(1, 2, -3, 0.5), b(4, -1, 2, 3);
  const Quartic<double> f = pencil_determinant(a.asDiagonal().toDenseMatrix(), b.asDiagonal().toDenseMatrix());
  for (double lambda : {-2.0, -0.5, 0.0, 0.7, 3.0}) {
    double expected = 1, got = 0;
    for (int i = 0; i < 4; ++i) expected *= lambda * a(i) + b(i);
    for (int k = 4; k >= 0; --k) got = got * lambda + f.c[k];
    CHECK(got == Approx(expected).epsilon(1e-14));
  }
}

// Premise: with T the map from A's unit-sphere frame to the world, T^T A T = J and
// T^T B T = B', so det(λA + B) det(T)² = det(λJ + B') = -p(λ), det T = r0 r1 r2.
TEST_CASE("the cofactor and rearranged quartics are the same polynomial up to -(r0 r1 r2)^2",
          "[characteristic]") {
  for (const testkit::LabelledPair& p : test::generic_pairs().pairs) {
    const Quartic<double> f = cofactor_quartic(p.a, p.b);
    const Quartic<double> q = rearranged_quartic(p.a, p.b);
    const double det_t = p.a.radii().prod();
    double norm = 0, diff = 0;
    for (int k = 0; k < 5; ++k) {
      norm = std::max(norm, std::fabs(f.c[k]));
      diff = std::max(diff, std::fabs(f.c[k] + q.c[k] / (det_t * det_t)));
    }
    REQUIRE(diff <= 1e-9 * norm);
  }
}

// Premise: the exact frame is the double frame scaled by κ, so the exact monic coefficients are
// p_k = p̃_k / κ^(2(4-k)); every filtered coefficient must lie within its bound of that value.
TEST_CASE("filtered coefficients lie within their certified bounds of the exact ones", "[characteristic]") {
  const testkit::PairSet* sets[] = {&test::near_tangent_pairs(), &test::extreme_pairs()};
  int checked = 0;
  for (const testkit::PairSet* set : sets) {
    for (size_t i = 0; i < set->pairs.size(); i += 3) {
      const testkit::LabelledPair& p = set->pairs[i];
      const PairFrame<Dyadic> exact_frame = exact_pair_frame(p.a, p.b);
      const Quartic<Dyadic> exact = rearranged_from_frame(exact_frame);
      const mpq_class kappa2 = to_rational(exact_frame.kappa2);
      const Quartic<Filtered<double>> fd = rearranged_from_frame(filtered_pair_frame(p.a, p.b));
      const Quartic<Filtered<long double>> fl = rearranged_from_frame(extended_pair_frame(p.a, p.b));
      mpq_class scale = 1;
      for (int k = 4; k >= 0; --k) {
        const mpq_class value = to_rational(exact.c[k]) / scale;
        if (std::isfinite(fd.c[k].bound())) {
          REQUIRE(abs(mpq_class(fd.c[k].v) - value) <= mpq_class(fd.c[k].bound()));
        }
        if (long_double_is_extended() && std::isfinite(static_cast<double>(fl.c[k].bound()))) {
          REQUIRE(abs(to_rational(fl.c[k].v) - value) <= to_rational(fl.c[k].bound()));
        }
        scale *= kappa2;
        ++checked;
      }
    }
  }
  CHECK(checked > 1000);
}

}  // namespace ovoid
