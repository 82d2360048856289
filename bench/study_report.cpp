#include "bench/study_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"

namespace ovoid::bench {

namespace {

// Thesis Table 1 (§5.1.2; SGI Onyx, 195 MHz R10000), average µs per pair, quoted for comparison:
// {separated, colliding} for cofactor+Sturm, cofactor+Descartes, rearranged+Sturm,
// rearranged+Descartes. Not a result of this run: the one table of figures from elsewhere.
struct ThesisRow {
  StudyMethod method;
  double separated_us, colliding_us;
};
constexpr ThesisRow kThesisTable1[] = {{StudyMethod::CofactorSturm, 23.34, 22.39},
                                       {StudyMethod::CofactorDescartes, 19.80, 20.98},
                                       {StudyMethod::RearrangedSturm, 22.17, 20.06},
                                       {StudyMethod::RearrangedDescartes, 18.67, 16.56}};

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Three significant figures, no exponent for the ranges a benchmark produces.
std::string sig(double v) {
  if (std::isnan(v)) return "";
  const double a = std::fabs(v);
  const int digits = a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3;
  return fixed(v, digits);
}

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0e", v);
  return buf;
}

const MethodResult* find(const StudyRun& run, StudyMethod m, const std::string& set) {
  for (const MethodResult& r : run.results) {
    if (r.method == m && r.set == set) return &r;
  }
  return nullptr;
}

const StudySet* find_set(const StudyRun& run, const std::string& name) {
  for (const StudySet& s : run.sets) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

double rate(const MethodResult& r) {
  return r.pairs ? static_cast<double>(r.errors()) / r.pairs : 0;
}

std::string seeds_text(const StudyRun& run) {
  std::string s;
  for (const GeneratedSet& g : run.generated)
    s += (s.empty() ? "" : ", ") + g.name + " " + std::to_string(g.seed);
  return s;
}

struct EpsilonErrors {
  double epsilon;
  int pairs = 0, false_collide = 0, false_separate = 0;
  int errors() const { return false_collide + false_separate; }
};

// Errors of one method on the near-tangent set, per |ε| (both sides together).
std::vector<EpsilonErrors> near_tangent_errors(const StudyRun& run, const MethodResult& r) {
  std::vector<EpsilonErrors> out;
  for (double e : run.epsilons) out.push_back({e});
  const StudySet* set = find_set(run, "near-tangent");
  if (!set || r.set != "near-tangent") return out;
  for (size_t k = 0; k < set->indices.size(); ++k) {
    const testkit::LabelledPair& p = run.prepared->pairs[set->indices[k]];
    for (EpsilonErrors& e : out) {
      if (std::fabs(p.epsilon) != e.epsilon) continue;
      ++e.pairs;
      e.false_collide += collides(r.answers[k]) && !collides(p.truth);
      e.false_separate += !collides(r.answers[k]) && collides(p.truth);
    }
  }
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string gnuplot_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot open for writing");
  out << text;
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace

std::string results_csv(const StudyRun& run) {
  std::ostringstream o;
  o << "# ovoid bench: one row per method x set; ns per pair (thread CPU time) = median, min, max "
       "of "
    << run.repetitions << " repetitions over every pair of the set\n"
    << "# machine: " << run.machine.cpu << ", " << run.machine.cores << " cores, " << run.machine.os
    << '\n'
    << "# compiler: " << run.machine.compiler << ", " << run.machine.build << '\n'
    << "# command: " << run.command << '\n'
    << "# seeds: " << seeds_text(run) << "; labels by the exact oracle (testkit/oracle.h)\n"
    << "# false_collide: answered collide (overlap or touching) where the oracle says separated; "
       "false_separate: the opposite\n"
    << "method,set,pairs,ns_per_pair_median,ns_per_pair_min,ns_per_pair_max,false_collide,false_"
       "separate,errors,"
       "error_rate,relation_errors,gjk_iterations_colliding,gjk_iterations_separated\n";
  for (const MethodResult& r : run.results) {
    o << to_string(r.method) << ',' << r.set << ',' << r.pairs << ',' << fixed(r.ns_median, 2)
      << ',' << fixed(r.ns_min, 2) << ',' << fixed(r.ns_max, 2) << ',' << r.false_collide << ','
      << r.false_separate << ',' << r.errors() << ',' << fixed(rate(r), 6) << ','
      << (r.relation_errors < 0 ? "" : std::to_string(r.relation_errors)) << ','
      << fixed(r.iterations_colliding, 2) << ',' << fixed(r.iterations_separated, 2) << '\n';
  }
  return o.str();
}

nlohmann::json results_json(const StudyRun& run) {
  nlohmann::json results = nlohmann::json::array(), near = nlohmann::json::array();
  for (const MethodResult& r : run.results) {
    nlohmann::json j = {{"method", to_string(r.method)},
                        {"set", r.set},
                        {"pairs", r.pairs},
                        {"ns_per_pair_median", r.ns_median},
                        {"ns_per_pair_min", r.ns_min},
                        {"ns_per_pair_max", r.ns_max},
                        {"false_collide", r.false_collide},
                        {"false_separate", r.false_separate},
                        {"errors", r.errors()}};
    j["relation_errors"] =
        r.relation_errors < 0 ? nlohmann::json(nullptr) : nlohmann::json(r.relation_errors);
    if (!std::isnan(r.iterations_colliding) || !std::isnan(r.iterations_separated)) {
      j["gjk_iterations"] = {{"colliding", std::isnan(r.iterations_colliding)
                                               ? nlohmann::json(nullptr)
                                               : nlohmann::json(r.iterations_colliding)},
                             {"separated", std::isnan(r.iterations_separated)
                                               ? nlohmann::json(nullptr)
                                               : nlohmann::json(r.iterations_separated)},
                             {"capped", r.capped}};
    }
    if (r.method == StudyMethod::Certified) {
      nlohmann::json d = nlohmann::json::object();
      for (int k = 0; k < kDeciderCount; ++k) d[to_string(static_cast<Decider>(k))] = r.decided[k];
      j["decided_by"] = d;
    }
    results.push_back(j);
    if (r.set == "near-tangent") {
      for (const EpsilonErrors& e : near_tangent_errors(run, r)) {
        near.push_back({{"method", to_string(r.method)},
                        {"epsilon", e.epsilon},
                        {"pairs", e.pairs},
                        {"false_collide", e.false_collide},
                        {"false_separate", e.false_separate},
                        {"errors", e.errors()}});
      }
    }
  }
  nlohmann::json sets = nlohmann::json::array(), construction = nlohmann::json::array();
  for (const GeneratedSet& g : run.generated) {
    sets.push_back({{"name", g.name},
                    {"seed", g.seed},
                    {"pairs", g.pairs},
                    {"label_seconds", g.label_seconds}});
  }
  for (const ConstructionTiming& c : run.construction) {
    construction.push_back({{"object", c.what},
                            {"objects", c.objects},
                            {"ns_per_object_median", c.ns_median},
                            {"ns_per_object_min", c.ns_min},
                            {"ns_per_object_max", c.ns_max}});
  }
  return {{"version", 1},
          {"machine",
           {{"cpu", run.machine.cpu},
            {"cores", run.machine.cores},
            {"os", run.machine.os},
            {"compiler", run.machine.compiler},
            {"build", run.machine.build}}},
          {"command", run.command},
          {"mode", run.mode},
          {"repetitions", run.repetitions},
          {"generated_sets", sets},
          {"excluded", run.excluded},
          {"results", results},
          {"near_tangent", near},
          {"construction", construction},
          {"seconds", run.seconds}};
}

std::string summary_markdown(const StudyRun& run) {
  std::ostringstream o;
  o << "# ovoid benchmark study\n\n"
    << "- Machine: " << run.machine.cpu << ", " << run.machine.cores << " logical cores, "
    << run.machine.os << '\n'
    << "- Compiler: " << run.machine.compiler << " (" << run.machine.build << ")\n"
    << "- Command: `" << run.command << "` (" << run.mode << " run, " << fixed(run.seconds, 1)
    << " s in all)\n"
    << "- Sets (generated with fixed seeds, labelled by the exact oracle before timing):";
  for (const GeneratedSet& g : run.generated) {
    o << ' ' << g.name << " " << g.pairs << " pairs (seed " << g.seed << ", labelled in "
      << fixed(g.label_seconds, 1) << " s);";
  }
  for (const std::string& e : run.excluded) o << "\n- Left out: " << e;
  o << "\n- Timing: ns per pair in thread CPU time, median (min–max) of " << run.repetitions
    << " repetitions; each repetition runs the method over every pair of the set (at least "
    << fixed(kMinRepetitionSeconds * 1e3, 0)
    << " ms), repetitions of all methods interleaved. Ellipsoids, FCL objects and polyhedra are "
       "built before "
       "timing (construction below).\n"
    << "- Errors against the oracle: *false collide* = answered collide (overlap or touching) for "
       "a separated "
       "pair; *false separate* = answered separated for a colliding pair.\n\n";

  // Thesis Table 1 beside this run.
  o << "## Thesis Table 1 beside ovoid on this machine\n\n"
    << "The thesis's figures are quoted from its Table 1 (SGI Onyx, 195 MHz R10000, µs per pair); "
       "ovoid's are this "
       "run's medians on the generic set's separated and colliding pairs.\n\n"
    << "| variant | pairs | thesis µs/pair | ovoid ns/pair | speed-up | ovoid errors "
       "|\n|---|---|---|---|---|---|\n";
  for (const ThesisRow& t : kThesisTable1) {
    for (int side = 0; side < 2; ++side) {
      const MethodResult* r = find(run, t.method, side ? "generic-colliding" : "generic-separated");
      if (!r) continue;
      const double thesis = side ? t.colliding_us : t.separated_us;
      o << "| " << to_string(t.method) << " | " << (side ? "colliding" : "separated") << " | "
        << fixed(thesis, 2) << " | " << sig(r->ns_median) << " | "
        << sig(thesis * 1e3 / r->ns_median) << "× | " << r->errors() << " |\n";
    }
  }
  for (int side = 0; side < 2; ++side) {
    const MethodResult* r =
        find(run, StudyMethod::Certified, side ? "generic-colliding" : "generic-separated");
    if (r) {
      o << "| classify (certified) | " << (side ? "colliding" : "separated") << " | — | "
        << sig(r->ns_median) << " | — | " << r->errors() << " |\n";
    }
  }

  // classify against the peer and the fastest thesis variant, per set.
  o << "\n## Certified classify against FCL and the thesis variants, per set\n\n"
    << "Ratios use the medians of this run on the same pairs (FCL ÷ classify > 1: classify is "
       "faster).\n\n"
    << "| set | pairs | classify ns | classify errors | FCL (libccd) ns | FCL errors | FCL ÷ "
       "classify | FCL indep ns | "
       "indep errors | indep ÷ classify | fastest thesis variant | its ns | its errors | classify "
       "÷ it |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StudySet& s : run.sets) {
    const MethodResult* c = find(run, StudyMethod::Certified, s.name);
    const MethodResult* f = find(run, StudyMethod::FclLibccd, s.name);
    const MethodResult* g = find(run, StudyMethod::FclIndep, s.name);
    if (!c || !f || !g || c->pairs == 0) continue;
    const MethodResult* fastest = nullptr;
    for (const MethodResult& r : run.results) {
      if (r.set == s.name && is_thesis_variant(r.method) &&
          (!fastest || r.ns_median < fastest->ns_median))
        fastest = &r;
    }
    o << "| " << s.name << " | " << c->pairs << " | " << sig(c->ns_median) << " | " << c->errors()
      << " | " << sig(f->ns_median) << " | " << f->errors() << " | "
      << sig(f->ns_median / c->ns_median) << "× | " << sig(g->ns_median) << " | " << g->errors()
      << " | " << sig(g->ns_median / c->ns_median) << "× | " << to_string(fastest->method) << " | "
      << sig(fastest->ns_median) << " | " << fastest->errors() << " | "
      << sig(c->ns_median / fastest->ns_median) << " |\n";
  }
  o << "\nWhich level of classify decided, share of the set's pairs (%):\n\n| set |";
  for (int k = 0; k < kDeciderCount; ++k) o << ' ' << to_string(static_cast<Decider>(k)) << " |";
  o << " relation errors |\n|---|";
  for (int k = 0; k <= kDeciderCount; ++k) o << "---|";
  o << '\n';
  for (const StudySet& s : run.sets) {
    const MethodResult* c = find(run, StudyMethod::Certified, s.name);
    if (!c || c->pairs == 0) continue;
    o << "| " << s.name << " |";
    for (int k = 0; k < kDeciderCount; ++k)
      o << ' ' << fixed(100.0 * c->decided[k] / c->pairs, 2) << " |";
    o << ' ' << c->relation_errors << " |\n";
  }

  // Near tangency.
  const StudySet* near = find_set(run, "near-tangent");
  if (near && !near->indices.empty()) {
    o << "\n## Near tangency: errors per ε (both sides together)\n\n"
      << "Each pair is scaled to (1 ∓ ε) times its touching scale; the oracle labels it. 'fails "
         "from' is the largest "
         "ε with an error (— when none).\n\n| method | fails from ε |";
    for (double e : run.epsilons) o << ' ' << sci(e) << " |";
    o << "\n|---|---|";
    for (size_t k = 0; k < run.epsilons.size(); ++k) o << "---|";
    o << '\n';
    for (const MethodResult& r : run.results) {
      if (r.set != "near-tangent") continue;
      const std::vector<EpsilonErrors> per = near_tangent_errors(run, r);
      std::string first = "—";
      for (const EpsilonErrors& e : per) {
        if (e.errors() > 0) {
          first = sci(e.epsilon);
          break;
        }
      }
      o << "| " << to_string(r.method) << " | " << first << " |";
      for (const EpsilonErrors& e : per) o << ' ' << e.errors() << '/' << e.pairs << " |";
      o << '\n';
    }
  }

  // Polyhedra (charts 1-2).
  o << "\n## Polyhedra with libccd's GJK (thesis §5.2, charts 1–2)\n\n"
    << "Vertices on each ellipsoid's surface (superquadric parameterisation, n = e = 1), so the "
       "polyhedra are "
       "inscribed: their errors are missed collisions of the true ellipsoids. Iterations = GJK "
       "loop iterations.\n\n"
    << "| vertices | ns separated | ns colliding | colliding ÷ separated | iterations separated | "
       "iterations colliding "
       "| ÷ rearranged-descartes (generic) | false separate generic | near-tangent | touching | "
       "extreme |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const MethodResult* fastest_generic = find(run, StudyMethod::RearrangedDescartes, "generic");
  for (StudyMethod m :
       {StudyMethod::Polyhedra6, StudyMethod::Polyhedra50, StudyMethod::Polyhedra170}) {
    const MethodResult* sep = find(run, m, "generic-separated");
    const MethodResult* col = find(run, m, "generic-colliding");
    const MethodResult* gen = find(run, m, "generic");
    if (!sep || !col || !gen) continue;
    o << "| "
      << kPolyhedronSizes[m == StudyMethod::Polyhedra6    ? 0
                          : m == StudyMethod::Polyhedra50 ? 1
                                                          : 2]
      << " | " << sig(sep->ns_median) << " | " << sig(col->ns_median) << " | "
      << sig(col->ns_median / sep->ns_median) << " | " << sig(gen->iterations_separated) << " | "
      << sig(gen->iterations_colliding) << " | "
      << (fastest_generic ? sig(gen->ns_median / fastest_generic->ns_median) + "×"
                          : std::string(""))
      << " | " << gen->false_separate << '/' << gen->pairs << " |";
    for (const char* set : {"near-tangent", "touching", "extreme"}) {
      const MethodResult* r = find(run, m, set);
      o << ' '
        << (r ? std::to_string(r->false_separate) + "/" + std::to_string(r->pairs)
              : std::string(""))
        << " |";
    }
    o << '\n';
  }

  // Every method on every set.
  o << "\n## Every method on every set\n\n"
    << "ns per pair median (min–max); errors as false collide / false separate; × FCL = the "
       "method's median ÷ "
       "FCL (libccd)'s on the same set.\n";
  for (const StudySet& s : run.sets) {
    const MethodResult* f = find(run, StudyMethod::FclLibccd, s.name);
    o << "\n### " << s.name << " (" << s.indices.size() << " pairs)\n\n"
      << "| method | ns/pair median | min–max | false collide | false separate | error rate | × "
         "FCL |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const MethodResult& r : run.results) {
      if (r.set != s.name) continue;
      o << "| " << to_string(r.method) << " | " << sig(r.ns_median) << " | " << sig(r.ns_min) << "–"
        << sig(r.ns_max) << " | " << r.false_collide << " | " << r.false_separate << " | "
        << fixed(100 * rate(r), 2) << " % | "
        << (f && f->ns_median > 0 ? sig(r.ns_median / f->ns_median) : std::string("")) << " |\n";
    }
  }

  o << "\n## Construction (before timing), ns per object\n\n| object | objects | median | min–max "
       "|\n|---|---|---|---|\n";
  for (const ConstructionTiming& c : run.construction) {
    o << "| " << c.what << " | " << c.objects << " | " << sig(c.ns_median) << " | " << sig(c.ns_min)
      << "–" << sig(c.ns_max) << " |\n";
  }
  o << "\n## Plots\n\n![run time against error](runtime_vs_error.png)\n\n"
    << "![error rate against epsilon](error_vs_epsilon.png)\n";
  return o.str();
}

std::vector<std::string> write_plots(const StudyRun& run, const std::string& dir,
                                     std::vector<std::string>& warnings) {
  std::vector<std::string> written;
  const std::string machine =
      run.machine.cpu + ", " + run.machine.compiler.substr(0, run.machine.compiler.find(' ', 5));

  // Run time against error on all pairs: one point per method, grouped by family (one gnuplot
  // index block each); zero errors sit on the floor line. Labels alternate above and below.
  const StudySet* all = find_set(run, "all");
  const std::string rt_dat = dir + "/runtime_vs_error.dat", rt_gp = dir + "/runtime_vs_error.gp";
  const char* kFamilies[] = {"thesis variants (plain double)",
                             "ovoid classify (certified)",
                             "contact function",
                             "FCL collide (peer)",
                             "libccd GJK on polyhedra",
                             "bounding spheres and boxes"};
  auto family = [](StudyMethod m) {
    if (is_thesis_variant(m)) return 0;
    if (m == StudyMethod::Certified) return 1;
    if (m == StudyMethod::ContactFunction) return 2;
    if (m == StudyMethod::FclLibccd || m == StudyMethod::FclIndep) return 3;
    if (m == StudyMethod::Polyhedra6 || m == StudyMethod::Polyhedra50 ||
        m == StudyMethod::Polyhedra170)
      return 4;
    return 5;
  };
  std::string source_sets;
  for (const GeneratedSet& g : run.generated)
    source_sets += (source_sets.empty() ? "" : ", ") + g.name;
  if (all && !all->indices.empty()) {
    const double floor = 0.5 / static_cast<double>(all->indices.size());
    double ns_lo = 1e300, ns_hi = 0;
    for (const MethodResult& r : run.results) {
      if (r.set != "all" || !(r.ns_median > 0)) continue;
      ns_lo = std::min(ns_lo, r.ns_median);
      ns_hi = std::max(ns_hi, r.ns_median);
    }
    if (ns_hi <= 0) ns_lo = ns_hi = 1;
    std::ostringstream d;
    d << "# method ns_per_pair_median error_rate errors label_side (set 'all', "
      << all->indices.size() << " pairs); one block per family\n";
    int k = 0;  // label side alternates along the methods
    for (int f = 0; f < 6; ++f) {
      d << '"' << kFamilies[f] << "\" x y e s\n";
      for (const MethodResult& r : run.results) {
        if (r.set != "all" || family(r.method) != f) continue;
        d << '"' << to_string(r.method) << "\" " << r.ns_median << ' ' << std::max(rate(r), floor)
          << ' ' << r.errors() << ' ' << (k++ % 2 ? -1 : 1) << '\n';
      }
      d << "\n\n";
    }
    write_file(rt_dat, d.str());
    std::ostringstream g;
    g << "set terminal pngcairo enhanced size 1100,750 font ',11'\nset output "
      << gnuplot_string(dir + "/runtime_vs_error.png") << "\nset logscale xy\nset grid\n"
      << "set format x '10^{%L}'\nset format y '10^{%L}'\nset key bottom left box opaque "
         "noenhanced\n"
      << "set title "
      << gnuplot_string("Run time against error, all " + std::to_string(all->indices.size()) +
                        " pairs (" + source_sets + ") - " + machine)
      << " noenhanced\nset xlabel 'ns per pair (median of " << run.repetitions << " repetitions)'\n"
      << "set ylabel 'error rate (false collide + false separate) / pairs'\n"
      << "set yrange [" << floor / 4 << ":1.5]\nset xrange [" << ns_lo / 2 << ':' << ns_hi * 8
      << "]\n"
      << "set arrow from graph 0, first " << floor << " to graph 1, first " << floor
      << " nohead dashtype 2\n"
      << "set label "
      << gnuplot_string("no error in " + std::to_string(all->indices.size()) + " pairs")
      << " at graph 0.75, first " << floor * 0.7 << '\n'
      << "plot for [i=0:5] " << gnuplot_string(rt_dat)
      << " index i using 2:3 with points pointtype 7+i pointsize 1.8 title columnheader(1), \\\n"
      << "  for [i=0:5] '' index i using 2:($5 > 0 ? $3 * 1.25 : $3 / 1.3):1 with labels left "
         "offset 1,0 "
         "font ',10' noenhanced notitle\n";
    write_file(rt_gp, g.str());
  }

  // Error rate against ε on the near-tangent set, one line per method that is meant to be exact
  // on the ellipsoids (the bounding volumes and the coarse polyhedra are wrong on one side at every
  // ε: their rows are in the summary's table).
  const StudySet* near = find_set(run, "near-tangent");
  const std::string ep_dat = dir + "/error_vs_epsilon.dat", ep_gp = dir + "/error_vs_epsilon.gp";
  std::vector<const MethodResult*> near_results;
  for (const MethodResult& r : run.results) {
    if (r.set == "near-tangent" && family(r.method) < 5 && r.method != StudyMethod::Polyhedra6 &&
        r.method != StudyMethod::Polyhedra50) {
      near_results.push_back(&r);
    }
  }
  if (near && !near->indices.empty() && !near_results.empty()) {
    std::vector<std::vector<EpsilonErrors>> per;
    for (const MethodResult* r : near_results) per.push_back(near_tangent_errors(run, *r));
    const int pairs_per_epsilon = per.front().front().pairs;
    const double floor = 0.5 / std::max(1, pairs_per_epsilon);
    std::ostringstream d;
    d << "epsilon";
    for (const MethodResult* r : near_results) d << ' ' << to_string(r->method);
    d << '\n';
    for (size_t e = 0; e < run.epsilons.size(); ++e) {
      d << run.epsilons[e];
      for (const std::vector<EpsilonErrors>& p : per) {
        d << ' '
          << std::max(floor, p[e].pairs ? static_cast<double>(p[e].errors()) / p[e].pairs : 0.0);
      }
      d << '\n';
    }
    write_file(ep_dat, d.str());
    std::ostringstream g;
    g << "set terminal pngcairo enhanced size 1100,750 font ',11'\nset output "
      << gnuplot_string(dir + "/error_vs_epsilon.png")
      << "\nset logscale xy\nset grid\nset key outside right top font ',10' noenhanced\nset xrange "
         "[*:*] reverse\n"
      << "set format x '10^{%L}'\nset format y '10^{%L}'\n"
      << "set title "
      << gnuplot_string("Error rate against epsilon, near-tangent set (" +
                        std::to_string(pairs_per_epsilon) + " pairs per epsilon, both sides) - " +
                        machine)
      << " noenhanced\nset xlabel 'epsilon (each pair scaled to (1 -/+ epsilon) times its touching "
         "scale)' "
         "noenhanced\n"
      << "set ylabel 'error rate at that epsilon'\nset yrange [" << floor / 4 << ":1.5]\n"
      << "set arrow from graph 0, first " << floor << " to graph 1, first " << floor
      << " nohead dashtype 2\n"
      << "set label 'no error' at graph 0.01, first " << floor * 0.7 << '\n'
      << "plot for [i=2:" << near_results.size() + 1 << "] " << gnuplot_string(ep_dat)
      << " using 1:(column(i) * (1 + 0.04 * (i - 2))) with linespoints linewidth 2 pointsize 1.3 "
         "title "
         "columnheader(i)\n";
    write_file(ep_gp, g.str());
  }

  for (const std::string& name :
       {std::string("runtime_vs_error"), std::string("error_vs_epsilon")}) {
    const std::string gp = dir + "/" + name + ".gp";
    if (!std::ifstream(gp)) continue;
    const std::string cmd =
        "gnuplot " + shell_quote(gp) + " 2> " + shell_quote(dir + "/" + name + ".log");
    if (std::system(cmd.c_str()) != 0) {
      warnings.push_back("gnuplot failed on " + gp +
                         " (is gnuplot installed? scripts/setup.sh installs it); see " + dir + "/" +
                         name + ".log");
      continue;
    }
    written.push_back(name + ".png");
  }
  return written;
}

}  // namespace ovoid::bench
