// The methods of the benchmark study (thesis ch. 5 reproduced, issue 3), how they are timed, and
// how their answers are scored against the exact oracle.
//
// All pairs are prepared once (ellipsoids, FCL objects, approximating polyhedra) before anything is
// timed; a set is a list of indices into that storage, so the same pairs are timed by every method.
// Timing, in thread CPU time (the machine is shared): one repetition runs each method over every
// pair of the set, as many passes as it takes to last at least kMinRepetitionSeconds, and reports
// ns per pair; repetitions of the different methods are interleaved so that a slow spell of the
// (shared) machine hits all of them alike. Scoring is a separate, untimed pass that records every
// answer.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bench/peers.h"
#include "core/classify.h"
#include "testkit/pairsets.h"

namespace ovoid::bench {

/// Shortest time one repetition of one method on one set lasts (seconds): long enough that the
/// steady clock's resolution and the loop overhead do not matter.
inline constexpr double kMinRepetitionSeconds = 2e-3;

/// The vertex counts of the thesis's approximating polyhedra (fig 25).
inline constexpr std::array<int, 3> kPolyhedronSizes = {6, 50, 170};

enum class StudyMethod {
  CofactorSturm,
  CofactorDescartes,
  RearrangedSturm,
  RearrangedDescartes,
  Certified,
  ContactFunction,
  FclLibccd,
  FclIndep,
  Polyhedra6,
  Polyhedra50,
  Polyhedra170,
  EnclosingSpheres,
  CoreSpheres,
  Boxes,
};
inline constexpr int kStudyMethodCount = 14;

/// "cofactor-sturm", ..., "classify", "contact-function", "fcl-libccd", "fcl-indep",
/// "gjk-polyhedra-6", ..., "enclosing-spheres", "core-spheres", "aabb".
const char* to_string(StudyMethod m);
/// True for methods whose answer distinguishes touching from overlapping.
bool answers_three_way(StudyMethod m);
/// True for the four plain-double thesis variants.
bool is_thesis_variant(StudyMethod m);

/// Every pair of the run with what the methods need, built before timing.
struct PreparedPairs {
  std::vector<testkit::LabelledPair> pairs;
  std::vector<FclEllipsoid> fcl_a, fcl_b;
  /// polyhedra[k][i]: the vertices approximating pair i's first (a) and second (b) ellipsoid
  /// with kPolyhedronSizes[k] vertices.
  std::array<std::vector<std::vector<Eigen::Vector3d>>, 3> poly_a, poly_b;
};

/// Construction cost, ns per object: median, min, max over repetitions.
struct ConstructionTiming {
  std::string what;
  int objects;
  double ns_median, ns_min, ns_max;
};

/// Builds FCL objects and polyhedra for `pairs` (the ellipsoids are already built) and times
/// each kind of construction separately over the first ellipsoids.
PreparedPairs prepare(std::vector<testkit::LabelledPair> pairs, int repetitions,
                      std::vector<ConstructionTiming>& timings);

struct StudySet {
  std::string name;
  std::vector<size_t> indices;  ///< into PreparedPairs::pairs
};

struct MethodResult {
  StudyMethod method;
  std::string set;
  int pairs = 0;
  double ns_median = 0, ns_min = 0, ns_max = 0;
  int false_collide = 0;   ///< answered collide (overlap or touching), the oracle says separated
  int false_separate = 0;  ///< answered separated, the oracle says they collide
  /// Three-way answers that differ from the oracle's relation; -1 for two-way methods.
  int relation_errors = -1;
  /// The answer per pair of the set, from the untimed pass.
  std::vector<Relation> answers;
  /// GJK methods: mean iterations over the set's colliding and separated pairs (by the oracle),
  /// and how many runs hit kGjkMaxIterations. NaN / 0 otherwise.
  double iterations_colliding = 0, iterations_separated = 0;
  int capped = 0;
  /// classify: pairs decided by each level (Decider order).
  std::array<int, kDeciderCount> decided{};
  int errors() const { return false_collide + false_separate; }
};

/// Scores and times every method on every set; results in (set, method) order.
std::vector<MethodResult> run_study(const PreparedPairs& prepared,
                                    const std::vector<StudySet>& sets,
                                    const std::vector<StudyMethod>& methods, int repetitions);

}  // namespace ovoid::bench
