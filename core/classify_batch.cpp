// The SIMD levels of classify_batch (core/classify_batch.h). This file is compiled once per
// instruction set by Highway's foreach_target (it includes itself through HWY_TARGET_INCLUDE);
// the code between HWY_BEFORE_NAMESPACE and HWY_AFTER_NAMESPACE is the per-target part, the
// HWY_ONCE part the dispatcher and the scalar escalation.
//
// The pairs go through three stages, each on groups of as many pairs as there are double lanes,
// the lanes' data gathered from the Ellipsoids (their stored rotations, scaled axes and bounds,
// core/ellipsoid.h) and the pairs a stage cannot decide compacted into the next stage's list:
//   1. range check (in_pretest_range), enclosing spheres, core spheres, boxes;
//   2. the centre-line projections and the centre segment;
//   3. the double filter: the filtered quartic's values and magnitudes (Tracked), its error
//      coefficients d from the scalar expression (filtered_quartic: they depend only on the
//      expression's shape, core/filtered.h), then the Sturm signs in Bounded arithmetic.
// Out of Ellipsoids every lane's data is gathered (one 368-byte struct per lane); out of
// EllipsoidColumns stage 1 loads whole vectors of consecutive pairs and runs stage 2 at once on
// the same vectors wherever a lane is left undecided (a group of 8 nearly always has one, and
// loading whole vectors costs less than gathering the compacted list again), and stage 3 gathers
// its compacted list out of the columns.
// Every formula is the scalar one of core/prefilter.cpp, core/characteristic.{h,cpp} and
// core/roots.cpp, written in the same order with the same rounding rules; the derivations of the
// error bounds are there, above the scalar code. What is left goes to the scalar classify.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/classify_batch.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/bounded.h"
#include "core/characteristic.h"
#include "core/classify.h"
#include "core/classify_batch.h"
#include "core/ellipsoid.h"

#ifndef OVOID_CLASSIFY_BATCH_SHARED
#define OVOID_CLASSIFY_BATCH_SHARED
namespace ovoid {
namespace batch_detail {

/// What a lane's stage answered: undecided (0), one of the deciders, or escalate to the scalar
/// classify at once (a pair outside the pre-tests' range).
enum Code : int {
  kUndecided = 0,
  kSphereSeparation = 1,
  kSphereOverlap = 2,
  kBoxSeparation = 3,
  kCentreLineSeparation = 4,
  kCentreSegmentOverlap = 5,
  kFilterSeparated = 6,
  kFilterOverlapping = 7,
  kEscalate = 8,
};

/// The answer of each code (indexed by Code; a table, not a switch: the codes of neighbouring
/// pairs are unpredictable, and a mispredicted branch per pair cost more than the stage itself).
/// kUndecided and kEscalate hold a placeholder that a later stage overwrites.
constexpr ClassifyResult kResults[9] = {
    {Relation::Overlapping, Decider::Exact},
    {Relation::Separated, Decider::SphereSeparation},
    {Relation::Overlapping, Decider::SphereOverlap},
    {Relation::Separated, Decider::BoxSeparation},
    {Relation::Separated, Decider::CentreLineSeparation},
    {Relation::Overlapping, Decider::CentreSegmentOverlap},
    {Relation::Separated, Decider::DoubleFilter},
    {Relation::Overlapping, Decider::DoubleFilter},
    {Relation::Overlapping, Decider::Exact},
};

/// Offsets, in doubles from the start of an Ellipsoid, of the stored data the stages read; the
/// same for every Ellipsoid, so they are measured once on one.
struct Layout {
  std::int64_t stride;  ///< sizeof(Ellipsoid) in doubles
  std::int64_t center, radii, box_half, scaled_axes, inverse_scaled_axes, inverse_radii;
};

inline const Layout& layout() {
  static_assert(sizeof(Ellipsoid) % sizeof(double) == 0, "Ellipsoid holds doubles only");
  static const Layout l = [] {
    const Ellipsoid e(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 0, 0, 0),
                      Eigen::Vector3d(1, 2, 3));
    const char* base = reinterpret_cast<const char*>(&e);
    auto at = [&](const double* p) {
      return static_cast<std::int64_t>((reinterpret_cast<const char*>(p) - base) /
                                       static_cast<std::ptrdiff_t>(sizeof(double)));
    };
    Layout out;
    out.stride = static_cast<std::int64_t>(sizeof(Ellipsoid) / sizeof(double));
    out.center = at(e.center().data());
    out.radii = at(e.radii().data());
    out.box_half = at(e.box_half_extents().data());
    out.scaled_axes = at(e.scaled_axes().data());
    out.inverse_scaled_axes = at(e.inverse_scaled_axes().data());
    out.inverse_radii = at(e.inverse_radii().data());
    return out;
  }();
  return l;
}

/// The offset, in doubles from the start of an Ellipsoid, of each EllipsoidColumns::Field (the
/// quaternion's are not read out of Ellipsoids: an escalated pair's Ellipsoid is at hand).
struct AosOffsets {
  std::int64_t field[EllipsoidColumns::kFields];
};
inline const AosOffsets& aos_offsets() {
  static const AosOffsets o = [] {
    using F = EllipsoidColumns::Field;
    const Layout& l = layout();
    AosOffsets out{};
    for (int i = 0; i < 3; ++i) {
      out.field[F::kCenter + i] = l.center + i;
      out.field[F::kRadii + i] = l.radii + i;
      out.field[F::kBoxHalf + i] = l.box_half + i;
      out.field[F::kInverseRadii + i] = l.inverse_radii + i;
    }
    for (int k = 0; k < 9; ++k) {
      out.field[F::kScaledAxes + k] = l.scaled_axes + k;
      out.field[F::kInverseScaledAxes + k] = l.inverse_scaled_axes + k;
    }
    return out;
  }();
  return o;
}

/// The error coefficients d of the filtered quartic's c[0..3] (data-independent, core/filtered.h).
struct Coefficients {
  double d[4];
};
inline const Coefficients& quartic_coefficients() {
  static const Coefficients c = [] {
    const Ellipsoid unit(Eigen::Vector3d::Zero(), Eigen::Quaterniond(1, 0, 0, 0),
                         Eigen::Vector3d(1, 1, 1));
    const Quartic<Filtered<double>> f = filtered_quartic(unit, unit);
    Coefficients out;
    for (int k = 0; k < 4; ++k) out.d[k] = f.c[k].d;
    return out;
  }();
  return c;
}

/// The Ellipsoid `offset` bytes after `e`.
inline const Ellipsoid* at(const Ellipsoid* e, std::size_t offset) {
  return reinterpret_cast<const Ellipsoid*>(reinterpret_cast<const char*>(e) + offset);
}

/// The most double lanes of any target (AVX-512: 8); buffers are sized for it. Columns are padded
/// to a multiple of it, so that whole vectors load past their end.
constexpr std::size_t kMaxLanes = 16;
static_assert(EllipsoidColumns::kPadding % kMaxLanes == 0, "columns padded to whole vectors");

}  // namespace batch_detail
}  // namespace ovoid
#endif  // OVOID_CLASSIFY_BATCH_SHARED

HWY_BEFORE_NAMESPACE();
namespace ovoid {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace bd = batch_detail;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

constexpr double u = kUnitRoundoff;

HWY_INLINE V con(double x) {
  return hn::Set(D(), x);
}

using F = EllipsoidColumns::Field;

/// Where a group of lanes reads its pairs' data, field by field (EllipsoidColumns::Field); side 0
/// is ellipsoid a, side 1 is b.
/// Gathered: out of Ellipsoids, field f of a lane's pair at base[side] + offset[f] + index (the
/// index vector holds pair × stride).
struct Gathered {
  const double* base[2];
  const std::int64_t* offset;
  hn::Vec<DI> index;
  HWY_INLINE V get(int side, int field) const {
    return hn::GatherIndex(D(), base[side] + offset[field], index);
  }
  /// max_radius() / min_radius(), rounded once (centre_segment_overlap's quotient).
  HWY_INLINE V aspect(int, V max, V min) const { return max / min; }
};
/// ColumnsGathered: out of columns `stride` doubles apart, the index vector holding the pairs.
struct ColumnsGathered {
  const double* base[2];
  std::int64_t stride[2];
  hn::Vec<DI> index;
  HWY_INLINE V get(int side, int field) const {
    return hn::GatherIndex(D(), base[side] + field * stride[side], index);
  }
  HWY_INLINE V aspect(int side, V, V) const { return get(side, F::kAspect); }
};
/// Dense: the consecutive pairs at, at + 1, ... of columns, loaded whole.
struct Dense {
  const double* base[2];
  std::int64_t stride[2];
  std::size_t at;
  HWY_INLINE V get(int side, int field) const {
    return hn::LoadU(D(), base[side] + field * stride[side] + at);
  }
  HWY_INLINE V aspect(int side, V, V) const { return get(side, F::kAspect); }
};

/// max_radius() and min_radius(): the largest and smallest semi-axis, exactly (maxCoeff and
/// minCoeff in ellipsoid.cpp), from the stored radii.
struct Extremes {
  V max, min;
};
template <class Source>
HWY_INLINE Extremes extremes(const Source& s, int side) {
  const V r0 = s.get(side, F::kRadii), r1 = s.get(side, F::kRadii + 1),
          r2 = s.get(side, F::kRadii + 2);
  return {hn::Max(hn::Max(r0, r1), r2), hn::Min(hn::Min(r0, r1), r2)};
}

// ---- Tracked and Bounded in lanes (core/filtered.h, core/bounded.h: the same rules) ----

struct TrackedLanes {
  V v, m;
};
HWY_INLINE TrackedLanes operator+(const TrackedLanes& x, const TrackedLanes& y) {
  return {x.v + y.v, x.m + y.m};
}
HWY_INLINE TrackedLanes operator-(const TrackedLanes& x, const TrackedLanes& y) {
  return {x.v - y.v, x.m + y.m};
}
HWY_INLINE TrackedLanes operator*(const TrackedLanes& x, const TrackedLanes& y) {
  return {x.v * y.v, x.m * y.m + con(Filtered<double>::tiny())};
}

struct BoundedLanes {
  V v, e;
};
HWY_INLINE BoundedLanes exact_lanes(double k) {
  return {con(k), hn::Zero(D())};
}
HWY_INLINE BoundedLanes operator+(const BoundedLanes& x, const BoundedLanes& y) {
  using B = Bounded<double>;
  const V v = x.v + y.v;
  return {v, (x.e + y.e + con(B::kU) * hn::Abs(v) + con(B::kEta)) * con(1 + 4 * B::kU)};
}
HWY_INLINE BoundedLanes operator-(const BoundedLanes& x, const BoundedLanes& y) {
  using B = Bounded<double>;
  const V v = x.v - y.v;
  return {v, (x.e + y.e + con(B::kU) * hn::Abs(v) + con(B::kEta)) * con(1 + 4 * B::kU)};
}
HWY_INLINE BoundedLanes operator*(const BoundedLanes& x, const BoundedLanes& y) {
  using B = Bounded<double>;
  const V v = x.v * y.v;
  return {v, (hn::Abs(x.v) * y.e + hn::Abs(y.v) * x.e + x.e * y.e + con(B::kU) * hn::Abs(v) +
              con(4 * B::kEta)) *
                 con(1 + 8 * B::kU)};
}
/// Bounded<double>::sign() > 0 and < 0 (v > e, v < -e).
HWY_INLINE M positive(const BoundedLanes& x) {
  return x.v > x.e;
}
HWY_INLINE M negative(const BoundedLanes& x) {
  return x.v < hn::Neg(x.e);
}
HWY_INLINE V one_where(M m) {
  return hn::IfThenElseZero(m, con(1.0));
}

HWY_INLINE void store_codes(V code, std::size_t count, int* out) {
  HWY_ALIGN double lanes[bd::kMaxLanes];
  hn::Store(code, D(), lanes);
  for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<int>(lanes[i]);
}

// ---- stage 1: range, enclosing spheres, core spheres, boxes (core/prefilter.cpp) ----

template <class Source>
HWY_INLINE V stage_spheres_boxes(const Source& s) {
  const V low = con(0x1p-128), high = con(0x1p128);
  const Extremes ea = extremes(s, 0), eb = extremes(s, 1);
  const V max_a = ea.max, min_a = ea.min, max_b = eb.max, min_b = eb.min;
  V ca[3], cb[3], diff[3];
  for (int i = 0; i < 3; ++i) {
    ca[i] = s.get(0, F::kCenter + i);
    cb[i] = s.get(1, F::kCenter + i);
    diff[i] = ca[i] - cb[i];
  }
  // in_pretest_range
  M in_range = hn::And(min_a >= low, max_a <= high);
  in_range = hn::And(in_range, hn::And(min_b >= low, max_b <= high));
  for (int i = 0; i < 3; ++i) {
    in_range = hn::And(in_range, hn::And(hn::Abs(ca[i]) <= high, hn::Abs(cb[i]) <= high));
  }
  const V distance2 = diff[0] * diff[0] + diff[1] * diff[1] + diff[2] * diff[2];
  const V reach = max_a + max_b;
  const M enclosing = distance2 * con(1 - 16 * u) > reach * reach * con(1 + 16 * u);
  const V core_reach = min_a + min_b;
  const M core = distance2 * con(1 + 16 * u) < core_reach * core_reach * con(1 - 16 * u);
  M box = hn::FirstN(D(), 0);
  for (int i = 0; i < 3; ++i) {
    const V gap = hn::Abs(diff[i]);
    const V box_reach = s.get(0, F::kBoxHalf + i) + s.get(1, F::kBoxHalf + i);
    box = hn::Or(box, gap * con(1 - 4 * u) > box_reach * con(1 + 4 * u));
  }
  // The first test that decides names the level, as in classify; out of range escalates.
  V code = hn::IfThenElseZero(box, con(bd::kBoxSeparation));
  code = hn::IfThenElse(core, con(bd::kSphereOverlap), code);
  code = hn::IfThenElse(enclosing, con(bd::kSphereSeparation), code);
  return hn::IfThenElse(in_range, code, con(bd::kEscalate));
}

// ---- stage 2: centre line and centre segment (core/prefilter.cpp) ----

template <class Source>
HWY_INLINE V stage_centre_line(const Source& s) {
  V n[3];
  for (int i = 0; i < 3; ++i) n[i] = s.get(1, F::kCenter + i) - s.get(0, F::kCenter + i);
  const V length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  // |S^T n| with S = R D stored column-major: (S^T n)_j = sum_i S(i, j) n_i.
  V sigma[2], alpha[2];
  for (int k = 0; k < 2; ++k) {
    V sn[3], wn[3];
    for (int j = 0; j < 3; ++j) {
      sn[j] = s.get(k, F::kScaledAxes + 3 * j + 0) * n[0] +
              s.get(k, F::kScaledAxes + 3 * j + 1) * n[1] +
              s.get(k, F::kScaledAxes + 3 * j + 2) * n[2];
      // (W n)_j = sum_i W(j, i) n_i, W = D^-1 R^T column-major: W(j, i) at 3 i + j.
      wn[j] = s.get(k, F::kInverseScaledAxes + j + 0) * n[0] +
              s.get(k, F::kInverseScaledAxes + j + 3) * n[1] +
              s.get(k, F::kInverseScaledAxes + j + 6) * n[2];
    }
    sigma[k] = hn::Sqrt(sn[0] * sn[0] + sn[1] * sn[1] + sn[2] * sn[2]);
    alpha[k] = hn::Sqrt(wn[0] * wn[0] + wn[1] * wn[1] + wn[2] * wn[2]);
  }
  const Extremes ea = extremes(s, 0), eb = extremes(s, 1);
  const V max_a = ea.max, min_a = ea.min, max_b = eb.max, min_b = eb.min;
  const V slack = con(144 * u) * (max_a + max_b) * hn::Sqrt(length2);
  const M line = length2 * con(1 - 16 * u) > (sigma[0] + sigma[1]) * con(1 + 8 * u) + slack;
  const V aspect = hn::Max(s.aspect(0, max_a, min_a), s.aspect(1, max_b, min_b));
  const V delta = con(2) * (con(75 * u) * aspect * con(1 + 4 * u) + con(4 * u));
  const V one = con(1);
  const M segment = (alpha[0] + alpha[1]) * (one - delta) * con(1 - 4 * u) >
                    alpha[0] * alpha[1] * (one + delta) * (one + delta) * con(1 + 4 * u);
  const V code = hn::IfThenElseZero(segment, con(bd::kCentreSegmentOverlap));
  return hn::IfThenElse(line, con(bd::kCentreLineSeparation), code);
}

// ---- stage 3: the double filter (core/characteristic.{h,cpp}, core/roots.cpp) ----

/// filtered_quartic's values and magnitudes: stored_frame then rearranged_from_frame, the same
/// expressions in the same order (batch_quartic_values lets the tests compare them bit for bit).
template <class Source>
HWY_INLINE void tracked_quartic(const Source& s, TrackedLanes c[5]) {
  constexpr double slack = 1.0 + 0x1p-40;  // kMagnitudeSlack of characteristic.cpp
  TrackedLanes w[3][3], sa[3][3], dc[3];
  for (int i = 0; i < 3; ++i) {
    const V inv_rb = s.get(1, F::kInverseRadii + i) * con(slack);
    const V ra = s.get(0, F::kRadii + i) * con(slack);
    const V diff = s.get(0, F::kCenter + i) - s.get(1, F::kCenter + i);
    dc[i] = {diff, hn::Abs(diff)};
    for (int j = 0; j < 3; ++j) {
      // W_B(i, j) with magnitude 1/r_B,i; S_A(j, i) with magnitude r_A,i (column i of S_A).
      w[i][j] = {s.get(1, F::kInverseScaledAxes + i + 3 * j), inv_rb};
      sa[j][i] = {s.get(0, F::kScaledAxes + j + 3 * i), ra};
    }
  }
  TrackedLanes g[3][3], h[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      g[i][j] = w[i][0] * sa[0][j] + w[i][1] * sa[1][j] + w[i][2] * sa[2][j];
    h[i] = w[i][0] * dc[0] + w[i][1] * dc[1] + w[i][2] * dc[2];
  }
  const TrackedLanes kappa2 = {con(1), con(1)};
  // rearranged_from_frame
  TrackedLanes sm[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      sm[i][j] = g[0][i] * g[0][j] + g[1][i] * g[1][j] + g[2][i] * g[2][j];
      sm[j][i] = sm[i][j];
    }
  }
  TrackedLanes wv[3];
  for (int i = 0; i < 3; ++i) wv[i] = g[0][i] * h[0] + g[1][i] * h[1] + g[2][i] * h[2];
  const TrackedLanes gamma = h[0] * h[0] + h[1] * h[1] + h[2] * h[2] - kappa2;
  const TrackedLanes trace = sm[0][0] + sm[1][1] + sm[2][2];
  const TrackedLanes e2s = (sm[0][0] * sm[1][1] - sm[0][1] * sm[0][1]) +
                           (sm[0][0] * sm[2][2] - sm[0][2] * sm[0][2]) +
                           (sm[1][1] * sm[2][2] - sm[1][2] * sm[1][2]);
  const TrackedLanes m0 = g[1][1] * g[2][2] - g[1][2] * g[2][1];
  const TrackedLanes m1 = g[1][0] * g[2][2] - g[1][2] * g[2][0];
  const TrackedLanes m2 = g[1][0] * g[2][1] - g[1][1] * g[2][0];
  const TrackedLanes det_g = g[0][0] * m0 - g[0][1] * m1 + g[0][2] * m2;
  const TrackedLanes det_s = det_g * det_g;
  const TrackedLanes ww = wv[0] * wv[0] + wv[1] * wv[1] + wv[2] * wv[2];
  const TrackedLanes cross =
      sm[0][1] * wv[0] * wv[1] + sm[0][2] * wv[0] * wv[2] + sm[1][2] * wv[1] * wv[2];
  const TrackedLanes wsw = sm[0][0] * wv[0] * wv[0] + sm[1][1] * wv[1] * wv[1] +
                           sm[2][2] * wv[2] * wv[2] + cross + cross;
  c[4] = kappa2;
  c[3] = trace - gamma;
  c[2] = e2s - gamma * trace + ww;
  c[1] = det_s - gamma * e2s + trace * ww - wsw;
  c[0] = kappa2 * det_s;
}

template <class Source>
HWY_INLINE V stage_double_filter(const Source& s, const bd::Coefficients& coefficients) {
  TrackedLanes q[5];
  tracked_quartic(s, q);
  // Bounded{v, Filtered::bound()} with bound = d m (1 + 4u) (double_filter_level).
  BoundedLanes p[4];
  for (int k = 0; k < 4; ++k) {
    p[k] = {q[k].v, con(coefficients.d[k]) * q[k].m * con(1 + 4 * u)};
  }
  // normalized_roots rescales unless e is in (2^-64, 2^64); such lanes escalate.
  const M unscaled = hn::And(p[0].v > con(0x1p-64), p[0].v < con(0x1p64));
  // sturm_decide (core/roots.cpp) for Bounded<double>, every lane through every step.
  const BoundedLanes& bb = p[3];
  const BoundedLanes& cc = p[2];
  const BoundedLanes& dd = p[1];
  const BoundedLanes& ee = p[0];
  const M descartes = hn::And(positive(dd), hn::And(positive(cc), positive(bb)));
  const BoundedLanes big_p = exact_lanes(3) * bb * bb - exact_lanes(8) * cc;
  const BoundedLanes big_q = exact_lanes(2) * bb * cc - exact_lanes(12) * dd;
  const BoundedLanes big_r = bb * dd - exact_lanes(16) * ee;
  const BoundedLanes big_a = exact_lanes(3) * bb * big_p - exact_lanes(4) * big_q;
  const BoundedLanes p2 = big_p * big_p;
  const BoundedLanes big_s =
      exact_lanes(4) * big_r * big_p + big_a * big_q - exact_lanes(2) * cc * p2;
  const BoundedLanes big_t = big_a * big_r - dd * p2;
  const BoundedLanes big_u = big_p * big_t * big_t - big_q * big_t * big_s + big_r * big_s * big_s;
  const M nd = negative(dd), nr = negative(big_r), nt = negative(big_t);
  const M np = negative(big_p), ns = negative(big_s);
  const M pu = positive(big_u);  // the sign of -U is negative
  M known = hn::Or(positive(dd), nd);
  known = hn::And(known, hn::Or(positive(big_p), np));
  known = hn::And(known, hn::Or(positive(big_r), nr));
  known = hn::And(known, hn::Or(positive(big_s), ns));
  known = hn::And(known, hn::Or(positive(big_t), nt));
  // U matters only where S and T differ in sign.
  const M five = hn::Xor(ns, nt);
  known = hn::And(known, hn::Or(hn::Not(five), hn::Or(pu, negative(big_u))));
  // Sign changes of (+, d, R, T, [-U]) at 0 and of (+, +, P, S, [-U]) at +∞, every sign ±1.
  const V five_v = one_where(five);
  const V at_zero = one_where(nd) + one_where(hn::Xor(nd, nr)) + one_where(hn::Xor(nr, nt)) +
                    five_v * one_where(hn::Xor(nt, pu));
  const V at_infinity =
      one_where(np) + one_where(hn::Xor(np, ns)) + five_v * one_where(hn::Xor(ns, pu));
  const V roots = at_zero - at_infinity;
  known = hn::And(known, unscaled);
  V code = hn::IfThenElseZero(hn::And(known, roots == con(2)), con(bd::kFilterSeparated));
  code = hn::IfThenElse(hn::And(known, roots == con(0)), con(bd::kFilterOverlapping), code);
  // Descartes is read off the unscaled coefficients, as double_filter_level does.
  return hn::IfThenElse(descartes, con(bd::kFilterOverlapping), code);
}

// ---- the driver ----

/// Index lanes for pairs list[i .. i + N), the last one repeated past count, times `scale`.
HWY_INLINE hn::Vec<DI> lanes_of(const std::size_t* list, std::size_t i, std::size_t count,
                                std::int64_t scale) {
  HWY_ALIGN std::int64_t index[bd::kMaxLanes];
  const std::size_t n = hn::Lanes(D());
  for (std::size_t k = 0; k < n; ++k) {
    index[k] = static_cast<std::int64_t>(list[std::min(i + k, count - 1)]) * scale;
  }
  return hn::Load(DI(), index);
}

/// The three stages on blocks of pairs, then the scalar escalation. first(all, start, i, count)
/// is stage 1's source for the block's pairs start + i ...; gathered(list, i, count) the source
/// of a compacted list's pairs list[i] ...; escalate(pair) the scalar classify of a pair.
///
/// kFused: stage 2 runs at once on stage 1's source wherever a lane of the group is undecided
/// (whole vectors out of columns cost less than gathering the compacted list again), its code
/// taken where stage 1 had none.
template <bool kFused, class First, class Gather, class Escalate>
HWY_INLINE void run_stages(std::size_t n, ClassifyResult* out, const First& first,
                           const Gather& gathered, const Escalate& escalate) {
  const bd::Coefficients& coefficients = bd::quartic_coefficients();
  const std::size_t lanes = hn::Lanes(D());
  constexpr std::size_t kBlock = 256;
  std::size_t all[kBlock], next[kBlock], later[kBlock], scalar[kBlock];
  int codes[bd::kMaxLanes];
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t count = std::min(kBlock, n - start);
    for (std::size_t k = 0; k < count; ++k) all[k] = start + k;
    std::size_t n_next = 0, n_later = 0, n_scalar = 0;
    for (std::size_t i = 0; i < count; i += lanes) {
      const std::size_t m = std::min(lanes, count - i);
      const auto source = first(all, start, i, count);
      V code = stage_spheres_boxes(source);
      if (kFused) {
        const M undecided = code == hn::Zero(D());
        if (!hn::AllFalse(D(), undecided)) {
          code = hn::IfThenElse(undecided, stage_centre_line(source), code);
        }
      }
      store_codes(code, m, codes);
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t pair = all[i + k];
        out[pair] = bd::kResults[codes[k]];
        next[n_next] = pair;
        n_next += codes[k] == bd::kUndecided;
        scalar[n_scalar] = pair;
        n_scalar += codes[k] == bd::kEscalate;
      }
    }
    if (kFused) {
      std::copy(next, next + n_next, later);
      n_later = n_next;
      n_next = 0;
    }
    for (std::size_t i = 0; i < n_next; i += lanes) {
      const std::size_t m = std::min(lanes, n_next - i);
      store_codes(stage_centre_line(gathered(next, i, n_next)), m, codes);
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t pair = next[i + k];
        out[pair] = bd::kResults[codes[k]];
        later[n_later] = pair;
        n_later += codes[k] == bd::kUndecided;
      }
    }
    for (std::size_t i = 0; i < n_later; i += lanes) {
      const std::size_t m = std::min(lanes, n_later - i);
      store_codes(stage_double_filter(gathered(later, i, n_later), coefficients), m, codes);
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t pair = later[i + k];
        out[pair] = bd::kResults[codes[k]];
        scalar[n_scalar] = pair;
        n_scalar += codes[k] == bd::kUndecided;
      }
    }
    for (std::size_t k = 0; k < n_scalar; ++k) out[scalar[k]] = escalate(scalar[k]);
  }
}

/// Pairs out of Ellipsoids (arrays of structs, `stride_bytes` apart): every lane gathered.
void ClassifyBatchImpl(const Ellipsoid* a, const Ellipsoid* b, std::size_t stride_bytes,
                       std::size_t n, ClassifyResult* out) {
  const bd::AosOffsets& offsets = bd::aos_offsets();
  const std::int64_t stride = static_cast<std::int64_t>(stride_bytes / sizeof(double));
  const Gathered base{{reinterpret_cast<const double*>(a), reinterpret_cast<const double*>(b)},
                      offsets.field,
                      hn::Zero(DI())};
  auto gathered = [&](const std::size_t* list, std::size_t i, std::size_t count) {
    Gathered g = base;
    g.index = lanes_of(list, i, count, stride);
    return g;
  };
  auto first = [&](const std::size_t* all, std::size_t, std::size_t i, std::size_t count) {
    return gathered(all, i, count);
  };
  auto escalate = [&](std::size_t pair) {
    const std::size_t offset = pair * stride_bytes;
    return classify(*bd::at(a, offset), *bd::at(b, offset));
  };
  run_stages<false>(n, out, first, gathered, escalate);
}

/// Pairs out of columns (EllipsoidColumns): stage 1 loads whole vectors, the later stages
/// gather their compacted lists out of the columns; an escalated pair's Ellipsoids are rebuilt.
void ClassifyColumnsImpl(const EllipsoidColumns& a, const EllipsoidColumns& b,
                         ClassifyResult* out) {
  const double* base[2] = {a.column(0), b.column(0)};
  const std::int64_t stride[2] = {static_cast<std::int64_t>(a.column(1) - a.column(0)),
                                  static_cast<std::int64_t>(b.column(1) - b.column(0))};
  auto first = [&](const std::size_t*, std::size_t start, std::size_t i, std::size_t) {
    // Columns are padded to a multiple of kMaxLanes, so a whole vector is there past size().
    return Dense{{base[0], base[1]}, {stride[0], stride[1]}, start + i};
  };
  auto gathered = [&](const std::size_t* list, std::size_t i, std::size_t count) {
    return ColumnsGathered{{base[0], base[1]}, {stride[0], stride[1]}, lanes_of(list, i, count, 1)};
  };
  auto escalate = [&](std::size_t pair) { return classify(a.ellipsoid(pair), b.ellipsoid(pair)); };
  run_stages<true>(a.size(), out, first, gathered, escalate);
}

void BatchQuartic(const Ellipsoid* a, const Ellipsoid* b, std::size_t n,
                  Quartic<Tracked<double>>* out) {
  const bd::AosOffsets& offsets = bd::aos_offsets();
  const std::int64_t stride = static_cast<std::int64_t>(sizeof(Ellipsoid) / sizeof(double));
  const std::size_t lanes = hn::Lanes(D());
  std::size_t list[bd::kMaxLanes];
  HWY_ALIGN double v[bd::kMaxLanes], m[bd::kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    for (std::size_t k = 0; k < count; ++k) list[k] = i + k;
    const Gathered g{{reinterpret_cast<const double*>(a), reinterpret_cast<const double*>(b)},
                     offsets.field,
                     lanes_of(list, 0, count, stride)};
    TrackedLanes q[5];
    tracked_quartic(g, q);
    for (int c = 0; c < 5; ++c) {
      hn::Store(q[c].v, D(), v);
      hn::Store(q[c].m, D(), m);
      for (std::size_t k = 0; k < count; ++k) out[i + k].c[c] = Tracked<double>{v[k], m[k]};
    }
  }
}

const char* TargetName() {
  return hwy::TargetName(HWY_TARGET);
}

}  // namespace HWY_NAMESPACE
}  // namespace ovoid
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ovoid {

HWY_EXPORT(ClassifyBatchImpl);
HWY_EXPORT(BatchQuartic);
HWY_EXPORT(ClassifyColumnsImpl);
HWY_EXPORT(TargetName);

void classify_batch(const Ellipsoid* a, const Ellipsoid* b, std::size_t n, ClassifyResult* out) {
  if (n == 0) return;
  HWY_DYNAMIC_DISPATCH(ClassifyBatchImpl)(a, b, sizeof(Ellipsoid), n, out);
}

void classify_batch_strided(const Ellipsoid* a, const Ellipsoid* b, std::size_t stride,
                            std::size_t n, ClassifyResult* out) {
  if (stride % sizeof(double) != 0 || stride < sizeof(Ellipsoid)) {
    throw std::invalid_argument("classify_batch_strided: stride " + std::to_string(stride) +
                                " is not a multiple of 8 bytes of at least sizeof(Ellipsoid)");
  }
  if (n == 0) return;
  HWY_DYNAMIC_DISPATCH(ClassifyBatchImpl)(a, b, stride, n, out);
}

std::vector<ClassifyResult> classify_batch(const std::vector<Ellipsoid>& a,
                                           const std::vector<Ellipsoid>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("classify_batch: " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " ellipsoids");
  }
  std::vector<ClassifyResult> out(a.size());
  classify_batch(a.data(), b.data(), a.size(), out.data());
  return out;
}

void classify_batch(const EllipsoidColumns& a, const EllipsoidColumns& b, ClassifyResult* out) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("classify_batch: columns of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " ellipsoids");
  }
  if (a.size() == 0) return;
  HWY_DYNAMIC_DISPATCH(ClassifyColumnsImpl)(a, b, out);
}

void batch_quartic_values(const Ellipsoid* a, const Ellipsoid* b, std::size_t n,
                          Quartic<Tracked<double>>* out) {
  if (n == 0) return;
  HWY_DYNAMIC_DISPATCH(BatchQuartic)(a, b, n, out);
}

const char* classify_batch_target() {
  return HWY_DYNAMIC_DISPATCH(TargetName)();
}

}  // namespace ovoid
#endif  // HWY_ONCE
