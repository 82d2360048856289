// The two constructions of the characteristic quartic agree, and the filtered construction's
// error bounds contain the exact coefficients.
#include "core/characteristic.h"

#include <catch2/catch.hpp>

#include "core/bounded.h"
#include "core/exact.h"
#include "tests/core/sets.h"

namespace ovoid {

TEST_CASE("det(λA + B) of diagonal matrices is the product of the diagonal pencils",
          "[characteristic]") {
  const Eigen::Vector4d a(1, 2, -3, 0.5), b(4, -1, 2, 3);
  const Quartic<double> f =
      pencil_determinant(a.asDiagonal().toDenseMatrix(), b.asDiagonal().toDenseMatrix());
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
// p_k = p̃_k / κ^(2(4-k)); every filtered coefficient must lie within its bound of that value, and
// every double-double coefficient of the division-free frame within its bound of p̃_k itself.
TEST_CASE(
    "filtered and double-double coefficients lie within their certified bounds of the exact ones",
    "[characteristic]") {
  using DD = Bounded<DoubleDouble>;
  const testkit::PairSet* sets[] = {&test::generic_pairs(), &test::near_tangent_pairs(),
                                    &test::extreme_pairs()};
  int checked = 0;
  for (const testkit::PairSet* set : sets) {
    for (size_t i = 0; i < set->pairs.size(); i += 11) {
      const testkit::LabelledPair& p = set->pairs[i];
      const FrameInputs in = frame_inputs(p.a, p.b);
      const PairFrame<Dyadic> exact_frame =
          division_free_frame<Dyadic>(in, [](double x) { return Dyadic(x); });
      const Quartic<Dyadic> exact = rearranged_from_frame(exact_frame);
      const Quartic<Filtered<double>> fd = filtered_quartic(p.a, p.b);
      const Quartic<DD> dd =
          rearranged_from_frame(division_free_frame<DD>(in, [](double x) { return DD::exact(x); }));
      // |x - y| <= bound, in exact dyadic arithmetic.
      auto within = [](const Dyadic& x, const Dyadic& y, const Dyadic& bound) {
        return (bound - (x - y)).sign() >= 0 && (bound + (x - y)).sign() >= 0;
      };
      Dyadic scale(1);
      for (int k = 4; k >= 0; --k) {
        if (std::isfinite(fd.c[k].bound())) {
          REQUIRE(within(Dyadic(fd.c[k].v) * scale, exact.c[k], Dyadic(fd.c[k].bound()) * scale));
        }
        if (std::isfinite(dd.c[k].e)) {
          REQUIRE(
              within(Dyadic(dd.c[k].v.hi) + Dyadic(dd.c[k].v.lo), exact.c[k], Dyadic(dd.c[k].e)));
        }
        scale = scale * exact_frame.kappa2;
        ++checked;
      }
    }
  }
  CHECK(checked > 5000);
}

}  // namespace ovoid
