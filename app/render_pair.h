// One pair of ellipsoids as `ovoid render PAIRS.csv` and the figures draw it: the certified
// relation (classify) and the Perram–Wertheim contact (contact) decided here, in app/, and the
// scene of render::pair_scene drawn from those answers (render/ draws, decides nothing).
#pragma once

#include "core/classify.h"
#include "core/contact.h"
#include "core/ellipsoid.h"
#include "render/scene.h"

namespace ovoid::cli {

struct ClassifiedPair {
  render::Scene scene;
  Relation relation;  ///< classify(a, b).relation, certified
  Contact contact;    ///< contact(a, b)
};

/// classify(a, b) and contact(a, b), and the pair drawn with them (render::pair_scene, opacity as
/// there).
ClassifiedPair classified_pair(const Ellipsoid& a, const Ellipsoid& b, float opacity = 1.0f);

}  // namespace ovoid::cli
