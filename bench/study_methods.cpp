#include "bench/study_methods.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "core/polyhedron.h"
#include "core/contact.h"
#include "core/prefilter.h"

namespace ovoid::bench {

namespace {

// The time this thread spent running, in ns: on a shared machine it leaves out the spells when the
// thread is descheduled, as Google Benchmark's CPU column does.
double thread_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

constexpr const char* kNames[kStudyMethodCount] = {"cofactor-sturm",    "cofactor-descartes",
                                                   "rearranged-sturm",  "rearranged-descartes",
                                                   "classify",          "contact-function",
                                                   "fcl-libccd",        "fcl-indep",
                                                   "gjk-polyhedra-6",   "gjk-polyhedra-50",
                                                   "gjk-polyhedra-170", "enclosing-spheres",
                                                   "core-spheres",      "aabb"};

volatile unsigned g_sink = 0;  // keeps the timed answers alive

Relation two_way(bool collide) {
  return collide ? Relation::Overlapping : Relation::Separated;
}

Relation contact_relation(const Ellipsoid& a, const Ellipsoid& b) {
  const double s = contact(a, b).scale;
  return s > 1 ? Relation::Separated : s == 1 ? Relation::Touching : Relation::Overlapping;
}

int polyhedron_slot(StudyMethod m) {
  return m == StudyMethod::Polyhedra6 ? 0 : m == StudyMethod::Polyhedra50 ? 1 : 2;
}

// Calls visit(test) with test(i) -> Relation or bool for method m: a direct, inlinable call, so
// that the timed loop measures the method and not a dispatch.
template <class R, class Visit>
R with_method(StudyMethod m, const PreparedPairs& p, Visit visit) {
  const auto& q = p.pairs;
  switch (m) {
    case StudyMethod::CofactorSturm:
      return visit([&](size_t i) { return classify_with(Method::CofactorSturm, q[i].a, q[i].b); });
    case StudyMethod::CofactorDescartes:
      return visit(
          [&](size_t i) { return classify_with(Method::CofactorDescartes, q[i].a, q[i].b); });
    case StudyMethod::RearrangedSturm:
      return visit(
          [&](size_t i) { return classify_with(Method::RearrangedSturm, q[i].a, q[i].b); });
    case StudyMethod::RearrangedDescartes:
      return visit(
          [&](size_t i) { return classify_with(Method::RearrangedDescartes, q[i].a, q[i].b); });
    case StudyMethod::Certified:
      return visit([&](size_t i) { return classify(q[i].a, q[i].b).relation; });
    case StudyMethod::ContactFunction:
      return visit([&](size_t i) { return contact(q[i].a, q[i].b).scale <= 1; });
    case StudyMethod::FclLibccd:
      return visit(
          [&](size_t i) { return fcl_collide(p.fcl_a[i], p.fcl_b[i], FclSolver::Libccd); });
    case StudyMethod::FclIndep:
      return visit([&](size_t i) { return fcl_collide(p.fcl_a[i], p.fcl_b[i], FclSolver::Indep); });
    case StudyMethod::Polyhedra6:
    case StudyMethod::Polyhedra50:
    case StudyMethod::Polyhedra170: {
      const int k = polyhedron_slot(m);
      return visit(
          [&, k](size_t i) { return gjk_intersect(p.poly_a[k][i], p.poly_b[k][i]).intersect; });
    }
    case StudyMethod::EnclosingSpheres:
      return visit([&](size_t i) { return enclosing_sphere_relation(q[i].a, q[i].b); });
    case StudyMethod::CoreSpheres:
      return visit([&](size_t i) { return core_sphere_relation(q[i].a, q[i].b); });
    case StudyMethod::Boxes:
      return visit([&](size_t i) { return box_relation(q[i].a, q[i].b); });
  }
  return R{};
}

Relation as_relation(Relation r) {
  return r;
}
Relation as_relation(bool collide) {
  return two_way(collide);
}

// ns per pair of `passes` passes over the set.
double time_passes(StudyMethod m, const PreparedPairs& p, const std::vector<size_t>& indices,
                   int passes) {
  return with_method<double>(m, p, [&](auto test) {
    unsigned sink = 0;
    const double start = thread_ns();
    for (int k = 0; k < passes; ++k) {
      for (size_t i : indices) sink += static_cast<unsigned>(test(i));
    }
    const double ns = thread_ns() - start;
    g_sink = g_sink + sink;
    return ns / (static_cast<double>(passes) * static_cast<double>(indices.size()));
  });
}

struct Answer {
  Relation relation;
  int iterations = 0;
  bool capped = false;
  Decider decider = Decider::Exact;
};

Answer answer(StudyMethod m, const PreparedPairs& p, size_t i) {
  const Ellipsoid& a = p.pairs[i].a;
  const Ellipsoid& b = p.pairs[i].b;
  switch (m) {
    case StudyMethod::Certified: {
      const ClassifyResult r = classify(a, b);
      return {r.relation, 0, false, r.decided_by};
    }
    case StudyMethod::ContactFunction:
      return {contact_relation(a, b)};
    case StudyMethod::Polyhedra6:
    case StudyMethod::Polyhedra50:
    case StudyMethod::Polyhedra170: {
      const int k = polyhedron_slot(m);
      const GjkResult g = gjk_intersect(p.poly_a[k][i], p.poly_b[k][i]);
      return {two_way(g.intersect), g.iterations, g.capped};
    }
    default:
      break;
  }
  return {with_method<Relation>(m, p, [&](auto test) { return as_relation(test(i)); })};
}

MethodResult score(StudyMethod m, const PreparedPairs& p, const StudySet& set) {
  MethodResult r;
  r.method = m;
  r.set = set.name;
  r.pairs = static_cast<int>(set.indices.size());
  if (answers_three_way(m)) r.relation_errors = 0;
  double iterations[2] = {0, 0};
  int counted[2] = {0, 0};
  for (size_t i : set.indices) {
    const Answer a = answer(m, p, i);
    const Relation truth = p.pairs[i].truth;
    r.answers.push_back(a.relation);
    r.false_collide += collides(a.relation) && !collides(truth);
    r.false_separate += !collides(a.relation) && collides(truth);
    if (answers_three_way(m)) r.relation_errors += a.relation != truth;
    iterations[collides(truth)] += a.iterations;
    ++counted[collides(truth)];
    r.capped += a.capped;
    if (m == StudyMethod::Certified) ++r.decided[static_cast<int>(a.decider)];
  }
  if (m == StudyMethod::Polyhedra6 || m == StudyMethod::Polyhedra50 ||
      m == StudyMethod::Polyhedra170) {
    r.iterations_separated = counted[0] ? iterations[0] / counted[0] : NAN;
    r.iterations_colliding = counted[1] ? iterations[1] / counted[1] : NAN;
  } else {
    r.iterations_separated = r.iterations_colliding = NAN;
  }
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

template <class F>
ConstructionTiming time_construction(const std::string& what, int objects, int repetitions,
                                     F build) {
  std::vector<double> ns;
  for (int r = 0; r < repetitions; ++r) {
    const double start = thread_ns();
    build();
    ns.push_back((thread_ns() - start) / objects);
  }
  return {what, objects, median(ns), *std::min_element(ns.begin(), ns.end()),
          *std::max_element(ns.begin(), ns.end())};
}

}  // namespace

const char* to_string(StudyMethod m) {
  return kNames[static_cast<int>(m)];
}

bool answers_three_way(StudyMethod m) {
  return is_thesis_variant(m) || m == StudyMethod::Certified || m == StudyMethod::ContactFunction;
}

bool is_thesis_variant(StudyMethod m) {
  return m == StudyMethod::CofactorSturm || m == StudyMethod::CofactorDescartes ||
         m == StudyMethod::RearrangedSturm || m == StudyMethod::RearrangedDescartes;
}

PreparedPairs prepare(std::vector<testkit::LabelledPair> pairs, int repetitions,
                      std::vector<ConstructionTiming>& timings) {
  PreparedPairs p;
  p.pairs = std::move(pairs);
  const size_t n = p.pairs.size();
  p.fcl_a.reserve(n);
  p.fcl_b.reserve(n);
  for (const testkit::LabelledPair& q : p.pairs) {
    p.fcl_a.emplace_back(q.a);
    p.fcl_b.emplace_back(q.b);
  }
  for (size_t k = 0; k < kPolyhedronSizes.size(); ++k) {
    const PolyhedronGrid grid = polyhedron_grid(kPolyhedronSizes[k]);
    for (const testkit::LabelledPair& q : p.pairs) {
      p.poly_a[k].push_back(ellipsoid_polyhedron(q.a, grid).vertices);
      p.poly_b[k].push_back(ellipsoid_polyhedron(q.b, grid).vertices);
    }
  }

  // Construction, timed on the first ellipsoid of every pair (objects built and dropped).
  const int objects = static_cast<int>(n);
  timings.push_back(time_construction(
      "ellipsoid (ovoid::Ellipsoid from centre, quaternion, semi-axes)", objects, repetitions, [&] {
        double sink = 0;
        for (const testkit::LabelledPair& q : p.pairs) {
          sink += Ellipsoid(q.a.center(), q.a.orientation(), q.a.radii()).max_radius();
        }
        g_sink = g_sink + static_cast<unsigned>(sink);
      }));
  timings.push_back(time_construction("FCL object (fcl::Ellipsoidd + CollisionObjectd)", objects,
                                      repetitions, [&] {
                                        for (const testkit::LabelledPair& q : p.pairs) {
                                          const FclEllipsoid f(q.a);
                                          g_sink = g_sink + 1;
                                        }
                                      }));
  for (int size : kPolyhedronSizes) {
    const PolyhedronGrid grid = polyhedron_grid(size);
    timings.push_back(time_construction(
        "polyhedron, " + std::to_string(size) + " vertices", objects, repetitions, [&] {
          for (const testkit::LabelledPair& q : p.pairs) {
            g_sink = g_sink + static_cast<unsigned>(ellipsoid_polyhedron(q.a, grid).vertices.size());
          }
        }));
  }
  return p;
}

std::vector<MethodResult> run_study(const PreparedPairs& prepared,
                                    const std::vector<StudySet>& sets,
                                    const std::vector<StudyMethod>& methods, int repetitions) {
  std::vector<MethodResult> results;
  std::vector<int> passes;
  for (const StudySet& set : sets) {
    for (StudyMethod m : methods) {
      results.push_back(score(m, prepared, set));
      // Calibration pass (also a warm-up): how many passes make a repetition long enough.
      const double ns = set.indices.empty() ? 0 : time_passes(m, prepared, set.indices, 1);
      const double pass_seconds = ns * 1e-9 * static_cast<double>(set.indices.size());
      passes.push_back(
          pass_seconds <= 0
              ? 1
              : std::max(1, static_cast<int>(std::ceil(kMinRepetitionSeconds / pass_seconds))));
    }
  }
  std::vector<std::vector<double>> ns(results.size());
  for (int rep = 0; rep < repetitions; ++rep) {
    size_t k = 0;
    for (const StudySet& set : sets) {
      for (StudyMethod m : methods) {
        if (!set.indices.empty()) ns[k].push_back(time_passes(m, prepared, set.indices, passes[k]));
        ++k;
      }
    }
  }
  for (size_t k = 0; k < results.size(); ++k) {
    if (ns[k].empty()) continue;
    results[k].ns_median = median(ns[k]);
    results[k].ns_min = *std::min_element(ns[k].begin(), ns[k].end());
    results[k].ns_max = *std::max_element(ns[k].begin(), ns[k].end());
  }
  return results;
}

}  // namespace ovoid::bench
