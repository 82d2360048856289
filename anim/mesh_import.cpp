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
#include <sstream>
#include <unordered_map>

#include "core/error.h"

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

  void add(const std::string& path, const aiMesh& source, const Eigen::Matrix4d& transform) {
    std::vector<int> remap(source.mNumVertices);
    for (unsigned i = 0; i < source.mNumVertices; ++i) {
      const aiVector3D& v = source.mVertices[i];
      const Eigen::Vector3d p = (transform * Eigen::Vector4d(v.x, v.y, v.z, 1)).head<3>();
      if (!p.allFinite()) {
        std::ostringstream s;
        s << path << ": mesh '" << source.mName.C_Str() << "' vertex " << i
          << ": coordinate is not finite (got " << v.x << ' ' << v.y << ' ' << v.z << ")";
        throw InputError(s.str());
      }
      const Key key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
      const auto [it, inserted] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
      if (inserted) {
        mesh_.vertices.push_back(p);
      } else {
        ++mesh_.corners_welded;
      }
      remap[i] = it->second;
    }
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      const ovoid::Triangle t{remap[face.mIndices[0]], remap[face.mIndices[1]],
                              remap[face.mIndices[2]]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++mesh_.degenerate_dropped;
        continue;
      }
      mesh_.triangles.push_back(t);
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

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

[[noreturn]] void header_error(const std::string& path, int line, const std::string& field,
                               const std::string& what) {
  throw InputError(path + ":" + std::to_string(line) + ": field '" + field + "': " + what);
}

/// Non-empty lines of text from `pos` on (a line holding only white space does not count).
long long count_data_lines(const std::string& text, size_t pos) {
  long long lines = 0;
  bool content = false;
  for (size_t i = pos; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      lines += content;
      content = false;
    } else if (c != ' ' && c != '\t' && c != '\r') {
      content = true;
    }
  }
  return lines + content;
}

long long header_count(const std::string& path, int line, const std::string& field,
                       const std::string& token) {
  const bool digits =
      !token.empty() && token.size() <= 18 && std::all_of(token.begin(), token.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      });
  if (!digits) header_error(path, line, field, "expected a count >= 0 (got '" + token + "')");
  return std::stoll(token);
}

/// PLY: the element counts of the header against what follows it. assimp reserves and loops over
/// the declared counts (an ASCII header declaring 10^8 vertices over three lines runs for minutes).
void prevalidate_ply(const std::string& path, const std::string& text) {
  if (text.compare(0, 3, "ply") != 0 && text.compare(0, 3, "PLY") != 0) return;  // assimp says so
  std::istringstream in(text);
  std::string line, format;
  int number = 0;
  struct Element {
    std::string name;
    long long count;
    int line;
    long long min_bytes;  // per item, binary: the scalar properties and the list counts
  };
  std::vector<Element> elements;
  auto size_of = [&](const std::string& type) -> int {
    static const std::pair<const char*, int> kSizes[] = {
        {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
        {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
        {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
    for (const auto& [name, size] : kSizes)
      if (type == name) return size;
    header_error(path, number, "property", "unknown type '" + type + "'");
  };
  size_t data = std::string::npos;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> format;
    } else if (word == "element") {
      std::string name, count;
      words >> name >> count;
      elements.push_back({name, header_count(path, number, "element " + name, count), number, 0});
    } else if (word == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type;
        words >> count_type;
        elements.back().min_bytes += size_of(count_type);
      } else {
        elements.back().min_bytes += size_of(type);
      }
    } else if (word == "end_header") {
      data = static_cast<size_t>(in.tellg() < 0 ? text.size() : static_cast<size_t>(in.tellg()));
      break;
    }
  }
  if (data == std::string::npos) header_error(path, number, "end_header", "missing (truncated?)");
  if (format == "ascii") {
    const long long lines = count_data_lines(text, data);
    long long needed = 0;
    for (const Element& e : elements) {
      needed += e.count;
      if (needed > lines) {
        header_error(path, e.line, "element " + e.name,
                     "the header declares " + std::to_string(e.count) + " items but only " +
                         std::to_string(lines) + " data lines follow end_header (truncated?)");
      }
    }
  } else {
    const long long bytes = static_cast<long long>(text.size() - data);
    long long needed = 0;
    for (const Element& e : elements) {
      if (e.min_bytes > 0 && e.count > (bytes - needed) / e.min_bytes) {
        header_error(path, e.line, "element " + e.name,
                     "the header declares " + std::to_string(e.count) + " items of at least " +
                         std::to_string(e.min_bytes) + " bytes but only " + std::to_string(bytes) +
                         " bytes follow end_header (truncated?)");
      }
      needed += e.count * e.min_bytes;
    }
  }
}

/// OFF: "OFF" then "NV NF NE"; NV + NF lines must follow. assimp's reader asserts (aborts the
/// process) in its triangulation step when fewer faces than declared are present.
void prevalidate_off(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::vector<std::string> counts;
  bool keyword = false;
  while (counts.size() < 3 && std::getline(in, line)) {
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string word;
    while (counts.size() < 3 && words >> word) {
      if (!keyword) {
        keyword = true;
        if (word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0) continue;
      }
      counts.push_back(word);
    }
  }
  if (counts.size() < 2) header_error(path, number, "counts", "missing (expected NV NF NE)");
  const long long vertices = header_count(path, number, "vertex count", counts[0]);
  const long long faces = header_count(path, number, "face count", counts[1]);
  const std::streamoff at = in.tellg();
  const long long lines = count_data_lines(text, at < 0 ? text.size() : static_cast<size_t>(at));
  if (vertices + faces > lines) {
    header_error(path, number, "counts",
                 "the header declares " + std::to_string(vertices) + " vertices and " +
                     std::to_string(faces) + " faces but only " + std::to_string(lines) +
                     " lines follow (truncated?)");
  }
}

/// OBJ: vertex lines ("v x y z ...") hold three numbers, and face lines ("f a b c ...",
/// "a/t/n" corners) indices of vertices the file defines (negative: relative to the vertices so
/// far). assimp's reader reports neither with a line ("OBJ: vertex index out of range" for
/// "v a b c").
void prevalidate_obj(const std::string& path, const std::string& text) {
  // The line's keyword ("v", "f") and the rest, leading white space skipped.
  auto split = [](const std::string& line, std::string& rest) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || first + 1 >= line.size()) return '\0';
    const char key = line[first];
    if (line[first + 1] != ' ' && line[first + 1] != '\t') return '\0';
    rest = line.substr(first + 2);
    return key;
  };
  long long total = 0;
  std::string line, rest;
  {
    std::istringstream in(text);
    while (std::getline(in, line)) total += split(line, rest) == 'v';
  }
  std::istringstream in(text);
  int number = 0;
  long long vertices = 0;
  while (std::getline(in, line)) {
    ++number;
    const char key = split(line, rest);
    if (key != 'v' && key != 'f') continue;
    std::istringstream words(rest);
    std::string word;
    if (key == 'v') {
      // Non-finite values ("nan", "inf", 1e999) are numbers here: the mesh builder reports them
      // with the vertex ("coordinate is not finite").
      for (const char* axis : {"x", "y", "z"}) {
        if (!(words >> word)) header_error(path, number, std::string("v.") + axis, "missing");
        char* end = nullptr;
        std::strtod(word.c_str(), &end);
        if (*end != '\0') {
          header_error(path, number, std::string("v.") + axis,
                       "not a number (got '" + word.substr(0, 40) + "')");
        }
      }
      ++vertices;
      continue;
    }
    int corner = 0;
    while (words >> word) {
      ++corner;
      char* end = nullptr;
      const long long index = std::strtoll(word.c_str(), &end, 10);
      const bool bad_syntax = end == word.c_str() || (*end != '\0' && *end != '/');
      const bool out_of_range =
          index == 0 || (index > 0 && index > total) || (index < 0 && index < -vertices);
      if (bad_syntax || out_of_range) {
        header_error(path, number, "f corner " + std::to_string(corner),
                     "not the index of a vertex (got '" + word.substr(0, 40) + "', the file has " +
                         std::to_string(total) + " vertices)");
      }
    }
  }
}

}  // namespace

void prevalidate_mesh_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".ply" && ext != ".off" && ext != ".obj") return;
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the reader reports it
  std::stringstream s;
  s << in.rdbuf();
  if (ext == ".ply") prevalidate_ply(path, s.str());
  if (ext == ".off") prevalidate_off(path, s.str());
  if (ext == ".obj") prevalidate_obj(path, s.str());
}

namespace {

// Reads the scene; the Importer owns it, so the caller keeps the Importer alive.
const aiScene& read_scene(Assimp::Importer& importer, const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": cannot open the file (no such file)");
  // assimp 5.2's format detection reads uninitialised memory on an empty file (valgrind).
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throw InputError(path + ": cannot read the mesh: the file is empty");
  prevalidate_mesh_file(path);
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

}  // namespace

ImportedMesh import_mesh(const std::string& path) {
  Assimp::Importer importer;
  const aiScene& scene = read_scene(importer, path);
  MeshBuilder builder(std::filesystem::path(path).filename().string());
  visit_nodes(*scene.mRootNode, Eigen::Matrix4d::Identity(),
              [&](const aiNode& node, const Eigen::Matrix4d& t) {
                for (unsigned k = 0; k < node.mNumMeshes; ++k)
                  builder.add(path, *scene.mMeshes[node.mMeshes[k]], t);
              });
  ImportedMesh mesh = builder.take();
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
                  triangles += part.triangles.size();
                  if (!part.triangles.empty()) parts.push_back(std::move(part));
                }
              });
  require_triangles(path, triangles);
  return parts;
}

}  // namespace ovoid::anim
