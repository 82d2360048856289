#include "anim/sweep.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "anim/rig.h"

namespace ovoid::anim {
namespace {

/// Golden-section search (Kiefer 1953) over [lo, hi] for the least key(f(t)): f evaluated at
/// most `steps` times, the bracket narrowed until it is `tolerance` wide; returns the better of
/// the last two points evaluated, (t, f(t)). Not certified: key(f) need not be unimodal.
template <class F, class Key>
auto golden_section_min(double lo, double hi, int steps, double tolerance, F&& f, Key key) {
  const double ratio = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  auto v1 = f(x1);
  auto v2 = f(x2);
  for (int step = 2; step < steps && hi - lo > tolerance; ++step) {
    if (key(v1) < key(v2)) {
      hi = x2;
      x2 = x1;
      v2 = v1;
      x1 = hi - ratio * (hi - lo);
      v1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      v1 = v2;
      x2 = lo + ratio * (hi - lo);
      v2 = f(x2);
    }
  }
  return key(v1) < key(v2) ? std::make_pair(x1, v1) : std::make_pair(x2, v2);
}

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Rounding margin of a certificate, file units: 2^-40 (about 9e-13) of the magnitudes involved.
/// The support and level evaluations round each of their ~12 operations once (a few u = 2^-53 of
/// those magnitudes, core/ellipsoid.h states the stored axes' bounds: at most 20 u), and |n| is
/// 1 to within 4 u; 2^-40 is over 100 times their sum.
double rounding_margin(const Ellipsoid& a, const Ellipsoid& b) {
  return 0x1p-40 * (a.center().norm() + b.center().norm() + a.max_radius() + b.max_radius());
}

/// The certified gap across the plane with unit normal n (from a towards b), or <= 0.
double slab_gap(const Ellipsoid& a, const Ellipsoid& b, const Eigen::Vector3d& n) {
  return -b.support(-n) - a.support(n) - rounding_margin(a, b);
}

void add_interval(std::vector<std::pair<double, double>>& list, double t0, double t1) {
  if (!list.empty() && t0 <= list.back().second) {
    list.back().second = std::max(list.back().second, t1);
  } else {
    list.push_back({t0, t1});
  }
}

/// Seconds: key times within this of a certificate's instant are taken as at it (the segment after
/// it ahead, before it behind); the motion of that sliver is paid for in the gap (second order).
constexpr double kRateSnap = 1e-9;

/// The largest d with g + s d - m d² / 2 > 0 (g > 0, m >= 0): the second-order lower model of
/// the gap, rounded down.
double taylor_radius(double g, double s, double m) {
  if (!(g > 0)) return 0.0;
  double d;
  if (m > 0) {
    const double root = std::sqrt(s * s + 2 * m * g);
    d = s > 0 ? (s + root) / m : 2 * g / (root - s);
  } else {
    d = s < 0 ? g / -s : kInfinity;
  }
  return d * (1 - 1e-9);
}

/// The key segment of `track` in effect just after (ahead) or before clip time t: whether the
/// channel moves there (i is then the segment); `limit` is lowered to the seconds from t to the
/// segment's far key. `hint`: the segment found last for this track (tried, and the one after it,
/// before a search; set to the one found).
template <class Value>
bool key_segment(const KeyTrack<Value>& track, double t, bool ahead, size_t& i, double& limit,
                 size_t& hint) {
  const std::vector<double>& k = track.times;
  if (k.size() < 2) return false;
  const double x = ahead ? t + kRateSnap : t - kRateSnap;
  if (x < k.front()) {
    if (ahead) limit = std::min(limit, k.front() - t);
    return false;
  }
  if (x >= k.back()) {
    if (!ahead) limit = std::min(limit, t - k.back());
    return false;
  }
  // The segment [k_i, k_{i+1}) holding x (k_i <= x < k_{i+1}: one only).
  auto holds = [&](size_t s) { return s + 1 < k.size() && k[s] <= x && x < k[s + 1]; };
  if (!holds(hint)) {
    hint = holds(hint + 1)
               ? hint + 1
               : static_cast<size_t>(std::upper_bound(k.begin(), k.end(), x) - k.begin()) - 1;
  }
  i = hint;
  limit = std::min(limit, ahead ? k[i + 1] - t : t - k[i]);
  return track.interpolation != Interpolation::Step;
}

}  // namespace

double SweepEvidence::radius(double va, double vb) const {
  switch (state) {
    case SweepState::Separated:
      return va + vb > 0 ? gap / (va + vb) : kInfinity;
    case SweepState::Overlapping: {
      const double fixed =
          std::min(va > 0 ? margin_a / va : kInfinity, vb > 0 ? margin_b / vb : kInfinity);
      const double carried = va + vb > 0 ? margin_carried / (va + vb) : kInfinity;
      return std::max(fixed, margin_carried > 0 ? carried : 0.0);
    }
    case SweepState::Unknown:
      break;
  }
  return 0.0;
}

SweepEvidence centre_line_evidence(const Ellipsoid& a, const Ellipsoid& b) {
  SweepEvidence e;
  const Eigen::Vector3d d = b.center() - a.center();
  const double length = d.norm();
  if (!(length > 0)) return e;
  const double gap = slab_gap(a, b, d / length);
  if (gap > 0) {
    e.state = SweepState::Separated;
    e.gap = gap;
    e.normal = d / length;
  }
  return e;
}

SweepEvidence warm_evidence(const Ellipsoid& a, const Ellipsoid& b, double lambda) {
  SweepEvidence e;
  if (!(lambda > 0 && lambda < 1)) return e;
  const Eigen::Matrix3d& ma = a.scaled_axes();
  const Eigen::Matrix3d& mb = b.scaled_axes();
  const Eigen::Matrix3d k = (1 - lambda) * (ma * ma.transpose()) + lambda * (mb * mb.transpose());
  const Eigen::Vector3d n = k.llt().solve(b.center() - a.center());
  const double length = n.norm();
  if (!(length > 0) || !std::isfinite(length)) return e;
  const Eigen::Vector3d unit = n / length;
  const double gap = slab_gap(a, b, unit);
  if (gap > 0) {
    e.state = SweepState::Separated;
    e.gap = gap;
    e.normal = unit;
    e.lambda = lambda;
  }
  return e;
}

SweepEvidence contact_evidence(const Ellipsoid& a, const Ellipsoid& b) {
  SweepEvidence e;
  e.solved = true;
  e.contact = contact(a, b);
  e.lambda = e.contact.lambda;
  const Contact& c = e.contact;
  if (c.scale > 1) {
    // Any unit direction gives a valid slab; the Perram–Wertheim normal is the best one near
    // contact, the centre line sometimes better far away (take the larger).
    const SweepEvidence line = centre_line_evidence(a, b);
    const double gap = slab_gap(a, b, c.normal);
    if (gap > 0 && gap >= line.gap) {
      e.state = SweepState::Separated;
      e.gap = gap;
      e.normal = c.normal;
    } else if (line.gap > 0) {
      e.state = SweepState::Separated;
      e.gap = line.gap;
      e.normal = line.normal;
    }
  } else if (c.scale < 1) {
    const double margin = rounding_margin(a, b) + 0x1p-40 * c.point.norm();
    const double ma = (1 - std::sqrt(a.level(c.point))) * a.min_radius() - margin;
    const double mb = (1 - std::sqrt(b.level(c.point))) * b.min_radius() - margin;
    // The centre of one, carried by it, inside the other.
    const double carried = std::max((1 - std::sqrt(b.level(a.center()))) * b.min_radius(),
                                    (1 - std::sqrt(a.level(b.center()))) * a.min_radius()) -
                           margin;
    if (ma > 0 && mb > 0) {
      e.state = SweepState::Overlapping;
      e.margin_a = ma;
      e.margin_b = mb;
    }
    if (carried > 0) {
      e.state = SweepState::Overlapping;
      e.margin_carried = carried;
    }
  }
  return e;
}

SweepOutcome sweep_pair(const PairPose& pose, double t0, double t1, const SweepEvidence& e0,
                        const SweepEvidence& e1, double va, double vb, double tolerance,
                        int max_evaluations, const PairRefine* refine) {
  SweepOutcome out;
  auto note_deepest = [&](double t, const SweepEvidence& e) {
    if (e.state == SweepState::Overlapping && e.solved &&
        (out.deepest_time < 0 || e.contact.scale < out.deepest.scale)) {
      out.deepest_time = t;
      out.deepest = e.contact;
    }
  };
  note_deepest(t0, e0);
  note_deepest(t1, e1);
  if (!(va + vb > 0)) {
    // No motion: the pose of t0 holds throughout; only a certified separation is "apart".
    if (e0.state != SweepState::Separated) out.meeting.push_back({t0, t1});
    return out;
  }
  if (e0.state == SweepState::Overlapping && e1.state == SweepState::Overlapping) {
    // Overlapping at both ends: counted as meeting throughout (as the subdivision below does; a
    // brief separation inside a contact is not looked for).
    out.meeting.push_back({t0, t1});
    return out;
  }
  struct Node {
    double a, b;
    SweepEvidence ea, eb;
    bool bisect = false;  // the last split (regula falsi) kept more than half: bisect this one
  };
  // A pair-interval separated (or unknown) at one end and overlapping at the other is swept from
  // the separated end only: the first meeting instant found from there (to the tolerance) and
  // everything up to the overlapping end are counted as meeting — a brief separation inside the
  // contact is not resolved, as for an interval overlapping at both ends (the times stay a
  // superset). `forward`: overlapping at t1 only, advancing from t0; `backward`: overlapping at
  // t0 only, advancing from t1. Every other pair-interval is subdivided (the stack below).
  const bool over0 = e0.state == SweepState::Overlapping;
  const bool over1 = e1.state == SweepState::Overlapping;
  const bool forward = over1 && !over0, backward = over0 && !over1;
  double reach = forward ? t1 : t0;  // forward: least meeting start; backward: greatest end
  auto meet = [&](double x, double y) { add_interval(out.meeting, x, y); };
  std::vector<std::pair<double, double>> undecided;
  if (forward || backward) {
    // Conservative advancement from the apart end. Offsets u from that end (u = t - t0 forwards,
    // t1 - t backwards): [0, front] is certified apart; `over` is the nearest pose not proved
    // apart (the overlapping end first). Each pose is placed between the frontier and the meeting
    // instant that regula falsi on the Perram–Wertheim scale predicts, where its certificate back
    // towards the frontier (a share `reach_share` of its distance to the meeting, as the second
    // order certificate gives near contact) should just reach the frontier; its certificate
    // ahead then moves the frontier on. A pose whose certificate falls short is kept as a
    // certified island beyond the frontier, and the next pose is taken at the frontier itself,
    // which always moves it. Once over - front is within kSweepLeafFraction of the tolerance the
    // first meeting instant lies in between: the meeting is counted from the frontier.
    const SweepEvidence& start = forward ? e0 : e1;
    const SweepEvidence& stop = forward ? e1 : e0;
    auto toward = [&](const SweepEvidence& e) {
      return forward ? e.radius_ahead(va, vb) : e.radius_behind(va, vb);
    };
    auto back = [&](const SweepEvidence& e) {
      return forward ? e.radius_behind(va, vb) : e.radius_ahead(va, vb);
    };
    const double length = t1 - t0;
    double over = length;
    double front = start.state == SweepState::Separated ? std::min(length, toward(start)) : 0.0;
    if (start.state != SweepState::Separated) over = 0.0;  // touching at the sampled end
    double u_apart = 0.0, s_apart = start.solved ? start.contact.scale : 0.0;
    double s_over = stop.solved ? stop.contact.scale : 0.0;
    bool scale_apart = start.solved && s_apart > 1, scale_over = stop.solved && s_over < 1;
    double u_prev = 0.0, s_prev = 0.0;  // the apart pose before u_apart
    bool scale_prev = false;
    double reach_share = 0.5, target_used = 0.0;
    bool at_front = false, budget = false;
    std::vector<std::pair<double, double>> islands;
    while (over - front > kSweepLeafFraction * tolerance) {
      if (out.evaluations >= max_evaluations) {
        budget = true;
        break;
      }
      double u = front;
      if (!at_front) {
        double target = 0.5 * (front + over);
        if (scale_apart && scale_over) {
          const double x = u_apart + (over - u_apart) * ((s_apart - 1) / (s_apart - s_over));
          if (x > front && x < over) target = x;
        }
        if (scale_apart && scale_prev && s_prev > s_apart) {
          // The secant through the last two apart poses, where it predicts the meeting sooner.
          const double x = u_apart + (u_apart - u_prev) * ((s_apart - 1) / (s_prev - s_apart));
          if (x > front && x < target) target = x;
        }
        u = (front + reach_share * target) / (1 + reach_share);
        target_used = target;
      }
      const double t = forward ? t0 + u : t1 - u;
      const std::pair<Ellipsoid, Ellipsoid> p = pose(t);
      ++out.evaluations;
      SweepEvidence em = contact_evidence(p.first, p.second);
      if (refine) (*refine)(t, p.first, p.second, em);
      note_deepest(t, em);
      if (em.state != SweepState::Separated) {
        over = u;
        scale_over = em.solved && em.contact.scale < 1;
        s_over = em.contact.scale;
        at_front = false;
        continue;
      }
      u_prev = u_apart;
      s_prev = s_apart;
      scale_prev = scale_apart;
      u_apart = u;
      s_apart = em.contact.scale;
      scale_apart = em.solved && s_apart > 1;
      const double lo = u - back(em), hi = std::min(over, u + toward(em));
      if (!at_front && target_used > u) {
        // The share the certificate actually reached back, towards the predicted meeting.
        reach_share = std::clamp(back(em) / (target_used - u), 1.0 / 64, 0.95);
      }
      if (lo <= front) {
        front = std::max(front, hi);
        at_front = false;
        if (toward(em) < 0.5 * kSweepLeafFraction * tolerance) {
          // A graze: the pair is apart by less than V times half a leaf here (the first-order
          // radius g / V is below the one taken), as close to touching as a leaf of the
          // subdivision counts as meeting (below): the meeting is counted from here.
          over = front;
          break;
        }
      } else {
        islands.push_back({lo, hi});
        reach_share = std::max(1.0 / 64, 0.5 * reach_share);
        at_front = true;
      }
      for (bool moved = true; moved;) {  // islands the frontier has reached
        moved = false;
        for (auto& island : islands) {
          if (island.first <= front && island.second > front) {
            front = island.second;
            moved = true;
          }
        }
      }
    }
    if (budget) {
      undecided.push_back(forward ? std::make_pair(t0 + front, t0 + over)
                                  : std::make_pair(t1 - over, t1 - front));
      front = over;
    }
    reach = forward ? t0 + front : t1 - front;
  }
  std::vector<Node> stack;
  if (!forward && !backward) stack.push_back({t0, t1, e0, e1, false});
  while (!stack.empty()) {
    const Node node = stack.back();
    stack.pop_back();
    const double lo = node.a + node.ea.radius_ahead(va, vb);   // certain up to lo from a
    const double hi = node.b - node.eb.radius_behind(va, vb);  // and from hi to b
    const bool meet_a = node.ea.state == SweepState::Overlapping;
    const bool meet_b = node.eb.state == SweepState::Overlapping;
    if (meet_a && meet_b &&
        ((node.a == t0 && node.b == t1) || node.b - node.a <= kSweepContactGap)) {
      // Overlapping at both ends of the whole interval, or of a short piece: counted as meeting
      // throughout. A brief separation inside a contact is not looked for (the times stay a
      // superset).
      meet(node.a, node.b);
      continue;
    }
    if (lo >= hi) {
      if (meet_a) meet(node.a, std::min(lo, node.b));
      if (meet_b) meet(std::max(hi, node.a), node.b);
      continue;
    }
    if (out.evaluations >= max_evaluations) {
      if (meet_a) meet(node.a, lo);
      undecided.push_back({lo, hi});
      if (meet_b) meet(hi, node.b);
      continue;
    }
    const bool leaf = hi - lo <= kSweepLeafFraction * tolerance;
    double m = 0.5 * (lo + hi);
    bool falsi = false;
    if (!leaf && !node.bisect && meet_a != meet_b && node.ea.solved && node.eb.solved &&
        node.ea.contact.scale != node.eb.contact.scale) {
      // One end apart, the other overlapping: regula falsi on the Perram–Wertheim scale, s(t) = 1
      // where they touch, kept inside the uncovered part. Where that keeps more than half of the
      // part, its next split is a bisection (at most twice bisection's poses).
      const double sa = node.ea.contact.scale, sb = node.eb.contact.scale;
      const double x = node.a + (node.b - node.a) * ((sa - 1) / (sa - sb));
      const double margin = 1e-3 * (hi - lo);
      if (x > lo + margin && x < hi - margin) {
        m = x;
        falsi = true;
      }
    }
    const std::pair<Ellipsoid, Ellipsoid> p = pose(m);
    ++out.evaluations;
    SweepEvidence em = contact_evidence(p.first, p.second);
    if (refine) (*refine)(m, p.first, p.second, em);
    note_deepest(m, em);
    if (leaf && !(em.state == SweepState::Separated &&
                  std::min(em.radius_ahead(va, vb), em.radius_behind(va, vb)) >= 0.5 * (hi - lo))) {
      // A short uncovered part whose middle is not separated by more than V (hi - lo) / 2 (or
      // overlaps): counted as meeting.
      meet(meet_a ? node.a : lo, meet_b ? node.b : hi);
      continue;
    }
    const bool over_m = em.state == SweepState::Overlapping;
    // After a regula falsi split, the part that still has one end apart and one overlapping.
    const bool left_bisect = falsi && over_m != meet_a && m - lo > 0.5 * (hi - lo);
    const bool right_bisect = falsi && over_m != meet_b && hi - m > 0.5 * (hi - lo);
    stack.push_back({m, node.b, em, node.eb, right_bisect});
    stack.push_back({node.a, m, node.ea, std::move(em), left_bisect});
  }
  if (forward || backward) {
    // The meeting part runs from the first meeting found to the overlapping end (the advancement
    // stops there at the latest); undecided parts inside it are dropped.
    const double from = forward ? reach : t0, to = forward ? t1 : reach;
    out.meeting.push_back({from, to});
    // The deepest instant of the part (not certified, as SweepStage::deepest_in): a
    // golden-section search of kSweepSideDeepestSteps poses for the least Perram–Wertheim scale
    // (scale_at keeps the deepest pose it sees).
    auto scale_at = [&](double t) {
      const std::pair<Ellipsoid, Ellipsoid> p = pose(t);
      ++out.evaluations;
      SweepEvidence e;
      e.state = SweepState::Overlapping;
      e.solved = true;
      e.contact = contact(p.first, p.second);
      if (e.contact.scale < 1) note_deepest(t, e);
      return e.contact.scale;
    };
    // First two probes, beside the overlapping (sampled) end and half-way: when the pair is
    // shallower at both, the part deepens towards that end and its deepest instant is taken as
    // the end's (the common case, a contact entered or left within the interval); else the search.
    const SweepEvidence& end = forward ? e1 : e0;
    auto at = [&](double fraction) {
      return forward ? to - fraction * (to - from) : from + fraction * (to - from);
    };
    const bool deepens = end.solved && to > from &&
                         scale_at(at(kSweepSideProbe)) >= end.contact.scale &&
                         scale_at(at(0.5)) >= end.contact.scale;
    if (!deepens) {
      golden_section_min(from, to, kSweepSideDeepestSteps, tolerance, scale_at,
                         [](double scale) { return scale; });
    }
    std::vector<std::pair<double, double>> kept;
    for (const auto& u : undecided) {
      if (u.second > from && u.first < to) {
        if (u.first < from) kept.push_back({u.first, from});
        if (u.second > to) kept.push_back({to, u.second});
      } else {
        kept.push_back(u);
      }
    }
    undecided = std::move(kept);
  }
  std::sort(undecided.begin(), undecided.end());
  for (const auto& u : undecided) add_interval(out.undecided, u.first, u.second);
  // Pieces closer than the tolerance are one contact (the gaps between them were certified
  // separated, but only just).
  std::vector<std::pair<double, double>> joined;
  for (const auto& m : out.meeting) {
    if (!joined.empty() && m.first - joined.back().second <= tolerance) {
      joined.back().second = std::max(joined.back().second, m.second);
    } else {
      joined.push_back(m);
    }
  }
  out.meeting = std::move(joined);
  return out;
}

SweepStage::SweepStage(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids,
                       std::function<bool(int, int)> checked, double fps, double start_time,
                       std::vector<int> rank)
    : scene_(scene),
      ellipsoids_(ellipsoids),
      checked_(std::move(checked)),
      fps_(fps),
      start_time_(start_time),
      rank_(std::move(rank)),
      bound_(scene, ellipsoids) {
  const size_t n = ellipsoids_.size();
  if (rank_.size() != n) rank_.clear();
  pair_index_.assign(n * n, -1);
  end_index_.assign(n * n, -1);
  const size_t characters = scene.characters.size();
  frames_.resize(characters);
  for (size_t c = 0; c < characters; ++c) {
    const size_t joints = scene.characters[c].character.skeleton.joints.size();
    chains_.emplace_back(scene_.characters[c]);
    rates_.emplace_back(joints);
    segments_.emplace_back(joints);
    chain_states_.emplace_back(joints);
    frames_[c].tau[0] = frames_[c].tau[1] = std::numeric_limits<double>::quiet_NaN();
  }
}

const Similarity& SweepStage::similar_world(int c, int j, double tau) {
  const FramePoses& f = frames_[c];
  if (f.tau[1] == tau) return f.joints[1][j];
  if (f.tau[0] == tau) return f.joints[0][j];
  return chains_[c].similarity(j, tau);
}

Ellipsoid SweepStage::pose_one(int i, double tau) {
  const SceneEllipsoid& se = ellipsoids_[i];
  const int c = se.character;
  const RigEllipsoid& local = scene_.characters[c].rig.ellipsoids[se.ellipsoid];
  return chains_[c].similar() ? world_ellipsoid(similar_world(c, se.joint, tau), local)
                              : world_ellipsoid(affine_world(c, se.joint, tau), local);
}

std::vector<Ellipsoid> SweepStage::pose_all(double tau) {
  std::vector<Ellipsoid> out;
  out.reserve(ellipsoids_.size());
  for (size_t i = 0; i < ellipsoids_.size(); ++i) out.push_back(pose_one(static_cast<int>(i), tau));
  return out;
}

void SweepStage::interval(int k, const std::vector<Ellipsoid>& w0, const std::vector<Ellipsoid>& w1,
                          const std::vector<std::vector<Similarity>>* joints1,
                          const std::vector<Aabb>* boxes1) {
  if (boxes1 && boxes1->size() != w1.size()) boxes1 = nullptr;
  const double tau0 = (k - 1) / fps_, tau1 = k / fps_;
  if (joints1) {
    for (size_t c = 0; c < chains_.size() && c < joints1->size(); ++c) {
      if (!chains_[c].similar() ||
          (*joints1)[c].size() != scene_.characters[c].character.skeleton.joints.size())
        continue;
      // The frame before stays posed for this interval's certificates at tau0.
      FramePoses& f = frames_[c];
      std::swap(f.joints[0], f.joints[1]);
      f.tau[0] = f.tau[1];
      f.joints[1] = (*joints1)[c];
      f.tau[1] = tau1;
    }
  }
  const std::vector<double>& steps = bound_.step_times();
  auto jump = std::upper_bound(steps.begin(), steps.end(), tau0);
  if (jump == steps.end() || *jump > tau1) {
    piece(tau0, tau1, w0, w1, true, boxes1);
    return;
  }
  // STEP channels jump inside: the motion is continuous only between the jumps.
  double from = tau0;
  std::vector<Ellipsoid> start = w0;
  for (; jump != steps.end() && *jump <= tau1; ++jump) {
    const double before = std::max(from, *jump - kSweepStepGap);
    piece(from, before, start, pose_all(before), false);
    from = *jump;
    if (from < tau1) start = pose_all(from);
  }
  if (from < tau1) piece(from, tau1, start, w1, true, boxes1);
}

void SweepStage::pivots_at(double tau, std::vector<std::vector<Eigen::Vector3d>>& out) {
  out.resize(chains_.size());
  for (size_t c = 0; c < chains_.size(); ++c) {
    if (!chains_[c].similar()) continue;
    const size_t joints = scene_.characters[c].character.skeleton.joints.size();
    out[c].resize(joints);
    for (size_t j = 0; j < joints; ++j)
      out[c][j] = similar_world(static_cast<int>(c), static_cast<int>(j), tau).translation;
  }
}

void SweepStage::speeds_between(double tau0, double tau1, std::vector<double>& out) {
  const std::vector<Ellipsoid> w0 = pose_all(tau0), w1 = pose_all(tau1);
  std::vector<std::vector<Eigen::Vector3d>> p0, p1;
  pivots_at(tau0, p0);
  pivots_at(tau1, p1);
  PosedEnds ends;
  ends.pivots0 = &p0;
  ends.pivots1 = &p1;
  ends.world0 = &w0;
  ends.world1 = &w1;
  bound_.speeds(tau0, tau1, out, &ends);
}

std::vector<SweepEvidence> SweepStage::evidence_at(const std::vector<std::pair<int, int>>& pairs,
                                                   double tau0, double tau1, double tau) {
  std::vector<double> speeds;
  speeds_between(tau0, tau1, speeds);
  std::vector<SweepEvidence> out;
  for (const auto& pair : pairs) {
    const int i = pair.first, j = pair.second;
    const std::pair<double, double> v = bound_.pair_speeds(i, j, speeds);
    const MotionBound::PairFrame frame = bound_.pair_frame(i, j);
    const Ellipsoid a = pose_one(i, tau), b = pose_one(j, tau);
    out.push_back(contact_evidence(a, b));
    refine(i, j, frame, v.first, v.second, tau0, tau1, tau, tau<tau1, tau> tau0, a, b, out.back());
  }
  return out;
}

void SweepStage::piece(double tau0, double tau1, const std::vector<Ellipsoid>& w0,
                       const std::vector<Ellipsoid>& w1, bool end_is_frame,
                       const std::vector<Aabb>* boxes1) {
  if (!(tau1 > tau0)) return;
  if (pivots_tau_ == tau0) {
    std::swap(pivots0_, pivots1_);
  } else {
    pivots_at(tau0, pivots0_);
  }
  pivots_at(tau1, pivots1_);
  pivots_tau_ = tau1;
  PosedEnds ends;
  ends.pivots0 = &pivots0_;
  ends.pivots1 = &pivots1_;
  ends.world0 = &w0;
  ends.world1 = &w1;
  // The speed bounds without the posed lever arms first: their swept boxes hold the tight ones,
  // so the pairs they give hold every pair to sweep; only the ellipsoids in those pairs are
  // tightened (MotionBound::tighten), and a pair is swept when its tight boxes overlap — the
  // pairs of MotionBound::speeds() with `ends`, for less.
  bound_.loose_speeds(tau0, tau1, speeds_);
  const size_t n = ellipsoids_.size();
  boxes_.resize(n);
  hull_.resize(n);
  // Every point at time t is within V min(t - t0, t1 - t) <= V (t1 - t0) / 2 of its position at
  // t0 or at t1: the hull of the two boxes grown by that much holds the swept ellipsoid.
  const bool reuse = end_boxes_tau_ == tau0 && end_boxes_.size() == n;
  end_boxes_.resize(n);
  auto swept_box = [&](size_t i) {
    const double grow = speeds_[i] * (tau1 - tau0) * 0.5 * (1 + 1e-9);
    boxes_[i].min = hull_[i].min.array() - grow;
    boxes_[i].max = hull_[i].max.array() + grow;
  };
  for (size_t i = 0; i < n; ++i) {
    const Aabb b0 = reuse ? end_boxes_[i] : w0[i].aabb();
    const Aabb b1 = boxes1 ? (*boxes1)[i] : w1[i].aabb();
    end_boxes_[i] = b1;
    hull_[i].min = b0.min.cwiseMin(b1.min);
    hull_[i].max = b0.max.cwiseMax(b1.max);
    swept_box(i);
  }
  end_boxes_tau_ = tau1;
  const std::vector<BoxPair>& swept = broad_.update(boxes_);
  // Each swept box holds its ellipsoid's box at tau1: these pairs hold the frame's overlapping
  // boxes (frame_candidates()).
  frame_candidates_tau_ = end_is_frame && boxes1 ? tau1 : std::numeric_limits<double>::quiet_NaN();
  tight_.assign(n, 0);
  for (const BoxPair& pair : swept) {
    const int lo = std::min(pair.a, pair.b), hi = std::max(pair.a, pair.b);
    if (!checked_(lo, hi)) continue;
    const size_t slot = static_cast<size_t>(lo) * n + static_cast<size_t>(hi);
    // The pair in the stage's order: its evidence, contacts and record are (i, j)'s.
    const bool keep = in_order(lo, hi);
    const int i = keep ? lo : hi, j = keep ? hi : lo;
    const EndEvidence* before = end_at(slot, tau0);
    // The speeds as they stand: the loose bound, or the posed lever arms' where an earlier pair
    // tightened them.
    std::pair<double, double> v = bound_.pair_speeds(i, j, speeds_);
    if (before && before->evidence.state == SweepState::Separated) {
      // Apart at tau0 by more than those speeds can close over the interval: apart throughout,
      // without looking at tau1, and the gap left is carried there (the slab moves with the
      // pair's frame, in which the speeds are bounded).
      const double left = before->evidence.gap - (v.first + v.second) * (tau1 - tau0) * (1 + 1e-9);
      if (left > 0) {
        ++stats_.pair_intervals;
        ++stats_.decided_at_ends;
        if (end_is_frame) {
          EndEvidence& end = ends_[end_index_[slot]];  // `before`'s slot
          end.evidence.gap = left;
          end.evidence.carried = true;
          end.evidence.solved = false;  // its contact is not tau1's
          end.evidence.lambda = -1.0;
          end.tau = tau1;
        }
        continue;
      }
    }
    SweepEvidence e0 =
        before && !before->evidence.carried ? before->evidence : centre_line_evidence(w0[i], w0[j]);
    SweepEvidence e1 = centre_line_evidence(w1[i], w1[j]);
    const bool apart = e0.state == SweepState::Separated && e1.state == SweepState::Separated;
    auto covered = [&](const std::pair<double, double>& v) {
      return apart && tau0 + e0.radius(v.first, v.second) >= tau1 - e1.radius(v.first, v.second);
    };
    // The cheap certificate first with the speeds as they stand: a pair it proves apart needs no
    // posed lever arms.
    bool cheap = covered(v);
    if (!cheap) {
      bool tightened = false;
      for (const int e : {lo, hi}) {
        if (tight_[e]) continue;
        tight_[e] = 1;
        tightened = true;
        bound_.tighten(e, tau1 - tau0, ends, speeds_);
        swept_box(static_cast<size_t>(e));
      }
      if (!boxes_overlap(boxes_[lo], boxes_[hi])) continue;
      if (tightened) {
        v = bound_.pair_speeds(i, j, speeds_);
        cheap = covered(v);
      }
    }
    ++stats_.pair_intervals;
    const double va = v.first, vb = v.second;
    SweepOutcome outcome;
    if (!cheap) {
      // The second-order certificates of the two ends, then the contact solves and the sweep.
      // The pair's frame only where an end or a pose between is apart (refine() certifies
      // nothing else): not for a pair overlapping throughout.
      MotionBound::PairFrame frame;
      bool framed = false;
      auto refine_at = [&](double tau, bool ahead, bool behind, const Ellipsoid& a,
                           const Ellipsoid& b, SweepEvidence& e) {
        if (e.state != SweepState::Separated) return;
        if (!framed) {
          frame = bound_.pair_frame(i, j);
          framed = true;
        }
        refine(i, j, frame, va, vb, tau0, tau1, tau, ahead, behind, a, b, e);
      };
      e0.ahead = e0.behind = e1.ahead = e1.behind = 0.0;
      auto ends_cover = [&] {
        return e0.state == SweepState::Separated && e1.state == SweepState::Separated &&
               tau0 + e0.radius_ahead(va, vb) >= tau1 - e1.radius_behind(va, vb);
      };
      refine_at(tau0, true, false, w0[i], w0[j], e0);
      // The end behind only where the one ahead does not cover the interval alone.
      if (!ends_cover()) refine_at(tau1, false, true, w1[i], w1[j], e1);
      if (!ends_cover() && e0.state == SweepState::Separated &&
          e1.state != SweepState::Overlapping && !e1.solved && e0.lambda > 0) {
        // Apart at tau0: the slab across the Perram–Wertheim direction at tau1 from tau0's λ
        // before a contact solve there (the pair moved little).
        SweepEvidence warm = warm_evidence(w1[i], w1[j], e0.lambda);
        if (warm.state == SweepState::Separated && !(warm.gap <= e1.gap)) {
          e1 = std::move(warm);
          refine_at(tau1, false, true, w1[i], w1[j], e1);
        }
      }
      if (!ends_cover()) {
        if (!e0.solved) {
          e0 = contact_evidence(w0[i], w0[j]);
          refine_at(tau0, true, false, w0[i], w0[j], e0);
        }
        if (!e1.solved) {
          e1 = contact_evidence(w1[i], w1[j]);
          refine_at(tau1, false, true, w1[i], w1[j], e1);
        }
        const PairRefine hook = [&](double t, const Ellipsoid& a, const Ellipsoid& b,
                                    SweepEvidence& e) { refine_at(t, true, true, a, b, e); };
        outcome = sweep_pair(
            [this, i, j](double t) { return std::make_pair(pose_one(i, t), pose_one(j, t)); }, tau0,
            tau1, e0, e1, va, vb, kSweepTimeTolerance, kSweepMaxEvaluations, &hook);
      }
    }
    if (outcome.evaluations == 0) ++stats_.decided_at_ends;
    stats_.evaluations += outcome.evaluations;
    if (!outcome.undecided.empty()) ++stats_.undecided;
    if (end_is_frame) {
      int& at = end_index_[slot];
      if (at < 0) {
        at = static_cast<int>(ends_.size());
        ends_.emplace_back();
      }
      ends_[at].evidence = std::move(e1);
      ends_[at].tau = tau1;
    }
    if (!outcome.meeting.empty() || !outcome.undecided.empty()) record(i, j, outcome);
  }
}

void SweepStage::joint_rates(int c, int j, double tau, bool ahead, Eigen::Vector3d& velocity,
                             Eigen::Vector3d& omega, double& limit) {
  JointRates& cached = rates_[c][j][ahead ? 1 : 0];
  if (cached.tau == tau) {
    velocity = cached.velocity;
    omega = cached.omega;
    limit = std::min(limit, cached.limit);
    return;
  }
  cached.tau = tau;
  cached.limit = kInfinity;
  joint_rates_uncached(c, j, tau, ahead, cached.velocity, cached.omega, cached.limit);
  velocity = cached.velocity;
  omega = cached.omega;
  limit = std::min(limit, cached.limit);
}

void SweepStage::joint_rates_uncached(int c, int j, double tau, bool ahead,
                                      Eigen::Vector3d& velocity, Eigen::Vector3d& omega,
                                      double& limit) {
  const SceneCharacter& ch = scene_.characters[c];
  const JointTrack& track = ch.clip_data.tracks[j];
  const double t = ch.clip_data.start + tau;
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  SegmentRates& s = segments_[c][j];
  size_t i = 0;
  const size_t moving_t =
      key_segment(track.translation, t, ahead, i, limit, s.hint_translation) ? i : kNone;
  const size_t moving_r =
      key_segment(track.rotation, t, ahead, i, limit, s.hint_rotation) ? i : kNone;
  if (!s.valid || s.translation != moving_t || s.rotation != moving_r) {
    s.valid = true;
    s.translation = moving_t;
    s.rotation = moving_r;
    s.velocity.setZero();
    s.omega.setZero();
    if (moving_t != kNone) {
      s.velocity = (track.translation.values[moving_t + 1] - track.translation.values[moving_t]) /
                   (track.translation.times[moving_t + 1] - track.translation.times[moving_t]);
    }
    if (moving_r != kNone) {
      // The slerp q_i (q_i⁻¹ q_{i+1})^u of the shorter arc: constant body angular velocity
      // axis · angle / Δt.
      const Eigen::Quaterniond q0 = track.rotation.values[moving_r].normalized();
      Eigen::Quaterniond q1 = track.rotation.values[moving_r + 1].normalized();
      if (q0.coeffs().dot(q1.coeffs()) < 0) q1.coeffs() = -q1.coeffs();
      const Eigen::Quaterniond d = q0.conjugate() * q1;
      const double sine = d.vec().norm();
      if (sine > 0) {
        const double angle = 2 * std::atan2(sine, d.w());
        s.omega = d.vec() * (angle / sine /
                             (track.rotation.times[moving_r + 1] - track.rotation.times[moving_r]));
      }
    }
  }
  velocity = s.velocity;
  omega = s.omega;
}

void SweepStage::chain_rates(int e, int top, size_t links, double tau, bool ahead,
                             const Eigen::Vector3d& centre, Eigen::Vector3d& velocity,
                             Eigen::Vector3d& omega, double& limit) {
  const int c = ellipsoids_[e].character;
  const SceneCharacter& ch = scene_.characters[c];
  std::vector<std::array<ChainState, 2>>& states = chain_states_[c];
  const int side = ahead ? 1 : 0;
  // The lowest link whose state relative to `top` at tau an earlier chain left (links: none).
  size_t start = links;
  for (size_t m = 0; m < links; ++m) {
    const ChainState& known = states[bound_.chain_joint(e, m)][side];
    if (known.tau == tau && known.top == top) {
      start = m;
      break;
    }
  }
  Eigen::Quaterniond rotation;
  Eigen::Vector3d pivot;
  double scale;
  // Down the chain from the frame (at rest in it): v(o_j) = v(o_p) + Ω_p × (o_j - o_p) +
  // σ_p Q_p ṫ_j, Ω_j = Ω_p + Q_j ω_j (motion_bound.h, second order).
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  double keys = kInfinity;  // the nearest key of the links so far
  if (start < links) {
    const int j = bound_.chain_joint(e, start);
    const ChainState& known = states[j][side];
    v = known.velocity;
    w = known.omega;
    keys = known.limit;
    const Similarity& world = similar_world(c, j, tau);
    rotation = world.rotation;
    pivot = world.translation;
    scale = world.scale;
  } else if (top < 0) {
    rotation = ch.rotation.normalized();
    pivot = ch.translation;
    scale = ch.scale;
  } else {
    const Similarity& f = similar_world(c, top, tau);
    rotation = f.rotation;
    pivot = f.translation;
    scale = f.scale;
  }
  for (size_t m = start; m-- > 0;) {
    const int j = bound_.chain_joint(e, m);
    const Similarity& world = similar_world(c, j, tau);
    Eigen::Vector3d tdot, wb;
    joint_rates(c, j, tau, ahead, tdot, wb, keys);
    v += w.cross(world.translation - pivot) + scale * (rotation * tdot);
    w += world.rotation * wb;
    rotation = world.rotation;
    pivot = world.translation;
    scale = world.scale;
    ChainState& state = states[j][side];
    state.tau = tau;
    state.top = top;
    state.limit = keys;
    state.velocity = v;
    state.omega = w;
  }
  limit = std::min(limit, keys);
  velocity = v + w.cross(centre - pivot);
  omega = w;
}

void SweepStage::refine(int i, int j, const MotionBound::PairFrame& frame, double va, double vb,
                        double tau0, double tau1, double tau, bool ahead, bool behind,
                        const Ellipsoid& a, const Ellipsoid& b, SweepEvidence& e) {
  if (!frame.taylor || e.state != SweepState::Separated) return;
  // A key within kRateSnap of tau (or a sampling time snapped to a key, clip.cpp) puts a sliver
  // of the other segment's motion in: at most 2 (va + vb) that long.
  const double sliver = kRateSnap + 1e-9 * bound_.max_key_step();
  const double gap = e.gap - 2 * (va + vb) * sliver;
  if (!(gap > 0)) return;
  // The velocities are exact for unit keys; kMotionSafety's share (keys unit to single precision,
  // Eigen's nlerp fallback, rounding) twice over, of the speed bounds.
  const double slack = 2 * (kMotionSafety - 1) * (va + vb);
  for (int side = 0; side < 2; ++side) {
    const bool forward = side == 0;
    if (forward ? !ahead : !behind) continue;
    PairRates& rates = pair_rates_[forward ? 1 : 0];
    if (rates.a != i || rates.b != j || rates.tau != tau) {
      rates.a = i;
      rates.b = j;
      rates.tau = tau;
      rates.limit = kInfinity;
      chain_rates(i, frame.joint, frame.links_a, tau, forward, a.center(), rates.v_a, rates.w_a,
                  rates.limit);
      chain_rates(j, frame.joint, frame.links_b, tau, forward, b.center(), rates.v_b, rates.w_b,
                  rates.limit);
    }
    const double limit = std::min(forward ? tau1 - tau : tau - tau0, rates.limit);
    const Eigen::Vector3d &v_a = rates.v_a, &w_a = rates.w_a, &v_b = rates.v_b, &w_b = rates.w_b;
    // Each point x of an ellipsoid X = c + M·(unit ball) moves as x + Δ ẋ + (within M_acc Δ²/2)
    // with ẋ = v + Ω × (x - c), Δ the time from tau (negative behind). The points x + Δ ẋ form
    // the ellipsoid c + Δ v + (I + Δ [Ω]×) M·ball, whose support along n is n·(c + Δ v) +
    // |p + Δ q|, p = Mᵀ n, q = Mᵀ (n × Ω); and |p + Δ q| <= |p| + Δ p·q / |p| + Δ² |q|² / (2 |p|)
    // (the square of the right side exceeds |p + Δ q|² by (Δ p·q / |p| + Δ² |q|² / (2 |p|))²).
    // So the slab's gap stays above g + Δ (n·(v_B - v_A) - p_A·q_A / |p_A| - p_B·q_B / |p_B|)
    // - Δ² (M_acc + |q_A|² / |p_A| + |q_B|² / |p_B|) / 2: the exact rate of the gap at tau, not
    // the largest normal speed of any point of the ellipsoids (|q|), with the spin's curvature
    // in the second-order term.
    const Eigen::Vector3d& n = e.normal;
    const double along = n.dot(v_b - v_a);
    double spin = 0.0, curvature = 0.0, spin_bound = 0.0;
    for (const auto& [x, w] : {std::pair<const Ellipsoid*, const Eigen::Vector3d*>{&a, &w_a},
                               std::pair<const Ellipsoid*, const Eigen::Vector3d*>{&b, &w_b}}) {
      const Eigen::Vector3d p = x->scaled_axes().transpose() * n;
      const Eigen::Vector3d q = x->scaled_axes().transpose() * n.cross(*w);
      const double length = p.norm();
      if (!(length > 0)) return;
      spin += p.dot(q) / length;
      curvature += q.squaredNorm() / length;
      spin_bound += q.norm();
    }
    const double rate = (forward ? along - spin : spin - along) - slack;
    // Also valid, and the better one far from tau: the largest normal speed of any point,
    // |p + Δ q| - |p| <= |Δ| |q|, with no curvature term.
    const double rate_bound = (forward ? along : -along) - spin_bound - slack;
    const double r = std::max(
        0.0, std::min(limit, std::max(taylor_radius(gap, rate,
                                                    frame.acceleration + curvature * kMotionSafety),
                                      taylor_radius(gap, rate_bound, frame.acceleration))));
    (forward ? e.ahead : e.behind) = r;
  }
}

void SweepStage::record(int a, int b, const SweepOutcome& outcome) {
  const size_t slot = static_cast<size_t>(a) * ellipsoids_.size() + static_cast<size_t>(b);
  if (pair_index_[slot] < 0) {
    pair_index_[slot] = static_cast<int>(pairs_.size());
    pairs_.emplace_back();
    pairs_.back().a = a;
    pairs_.back().b = b;
  }
  SweptPair& p = pairs_[pair_index_[slot]];
  for (const auto& m : outcome.meeting)
    add_interval(p.meeting, start_time_ + m.first, start_time_ + m.second);
  for (const auto& u : outcome.undecided)
    add_interval(p.undecided, start_time_ + u.first, start_time_ + u.second);
  if (outcome.deepest_time >= 0 && (!p.has_deepest || outcome.deepest.scale < p.deepest.scale)) {
    p.has_deepest = true;
    p.deepest_time = start_time_ + outcome.deepest_time;
    p.deepest = outcome.deepest;
  }
}

const Contact* SweepStage::frame_contact(int k, int a, int b) const {
  const size_t n = ellipsoids_.size();
  const int lo = std::min(a, b), hi = std::max(a, b);
  const size_t slot = static_cast<size_t>(lo) * n + static_cast<size_t>(hi);
  const EndEvidence* end = end_at(slot, k / fps_);
  if ((in_order(lo, hi) ? lo : hi) != a || !end || !end->evidence.solved) return nullptr;
  return &end->evidence.contact;
}

std::pair<double, Contact> SweepStage::deepest_in(int a, int b, double t0, double t1) {
  auto scale_at = [&](double seconds) {
    const double tau = seconds - start_time_;
    return contact(pose_one(a, tau), pose_one(b, tau));
  };
  // The least s on [t0, t1].
  return golden_section_min(t0, t1, kSweepDeepestSteps, kSweepTimeTolerance, scale_at,
                            [](const Contact& c) { return c.scale; });
}

}  // namespace ovoid::anim
