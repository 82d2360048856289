// Fuzz target: the PLY and OFF path of `ovoid fit` on arbitrary bytes — ovoid's pre-validation
// (anim/mesh_validate.h), its double-precision readers (anim/ply_off_mesh.h) or assimp's (binary
// PLY), the welded mesh and one fit. Bytes beginning with "ply" are written as a .ply, any other
// as a .off. Each input must give a mesh whose triangles index its finite vertices, fitted by an
// ellipsoid, or throw InputError whose message begins with the file's path (or names the fit) —
// never crash, hang, allocate without bound or throw anything else.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "anim/mesh_import.h"
#include "core/error.h"
#include "core/fit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bool ply = bytes.substr(0, 3) == "ply";
  const std::string path =
      (fs::temp_directory_path() /
       ("ovoid-fuzz-mesh-" + std::to_string(::getpid()) + (ply ? ".ply" : ".off")))
          .string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(size));
  try {
    const ovoid::anim::ImportedMesh mesh = ovoid::anim::import_mesh(path);
    for (const Eigen::Vector3d& v : mesh.vertices)
      if (!v.allFinite()) std::abort();
    for (const ovoid::Triangle& t : mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] < 0 || static_cast<size_t>(t[k]) >= mesh.vertices.size()) std::abort();
    if (mesh.vertices.size() <= 2000) {
      try {
        ovoid::fit(ovoid::FitMethod::Covariance, mesh.vertices, mesh.triangles);
      } catch (const ovoid::InputError& e) {
        if (std::string_view(e.what()).substr(0, 4) != "fit:") std::abort();
      }
    }
  } catch (const ovoid::InputError& e) {
    if (std::string_view(e.what()).substr(0, path.size()) != path) std::abort();
  }
  std::error_code ec;
  fs::remove(path, ec);
  return 0;
}
