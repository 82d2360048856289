// The numerical stress suite (issue 7): aspect ratios to 1e6, coordinates to 1e8, semi-axes 1e-8
// against 1e8, ε = 1e-15, congruent pairs with a double root, internal tangency — classify is
// never wrong, and the log shows which level each kind needed.
#include <catch2/catch.hpp>
#include <map>

#include "core/classify.h"
#include "tests/core/sets.h"

namespace ovoid {

TEST_CASE("classify is never wrong on the numerical stress set", "[classify][stress]") {
  const testkit::PairSet& set = test::stress_pairs();
  std::map<std::string, std::array<int, kDeciderCount>> levels;
  int wrong = 0, separated = 0;
  for (size_t i = 0; i < set.pairs.size(); ++i) {
    const testkit::LabelledPair& p = set.pairs[i];
    const ClassifyResult r = classify(p.a, p.b);
    ++levels[testkit::stress_kind(static_cast<int>(i))][static_cast<int>(r.decided_by)];
    separated += p.truth == Relation::Separated;
    if (r.relation != p.truth) {
      ++wrong;
      UNSCOPED_INFO("pair " << i << " (" << testkit::stress_kind(static_cast<int>(i)) << "): truth "
                            << to_string(p.truth) << ", classify " << to_string(r.relation));
    }
  }
  for (const auto& [kind, counts] : levels) {
    std::cout << "  " << kind << ":";
    for (int d = 0; d < kDeciderCount; ++d) {
      if (counts[d]) std::cout << ' ' << to_string(static_cast<Decider>(d)) << '=' << counts[d];
    }
    std::cout << '\n';
  }
  CHECK(wrong == 0);
  // Both sides of contact are represented.
  CHECK(separated > static_cast<int>(set.pairs.size()) / 5);
  CHECK(separated < static_cast<int>(set.pairs.size()) * 4 / 5);
}

}  // namespace ovoid
