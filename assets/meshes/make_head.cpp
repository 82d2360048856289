// Writes the generated head-like mesh (assets/meshes/head_mesh.h) as a Wavefront OBJ, in cm.
// Usage: make_head OUT.obj [FREQUENCY (default 100: 200,000 triangles)] [SEED (default 2026)]
// Not committed at full size (about 7 MB); the tests and benchmarks generate it in memory.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "assets/meshes/head_mesh.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: make_head OUT.obj [FREQUENCY] [SEED]\n");
    return 2;
  }
  const int frequency = argc > 2 ? std::atoi(argv[2]) : 100;
  const unsigned seed =
      argc > 3 ? static_cast<unsigned>(std::strtoul(argv[3], nullptr, 10)) : 2026u;
  if (frequency < 1) {
    std::fprintf(stderr, "make_head: FREQUENCY must be >= 1\n");
    return 2;
  }
  const ovoid::assets::HeadMesh mesh = ovoid::assets::make_head_mesh(frequency, seed);
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out) {
    std::fprintf(stderr, "make_head: cannot write %s\n", argv[1]);
    return 2;
  }
  std::fprintf(out,
               "# ovoid generated head: frequency %d, seed %u, %zu vertices, %zu triangles, cm\n",
               frequency, seed, mesh.vertices.size(), mesh.triangles.size());
  for (const Eigen::Vector3d& v : mesh.vertices)
    std::fprintf(out, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
  for (const ovoid::Triangle& t : mesh.triangles)
    std::fprintf(out, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
  const bool ok = std::fclose(out) == 0;
  std::fprintf(stderr, "make_head: wrote %s (%zu vertices, %zu triangles)\n", argv[1],
               mesh.vertices.size(), mesh.triangles.size());
  return ok ? 0 : 2;
}
