// ovoid::classify_batch — the certified test on many pairs at once, the cheap levels in SIMD.
//
// classify_batch(a, b, n, out) sets out[i] = classify(a[i], b[i]).relation for every i < n: the
// same answers as the scalar classify (core/classify.h), pair by pair, on any input. It runs the
// levels of classify that cost a few nanoseconds — the pre-tests (core/prefilter.h) and the
// double filter (the filtered rearranged quartic, core/characteristic.h, and the closed-form
// Sturm signs with running error bounds, core/roots.h) — on as many pairs as the machine has
// double lanes (2 to 8), with the same formulas, operation for operation, and the same error
// bounds as the scalar code, so a lane answers only where the scalar certified filter would. A lane
// that cannot answer (an uncertain sign, a pair outside the pre-tests' range, a constant term that
// normalized_roots would rescale) is escalated alone to the scalar classify, which then runs its
// wider levels (double-double, exact).
//
// The vector code is compiled for several instruction sets (Highway's foreach_target: SSE4,
// AVX2, AVX-512, ...) and the best one the CPU has is chosen at run time (HWY_DYNAMIC_DISPATCH):
// the library itself is built without -march=native.
//
// Three entry points: arrays of Ellipsoids (each lane's data gathered out of its struct), arrays of
// structs holding both ellipsoids of a pair (strided), and EllipsoidColumns — the pairs' data in
// columns, the fastest (on the generic set about 2.5x the scalar classify, against 1.4x out of
// Ellipsoids; README "Benchmarks").
//
// The decided_by of a vector lane is the scalar level whose test it ran (SphereSeparation ...
// DoubleFilter); an escalated pair's is the scalar classify's. Where a pre-test's sum is near its
// threshold the vector and scalar sums (whose order Eigen chooses) may round differently and name
// different levels; the relation, certified either way, is the same.
#pragma once

#include <cstddef>
#include <vector>

#include "core/characteristic.h"
#include "core/classify.h"
#include "core/ellipsoid.h"
#include "core/ellipsoid_columns.h"

namespace ovoid {

/// out[i] = classify(a[i], b[i]) for i < n (relations identical to the scalar classify).
void classify_batch(const Ellipsoid* a, const Ellipsoid* b, std::size_t n, ClassifyResult* out);

/// The same where pair i is a[i * stride bytes] and b[i * stride bytes]: for arrays of structs
/// that hold both ellipsoids of a pair (e.g. io/pairs_csv.h's PairRow: pass &rows[0].a,
/// &rows[0].b, sizeof(PairRow)). stride must be a multiple of 8 and at least sizeof(Ellipsoid)
/// (else std::invalid_argument).
void classify_batch_strided(const Ellipsoid* a, const Ellipsoid* b, std::size_t stride,
                            std::size_t n, ClassifyResult* out);

/// The same over two equally long vectors (throws std::invalid_argument when they are not).
std::vector<ClassifyResult> classify_batch(const std::vector<Ellipsoid>& a,
                                           const std::vector<Ellipsoid>& b);

/// out[i] = classify(a.ellipsoid(i), b.ellipsoid(i)) for i < a.size(): classify_batch on pairs in
/// columns (the fastest entry point). Throws std::invalid_argument when the sizes differ.
void classify_batch(const EllipsoidColumns& a, const EllipsoidColumns& b, ClassifyResult* out);

/// The vector double filter's coefficients of the rearranged quartic, value and magnitude
/// (Tracked, core/filtered.h), for tests: they equal filtered_quartic(a[i], b[i])'s v and m bit
/// for bit, which shows the vector expression is the scalar one (the error coefficients d, taken
/// from the scalar expression, then apply).
void batch_quartic_values(const Ellipsoid* a, const Ellipsoid* b, std::size_t n,
                          Quartic<Tracked<double>>* out);

/// The instruction set the dispatcher chose on this machine ("AVX3", "AVX2", "SSE4", ...).
const char* classify_batch_target();

}  // namespace ovoid
