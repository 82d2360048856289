#include "app/render_pair.h"

#include "render/stock_scenes.h"

namespace ovoid::cli {

ClassifiedPair classified_pair(const Ellipsoid& a, const Ellipsoid& b, float opacity) {
  const Relation relation = classify(a, b).relation;
  const Contact c = contact(a, b);
  return ClassifiedPair{render::pair_scene(a, b, relation, c, opacity), relation, c};
}

}  // namespace ovoid::cli
