#include "anim/skin_stage.h"

#include <algorithm>
#include <map>
#include <set>

#include "anim/skin.h"
#include "anim/skin_check.h"
#include "anim/skin_sweep.h"
#include "anim/skin_tree.h"
#include "core/classify.h"

namespace ovoid::anim {

struct SkinStage::Character {
  int index = -1;  // the scene character
  SkinChecker checker;
  std::vector<int> name_of;       // per region: index into the check's names
  std::vector<int> vertex_names;  // per vertex: name_of its dominant joint's region, or -1
  std::vector<char> ignored;      // per checked pair (checker.pairs order): ignored by the scene
  std::vector<SkippedPair> skipped;
};

SkinStage::SkinStage(const Scene& scene, std::vector<std::string>& names, bool proxies)
    : on_skin_(scene.characters.size(), 0) {
  if (proxies) return;
  std::map<std::string, int> index_of;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) index_of[names[i]] = i;
  std::set<std::pair<std::string, std::string>> ignore;
  for (const std::array<std::string, 2>& p : scene.ignore) ignore.insert(std::minmax(p[0], p[1]));
  for (int c = 0; c < static_cast<int>(scene.characters.size()); ++c) {
    const SceneCharacter& ch = scene.characters[c];
    if (ch.character.skin.empty() || ch.clip_path.empty()) continue;
    Skin skin = import_skin(ch.clip_path, ch.character);
    if (skin.regions.empty()) continue;
    Character sc;
    sc.index = c;
    sc.checker = prepare_skin_checker(ch.character, ch.rig, std::move(skin), is_animated(ch));
    const std::string prefix = scene.characters.size() == 1 ? "" : ch.name + "/";
    for (const SkinRegion& r : sc.checker.skin.regions) {
      const std::string name = prefix + ch.character.skeleton.joints[r.joint].name;
      auto it = index_of.find(name);
      if (it == index_of.end()) {
        it = index_of.emplace(name, static_cast<int>(names.size())).first;
        names.push_back(name);
      }
      sc.name_of.push_back(it->second);
    }
    const Skin& sk = sc.checker.skin;
    sc.vertex_names.assign(sk.dominant_joint.size(), -1);
    for (std::size_t v = 0; v < sk.dominant_joint.size(); ++v) {
      const int j = sk.dominant_joint[v];
      const int r =
          j >= 0 && j < static_cast<int>(sk.region_of_joint.size()) ? sk.region_of_joint[j] : -1;
      if (r >= 0) sc.vertex_names[v] = sc.name_of[r];
    }
    auto by_names = [&](int a, int b) {
      const int x = sc.name_of[a], y = sc.name_of[b];
      return names[x] < names[y] ? std::make_pair(x, y) : std::make_pair(y, x);
    };
    for (const SkinSkippedPair& s : sc.checker.skipped) {
      const auto [a, b] = by_names(s.a, s.b);
      sc.skipped.push_back({a, b, s.reason});
    }
    for (const auto& [ra, rb] : sc.checker.pairs) {
      const auto [a, b] = by_names(ra, rb);
      const bool ig = ignore.count({names[a], names[b]}) > 0;
      sc.ignored.push_back(ig);
      if (ig) sc.skipped.push_back({a, b, to_string(SkipReason::Ignored)});
    }
    on_skin_[c] = 1;
    characters_.push_back(std::move(sc));
  }
  // Across two skinned characters every region pair is checked (none shares a joint or a mesh
  // edge, none is in contact by construction), unless the scene ignores it.
  for (int x = 0; x < static_cast<int>(characters_.size()); ++x) {
    for (int y = x + 1; y < static_cast<int>(characters_.size()); ++y) {
      const Character &cx = characters_[x], &cy = characters_[y];
      for (int rx = 0; rx < static_cast<int>(cx.name_of.size()); ++rx) {
        for (int ry = 0; ry < static_cast<int>(cy.name_of.size()); ++ry) {
          const int a = cx.name_of[rx], b = cy.name_of[ry];
          if (ignore.count(std::minmax(names[a], names[b])) > 0) {
            const auto [first, second] = names[a] < names[b] ? std::pair{a, b} : std::pair{b, a};
            cross_skipped_.push_back({first, second, to_string(SkipReason::Ignored)});
            continue;
          }
          cross_.push_back({x, rx, y, ry});
        }
      }
    }
  }
}

SkinStage::~SkinStage() = default;
SkinStage::SkinStage(SkinStage&&) noexcept = default;

bool SkinStage::any() const {
  return !characters_.empty();
}

std::vector<SkippedPair> SkinStage::skipped() const {
  std::vector<SkippedPair> out;
  for (const Character& c : characters_) out.insert(out.end(), c.skipped.begin(), c.skipped.end());
  out.insert(out.end(), cross_skipped_.begin(), cross_skipped_.end());
  return out;
}

long SkinStage::checked_pairs() const {
  long n = static_cast<long>(cross_.size());
  for (const Character& c : characters_)
    n += static_cast<long>(std::count(c.ignored.begin(), c.ignored.end(), 0));
  return n;
}

const std::vector<SkinPairHit>& SkinStage::check_frame(
    const std::vector<std::vector<Eigen::Affine3d>>& joints, SkinStats& stats) {
  hits_.clear();
  for (Character& c : characters_) {
    const SkinFrameResult frame = check_skin_frame(c.checker, joints[c.index]);
    stats.region_pairs += frame.stats.pairs;
    stats.culled += frame.stats.culled;
    stats.confirmed += frame.stats.confirmed;
    stats.triangle_tests += frame.stats.triangle_tests;
    for (const SkinHit& h : frame.hits) {
      const auto pair = std::find(c.checker.pairs.begin(), c.checker.pairs.end(),
                                  std::make_pair(std::min(h.a, h.b), std::max(h.a, h.b)));
      if (pair != c.checker.pairs.end() && c.ignored[pair - c.checker.pairs.begin()]) continue;
      int a = c.name_of[h.a], b = c.name_of[h.b];
      hits_.push_back({a, b, h.depth, h.contact, h.normal});
    }
  }
  // Across characters: the same certified cull on both characters' grown region ellipsoids,
  // then the exact test on the two skins' triangles.
  for (const CrossPair& p : cross_) {
    SkinChecker &x = characters_[p.x].checker, &y = characters_[p.y].checker;
    ++stats.region_pairs;
    if (classify(x.world[p.rx], y.world[p.ry]).relation == Relation::Separated) {
      ++stats.culled;
      continue;
    }
    ++stats.confirmed;
    for (auto [checker, r] : {std::pair{&x, p.rx}, std::pair{&y, p.ry}}) {
      if (checker->refitted_at[r] != checker->serial) {
        refit(checker->trees[r], checker->skin, checker->positions);
        checker->refitted_at[r] = checker->serial;
      }
    }
    const SkinPairResult pair = intersect_regions(RegionOnSkin{x.trees[p.rx], x.skin, x.positions},
                                                  RegionOnSkin{y.trees[p.ry], y.skin, y.positions});
    stats.triangle_tests += pair.triangle_tests;
    if (pair.intersects) {
      hits_.push_back({characters_[p.x].name_of[p.rx], characters_[p.y].name_of[p.ry], pair.depth,
                       pair.contact, pair.normal});
    }
  }
  return hits_;
}

std::vector<SkinFrameView> SkinStage::views() const {
  std::vector<SkinFrameView> out;
  for (const Character& c : characters_)
    out.push_back({c.index, &c.checker.positions, &c.checker.skin.triangles, &c.vertex_names});
  return out;
}

std::vector<std::string> SkinStage::warnings() const {
  std::vector<std::string> out;
  for (const Character& c : characters_)
    out.insert(out.end(), c.checker.skin.warnings.begin(), c.checker.skin.warnings.end());
  return out;
}

// The skin sweep's view of the stage's characters (skin_sweep.h).
int SkinSweep::characters_of(const SkinStage& stage) {
  return static_cast<int>(stage.characters_.size());
}
int SkinSweep::scene_of(const SkinStage& stage, int x) {
  return stage.characters_[x].index;
}
SkinChecker& SkinSweep::checker(SkinStage& stage, int x) {
  return stage.characters_[x].checker;
}
const std::vector<int>& SkinSweep::names_of(const SkinStage& stage, int x) {
  return stage.characters_[x].name_of;
}
const std::vector<char>& SkinSweep::ignored_of(const SkinStage& stage, int x) {
  return stage.characters_[x].ignored;
}

}  // namespace ovoid::anim
