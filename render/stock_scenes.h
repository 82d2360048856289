// Scenes shared by the commands, the figures, the tests and the benchmarks (defined once here).
#pragma once

#include <cstdint>
#include <vector>

#include "core/contact.h"
#include "core/ellipsoid.h"
#include "core/relation.h"
#include "render/scene.h"

namespace ovoid::render {

/// The state a certified relation is drawn in: separated → free, touching, overlapping → colliding.
ContactState state_of(Relation relation);

/// Two ellipsoids drawn with the answers the caller already has (render decides nothing):
/// coloured by `relation` (state_of), the contact point of `contact` with its normal from a towards
/// b (arrow length 0.6 × the smaller of the two longest semi-axes), and, when `relation` is
/// separated, the separating plane of `contact` as a translucent square. opacity < 1 draws the
/// ellipsoids translucent. The legend holds the state's colour. The certified answers and this
/// scene together: app/render_pair.h.
Scene pair_scene(const Ellipsoid& a, const Ellipsoid& b, Relation relation, const Contact& contact,
                 float opacity = 1.0f);

/// `count` ellipsoids with centres uniform in the cube [-extent/2, extent/2]³, semi-axes uniform in
/// [0.25, 1] × radius, uniformly random orientations; std::mt19937 with the given seed, so the same
/// arguments give the same ellipsoids.
std::vector<Ellipsoid> random_ellipsoids(int count, std::uint32_t seed, double extent,
                                         double radius);

/// The scene of random_ellipsoids(count, seed, extent, radius), in that order, colours cycling
/// through a fixed palette of six.
Scene ellipsoid_field(int count, std::uint32_t seed, double extent, double radius);

/// A torus about the y axis (ring radius `major`, tube radius `minor`, world units) with
/// 2 · rings · sides triangles.
TriangleMesh torus_mesh(double major, double minor, int rings, int sides);

}  // namespace ovoid::render
