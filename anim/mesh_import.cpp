#include "anim/mesh_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "anim/bvh.h"
#include "anim/gltf_validate.h"
#include "anim/mesh_validate.h"
#include "anim/obj_mesh.h"
#include "anim/ply_off_mesh.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {

namespace {

// Exact-coordinate key for welding (bit patterns; -0 and +0 are unified first).
struct Key {
  double x, y, z;
  bool operator==(const Key& o) const { return std::memcmp(this, &o, sizeof(Key)) == 0; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h[3];
    std::memcpy(h, &k, sizeof h);
    uint64_t v = h[0] * 0x9E3779B97F4A7C15ull;
    v ^= h[1] + 0x7F4A7C159E3779B9ull + (v << 6) + (v >> 2);
    v ^= h[2] + 0x94D049BB133111EBull + (v << 6) + (v >> 2);
    return static_cast<size_t>(v ^ (v >> 31));
  }
};

class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) { mesh_.name = std::move(name); }

  /// The index of p among the welded vertices (added when new).
  int add_vertex(const Eigen::Vector3d& p) {
    const Key key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
    const auto [it, inserted] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) {
      mesh_.vertices.push_back(p);
    } else {
      ++mesh_.corners_welded;
    }
    return it->second;
  }

  /// Adds the triangle of welded vertices t unless welding made it degenerate.
  void add_triangle(const ovoid::Triangle& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++mesh_.degenerate_dropped;
      return;
    }
    mesh_.triangles.push_back(t);
  }

  void add(const std::string& path, const aiMesh& source, const Eigen::Matrix4d& transform) {
    std::vector<int> remap(source.mNumVertices);
    for (unsigned i = 0; i < source.mNumVertices; ++i) {
      const aiVector3D& v = source.mVertices[i];
      const Eigen::Vector3d p = (transform * Eigen::Vector4d(v.x, v.y, v.z, 1)).head<3>();
      if (!p.allFinite()) {
        std::ostringstream s;
        s << path << ": mesh '" << source.mName.C_Str() << "' vertex " << i
          << ": coordinate is not finite (got " << v.x << ' ' << v.y << ' ' << v.z << ")";
        if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) {
          s << " after the node transforms";
        } else if (!std::isnan(v.x) && !std::isnan(v.y) && !std::isnan(v.z)) {
          s << " (assimp reads this format in single precision: a value beyond 3.4e38 in the "
               "file is inf; write it as OBJ, OFF or ASCII PLY, read in double)";
        }
        throw InputError(s.str());
      }
      remap[i] = add_vertex(p);
    }
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      // assimp passes a format's indices on as the file gives them (a PLY face "3 0 1 999999" on
      // four vertices): each must be a vertex of this mesh.
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= source.mNumVertices) {
          throw InputError(path + ": mesh '" + source.mName.C_Str() + "' face " +
                           std::to_string(f) + ": vertex index " +
                           std::to_string(face.mIndices[k]) + " is not a vertex (the mesh has " +
                           std::to_string(source.mNumVertices) + ")");
        }
      }
      add_triangle({remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]});
    }
  }

  /// An OBJ file's vertices as written and its faces, triangulated as fans.
  void add(const std::string& path, const ObjMesh& source) {
    std::vector<int> remap(source.vertices.size());
    for (size_t i = 0; i < source.vertices.size(); ++i) {
      if (!source.vertices[i].allFinite()) {
        std::ostringstream s;
        const Eigen::Vector3d& v = source.vertices[i];
        s << path << ": vertex " << i << ": coordinate is not finite (got " << v.x() << ' ' << v.y()
          << ' ' << v.z() << ")";
        throw InputError(s.str());
      }
      remap[i] = add_vertex(source.vertices[i]);
    }
    for (const std::vector<int>& face : source.faces) {
      for (int index : face) {
        if (index < 0 || static_cast<size_t>(index) >= source.vertices.size())
          throw InputError(path + ": face vertex index " + std::to_string(index) +
                           " is not a vertex (the file has " +
                           std::to_string(source.vertices.size()) + ")");
      }
      for (size_t k = 2; k < face.size(); ++k)
        add_triangle({remap[face[0]], remap[face[k - 1]], remap[face[k]]});
    }
  }

  ImportedMesh take() { return std::move(mesh_); }

 private:
  ImportedMesh mesh_;
  std::unordered_map<Key, int, KeyHash> index_;
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

// What every reader checks first: a regular, non-empty file that the pre-checks accept.
void check_readable(const std::string& path) {
  if (path.find('\0') != std::string::npos)
    throw InputError(shown(path) + ": the path holds a NUL byte");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open the file (no such file)");
  // assimp 5.2's format detection reads uninitialised memory on an empty file (valgrind).
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throw InputError(path + ": cannot read the mesh: the file is empty");
  prevalidate_mesh_file(path);
  prevalidate_gltf_file(path);
  // A BVH (by content, whatever its name) goes to assimp only once validated, as in
  // import_character.
  if (is_bvh_file(path)) validate_bvh(path);
}

// Reads the scene; the Importer owns it, so the caller keeps the Importer alive.
const aiScene& read_scene(Assimp::Importer& importer, const std::string& path) {
  check_readable(path);
  // Read first, then triangulate: given the step directly, ReadFile fails a file of points or
  // lines with "No meshes remaining", whereas this loader reports "no triangles" itself. Points
  // and lines stay in the scene and are skipped face by face.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene) scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
  if (!scene) throw InputError(path + ": cannot read the mesh: " + importer.GetErrorString());
  if (!scene->mRootNode)
    throw InputError(path + ": cannot read the mesh: the file has no node hierarchy");
  return *scene;
}

// Depth-first over the nodes with the accumulated transform.
template <class Visit>
void visit_nodes(const aiNode& node, const Eigen::Matrix4d& parent, Visit&& visit) {
  const Eigen::Matrix4d transform = parent * to_eigen(node.mTransformation);
  visit(node, transform);
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    visit_nodes(*node.mChildren[c], transform, visit);
}

void require_triangles(const std::string& path, size_t triangles) {
  if (triangles == 0) throw InputError(path + ": the file has no triangles");
}

/// OBJ, OFF and ASCII PLY in double, as written (obj_mesh.h, ply_off_mesh.h), after the same
/// checks as every file; nullopt for the other formats.
std::optional<ObjMesh> read_text_mesh(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".ply") return read_ascii_ply(path);
  return std::nullopt;
}

/// What single precision did to the vertices assimp returned: each coordinate is a float, whose
/// rounding of the value written is up to |x| 2^-24. Where that is more than kMaxFloatRounding of
/// the mesh's size (its box's diagonal), the mesh is not the one the file writes (a unit
/// tetrahedron at x = 1e6 is rounded by 0.06), and the fit would not hold it: an error.
void check_single_precision(const std::string& path, const ImportedMesh& mesh) {
  constexpr double kMaxFloatRounding = 1e-4;
  if (mesh.vertices.empty()) return;
  Eigen::Vector3d low = mesh.vertices.front(), high = low;
  double far = 0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
    far = std::max(far, v.cwiseAbs().maxCoeff());
  }
  const double size = (high - low).norm();
  const double rounding = far * 0x1p-24;
  if (rounding > kMaxFloatRounding * size) {
    std::ostringstream s;
    s << path << ": vertices up to " << far << " from the origin in a mesh " << size
      << " across: assimp reads this format in single precision, which rounds them by up to "
      << rounding << " (" << 100 * rounding / std::max(size, 1e-300)
      << " % of the mesh's size, more than 0.01 %); the fit would not be the file's. Move the "
         "mesh near the origin, or write it as OBJ, OFF or ASCII PLY (read in double)";
    throw InputError(s.str());
  }
}

}  // namespace

ImportedMesh import_mesh(const std::string& path) {
  check_readable(path);
  if (const std::optional<ObjMesh> text = read_text_mesh(path)) {
    MeshBuilder builder(std::filesystem::path(path).filename().string());
    builder.add(path, *text);
    ImportedMesh mesh = builder.take();
    require_triangles(path, mesh.triangles.size());
    return mesh;
  }
  Assimp::Importer importer;
  const aiScene& scene = read_scene(importer, path);
  MeshBuilder builder(std::filesystem::path(path).filename().string());
  visit_nodes(*scene.mRootNode, Eigen::Matrix4d::Identity(),
              [&](const aiNode& node, const Eigen::Matrix4d& t) {
                for (unsigned k = 0; k < node.mNumMeshes; ++k)
                  builder.add(path, *scene.mMeshes[node.mMeshes[k]], t);
              });
  ImportedMesh mesh = builder.take();
  check_single_precision(path, mesh);
  require_triangles(path, mesh.triangles.size());
  return mesh;
}

std::vector<ImportedMesh> import_mesh_parts(const std::string& path) {
  Assimp::Importer importer;
  const aiScene& scene = read_scene(importer, path);
  std::vector<ImportedMesh> parts;
  size_t triangles = 0;
  visit_nodes(*scene.mRootNode, Eigen::Matrix4d::Identity(),
              [&](const aiNode& node, const Eigen::Matrix4d& t) {
                for (unsigned k = 0; k < node.mNumMeshes; ++k) {
                  const aiMesh& source = *scene.mMeshes[node.mMeshes[k]];
                  MeshBuilder builder(std::string(node.mName.C_Str()) + "/" + source.mName.C_Str());
                  builder.add(path, source, t);
                  ImportedMesh part = builder.take();
                  check_single_precision(path, part);
                  triangles += part.triangles.size();
                  if (!part.triangles.empty()) parts.push_back(std::move(part));
                }
              });
  require_triangles(path, triangles);
  return parts;
}

}  // namespace ovoid::anim
