#include "anim/skin_tree.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace ovoid::anim {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const Eigen::Vector3d& p) {
  return {p.x(), p.y(), p.z()};
}

Kernel::Triangle_3 triangle(const Skin& skin, const std::vector<Eigen::Vector3d>& x, int t) {
  const std::array<int, 3>& f = skin.triangles[t];
  return {point(x[f[0]]), point(x[f[1]]), point(x[f[2]])};
}

Eigen::AlignedBox3d triangle_box(const Skin& skin, const std::vector<Eigen::Vector3d>& x, int t) {
  const std::array<int, 3>& f = skin.triangles[t];
  Eigen::AlignedBox3d box(x[f[0]]);
  box.extend(x[f[1]]);
  box.extend(x[f[2]]);
  return box;
}

bool share_vertex(const std::array<int, 3>& s, const std::array<int, 3>& t) {
  for (int i : s)
    for (int j : t)
      if (i == j) return true;
  return false;
}

/// Collinear corners (a triangle collapsed by the pose): exact (CGAL::collinear), after a cheap
/// certificate of the common case. The double cross product n of the rounded edges differs from
/// the exact one by less than 24u |ab| |ac| in norm (each edge rounded once, u relative; each
/// product and the difference once more; the norms of the rounded edges within 2u of exact), so
/// |n|^2 > 1e-24 |ab|^2 |ac|^2, i.e. |n| > 1e-12 |ab| |ac| >> 24u |ab| |ac| = 2.7e-15 |ab| |ac|,
/// proves the exact cross product non-zero.
bool degenerate(const Skin& skin, const std::vector<Eigen::Vector3d>& x, int t) {
  const std::array<int, 3>& f = skin.triangles[t];
  const Eigen::Vector3d ab = x[f[1]] - x[f[0]], ac = x[f[2]] - x[f[0]];
  if (ab.cross(ac).squaredNorm() > 1e-24 * ab.squaredNorm() * ac.squaredNorm()) return false;
  return CGAL::collinear(point(x[f[0]]), point(x[f[1]]), point(x[f[2]]));
}

int build_node(RegionTree& tree, const std::vector<Eigen::Vector3d>& centroid, int begin, int end) {
  const int index = static_cast<int>(tree.nodes.size());
  tree.nodes.emplace_back();
  if (end - begin <= kTreeLeafSize) {
    tree.nodes[index].begin = begin;
    tree.nodes[index].end = end;
    return index;
  }
  Eigen::AlignedBox3d box;
  for (int k = begin; k < end; ++k) box.extend(centroid[tree.triangles[k]]);
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(tree.triangles.begin() + begin, tree.triangles.begin() + mid,
                   tree.triangles.begin() + end, [&](int s, int t) {
                     return centroid[s](axis) < centroid[t](axis) ||
                            (centroid[s](axis) == centroid[t](axis) && s < t);
                   });
  const int left = build_node(tree, centroid, begin, mid);
  const int right = build_node(tree, centroid, mid, end);
  tree.nodes[index].left = left;
  tree.nodes[index].right = right;
  return index;
}

/// The feature of a triangle (corners 0, 1, 2) that holds a closest point.
enum class Feature { Vertex0, Vertex1, Vertex2, Edge01, Edge02, Edge12, Face };

struct ClosestOnTriangle {
  Eigen::Vector3d point;
  Feature feature;
};

/// Ericson, Real-Time Collision Detection, §5.1.5 ClosestPtPointTriangle (Voronoi regions), with
/// the region that decided.
ClosestOnTriangle closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, Feature::Vertex0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, Feature::Vertex1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + (d1 / (d1 - d3)) * ab, Feature::Edge01};
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, Feature::Vertex2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + (d2 / (d2 - d6)) * ac, Feature::Edge02};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), Feature::Edge12};
  const double denom = 1 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), Feature::Face};
}

Eigen::Vector3d unit_normal(const Skin& skin, const std::vector<Eigen::Vector3d>& x, int t) {
  const std::array<int, 3>& f = skin.triangles[t];
  const Eigen::Vector3d n = (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

/// The angle-weighted pseudo-normal of a triangle's feature (Bærentzen & Aanæs, "Signed distance
/// computation using the angle weighted pseudonormal", IEEE TVCG 11(3), 2005, §3): the face
/// normal inside the face; the sum of the normals of the (whole skin's) triangles on an edge; the
/// sum over the triangles around a vertex of their normals weighted by their angles there. The
/// sign of (x - p)·N is then right at edges and vertices too, where a single face's normal can
/// mis-sign points near a sharp edge (the paper's Theorem 1 needs a closed, manifold skin).
Eigen::Vector3d pseudo_normal(const Skin& skin, const std::vector<Eigen::Vector3d>& x, int t,
                              Feature feature) {
  const std::array<int, 3>& f = skin.triangles[t];
  if (feature == Feature::Face) return unit_normal(skin, x, t);
  auto around = [&](int v, auto&& visit) {
    for (int k = skin.vertex_triangle_begin[v]; k < skin.vertex_triangle_begin[v + 1]; ++k)
      visit(skin.vertex_triangles[k]);
  };
  if (feature == Feature::Edge01 || feature == Feature::Edge02 || feature == Feature::Edge12) {
    const int i = feature == Feature::Edge12 ? f[1] : f[0];
    const int j = feature == Feature::Edge01 ? f[1] : f[2];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    around(i, [&](int s) {
      const std::array<int, 3>& g = skin.triangles[s];
      if (g[0] == j || g[1] == j || g[2] == j) n += unit_normal(skin, x, s);
    });
    return n;
  }
  const int v = f[feature == Feature::Vertex0 ? 0 : feature == Feature::Vertex1 ? 1 : 2];
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  around(v, [&](int s) {
    const std::array<int, 3>& g = skin.triangles[s];
    const int k = g[0] == v ? 0 : g[1] == v ? 1 : 2;
    const Eigen::Vector3d e1 = x[g[(k + 1) % 3]] - x[v], e2 = x[g[(k + 2) % 3]] - x[v];
    const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    n += angle * unit_normal(skin, x, s);
  });
  return n;
}

/// A point of the intersection of two triangles known to intersect (an estimate in double: the
/// midpoint of the overlap of the two triangles' chords on the line of their planes, Möller, "A
/// fast triangle-triangle intersection test", J. Graphics Tools 2(2), 1997, §2; for coplanar or
/// nearly coplanar pairs, the midpoint of their closest corners).
Eigen::Vector3d meeting_point(const std::array<Eigen::Vector3d, 3>& s,
                              const std::array<Eigen::Vector3d, 3>& t) {
  const Eigen::Vector3d ns = (s[1] - s[0]).cross(s[2] - s[0]);
  const Eigen::Vector3d nt = (t[1] - t[0]).cross(t[2] - t[0]);
  const Eigen::Vector3d line = ns.cross(nt);
  // The chord of triangle u on the plane (n, o): its corners' crossings, as line parameters.
  auto chord = [&](const std::array<Eigen::Vector3d, 3>& u, const Eigen::Vector3d& n,
                   const Eigen::Vector3d& o, double& lo, double& hi) {
    lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d &p = u[k], &q = u[(k + 1) % 3];
      const double dp = n.dot(p - o), dq = n.dot(q - o);
      if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) continue;
      const Eigen::Vector3d x = dp == dq ? p : Eigen::Vector3d(p + (dp / (dp - dq)) * (q - p));
      lo = std::min(lo, line.dot(x));
      hi = std::max(hi, line.dot(x));
    }
  };
  if (line.squaredNorm() > 1e-12 * ns.squaredNorm() * nt.squaredNorm()) {
    double s_lo, s_hi, t_lo, t_hi;
    chord(s, nt, t[0], s_lo, s_hi);
    chord(t, ns, s[0], t_lo, t_hi);
    const double lo = std::max(s_lo, t_lo), hi = std::min(s_hi, t_hi);
    if (std::isfinite(lo) && std::isfinite(hi)) {
      // The point of the line at parameter (lo + hi) / 2: the line through a point of both planes.
      const double mid = 0.5 * (lo + hi);
      // A point on both planes: solve for x with ns·x = ns·s0, nt·x = nt·t0, line·x = mid.
      Eigen::Matrix3d m;
      m.row(0) = ns.transpose();
      m.row(1) = nt.transpose();
      m.row(2) = line.transpose();
      const Eigen::Vector3d rhs(ns.dot(s[0]), nt.dot(t[0]), mid);
      const Eigen::Vector3d x = m.partialPivLu().solve(rhs);
      if (x.allFinite()) return x;
    }
  }
  double best = INFINITY;
  Eigen::Vector3d point = s[0];
  for (const Eigen::Vector3d& p : s) {
    for (const Eigen::Vector3d& q : t) {
      if ((p - q).squaredNorm() < best) best = (p - q).squaredNorm(), point = 0.5 * (p + q);
    }
  }
  return point;
}

/// The depth of `a` behind `b`'s surface, flooded from `seeds` (vertices of a's skin; see
/// skin_tree.h).
double depth_behind(const RegionOnSkin& a_on, const RegionOnSkin& b,
                    const std::vector<int>& seeds) {
  const RegionTree& a = a_on.tree;
  const std::vector<Eigen::Vector3d>& x = a_on.positions;
  std::vector<char> seen(a.vertices.size(), 0);
  std::vector<int> queue;
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(a.vertices.begin(), a.vertices.end(), v) -
                            a.vertices.begin());
  };
  for (int v : seeds) {
    const int i = local(v);
    if (!seen[i]) seen[i] = 1, queue.push_back(i);
  }
  double depth = 0;
  for (size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const Eigen::Vector3d& p = x[a.vertices[i]];
    const ClosestOnRegion c = closest_on_region(b.tree, b.skin, b.positions, p);
    if (!((p - c.point).dot(c.normal) < 0)) continue;  // not behind: the flood stops here
    depth = std::max(depth, std::sqrt(c.squared_distance));
    for (int k = a.neighbour_begin[i]; k < a.neighbour_begin[i + 1]; ++k) {
      const int j = local(a.neighbours[k]);
      if (!seen[j]) seen[j] = 1, queue.push_back(j);
    }
  }
  return depth;
}

}  // namespace

RegionTree build_region_tree(const Skin& skin, int region,
                             const std::vector<Eigen::Vector3d>& positions) {
  const SkinRegion& r = skin.regions[region];
  RegionTree tree;
  tree.region = region;
  tree.triangles = r.triangles;
  tree.vertices = r.vertices;
  std::vector<std::set<int>> neighbours(r.vertices.size());
  auto local = [&](int v) {
    return std::lower_bound(r.vertices.begin(), r.vertices.end(), v) - r.vertices.begin();
  };
  for (int t : r.triangles) {
    const std::array<int, 3>& f = skin.triangles[t];
    for (int k = 0; k < 3; ++k) {
      neighbours[local(f[k])].insert(f[(k + 1) % 3]);
      neighbours[local(f[k])].insert(f[(k + 2) % 3]);
    }
  }
  tree.neighbour_begin.push_back(0);
  for (const std::set<int>& n : neighbours) {
    tree.neighbours.insert(tree.neighbours.end(), n.begin(), n.end());
    tree.neighbour_begin.push_back(static_cast<int>(tree.neighbours.size()));
  }
  if (r.triangles.empty()) return tree;
  std::vector<Eigen::Vector3d> centroid(skin.triangles.size(), Eigen::Vector3d::Zero());
  for (int t : r.triangles) {
    const std::array<int, 3>& f = skin.triangles[t];
    centroid[t] = (positions[f[0]] + positions[f[1]] + positions[f[2]]) / 3.0;
  }
  build_node(tree, centroid, 0, static_cast<int>(tree.triangles.size()));
  refit(tree, skin, positions);
  return tree;
}

void refit(RegionTree& tree, const Skin& skin, const std::vector<Eigen::Vector3d>& positions) {
  for (int n = static_cast<int>(tree.nodes.size()); n-- > 0;) {
    RegionTree::Node& node = tree.nodes[n];
    if (node.left < 0) {
      node.box.setEmpty();
      for (int k = node.begin; k < node.end; ++k) {
        for (int v : skin.triangles[tree.triangles[k]]) node.box.extend(positions[v]);
      }
    } else {
      node.box = tree.nodes[node.left].box.merged(tree.nodes[node.right].box);
    }
  }
}

SkinPairResult intersect_regions(const RegionTree& a, const RegionTree& b, const Skin& skin,
                                 const std::vector<Eigen::Vector3d>& positions, bool first_only) {
  return intersect_regions(RegionOnSkin{a, skin, positions}, RegionOnSkin{b, skin, positions},
                           first_only);
}

SkinPairResult intersect_regions(const RegionOnSkin& a_on, const RegionOnSkin& b_on,
                                 bool first_only) {
  const RegionTree &a = a_on.tree, &b = b_on.tree;
  const Skin &skin_a = a_on.skin, &skin_b = b_on.skin;
  const std::vector<Eigen::Vector3d>&xa = a_on.positions, &xb = b_on.positions;
  // Welded vertices are shared only within one skin.
  const bool one_skin = &skin_a == &skin_b && &xa == &xb;
  SkinPairResult result;
  if (a.nodes.empty() || b.nodes.empty()) return result;
  std::vector<int> seeds_a, seeds_b;
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  while (!stack.empty()) {
    const auto [na, nb] = stack.back();
    stack.pop_back();
    const RegionTree::Node &p = a.nodes[na], &q = b.nodes[nb];
    if (!p.box.intersects(q.box)) continue;
    const bool leaf_a = p.left < 0, leaf_b = q.left < 0;
    if (!leaf_a && (leaf_b || p.box.sizes().sum() >= q.box.sizes().sum())) {
      stack.push_back({p.right, nb});
      stack.push_back({p.left, nb});
      continue;
    }
    if (!leaf_b) {
      stack.push_back({na, q.right});
      stack.push_back({na, q.left});
      continue;
    }
    for (int i = p.begin; i < p.end; ++i) {
      const int s = a.triangles[i];
      const Eigen::AlignedBox3d box_s = triangle_box(skin_a, xa, s);
      if (!box_s.intersects(q.box)) continue;
      bool degenerate_s = false, checked_s = false;
      for (int j = q.begin; j < q.end; ++j) {
        const int t = b.triangles[j];
        if (one_skin && share_vertex(skin_a.triangles[s], skin_b.triangles[t])) continue;
        if (!box_s.intersects(triangle_box(skin_b, xb, t))) continue;
        if (!checked_s) degenerate_s = degenerate(skin_a, xa, s), checked_s = true;
        if (degenerate_s) break;
        if (degenerate(skin_b, xb, t)) continue;
        ++result.triangle_tests;
        const Kernel::Triangle_3 ts = triangle(skin_a, xa, s), tt = triangle(skin_b, xb, t);
        if (!CGAL::do_intersect(ts, tt)) continue;
        if (!result.intersects) {
          result.intersects = true;
          const std::array<int, 3>&fs = skin_a.triangles[s], &ft = skin_b.triangles[t];
          result.contact =
              meeting_point({xa[fs[0]], xa[fs[1]], xa[fs[2]]}, {xb[ft[0]], xb[ft[1]], xb[ft[2]]});
        }
        ++result.intersecting_pairs;
        if (first_only) return result;
        for (int v : skin_a.triangles[s]) seeds_a.push_back(v);
        for (int v : skin_b.triangles[t]) seeds_b.push_back(v);
      }
    }
  }
  if (result.intersects) {
    result.depth = std::max(depth_behind(a_on, b_on, seeds_a), depth_behind(b_on, a_on, seeds_b));
  }
  return result;
}

ClosestOnRegion closest_on_region(const RegionTree& tree, const Skin& skin,
                                  const std::vector<Eigen::Vector3d>& positions,
                                  const Eigen::Vector3d& x) {
  ClosestOnRegion best{x, Eigen::Vector3d::Zero(), INFINITY};
  int best_triangle = tree.triangles.front();
  Feature best_feature = Feature::Face;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const RegionTree::Node& node = tree.nodes[n];
    if (node.box.squaredExteriorDistance(x) >= best.squared_distance) continue;
    if (node.left >= 0) {
      // Nearer child last, so it is visited first and prunes the other.
      const double dl = tree.nodes[node.left].box.squaredExteriorDistance(x);
      const double dr = tree.nodes[node.right].box.squaredExteriorDistance(x);
      stack.push_back(dl < dr ? node.right : node.left);
      stack.push_back(dl < dr ? node.left : node.right);
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      const std::array<int, 3>& f = skin.triangles[tree.triangles[k]];
      const Eigen::Vector3d &p = positions[f[0]], &q = positions[f[1]], &r = positions[f[2]];
      const ClosestOnTriangle c = closest_on_triangle(x, p, q, r);
      const double d = (x - c.point).squaredNorm();
      if (d < best.squared_distance) {
        best = {c.point, Eigen::Vector3d::Zero(), d};
        best_triangle = tree.triangles[k];
        best_feature = c.feature;
      }
    }
  }
  best.normal = pseudo_normal(skin, positions, best_triangle, best_feature);
  return best;
}

}  // namespace ovoid::anim
