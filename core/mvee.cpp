#include "core/mvee.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/enclose.h"
#include "core/fit_input.h"
#include "core/tolerances.h"

namespace ovoid {

namespace {

constexpr double kLift = 4;  // d + 1 for d = 3

// The working state on the active set: lifted points, weights, κ and M(u)^-1, and a flag per input
// point saying whether it is in the set.
struct ActiveSet {
  std::vector<int> index;  // into the input
  std::vector<Eigen::Vector4d> q;
  std::vector<double> u;
  std::vector<double> kappa;
  Eigen::Matrix4d m_inverse = Eigen::Matrix4d::Identity();
  std::vector<char> member;

  explicit ActiveSet(size_t n) : member(n, 0) {}

  void add(int i, const Eigen::Vector4d& lifted, double weight) {
    if (member[i]) return;
    member[i] = 1;
    index.push_back(i);
    q.push_back(lifted);
    u.push_back(weight);
    kappa.push_back(0);
  }

  // M(u) and κ from the weights, discarding the rank-one updates' accumulated rounding.
  void refresh() {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (size_t i = 0; i < q.size(); ++i) {
      if (u[i] > 0) m.noalias() += u[i] * q[i] * q[i].transpose();
    }
    m_inverse = m.llt().solve(Eigen::Matrix4d::Identity());
    for (size_t i = 0; i < q.size(); ++i) kappa[i] = q[i].dot(m_inverse * q[i]);
  }

  // Drops the points of zero weight whose κ is below kPruneFraction (d + 1): they cost a dot
  // product every step and, far inside, are unlikely to be needed again. A dropped point that is
  // needed after all is found by the next scan of every point and joins again.
  void prune() {
    size_t kept = 0;
    for (size_t i = 0; i < q.size(); ++i) {
      if (u[i] == 0 && kappa[i] < kPruneFraction * kLift) {
        member[index[i]] = 0;
        continue;
      }
      index[kept] = index[i];
      q[kept] = q[i];
      u[kept] = u[i];
      kappa[kept] = kappa[i];
      ++kept;
    }
    index.resize(kept);
    q.resize(kept);
    u.resize(kept);
    kappa.resize(kept);
  }

  static constexpr double kPruneFraction = 0.9;
};

// log det M(u) on the active set (-inf when M is not positive definite).
double log_det_moment(const ActiveSet& s, const std::vector<double>& u) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (size_t i = 0; i < s.q.size(); ++i) {
    if (u[i] > 0) m.noalias() += u[i] * s.q[i] * s.q[i].transpose();
  }
  const Eigen::LLT<Eigen::Matrix4d> llt(m);
  if (llt.info() != Eigen::Success) return -INFINITY;
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += std::log(llt.matrixL()(k, k));
  return 2 * sum;
}

// A second-order finish (a departure from Todd & Yildirim, whose method is first-order only and
// converges linearly, slowly when the support has fewer than d(d+3)/2 + 1 points, as on most
// meshes: some 10^5 steps for ε = 1e-10). On the face F = {i : u_i > 0}, Newton's method for
// max log det M(u) subject to Σ u_i = 1: with G_ij = q_iᵀ M^-1 q_j, the gradient is κ_i = G_ii and
// the Hessian -(G ∘ G) (elementwise square), so each step solves the KKT system
//   [ -(G∘G)  -1 ] [Δ]   [-κ]
//   [   1ᵀ     0 ] [ν] = [ 0 ],
// then moves by the largest step in (0, 1] that keeps u >= 0 (a weight reaching 0 leaves F) and
// increases log det M (halving). It is attempted only when the KKT matrix has full rank (the
// lifted outer products on F are independent, |F| <= 10); otherwise the first-order steps go on.
// The stopping test is unchanged, so the result's guarantee does not depend on this finish.
int newton_polish(ActiveSet& s) {
  // The lifted outer products q qᵀ live in the 10-dimensional space of symmetric 4x4 matrices, so
  // a face of more than 10 points has a singular Hessian.
  constexpr int kMaxFace = 10;
  // A step shorter than this (in weight, dimensionless) means Newton has converged in double.
  constexpr double kStepTolerance = 1e-15;
  int steps = 0;
  for (int iteration = 0; iteration < kMveeNewtonMaxIterations; ++iteration) {
    std::vector<int> face;
    for (size_t i = 0; i < s.q.size(); ++i) {
      if (s.u[i] > 0) face.push_back(static_cast<int>(i));
    }
    const int m = static_cast<int>(face.size());
    if (m > kMaxFace || m < 2) return steps;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(m + 1, m + 1);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 1);
    for (int a = 0; a < m; ++a) {
      const Eigen::Vector4d ga = s.m_inverse * s.q[face[a]];
      for (int b = 0; b < m; ++b) {
        const double g = ga.dot(s.q[face[b]]);
        kkt(a, b) = -g * g;
      }
      kkt(a, m) = -1;
      kkt(m, a) = 1;
      rhs(a) = -s.kappa[face[a]];
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (lu.rank() < m + 1) return steps;
    const Eigen::VectorXd step = lu.solve(rhs);
    double alpha = 1;
    int blocking = -1;
    for (int a = 0; a < m; ++a) {
      if (step(a) < 0 && -s.u[face[a]] / step(a) < alpha) {
        alpha = -s.u[face[a]] / step(a);
        blocking = a;
      }
    }
    const double before = log_det_moment(s, s.u);
    std::vector<double> trial = s.u;
    bool improved = false;
    for (int halving = 0; halving < kMveeNewtonMaxHalvings && !improved; ++halving) {
      for (int a = 0; a < m; ++a) trial[face[a]] = std::max(0.0, s.u[face[a]] + alpha * step(a));
      if (blocking >= 0 && halving == 0) trial[face[blocking]] = 0;
      improved = log_det_moment(s, trial) >= before;
      if (!improved) {
        alpha /= 2;
        blocking = -1;
      }
    }
    if (!improved) return steps;
    double total = 0;
    for (double w : trial) total += w;
    for (double& w : trial) w /= total;
    s.u = trial;
    s.refresh();
    ++steps;
    if (step.head(m).cwiseAbs().maxCoeff() * alpha < kStepTolerance) return steps;
  }
  return steps;
}

struct Solve {
  int iterations = 0;
  int newton_steps = 0;
  bool converged = false;
};

// Todd–Yildirim with away steps on the active set (Todd & Yildirim 2007, Algorithm 4.1 "WA-TY"),
// until max κ <= (1 + ε)(d + 1) or the step budget is spent.
//   Step toward j = argmax κ: u <- (1 - τ) u + τ e_j, τ = (κ_j - (d+1)) / ((d+1)(κ_j - 1)) > 0
//   (the exact maximiser of log det M along the segment, eq. (2.9)).
//   Away from k = argmin {κ_k : u_k > 0}: the same formula gives τ < 0, clipped at
//   -u_k / (1 - u_k), where u_k becomes 0 (a drop step).
//   The larger of ε+ = κ_j/(d+1) - 1 and ε- = 1 - κ_k/(d+1) picks the step.
// With g = M^-1 q_j and κ_j = q_jᵀ g, Sherman–Morrison gives
//   M'^-1 = (M^-1 - τ g gᵀ / (1 - τ + τ κ_j)) / (1 - τ),
//   κ'_i = (κ_i - τ (q_i·g)² / (1 - τ + τ κ_j)) / (1 - τ).
Solve solve_on_active_set(ActiveSet& s, double tolerance, int budget) {
  Solve result;
  const double bound = (1 + tolerance) * kLift;
  s.refresh();
  int since_refresh = 0;
  while (true) {
    size_t j = 0, k = 0;
    double kappa_min = INFINITY;
    for (size_t i = 0; i < s.q.size(); ++i) {
      if (s.kappa[i] > s.kappa[j]) j = i;
      if (s.u[i] > 0 && s.kappa[i] < kappa_min) {
        kappa_min = s.kappa[i];
        k = i;
      }
    }
    if (s.kappa[j] <= bound) {
      if (since_refresh == 0) {
        result.converged = true;
        return result;
      }
      s.refresh();  // confirm on freshly computed κ
      since_refresh = 0;
      continue;
    }
    if (result.iterations >= budget) return result;

    const double eps_plus = s.kappa[j] / kLift - 1;
    const double eps_minus = 1 - kappa_min / kLift;
    size_t idx = j;
    double tau = (s.kappa[j] - kLift) / (kLift * (s.kappa[j] - 1));
    bool drop = false;
    if (eps_minus > eps_plus && s.u[k] < 1) {
      idx = k;
      const double floor = -s.u[k] / (1 - s.u[k]);
      tau = s.kappa[k] > 1 ? (s.kappa[k] - kLift) / (kLift * (s.kappa[k] - 1)) : floor;
      if (tau <= floor) {
        tau = floor;
        drop = true;
      }
    }
    const Eigen::Vector4d g = s.m_inverse * s.q[idx];
    const double denominator = 1 - tau + tau * s.q[idx].dot(g);
    const double a = tau / denominator, b = 1 / (1 - tau);
    s.m_inverse = b * (s.m_inverse - a * g * g.transpose());
    for (size_t i = 0; i < s.q.size(); ++i) {
      const double t = s.q[i].dot(g);
      s.kappa[i] = b * (s.kappa[i] - a * t * t);
      s.u[i] *= 1 - tau;
    }
    s.u[idx] = drop ? 0 : s.u[idx] + tau;
    ++result.iterations;
    if (++since_refresh >= kMveeRefreshInterval) {
      s.refresh();
      s.prune();
      if (*std::max_element(s.kappa.begin(), s.kappa.end()) < (1 + kMveeNewtonStart) * kLift)
        result.newton_steps += newton_polish(s);
      since_refresh = 0;
    }
  }
}

int argmax_along(const std::vector<Eigen::Vector4d>& q, const Eigen::Vector3d& b) {
  int best = 0;
  double best_value = -INFINITY;
  for (size_t i = 0; i < q.size(); ++i) {
    const double v = b.dot(q[i].head<3>());
    if (v > best_value) {
      best_value = v;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace

MveeResult minimum_volume_ellipsoid(const std::vector<Eigen::Vector3d>& points, double tolerance) {
  const auto start = std::chrono::steady_clock::now();
  validate_fit_points(points);

  // Conditioning: the bounding box's centre to the origin, its largest half-extent to 1.
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d origin = 0.5 * (lo + hi);
  const double scale = 0.5 * (hi - lo).maxCoeff();
  std::vector<Eigen::Vector4d> lifted(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    lifted[i] << (points[i] - origin) / scale, 1;
  }

  // Kumar–Yildirim initialisation: extreme points along d mutually orthogonal directions, each
  // orthogonal to the previous extreme pairs' differences; uniform weights on these 2d points.
  ActiveSet s(points.size());
  const auto add_point = [&](int i, double weight) { s.add(i, lifted[i], weight); };
  std::vector<int> initial;
  Eigen::Vector3d b = Eigen::Vector3d::UnitX();
  Eigen::Vector3d w0 = Eigen::Vector3d::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const int plus = argmax_along(lifted, b), minus = argmax_along(lifted, -b);
    initial.push_back(plus);
    initial.push_back(minus);
    const Eigen::Vector3d w = (lifted[plus] - lifted[minus]).head<3>();
    if (axis == 0) {
      w0 = w;
      Eigen::Index least = 0;
      w0.cwiseAbs().minCoeff(&least);
      b = w0.cross(Eigen::Vector3d::Unit(least)).normalized();
    } else if (axis == 1) {
      b = w0.cross(w).normalized();
    }
  }
  std::sort(initial.begin(), initial.end());
  initial.erase(std::unique(initial.begin(), initial.end()), initial.end());
  for (int i : initial) add_point(i, 1.0 / static_cast<double>(initial.size()));
  // Extra candidates with zero weight: the extremes along the 13 directions of a cube's faces,
  // edges and corners, which usually contain most of the support.
  for (int x = -1; x <= 1; ++x) {
    for (int y = -1; y <= 1; ++y) {
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        add_point(argmax_along(lifted, Eigen::Vector3d(x, y, z)), 0);
      }
    }
  }

  MveeResult result{
      Ellipsoid(points.front(), Eigen::Quaterniond::Identity(), Eigen::Vector3d::Ones())};
  const double bound = (1 + tolerance) * kLift;
  std::vector<std::pair<double, int>> violators;
  for (result.rounds = 1; result.rounds <= kMveeMaxRounds; ++result.rounds) {
    const Solve solve = solve_on_active_set(s, tolerance, kMveeMaxIterations - result.iterations);
    result.iterations += solve.iterations;
    result.newton_steps += solve.newton_steps;
    // Scan every point with the active set's M^-1.
    violators.clear();
    double kappa_max = 0;
    for (size_t i = 0; i < lifted.size(); ++i) {
      const double kappa = lifted[i].dot(s.m_inverse * lifted[i]);
      kappa_max = std::max(kappa_max, kappa);
      if (kappa > bound && !s.member[i]) violators.emplace_back(kappa, static_cast<int>(i));
    }
    result.gap = kappa_max / kLift - 1;
    if (violators.empty() || !solve.converged) {
      result.converged = solve.converged && kappa_max <= bound;
      break;
    }
    const size_t take = std::min(violators.size(), static_cast<size_t>(kMveeAddPerRound));
    std::partial_sort(violators.begin(), violators.begin() + take, violators.end(),
                      [](const auto& x, const auto& y) { return x.first > y.first; });
    for (size_t t = 0; t < take; ++t) add_point(violators[t].second, 0);
  }
  result.rounds = std::min(result.rounds, kMveeMaxRounds);
  result.active_points = static_cast<int>(s.q.size());
  result.support_points =
      static_cast<int>(std::count_if(s.u.begin(), s.u.end(), [](double w) { return w > 0; }));

  // E(u) in the input's coordinates: c = origin + scale c', d Σ = d scale² Σ'.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < s.q.size(); ++i) c += s.u[i] * s.q[i].head<3>();
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < s.q.size(); ++i) {
    if (s.u[i] <= 0) continue;
    const Eigen::Vector3d d = s.q[i].head<3>() - c;
    sigma.noalias() += s.u[i] * d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(3 * scale * scale * sigma);
  const Eigen::Vector3d lambda =
      eigen.eigenvalues().cwiseMax(1e-30 * eigen.eigenvalues().maxCoeff());
  const Enclosure enclosure =
      enclose(points, origin + scale * c, eigen.eigenvectors(), lambda.cwiseSqrt());
  result.ellipsoid = enclosure.ellipsoid;
  result.outside_before_grow = enclosure.outside_before_grow;
  result.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ovoid
