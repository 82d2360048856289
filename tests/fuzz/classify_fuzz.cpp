// Differential fuzz target: classify against the exact oracle (and itself, swapped) on pairs built
// from the input bytes in three ways: raw doubles (any finite values, wide ranges), near-tangent
// pairs (a pair scaled to (1 ± 2^-k) times its contact scale, k up to 60), and exactly touching
// constructions (spheres at integer distances); the last two also scaled by 2^k over the whole
// exponent range. Any disagreement aborts with the pair printed.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/classify.h"
#include "core/contact.h"
#include "core/error.h"
#include "testkit/oracle.h"

namespace {

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;
  std::uint64_t word() {
    std::uint64_t w = 0;
    for (int i = 0; i < 8; ++i) w = (w << 8) | (pos < size ? data[pos++] : 0);
    return w;
  }
  double raw() {
    const std::uint64_t w = word();
    double x;
    std::memcpy(&x, &w, sizeof x);
    return x;
  }
  double in(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(word() >> 11) * 0x1p-53);
  }
  int byte() { return pos < size ? data[pos++] : 0; }
};

void check(const ovoid::Ellipsoid& a, const ovoid::Ellipsoid& b) {
  const ovoid::Relation truth = ovoid::testkit::oracle_relation(a, b);
  const ovoid::ClassifyResult r = ovoid::classify(a, b);
  const ovoid::Relation swapped = ovoid::classify(b, a).relation;
  if (r.relation == truth && swapped == truth) return;
  std::fprintf(stderr, "MISMATCH oracle %s classify %s (%s) swapped %s\n", ovoid::to_string(truth),
               ovoid::to_string(r.relation), ovoid::to_string(r.decided_by),
               ovoid::to_string(swapped));
  for (const ovoid::Ellipsoid* e : {&a, &b}) {
    std::fprintf(stderr, "  c %a %a %a q %a %a %a %a r %a %a %a\n", e->center()(0), e->center()(1),
                 e->center()(2), e->orientation().w(), e->orientation().x(), e->orientation().y(),
                 e->orientation().z(), e->radii()(0), e->radii()(1), e->radii()(2));
  }
  std::abort();
}

/// Checks the pair and, where it is exact (no bit lost to underflow, nothing overflows), the pair
/// scaled by 2^k: the relation must not change. k spans the whole exponent range, where the
/// pre-tests' relative error bounds alone would fail (in_pretest_range, core/prefilter.h).
void check_scaled(const ovoid::Ellipsoid& a, const ovoid::Ellipsoid& b, int k) {
  check(a, b);
  const ovoid::Ellipsoid* pair[2] = {&a, &b};
  Eigen::Vector3d c[2], r[2];
  for (int e = 0; e < 2; ++e) {
    for (int i = 0; i < 3; ++i) {
      c[e](i) = std::ldexp(pair[e]->center()(i), k);
      r[e](i) = std::ldexp(pair[e]->radii()(i), k);
      if (!std::isfinite(c[e](i)) || !std::isfinite(r[e](i)) ||
          std::ldexp(c[e](i), -k) != pair[e]->center()(i) ||
          std::ldexp(r[e](i), -k) != pair[e]->radii()(i))
        return;
    }
  }
  check(ovoid::Ellipsoid(c[0], a.orientation(), r[0]),
        ovoid::Ellipsoid(c[1], b.orientation(), r[1]));
}

ovoid::Ellipsoid nice(Reader& in, double spread) {
  return ovoid::Ellipsoid(
      Eigen::Vector3d(in.in(-spread, spread), in.in(-spread, spread), in.in(-spread, spread)),
      Eigen::Quaterniond(in.in(-1, 1), in.in(-1, 1), in.in(-1, 1), in.in(-1, 1)),
      Eigen::Vector3d(in.in(0.05, 4), in.in(0.05, 4), in.in(0.05, 4)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  try {
    switch (in.byte() % 3) {
      case 0: {  // raw doubles: whatever the bytes say, if the Ellipsoid accepts it
        double v[20];
        for (double& x : v) x = in.raw();
        for (int i = 0; i < 20; ++i) {
          if (!std::isfinite(v[i]) || std::fabs(v[i]) > 0x1p200 ||
              (v[i] != 0 && std::fabs(v[i]) < 0x1p-200))
            return 0;
        }
        const ovoid::Ellipsoid a(
            Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[3], v[4], v[5], v[6]),
            Eigen::Vector3d(std::fabs(v[7]), std::fabs(v[8]), std::fabs(v[9])));
        const ovoid::Ellipsoid b(
            Eigen::Vector3d(v[10], v[11], v[12]), Eigen::Quaterniond(v[13], v[14], v[15], v[16]),
            Eigen::Vector3d(std::fabs(v[17]), std::fabs(v[18]), std::fabs(v[19])));
        check(a, b);
        break;
      }
      case 1: {  // near tangent
        const ovoid::Ellipsoid a = nice(in, 3), b = nice(in, 3);
        const ovoid::Contact c = ovoid::contact(a, b);
        if (!(c.scale > 1e-3 && c.scale < 1e3)) return 0;
        const int k = in.byte() % 61;
        const double t = c.scale * (1 + (in.byte() % 2 ? 1 : -1) * std::ldexp(1.0, -k));
        const int high = in.byte();
        const int scale = (high << 8 | in.byte()) % 2098 - 1074;
        check_scaled(ovoid::Ellipsoid(a.center(), a.orientation(), a.radii() * t),
                     ovoid::Ellipsoid(b.center(), b.orientation(), b.radii() * t), scale);
        break;
      }
      default: {  // spheres at an integer distance, split at a dyadic fraction
        const int x = in.byte() % 16, y = in.byte() % 16, z = in.byte() % 16;
        const double d2 = x * x + y * y + z * z, d = std::sqrt(d2);
        if (d == 0) return 0;
        const double ra = std::floor(d * (1 + in.byte()) / 257.0 * 64) / 64 + 1.0 / 64;
        const double rb = (in.byte() % 3 == 0 ? d : std::floor(d * 64) / 64) - ra;
        if (!(rb > 0)) return 0;
        const int high = in.byte();
        const int scale = (high << 8 | in.byte()) % 2098 - 1074;
        check_scaled(
            ovoid::Ellipsoid(Eigen::Vector3d::Zero(), Eigen::Quaterniond(in.in(-1, 1), 1, 0, 0),
                             Eigen::Vector3d::Constant(ra)),
            ovoid::Ellipsoid(Eigen::Vector3d(x, y, z), Eigen::Quaterniond(1, in.in(-1, 1), 0, 0),
                             Eigen::Vector3d::Constant(rb)),
            scale);
        break;
      }
    }
  } catch (const ovoid::InputError&) {
    return 0;  // zero quaternion, zero radius: rejected at the boundary, as documented
  }
  return 0;
}
