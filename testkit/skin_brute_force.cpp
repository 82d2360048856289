#include "testkit/skin_brute_force.h"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <set>

#include "anim/rig.h"

namespace ovoid::test {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;
using P2 = Kernel::Point_2;

P3 p3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/// The projection dropping coordinate `axis` (exact: no arithmetic).
P2 drop(const P3& p, int axis) {
  return axis == 0 ? P2(p.y(), p.z()) : axis == 1 ? P2(p.x(), p.z()) : P2(p.x(), p.y());
}

bool on_segment_2(const P2& p, const P2& q, const P2& r) {  // r collinear with pq
  return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
         std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
}

bool segments_meet_2(const P2& p, const P2& q, const P2& r, const P2& s) {
  const int o1 = CGAL::orientation(p, q, r), o2 = CGAL::orientation(p, q, s);
  const int o3 = CGAL::orientation(r, s, p), o4 = CGAL::orientation(r, s, q);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment_2(p, q, r)) || (o2 == 0 && on_segment_2(p, q, s)) ||
         (o3 == 0 && on_segment_2(r, s, p)) || (o4 == 0 && on_segment_2(r, s, q));
}

bool in_triangle_2(const P2& a, const P2& b, const P2& c, const P2& x) {
  const int o1 = CGAL::orientation(a, b, x), o2 = CGAL::orientation(b, c, x),
            o3 = CGAL::orientation(c, a, x);
  return !((o1 < 0 || o2 < 0 || o3 < 0) && (o1 > 0 || o2 > 0 || o3 > 0));
}

bool segment_meets_triangle(const P3& p, const P3& q, const P3& a, const P3& b, const P3& c,
                            int axis) {
  const int op = CGAL::orientation(a, b, c, p), oq = CGAL::orientation(a, b, c, q);
  if (op == oq && op != 0) return false;
  if (op == 0 && oq == 0) {
    const P2 p2 = drop(p, axis), q2 = drop(q, axis), a2 = drop(a, axis), b2 = drop(b, axis),
             c2 = drop(c, axis);
    return in_triangle_2(a2, b2, c2, p2) || in_triangle_2(a2, b2, c2, q2) ||
           segments_meet_2(p2, q2, a2, b2) || segments_meet_2(p2, q2, b2, c2) ||
           segments_meet_2(p2, q2, c2, a2);
  }
  const int s1 = CGAL::orientation(p, q, a, b), s2 = CGAL::orientation(p, q, b, c),
            s3 = CGAL::orientation(p, q, c, a);
  return !((s1 < 0 || s2 < 0 || s3 < 0) && (s1 > 0 || s2 > 0 || s3 > 0));
}

/// The axis of the largest component of the (rounded) normal: the exact normal's component there
/// is non-zero for a non-degenerate triangle, so the projection keeps it a triangle.
int normal_axis(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  int axis = 0;
  (b - a).cross(c - a).cwiseAbs().maxCoeff(&axis);
  return axis;
}

bool collinear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return CGAL::collinear(p3(a), p3(b), p3(c));
}

}  // namespace

bool triangles_intersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                         const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                         const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const P3 a[3] = {p3(a0), p3(a1), p3(a2)}, b[3] = {p3(b0), p3(b1), p3(b2)};
  // Each triangle's vertices all strictly on one side of the other's plane: disjoint.
  const int ob0 = CGAL::orientation(a[0], a[1], a[2], b[0]);
  const int ob1 = CGAL::orientation(a[0], a[1], a[2], b[1]);
  const int ob2 = CGAL::orientation(a[0], a[1], a[2], b[2]);
  if (ob0 == ob1 && ob1 == ob2 && ob0 != 0) return false;
  const int oa0 = CGAL::orientation(b[0], b[1], b[2], a[0]);
  const int oa1 = CGAL::orientation(b[0], b[1], b[2], a[1]);
  const int oa2 = CGAL::orientation(b[0], b[1], b[2], a[2]);
  if (oa0 == oa1 && oa1 == oa2 && oa0 != 0) return false;
  const int axis_a = normal_axis(a0, a1, a2), axis_b = normal_axis(b0, b1, b2);
  for (int k = 0; k < 3; ++k) {
    if (segment_meets_triangle(a[k], a[(k + 1) % 3], b[0], b[1], b[2], axis_b)) return true;
    if (segment_meets_triangle(b[k], b[(k + 1) % 3], a[0], a[1], a[2], axis_a)) return true;
  }
  return false;
}

bool regions_intersect_brute_force(const anim::Skin& skin, const std::vector<Eigen::Vector3d>& x,
                                   int a, int b) {
  const std::vector<int>& tb = skin.regions[b].triangles;
  std::vector<char> flat_b(tb.size());
  for (size_t k = 0; k < tb.size(); ++k) {
    const std::array<int, 3>& g = skin.triangles[tb[k]];
    flat_b[k] = collinear(x[g[0]], x[g[1]], x[g[2]]);
  }
  for (int s : skin.regions[a].triangles) {
    const std::array<int, 3>& f = skin.triangles[s];
    if (collinear(x[f[0]], x[f[1]], x[f[2]])) continue;
    for (size_t k = 0; k < tb.size(); ++k) {
      const std::array<int, 3>& g = skin.triangles[tb[k]];
      bool shared = false;
      for (int i : f)
        for (int j : g) shared = shared || i == j;
      if (shared || flat_b[k]) continue;
      if (triangles_intersect(x[f[0]], x[f[1]], x[f[2]], x[g[0]], x[g[1]], x[g[2]])) return true;
    }
  }
  return false;
}

bool regions_intersect_brute_force(const anim::Skin& skin_a, const std::vector<Eigen::Vector3d>& xa,
                                   int a, const anim::Skin& skin_b,
                                   const std::vector<Eigen::Vector3d>& xb, int b) {
  auto box = [](const anim::Skin& skin, const std::vector<Eigen::Vector3d>& x, int t) {
    const std::array<int, 3>& f = skin.triangles[t];
    Eigen::AlignedBox3d out(x[f[0]]);
    out.extend(x[f[1]]);
    out.extend(x[f[2]]);
    return out;
  };
  const std::vector<int>& tb = skin_b.regions[b].triangles;
  std::vector<Eigen::AlignedBox3d> boxes_b;
  std::vector<char> flat_b;
  for (int t : tb) {
    const std::array<int, 3>& g = skin_b.triangles[t];
    boxes_b.push_back(box(skin_b, xb, t));
    flat_b.push_back(collinear(xb[g[0]], xb[g[1]], xb[g[2]]));
  }
  for (int s : skin_a.regions[a].triangles) {
    const std::array<int, 3>& f = skin_a.triangles[s];
    if (collinear(xa[f[0]], xa[f[1]], xa[f[2]])) continue;
    const Eigen::AlignedBox3d box_s = box(skin_a, xa, s);
    for (size_t k = 0; k < tb.size(); ++k) {
      if (flat_b[k] || !box_s.intersects(boxes_b[k])) continue;
      const std::array<int, 3>& g = skin_b.triangles[tb[k]];
      if (triangles_intersect(xa[f[0]], xa[f[1]], xa[f[2]], xb[g[0]], xb[g[1]], xb[g[2]]))
        return true;
    }
  }
  return false;
}

BruteForceSkin brute_force_pairs(const anim::Character& character, const anim::Skin& skin) {
  const anim::Skeleton& skeleton = character.skeleton;
  const int n = static_cast<int>(skin.regions.size());
  // Regions of each vertex, from the definition (a triangle is in its corners' dominant joints'
  // regions).
  std::vector<std::set<int>> region_joints_of_vertex(skin.vertex_count());
  for (const std::array<int, 3>& t : skin.triangles) {
    for (int v : t)
      for (int w : t) region_joints_of_vertex[v].insert(skin.dominant_joint[w]);
  }
  std::vector<int> region_of(skeleton.size(), -1);
  for (int r = 0; r < n; ++r) region_of[skin.regions[r].joint] = r;
  const std::vector<Eigen::Vector3d> rest = anim::rest_positions(skin, skeleton);
  const std::vector<std::vector<int>> children = skeleton.children();
  BruteForceSkin out;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const int ja = skin.regions[a].joint, jb = skin.regions[b].joint;
      auto nearest_region_ancestor = [&](int j) {
        for (int p = skeleton.joints[j].parent; p >= 0; p = skeleton.joints[p].parent)
          if (region_of[p] >= 0) return p;
        return -1;
      };
      bool adjacent = false;
      for (const std::set<int>& joints : region_joints_of_vertex)
        adjacent = adjacent || (joints.count(ja) && joints.count(jb));
      // Parts of one hand: both joints reach one hand joint through hand parts only.
      auto hand_of = [&](int j) {
        int top = -1;
        for (int k = j; k >= 0; k = skeleton.joints[k].parent) {
          const std::vector<std::vector<int>>& ch = children;
          const anim::BodyPart part =
              anim::body_part(skeleton.joints[k].name,
                              ch[k].empty() ? std::string() : skeleton.joints[ch[k][0]].name);
          if (part != anim::BodyPart::Hand && part != anim::BodyPart::Finger &&
              part != anim::BodyPart::Thumb)
            break;
          top = k;
        }
        // The hand is named by the joint its hand parts hang on (the forearm).
        return top < 0 || skeleton.joints[top].parent < 0 ? top : skeleton.joints[top].parent;
      };
      std::string reason;
      if (nearest_region_ancestor(ja) == jb || nearest_region_ancestor(jb) == ja) {
        reason = "parent-child";
      } else if (adjacent) {
        reason = "mesh-adjacent";
      } else if (hand_of(ja) >= 0 && hand_of(ja) == hand_of(jb)) {
        reason = "fingers of one hand";
      } else if (regions_intersect_brute_force(skin, rest, a, b)) {
        reason = "intersecting in the rest pose";
      }
      if (reason.empty()) {
        out.checked.push_back({a, b});
      } else {
        out.skipped.push_back({{a, b}, reason});
      }
    }
  }
  return out;
}

std::vector<std::pair<int, int>> brute_force_hits(const anim::Skin& skin,
                                                  const std::vector<Eigen::Vector3d>& positions,
                                                  const std::vector<std::pair<int, int>>& checked) {
  std::vector<std::pair<int, int>> hits;
  for (const auto& [a, b] : checked) {
    if (regions_intersect_brute_force(skin, positions, a, b)) hits.push_back({a, b});
  }
  return hits;
}

}  // namespace ovoid::test
