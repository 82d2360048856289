#include "anim/pair_filter.h"

#include <algorithm>
#include <map>

#include "anim/pair_policy.h"
#include "core/classify.h"

namespace ovoid::anim {
namespace {}  // namespace

bool is_animated(const SceneCharacter& ch) {
  for (const JointTrack& t : ch.clip_data.tracks) {
    if (!t.translation.empty() || !t.rotation.empty() || !t.scale.empty()) return true;
  }
  return false;
}

const char* to_string(SkipReason reason) {
  switch (reason) {
    case SkipReason::SameBone:
      return "same bone";
    case SkipReason::ParentChild:
      return "parent-child";
    case SkipReason::Siblings:
      return "siblings at one joint";
    case SkipReason::JointNeighbourhood:
      return "joint neighbourhood";
    case SkipReason::RestOverlap:
      return "overlapping in the rest pose";
    case SkipReason::Ignored:
      return "ignored by the scene";
    case SkipReason::OnSkin:
      return "decided on the skin";
    case SkipReason::None:
      break;
  }
  return "";
}

namespace {
/// Whether e is the ellipsoid of its bone (named by it), not an extra one of the scene.
bool is_bone_of(const Scene& scene, const SceneEllipsoid& e) {
  const SceneCharacter& ch = scene.characters[e.character];
  return ch.rig.ellipsoids[e.ellipsoid].name == ch.character.skeleton.joints[e.joint].name;
}
}  // namespace

PairFilter::PairFilter(const Scene& scene, const std::vector<SceneEllipsoid>& ellipsoids,
                       const std::vector<Ellipsoid>& rest, const std::vector<std::string>& names,
                       const std::vector<char>& on_skin)
    : n_(static_cast<int>(ellipsoids.size())),
      table_(static_cast<size_t>(n_) * n_, SkipReason::None) {
  std::vector<std::vector<int>> up;
  std::vector<char> animated;
  // The human-body pair rules for bodies without a mesh (the body model, the segment rig, and
  // their rigs spelled out in a scene); a skin decides its own (DESIGN.md, `ovoid check`).
  std::vector<PairPolicy> body;
  for (const SceneCharacter& ch : scene.characters) {
    up.push_back(carrier_parents(ch.character.skeleton, ch.rig));
    animated.push_back(is_animated(ch));
    body.push_back(ch.character.skin.empty() ? pair_policy(ch.character, ch.rig) : PairPolicy{});
  }
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) {
      const SceneEllipsoid &p = ellipsoids[i], &q = ellipsoids[j];
      if (p.character != q.character) {
        // Two skinned characters' bone pairs: the skin stage decides them on both skins.
        if (!on_skin.empty() && on_skin[p.character] && on_skin[q.character] &&
            is_bone_of(scene, p) && is_bone_of(scene, q))
          table_[slot(i, j)] = SkipReason::OnSkin;
        continue;
      }
      const std::vector<int>& parent = up[p.character];
      SkipReason& reason = table_[slot(i, j)];
      const SceneCharacter& ch = scene.characters[p.character];
      const auto& rig = ch.rig.ellipsoids;
      auto is_bone_ellipsoid = [&](const SceneEllipsoid& e) {
        return rig[e.ellipsoid].name == ch.character.skeleton.joints[e.joint].name;
      };
      if (!on_skin.empty() && on_skin[p.character] && p.joint != q.joint && is_bone_ellipsoid(p) &&
          is_bone_ellipsoid(q)) {
        reason = SkipReason::OnSkin;
      } else if (p.joint == q.joint) {
        reason = SkipReason::SameBone;
      } else if (!animated[p.character]) {
        continue;
      } else if (parent[p.joint] == q.joint || parent[q.joint] == p.joint) {
        reason = SkipReason::ParentChild;
      } else if (const PairPolicy& rules = body[p.character];
                 rules.size > 0 && rules.rule(p.ellipsoid, q.ellipsoid) == PairRule::Siblings) {
        reason = SkipReason::Siblings;
      } else if (rules.size > 0 &&
                 rules.rule(p.ellipsoid, q.ellipsoid) == PairRule::JointNeighbourhood) {
        reason = SkipReason::JointNeighbourhood;
      } else if (collides(classify(rest[i], rest[j]).relation)) {
        reason = SkipReason::RestOverlap;
      }
    }
  }
  std::map<std::string, int> index_of;
  for (int i = 0; i < n_; ++i) index_of[names[i]] = i;
  for (const std::array<std::string, 2>& pair : scene.ignore) {
    const int i = index_of.at(pair[0]), j = index_of.at(pair[1]);
    if (i != j && table_[slot(i, j)] == SkipReason::None) table_[slot(i, j)] = SkipReason::Ignored;
  }
  const NameOrder order(names);
  for (int i = 0; i < n_; ++i) {
    for (int j = i + 1; j < n_; ++j) {
      const SkipReason r = table_[slot(i, j)];
      if (r == SkipReason::None) {
        ++checked_;
        continue;
      }
      if (r == SkipReason::OnSkin) continue;
      const auto [a, b] = order.ordered(i, j);
      skipped_.push_back({a, b, to_string(r)});
    }
  }
  std::sort(skipped_.begin(), skipped_.end(), [&](const SkippedPair& x, const SkippedPair& y) {
    return order.pair_less(x.a, x.b, y.a, y.b);
  });
}

PairFilter scene_pair_filter(const Scene& scene) {
  ScenePoser poser(scene);
  poser.pose_rest();
  return PairFilter(scene, poser.ellipsoids(), poser.world(), poser.names());
}

}  // namespace ovoid::anim
