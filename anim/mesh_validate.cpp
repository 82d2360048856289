#include "anim/mesh_validate.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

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
  const std::optional<long long> count = parse_count(token);
  if (!count) header_error(path, line, field, "expected a count >= 0 (got '" + token + "')");
  return *count;
}

struct PlyProperty {
  std::string name;
  bool list = false;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  int line = 0;
  long long min_bytes = 0;  // per item, binary: the scalar properties and the list counts
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  size_t data = std::string::npos;  // offset of the first byte after end_header
  int lines = 0;                    // lines of the header, end_header included
};

int ply_type_size(const std::string& path, int line, const std::string& type) {
  static const std::pair<const char*, int> kSizes[] = {
      {"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},  {"short", 2}, {"ushort", 2},
      {"int16", 2}, {"uint16", 2},  {"int", 4},    {"uint", 4},   {"int32", 4}, {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, size] : kSizes)
    if (type == name) return size;
  header_error(path, line, "property", "unknown type '" + shown(type) + "'");
}

PlyHeader read_ply_header(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  PlyHeader header;
  int& number = header.lines;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "format") {
      words >> header.format;
    } else if (word == "element") {
      std::string name, count;
      words >> name >> count;
      header.elements.push_back(
          {name, header_count(path, number, "element " + name, count), number, 0, {}});
    } else if (word == "property" && !header.elements.empty()) {
      std::string type, name;
      words >> type;
      PlyElement& e = header.elements.back();
      if (type == "list") {
        std::string count_type, value_type;
        words >> count_type >> value_type >> name;
        e.min_bytes += ply_type_size(path, number, count_type);
        ply_type_size(path, number, value_type);
        e.properties.push_back({name, true});
      } else {
        words >> name;
        e.min_bytes += ply_type_size(path, number, type);
        e.properties.push_back({name, false});
      }
    } else if (word == "end_header") {
      header.data = in.tellg() < 0 ? text.size() : static_cast<size_t>(in.tellg());
      return header;
    }
  }
  header_error(path, number, "end_header", "missing (truncated?)");
}

/// The element counts against what follows the header: data lines (ASCII) or bytes (binary).
void check_ply_counts(const std::string& path, const std::string& text, const PlyHeader& header) {
  if (header.format == "ascii") {
    const long long lines = count_data_lines(text, header.data);
    long long needed = 0;
    for (const PlyElement& e : header.elements) {
      needed += e.count;
      if (needed > lines) {
        header_error(path, e.line, "element " + e.name,
                     "the header declares " + std::to_string(e.count) + " items but only " +
                         std::to_string(lines) + " data lines follow end_header (truncated?)");
      }
    }
    return;
  }
  const long long bytes = static_cast<long long>(text.size() - header.data);
  long long needed = 0;
  for (const PlyElement& e : header.elements) {
    if (e.min_bytes > 0 && e.count > (bytes - needed) / e.min_bytes) {
      header_error(path, e.line, "element " + e.name,
                   "the header declares " + std::to_string(e.count) + " items of at least " +
                       std::to_string(e.min_bytes) + " bytes but only " + std::to_string(bytes) +
                       " bytes follow end_header (truncated?)");
    }
    needed += e.count * e.min_bytes;
  }
}

/// ASCII data, one item a line: every list count is a whole number no larger than the values its
/// line holds (assimp reserves what it says: 4e9 is a bad_alloc), and every face's vertex indices
/// name a vertex of the file (assimp passes them on unchecked: a segfault, or a read past the
/// array that answers).
void check_ply_ascii_data(const std::string& path, const std::string& text,
                          const PlyHeader& header) {
  long long vertices = 0;
  for (const PlyElement& e : header.elements)
    if (e.name == "vertex") vertices = e.count;
  std::istringstream in(text.substr(header.data));
  std::string line;
  int number = header.lines;
  for (const PlyElement& e : header.elements) {
    for (long long item = 0; item < e.count && std::getline(in, line);) {
      ++number;
      std::istringstream words(line);
      std::vector<std::string> tokens{std::istream_iterator<std::string>(words), {}};
      if (tokens.empty()) continue;
      size_t next = 0;
      for (const PlyProperty& p : e.properties) {
        if (next >= tokens.size()) break;  // too few values: assimp's own message
        if (!p.list) {
          ++next;
          continue;
        }
        const std::string field = e.name + " " + std::to_string(item) + "." + p.name;
        const std::optional<long long> n = parse_count(tokens[next]);
        if (!n || *n > static_cast<long long>(tokens.size() - next - 1)) {
          header_error(path, number, field,
                       "the list count " + in_quotes(tokens[next]) +
                           " is not the number of values " + "that follow it on the line (" +
                           std::to_string(tokens.size() - next - 1) + ")");
        }
        const bool indices =
            e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
        for (long long k = 1; indices && k <= *n; ++k) {
          const std::optional<long long> index = parse_count(tokens[next + k]);
          if (!index || *index >= vertices) {
            header_error(path, number, field,
                         "not the index of a vertex (got " + in_quotes(tokens[next + k]) +
                             ", the file has " + std::to_string(vertices) + " vertices)");
          }
        }
        next += 1 + static_cast<size_t>(*n);
      }
      ++item;
    }
  }
}

/// PLY: the element counts of the header against what follows it (assimp reserves and loops
/// over the declared counts: an ASCII header declaring 10^8 vertices over three lines runs for
/// minutes), and, for ASCII, the list counts and face indices of the data.
void prevalidate_ply(const std::string& path, const std::string& text) {
  if (text.compare(0, 3, "ply") != 0 && text.compare(0, 3, "PLY") != 0) return;  // assimp says so
  const PlyHeader header = read_ply_header(path, text);
  check_ply_counts(path, text, header);
  if (header.format == "ascii") check_ply_ascii_data(path, text, header);
}

/// OFF faces ("n i1 ... in", after the vertex lines): n a whole number no larger than the values
/// on its line, each index that of a vertex (assimp accepts 99 or 99999999 on four vertices).
/// `in` stands after the counts line, which is line `number`.
void check_off_faces(const std::string& path, std::istream& in, int number, long long vertices,
                     long long faces) {
  std::string line;
  for (long long item = 0; item < vertices + faces && std::getline(in, line);) {
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> tokens{std::istream_iterator<std::string>(words), {}};
    if (tokens.empty()) continue;
    if (item++ < vertices) continue;
    const std::string field = "face " + std::to_string(item - vertices - 1);
    const std::optional<long long> n = parse_count(tokens[0]);
    if (!n || *n > static_cast<long long>(tokens.size() - 1)) {
      header_error(path, number, field,
                   "the corner count " + in_quotes(tokens[0]) +
                       " is not the number of indices that follow it on the line (" +
                       std::to_string(tokens.size() - 1) + ")");
    }
    for (long long k = 1; k <= *n; ++k) {
      const std::optional<long long> index = parse_count(tokens[k]);
      if (!index || *index >= vertices) {
        header_error(path, number, field,
                     "not the index of a vertex (got " + in_quotes(tokens[k]) + ", the file has " +
                         std::to_string(vertices) + " vertices)");
      }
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
  check_off_faces(path, in, number, vertices, faces);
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
                       "not a number (got '" + shown(word) + "')");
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
                     "not the index of a vertex (got '" + shown(word) + "', the file has " +
                         std::to_string(total) + " vertices)");
      }
    }
  }
}

/// Whether assimp's OBJ detection could claim text under an unknown name: text in its first 200
/// bytes (no NUL: binary formats have their own importers) with a line that begins, after blanks,
/// with one of the keywords assimp's OBJ importer looks for.
bool looks_like_obj(const std::string& text) {
  const std::string head = text.substr(0, 200);
  if (head.find('\0') != std::string::npos) return false;
  std::istringstream lines(head);
  std::string line;
  while (std::getline(lines, line)) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    for (const char* key : {"mtllib", "usemtl", "v ", "vt ", "vn ", "o ", "g ", "s ", "f "}) {
      if (line.compare(first, std::strlen(key), key) == 0) return true;
    }
  }
  return false;
}

/// Whether assimp has an importer for extension `ext` (".glb", lower case): its extension list
/// ("*.3ds;*.obj;..."), read once — not an Importer (which registers every importer) per file.
bool assimp_knows(const std::string& ext) {
  static const std::string list = [] {
    aiString names;
    Assimp::Importer().GetExtensionList(names);
    std::string out = names.C_Str();
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ";" + out + ";";
  }();
  return list.find(";*" + ext + ";") != std::string::npos;
}

}  // namespace

void prevalidate_mesh_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  // assimp picks its importer by the extension when it knows it; under any other name (or none)
  // it asks each importer in turn whether the content is its format, so the checks go by content
  // there: PLY by its magic, OFF by "off" in its first three bytes (assimp's OFF test, any case),
  // OBJ by its keyword lines (prevalidate_obj looks at those only). A crash found by fuzzing
  // (fuzz_bvh_noext): an extensionless OFF file with a malformed face killed assimp's OFF reader.
  const bool ours = ext == ".ply" || ext == ".off" || ext == ".obj";
  const bool by_content = !ours && (ext.empty() || !assimp_knows(ext));
  if (!ours && !by_content) return;
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // the reader reports it
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  auto begins_with = [&](const char* magic) {  // case-insensitive, as assimp's header search
    for (size_t i = 0; magic[i]; ++i) {
      if (i >= text.size() || std::tolower(static_cast<unsigned char>(text[i])) != magic[i])
        return false;
    }
    return true;
  };
  if (ext == ".ply" || (by_content && begins_with("ply"))) prevalidate_ply(path, text);
  if (ext == ".off" || (by_content && begins_with("off"))) prevalidate_off(path, text);
  if (ext == ".obj" || (by_content && looks_like_obj(text))) prevalidate_obj(path, text);
}

}  // namespace ovoid::anim
