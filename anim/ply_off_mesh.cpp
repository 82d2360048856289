#include "anim/ply_off_mesh.h"

#include <cstdlib>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream words(line);
  return {std::istream_iterator<std::string>(words), {}};
}

/// The line without its comment ('#' to the end).
std::string uncommented(std::string line) {
  const size_t hash = line.find('#');
  if (hash != std::string::npos) line.resize(hash);
  return line;
}

double number(const std::string& token) {
  return std::strtod(token.c_str(), nullptr);
}

struct PlyProperty {
  std::string name;
  bool list = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

}  // namespace

ObjMesh read_off(const std::string& path) {
  std::istringstream in(read_whole_file(path));
  std::string line;
  std::vector<std::string> counts;
  bool keyword = false;
  while (counts.size() < 3 && std::getline(in, line)) {
    for (const std::string& word : words_of(uncommented(line))) {
      if (counts.size() == 3) break;
      if (!keyword) {
        keyword = true;
        if (word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0) continue;
      }
      counts.push_back(word);
    }
  }
  ObjMesh mesh;
  if (counts.size() < 2) return mesh;
  const long long vertices = parse_count(counts[0]).value_or(0);
  const long long faces = parse_count(counts[1]).value_or(0);
  for (long long item = 0; item < vertices + faces && std::getline(in, line);) {
    const std::vector<std::string> tokens = words_of(uncommented(line));
    if (tokens.empty()) continue;
    if (item++ < vertices) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (size_t k = 0; k < 3 && k < tokens.size(); ++k)
        p(static_cast<int>(k)) = number(tokens[k]);
      mesh.vertices.push_back(p);
      continue;
    }
    const long long n = parse_count(tokens[0]).value_or(0);
    std::vector<int> face;
    for (long long k = 1; k <= n && k < static_cast<long long>(tokens.size()); ++k)
      face.push_back(static_cast<int>(parse_count(tokens[static_cast<size_t>(k)]).value_or(0)));
    mesh.faces.push_back(std::move(face));
  }
  return mesh;
}

std::optional<ObjMesh> read_ascii_ply(const std::string& path) {
  std::istringstream in(read_whole_file(path));
  std::string line, format;
  std::vector<PlyElement> elements;
  int line_number = 0, vertex_line = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> w = words_of(line);
    if (w.empty()) continue;
    if (w[0] == "element" && w.size() > 1 && w[1] == "vertex") vertex_line = line_number;
    if (w[0] == "format") {
      // One format line, one of the three PLY formats: assimp 5.2 leaked its scene on a header
      // with two (fuzz_mesh).
      const std::string given = w.size() > 1 ? w[1] : "";
      if (!format.empty() ||
          (given != "ascii" && given != "binary_little_endian" && given != "binary_big_endian")) {
        throw InputError(path + ":" + std::to_string(line_number) + ": field 'format': " +
                         (format.empty() ? "expected ascii, binary_little_endian or "
                                           "binary_big_endian (got '" +
                                               shown(given) + "')"
                                         : std::string("given twice")));
      }
      format = given;
    }
    if (w[0] == "element" && w.size() > 2)
      elements.push_back({w[1], parse_count(w[2]).value_or(0), {}});
    if (w[0] == "property" && !elements.empty() && w.size() > 2) {
      const bool list = w[1] == "list";
      elements.back().properties.push_back({list && w.size() > 4 ? w[4] : w[2], list});
    }
    if (w[0] == "end_header") break;
  }
  if (format != "ascii") return std::nullopt;
  int axis_of[3] = {-1, -1, -1};
  for (const PlyElement& e : elements) {
    if (e.name != "vertex") continue;
    for (size_t k = 0; k < e.properties.size(); ++k) {
      for (int a = 0; a < 3; ++a)
        if (!e.properties[k].list && e.properties[k].name == std::string(1, "xyz"[a]))
          axis_of[a] = static_cast<int>(k);
    }
  }
  // assimp 5.2 leaks its scene on such a file (fuzz_mesh): ovoid answers it.
  if (axis_of[0] < 0 || axis_of[1] < 0 || axis_of[2] < 0) {
    throw InputError(path + ":" + std::to_string(vertex_line) +
                     ": field 'element vertex': the vertices need scalar properties x, y and z");
  }
  ObjMesh mesh;
  for (const PlyElement& e : elements) {
    for (long long item = 0; item < e.count && std::getline(in, line);) {
      const std::vector<std::string> tokens = words_of(line);
      if (tokens.empty()) continue;
      ++item;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      size_t next = 0;
      for (size_t k = 0; k < e.properties.size() && next < tokens.size(); ++k) {
        const PlyProperty& property = e.properties[k];
        if (!property.list) {
          for (int a = 0; a < 3; ++a)
            if (e.name == "vertex" && axis_of[a] == static_cast<int>(k))
              p(a) = number(tokens[next]);
          ++next;
          continue;
        }
        const long long n = parse_count(tokens[next]).value_or(0);
        const bool indices = e.name == "face" &&
                             (property.name == "vertex_indices" || property.name == "vertex_index");
        if (indices) {
          std::vector<int> face;
          for (long long j = 1; j <= n && next + static_cast<size_t>(j) < tokens.size(); ++j)
            face.push_back(
                static_cast<int>(parse_count(tokens[next + static_cast<size_t>(j)]).value_or(0)));
          mesh.faces.push_back(std::move(face));
        }
        next += 1 + static_cast<size_t>(n);
      }
      if (e.name == "vertex") mesh.vertices.push_back(p);
    }
  }
  return mesh;
}

}  // namespace ovoid::anim
