#include "testkit/pairsets.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/contact.h"
#include "testkit/oracle.h"

namespace ovoid::testkit {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Cap on random draws per requested pair in the rejection loops (each draw is kept with
// probability about 1/2 or better), so a mis-sized generator fails loudly instead of hanging.
constexpr long kDrawsPerPair = 100;

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

int uniform_int(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

Ellipsoid scaled_radii(const Ellipsoid& e, double t) {
  return Ellipsoid(e.center(), e.orientation(), e.radii() * t);
}

LabelledPair labelled(const Ellipsoid& a, const Ellipsoid& b, double epsilon = 0) {
  return LabelledPair{a, b, oracle_relation(a, b), epsilon};
}

Eigen::Vector3d random_direction(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Vector3d d;
  do {
    d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
  } while (d.norm() < 1e-3);
  return d.normalized();
}

Eigen::Quaterniond random_orientation(std::mt19937& rng) {
  return euler_quaternion(uniform(rng, 0, kTwoPi), uniform(rng, 0, kTwoPi),
                          uniform(rng, 0, kTwoPi));
}

// A non-zero quaternion with small integer components: R = P/n has P integer.
Eigen::Quaterniond integer_quaternion(std::mt19937& rng, Eigen::Matrix3i& p, int& n) {
  int w, x, y, z;
  do {
    w = uniform_int(rng, -4, 4);
    x = uniform_int(rng, -4, 4);
    y = uniform_int(rng, -4, 4);
    z = uniform_int(rng, -4, 4);
  } while (w == 0 && x == 0 && y == 0 && z == 0);
  n = w * w + x * x + y * y + z * z;
  p << w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
      w * w - x * x + y * y - z * z, 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
      w * w - x * x - y * y + z * z;
  return Eigen::Quaterniond(w, x, y, z);
}

// A dyadic number k/16 drawn from [lo, hi] (few significant bits: sums stay exact).
double dyadic(std::mt19937& rng, double lo, double hi) {
  return uniform_int(rng, static_cast<int>(std::ceil(lo * 16)),
                     static_cast<int>(std::floor(hi * 16))) /
         16.0;
}

Eigen::Vector3d dyadic_point(std::mt19937& rng, double extent) {
  return Eigen::Vector3d(dyadic(rng, -extent, extent), dyadic(rng, -extent, extent),
                         dyadic(rng, -extent, extent));
}

// A near-tangent version of (a, b): both scaled by s*(1 - sign ε), s* the touching scale.
bool near_tangent_pair(const Ellipsoid& a, const Ellipsoid& b, double epsilon, LabelledPair& out) {
  const Contact c = contact(a, b);
  if (!c.converged || !(c.scale > 0.05 && c.scale < 20)) return false;
  const double t = c.scale * (1 - epsilon);
  out = labelled(scaled_radii(a, t), scaled_radii(b, t), epsilon);
  return true;
}

}  // namespace

std::vector<double> near_tangent_epsilons() {
  return {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15};
}

Eigen::Quaterniond euler_quaternion(double z, double y, double x) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(z, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX());
  return q;
}

Ellipsoid random_ellipsoid(std::mt19937& rng, double side, double rmin, double rmax) {
  const Eigen::Vector3d radii(uniform(rng, rmin, rmax), uniform(rng, rmin, rmax),
                              uniform(rng, rmin, rmax));
  const Eigen::Vector3d center(uniform(rng, 0, side), uniform(rng, 0, side), uniform(rng, 0, side));
  return Ellipsoid(center, random_orientation(rng), radii);
}

PairSet generic_set(std::uint32_t seed, int colliding, int separated) {
  PairSet set{"generic", seed, {}};
  std::mt19937 rng(seed);
  int have_colliding = 0, have_separated = 0;
  const long cap = kDrawsPerPair * (colliding + separated + 1);
  for (long draws = 0; have_colliding < colliding || have_separated < separated; ++draws) {
    if (draws == cap)
      throw std::runtime_error("generic_set: too many draws (cube side mis-sized?)");
    const Ellipsoid a = random_ellipsoid(rng, kGenericCubeSide);
    const Ellipsoid b = random_ellipsoid(rng, kGenericCubeSide);
    const Relation truth = oracle_relation(a, b);
    if (collides(truth) ? have_colliding++ < colliding : have_separated++ < separated) {
      set.pairs.push_back(LabelledPair{a, b, truth, 0});
    }
  }
  return set;
}

PairSet near_tangent_set(std::uint32_t seed, int pairs_per_epsilon,
                         const std::vector<double>& epsilons) {
  PairSet set{"near-tangent", seed, {}};
  std::mt19937 rng(seed);
  for (double epsilon : epsilons) {
    long draws = 0;
    for (int k = 0; k < pairs_per_epsilon; ++draws) {
      if (draws == kDrawsPerPair * (pairs_per_epsilon + 1))
        throw std::runtime_error("near_tangent_set: too many draws");
      const Ellipsoid a = random_ellipsoid(rng, kGenericCubeSide);
      const Ellipsoid b = random_ellipsoid(rng, kGenericCubeSide);
      LabelledPair outside{a, b, Relation::Separated, 0}, inside{a, b, Relation::Separated, 0};
      if (!near_tangent_pair(a, b, epsilon, outside) || !near_tangent_pair(a, b, -epsilon, inside))
        continue;
      set.pairs.push_back(outside);
      set.pairs.push_back(inside);
      ++k;
    }
  }
  return set;
}

PairSet touching_set(std::uint32_t seed, int count) {
  PairSet set{"touching", seed, {}};
  std::mt19937 rng(seed);
  static const int kQuadruples[][4] = {{1, 2, 2, 3},   {2, 3, 6, 7},    {1, 4, 8, 9},
                                       {4, 4, 7, 9},   {2, 6, 9, 11},   {6, 6, 7, 11},
                                       {3, 4, 12, 13}, {2, 10, 11, 15}, {1, 12, 12, 17},
                                       {8, 9, 12, 17}, {0, 3, 4, 5},    {0, 0, 1, 1}};
  for (int k = 0; k < count; ++k) {
    if (k % 2 == 0) {
      // Two spheres at a distance d that is exactly r_A + r_B.
      const int* quad = kQuadruples[uniform_int(rng, 0, 11)];
      int axes[3] = {0, 1, 2};
      std::shuffle(axes, axes + 3, rng);
      const double scale = std::ldexp(1.0, uniform_int(rng, -4, 4));
      Eigen::Vector3d offset;
      for (int i = 0; i < 3; ++i)
        offset(axes[i]) = quad[i] * scale * (uniform_int(rng, 0, 1) ? 1 : -1);
      const double d = quad[3] * scale;
      const double ra = d * uniform_int(rng, 1, 31) / 32.0;
      const double rb = d - ra;
      const Eigen::Vector3d ca = dyadic_point(rng, 64);
      set.pairs.push_back(
          labelled(Ellipsoid(ca, random_orientation(rng), Eigen::Vector3d::Constant(ra)),
                   Ellipsoid(ca + offset, random_orientation(rng), Eigen::Vector3d::Constant(rb))));
    } else {
      // Equally oriented ellipsoids touching at the end of principal axis `axis`: the offset
      // (r_A + r_B) R e_axis = t P e_axis with r_A + r_B = n t is exact.
      Eigen::Matrix3i p;
      int n = 0;
      const Eigen::Quaterniond q = integer_quaternion(rng, p, n);
      const int axis = uniform_int(rng, 0, 2);
      const double t = uniform_int(rng, 4, 32) / 8.0;
      const double sum = n * t;
      Eigen::Vector3d ra(dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n);
      Eigen::Vector3d rb(dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n);
      ra(axis) = sum * uniform_int(rng, 1, 15) / 16.0;
      rb(axis) = sum - ra(axis);
      const Eigen::Vector3d ca = dyadic_point(rng, 64);
      const Eigen::Vector3d cb = ca + t * p.col(axis).cast<double>();
      set.pairs.push_back(labelled(Ellipsoid(ca, q, ra), Ellipsoid(cb, q, rb)));
    }
  }
  return set;
}

PairSet containment_set(std::uint32_t seed, int count) {
  PairSet set{"containment", seed, {}};
  std::mt19937 rng(seed);
  for (int k = 0; k < count; ++k) {
    if (k % 2 == 0) {
      // Strictly inside: |offset| + r_max(B) < r_min(A).
      const Ellipsoid a = random_ellipsoid(rng, kGenericCubeSide);
      const double room = a.min_radius();
      const Eigen::Vector3d dir = random_direction(rng);
      const Eigen::Vector3d cb = a.center() + dir * room * uniform(rng, 0, 0.3);
      const Eigen::Vector3d rb(room * uniform(rng, 0.05, 0.6), room * uniform(rng, 0.05, 0.6),
                               room * uniform(rng, 0.05, 0.6));
      const Ellipsoid b(cb, random_orientation(rng), rb);
      set.pairs.push_back(uniform_int(rng, 0, 1) ? labelled(a, b) : labelled(b, a));
    } else {
      // Internal tangency: B = A shrunk by τ about the end of A's principal axis `axis`.
      Eigen::Matrix3i p;
      int n = 0;
      const Eigen::Quaterniond q = integer_quaternion(rng, p, n);
      const int axis = uniform_int(rng, 0, 2);
      const double t = uniform_int(rng, 4, 24) / 8.0;
      Eigen::Vector3d ra(dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n, dyadic(rng, 0.5, 3) * n);
      ra(axis) = n * t;
      const double tau = uniform_int(rng, 1, 3) / 4.0;
      const Eigen::Vector3d ca = dyadic_point(rng, 64);
      const Eigen::Vector3d cb = ca + (1 - tau) * t * p.col(axis).cast<double>();
      const Ellipsoid a(ca, q, ra), b(cb, q, ra * tau);
      set.pairs.push_back(uniform_int(rng, 0, 1) ? labelled(a, b) : labelled(b, a));
    }
  }
  return set;
}

PairSet extreme_set(std::uint32_t seed, int count) {
  PairSet set{"extreme", seed, {}};
  std::mt19937 rng(seed);
  int k = 0;
  auto add = [&](const Ellipsoid& a, const Ellipsoid& b, bool near) {
    if (near) {
      LabelledPair pair{a, b, Relation::Separated, 0};
      const double eps = uniform_int(rng, 0, 1) ? 1e-7 : -1e-7;
      if (!near_tangent_pair(a, b, eps, pair)) return;
      set.pairs.push_back(pair);
    } else {
      set.pairs.push_back(labelled(a, b));
    }
    ++k;
  };
  for (long draws = 0; k < count; ++draws) {
    if (draws == kDrawsPerPair * (count + 1))
      throw std::runtime_error("extreme_set: too many draws");
    const bool near = uniform_int(rng, 0, 1) == 1;
    switch (k % 4) {
      case 0: {  // needle against pancake, aspect ratios up to 1e5
        const double aspect = std::pow(10.0, uniform(rng, 2, 5));
        const Eigen::Vector3d center(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        const Ellipsoid needle(Eigen::Vector3d::Zero(), random_orientation(rng),
                               Eigen::Vector3d(1, 1 / aspect, 1 / aspect));
        const Ellipsoid pancake(center, random_orientation(rng), Eigen::Vector3d(1, 1, 1 / aspect));
        add(needle, pancake, near);
        break;
      }
      case 1: {  // a generic pair 1e6 from the origin
        const Eigen::Vector3d far(1e6, -1e6, 1e6);
        const Ellipsoid a0 = random_ellipsoid(rng, kGenericCubeSide);
        const Ellipsoid b0 = random_ellipsoid(rng, kGenericCubeSide);
        add(Ellipsoid(a0.center() + far, a0.orientation(), a0.radii()),
            Ellipsoid(b0.center() + far, b0.orientation(), b0.radii()), near);
        break;
      }
      case 2: {  // semi-axes 1e-6 and 1e6: a tiny ellipsoid at the surface of a huge one
        const Ellipsoid huge(Eigen::Vector3d::Zero(), random_orientation(rng),
                             Eigen::Vector3d(1e6 * uniform(rng, 0.5, 2), 1e6 * uniform(rng, 0.5, 2),
                                             1e6 * uniform(rng, 0.5, 2)));
        const Eigen::Vector3d dir = random_direction(rng);
        // The surface point along dir: x = dir / |D^-1 R^T dir|.
        const Eigen::Vector3d surface = dir / std::sqrt(huge.level(dir));
        const Ellipsoid tiny(
            surface + dir * 2e-6, random_orientation(rng),
            Eigen::Vector3d(1e-6 * uniform(rng, 0.5, 2), 1e-6 * uniform(rng, 0.5, 2),
                            1e-6 * uniform(rng, 0.5, 2)));
        add(tiny, huge, near);
        break;
      }
      case 3: {  // a generic pair scaled to 1e-6 or 1e6 file units
        const double scale = uniform_int(rng, 0, 1) ? 1e-6 : 1e6;
        const Ellipsoid a0 = random_ellipsoid(rng, kGenericCubeSide);
        const Ellipsoid b0 = random_ellipsoid(rng, kGenericCubeSide);
        add(Ellipsoid(a0.center() * scale, a0.orientation(), a0.radii() * scale),
            Ellipsoid(b0.center() * scale, b0.orientation(), b0.radii() * scale), near);
        break;
      }
    }
  }
  return set;
}

std::string serialize(const PairSet& set) {
  std::string out =
      set.name + " " + std::to_string(set.seed) + " " + std::to_string(set.pairs.size()) + "\n";
  char buffer[40];
  auto put = [&](double x) {
    std::snprintf(buffer, sizeof buffer, "%a ", x);
    out += buffer;
  };
  for (const LabelledPair& p : set.pairs) {
    for (const Ellipsoid* e : {&p.a, &p.b}) {
      for (int i = 0; i < 3; ++i) put(e->center()(i));
      put(e->orientation().w());
      put(e->orientation().x());
      put(e->orientation().y());
      put(e->orientation().z());
      for (int i = 0; i < 3; ++i) put(e->radii()(i));
    }
    put(p.epsilon);
    out += std::to_string(static_cast<int>(p.truth)) + "\n";
  }
  return out;
}

PairSet deserialize(const std::string& text) {
  std::istringstream in(text);
  PairSet set;
  size_t count = 0;
  in >> set.name >> set.seed >> count;
  auto get = [&] {
    std::string token;
    in >> token;
    return std::strtod(token.c_str(), nullptr);
  };
  for (size_t k = 0; k < count && in; ++k) {
    double v[21];
    for (double& x : v) x = get();
    int truth = 0;
    in >> truth;
    auto make = [](const double* w) {
      return Ellipsoid(Eigen::Vector3d(w[0], w[1], w[2]),
                       Eigen::Quaterniond(w[3], w[4], w[5], w[6]),
                       Eigen::Vector3d(w[7], w[8], w[9]));
    };
    set.pairs.push_back(LabelledPair{make(v), make(v + 10), static_cast<Relation>(truth), v[20]});
  }
  if (!in || set.pairs.size() != count) throw std::runtime_error("deserialize: truncated pair set");
  return set;
}

std::string generator_stamp() {
  return std::string(__DATE__) + " " + __TIME__ + " " + oracle_stamp();
}

const char* stress_kind(int k) {
  static const char* const kKinds[6] = {"aspect-1e6",    "offset-1e8", "sizes-1e-8-1e8",
                                        "epsilon-1e-15", "congruent",  "internal-tangency"};
  return kKinds[k % 6];
}

PairSet stress_set(std::uint32_t seed, int count) {
  PairSet set{"stress", seed, {}};
  std::mt19937 rng(seed);
  for (long draws = 0; static_cast<int>(set.pairs.size()) < count; ++draws) {
    if (draws == kDrawsPerPair * (count + 1))
      throw std::runtime_error("stress_set: too many draws");
    const int kind = static_cast<int>(set.pairs.size()) % 6;
    const double side = uniform_int(rng, 0, 1) ? 1 : -1;
    LabelledPair pair{random_ellipsoid(rng, 1), random_ellipsoid(rng, 1), Relation::Separated, 0};
    bool ok = true;
    switch (kind) {
      case 0: {
        const Ellipsoid needle(Eigen::Vector3d::Zero(), random_orientation(rng),
                               Eigen::Vector3d(1, 1e-6, 1e-6));
        const Ellipsoid pancake(
            Eigen::Vector3d(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)),
            random_orientation(rng), Eigen::Vector3d(1, 1, 1e-6));
        ok = near_tangent_pair(needle, pancake, side * 1e-9, pair);
        break;
      }
      case 1: {
        const Eigen::Vector3d far(1e8, -1e8, 1e8);
        const Ellipsoid a0 = random_ellipsoid(rng, kGenericCubeSide),
                        b0 = random_ellipsoid(rng, kGenericCubeSide);
        ok = near_tangent_pair(Ellipsoid(a0.center() + far, a0.orientation(), a0.radii()),
                               Ellipsoid(b0.center() + far, b0.orientation(), b0.radii()),
                               side * 1e-9, pair);
        break;
      }
      case 2: {
        const Ellipsoid huge(Eigen::Vector3d::Zero(), random_orientation(rng),
                             Eigen::Vector3d(1e8 * uniform(rng, 0.5, 2), 1e8 * uniform(rng, 0.5, 2),
                                             1e8 * uniform(rng, 0.5, 2)));
        const Eigen::Vector3d dir = random_direction(rng);
        const Eigen::Vector3d surface = dir / std::sqrt(huge.level(dir));
        const Ellipsoid tiny(
            surface + dir * 1e-8 * uniform(rng, 0.5, 3), random_orientation(rng),
            Eigen::Vector3d(1e-8 * uniform(rng, 0.5, 2), 1e-8 * uniform(rng, 0.5, 2),
                            1e-8 * uniform(rng, 0.5, 2)));
        pair = labelled(tiny, huge);
        break;
      }
      case 3: {
        ok = near_tangent_pair(random_ellipsoid(rng, kGenericCubeSide),
                               random_ellipsoid(rng, kGenericCubeSide), side * 1e-15, pair);
        break;
      }
      case 4: {
        // Congruent and equally oriented: A ∩ (A + t) is not empty iff t/2 lies in A - c, so they
        // touch at |W t/2| = 1 (W = D^-1 R^T).
        const Ellipsoid a = random_ellipsoid(rng, kGenericCubeSide);
        const Eigen::Vector3d n = random_direction(rng);
        const Eigen::Vector3d t = 2 * n / (a.inverse_scaled_axes() * n).norm() * (1 + side * 1e-12);
        const double grow = uniform_int(rng, 0, 1) ? 1 : 1 + 1e-12;
        pair = labelled(a, Ellipsoid(a.center() + t, a.orientation(), a.radii() * grow));
        break;
      }
      default: {
        // B = A shrunk by τ about the end of A's longest axis (aspect 1e3): internally tangent.
        Eigen::Matrix3i p;
        int n = 0;
        const Eigen::Quaterniond q = integer_quaternion(rng, p, n);
        const Eigen::Vector3d ra(n * 1024.0, n * 1.0, n * 2.0);
        const double tau = uniform_int(rng, 1, 3) / 4.0;
        const Eigen::Vector3d ca = dyadic_point(rng, 64);
        pair = labelled(Ellipsoid(ca, q, ra),
                        Ellipsoid(ca + (1 - tau) * 1024.0 * p.col(0).cast<double>(), q, ra * tau));
        break;
      }
    }
    if (ok) set.pairs.push_back(pair);
  }
  return set;
}

double share(const PairSet& set, Relation relation) {
  if (set.pairs.empty()) return 0;
  int n = 0;
  for (const LabelledPair& p : set.pairs) n += p.truth == relation;
  return static_cast<double>(n) / set.pairs.size();
}

}  // namespace ovoid::testkit
