#include "anim/gltf_validate.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "anim/limits.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr unsigned kFloat = 5126;            // accessor componentType FLOAT

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& what) {
  throw InputError(path + ": " + (where.empty() ? "" : where + ": ") + what);
}

uint32_t read_u32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;  // little-endian hosts only (as assimp)
}

/// The JSON chunk and the BIN chunk (if any) of a GLB, the header and chunks checked against the
/// file (glTF 2.0 §4.4).
void split_glb(const std::string& path, const std::string& bytes, std::string& json_text,
               std::optional<std::string>& bin) {
  const auto size = std::to_string(bytes.size());
  if (bytes.size() < 12) fail(path, "GLB header", "the file has " + size + " bytes, less than 12");
  if (read_u32(bytes, 0) != kGlbMagic) fail(path, "GLB header", "the magic is not 'glTF'");
  const uint32_t version = read_u32(bytes, 4);
  if (version != 2)
    fail(path, "GLB header", "version " + std::to_string(version) + " (only 2 is read)");
  const uint32_t length = read_u32(bytes, 8);
  if (length != bytes.size()) {
    fail(path, "GLB header",
         "length " + std::to_string(length) + " is not the file size (" + size + " bytes)");
  }
  size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    const std::string where = "GLB chunk " + std::to_string(chunk);
    if (bytes.size() - at < 8)
      fail(path, where, "its 8-byte header is cut at byte " + std::to_string(at));
    const uint32_t chunk_length = read_u32(bytes, at);
    const uint32_t type = read_u32(bytes, at + 4);
    if (chunk_length % 4 != 0)
      fail(path, where, "length " + std::to_string(chunk_length) + " is not a multiple of 4");
    if (chunk_length > bytes.size() - at - 8) {
      fail(path, where,
           "length " + std::to_string(chunk_length) + " runs past the end of the file (" +
               std::to_string(bytes.size() - at - 8) + " bytes left)");
    }
    if (chunk == 0 && type != kChunkJson) fail(path, where, "the first chunk is not JSON");
    if (chunk == 0) json_text = bytes.substr(at + 8, chunk_length);
    if (chunk == 1 && type == kChunkBin) bin = bytes.substr(at + 8, chunk_length);
    at += 8 + size_t{chunk_length};
  }
  if (at == 12) fail(path, "GLB", "no JSON chunk");
}

/// A glTF index: an integer >= 0 less than count.
size_t index_in(const std::string& path, const std::string& where, const json& value, size_t count,
                const std::string& of) {
  if (!value.is_number_unsigned() || value.get<unsigned long long>() >= count) {
    fail(path, where,
         value.dump() + " is not an index of " + of + " (" + std::to_string(count) + " entries)");
  }
  return value.get<size_t>();
}

size_t count_of(const std::string& path, const json& doc, const char* key) {
  const auto it = doc.find(key);
  if (it == doc.end()) return 0;
  if (!it->is_array()) fail(path, key, "expected an array");
  return it->size();
}

std::optional<std::vector<uint8_t>> decode_base64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  size_t end = text.size();
  while (end > 0 && text[end - 1] == '=' && text.size() - end < 2) --end;
  if (text.size() % 4 != 0 && end != text.size()) return std::nullopt;  // padded, badly
  if (end % 4 == 1) return std::nullopt;
  std::vector<uint8_t> out;
  out.reserve(end / 4 * 3 + 2);
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = 0; i < end; ++i) {
    const int v = value(text[i]);
    if (v < 0) return std::nullopt;
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>((acc >> bits) & 0xff));
    }
  }
  return out;
}

/// True when `inner` (canonical) is `folder` (canonical) or below it.
bool is_within(const fs::path& folder, const fs::path& inner) {
  auto f = folder.begin();
  auto i = inner.begin();
  for (; f != folder.end(); ++f, ++i) {
    if (i == inner.end() || *f != *i) return false;
  }
  return true;
}

/// The file an external URI names, once it is known to stay inside the asset's folder.
fs::path external_file(const std::string& path, const std::string& where, const std::string& uri) {
  const std::string policy =
      " (an external URI must be a relative path to a regular file inside the asset's folder; "
      "docs/reliability.md)";
  if (uri.empty()) fail(path, where, "the URI is empty");
  if (uri.find('\0') != std::string::npos) fail(path, where, "the URI holds a NUL byte");
  // A scheme (file:, http:, C:): only data: is read.
  const size_t colon = uri.find(':');
  const size_t slash = uri.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
    fail(path, where, in_quotes(uri) + " has a URI scheme; only data: URIs are read" + policy);
  if (uri.front() == '/' || uri.front() == '\\')
    fail(path, where, in_quotes(uri) + " is an absolute path" + policy);
  // Percent-decoded, as a URI reader would: the decoded path must satisfy the same rules.
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      decoded += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += uri[i];
    }
  }
  std::error_code ec;
  const fs::path folder = fs::canonical(fs::absolute(fs::path(path), ec).parent_path(), ec);
  if (ec) fail(path, where, "cannot resolve the asset's folder");
  for (const std::string& candidate : {uri, decoded}) {
    if (candidate.empty() || candidate.find('\0') != std::string::npos ||
        candidate.front() == '/' || candidate.front() == '\\') {
      fail(path, where, in_quotes(uri) + " decodes to an absolute or empty path" + policy);
    }
    const fs::path target = (folder / candidate).lexically_normal();
    if (!is_within(folder, target))
      fail(path, where, in_quotes(uri) + " points outside the asset's folder" + policy);
    std::error_code status_error;
    const fs::file_status status = fs::status(folder / candidate, status_error);
    if (!fs::exists(status)) {
      // assimp reports a missing file itself; only one that exists is resolved further.
      continue;
    }
    const fs::path real = fs::canonical(folder / candidate, status_error);
    if (status_error || !is_within(folder, real))
      fail(path, where, in_quotes(uri) + " resolves outside the asset's folder" + policy);
    if (!fs::is_regular_file(status))
      fail(path, where, in_quotes(uri) + " is not a regular file" + policy);
  }
  return folder / uri;
}

class Validator {
 public:
  Validator(std::string path, const json& doc, std::optional<std::string> bin)
      : path_(std::move(path)), doc_(doc), bin_(std::move(bin)) {}

  void run() {
    if (!doc_.is_object()) fail(path_, "", "the glTF JSON is not an object");
    check_uris("buffers", true);
    check_uris("images", false);
    check_nodes();
    check_animations();
  }

 private:
  void check_uris(const char* key, bool is_buffer) {
    const size_t n = count_of(path_, doc_, key);
    for (size_t i = 0; i < n; ++i) {
      const json& entry = doc_[key][i];
      const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
      if (!entry.is_object()) fail(path_, where, "expected an object");
      const auto uri_it = entry.find("uri");
      if (uri_it == entry.end()) continue;  // GLB's BIN chunk, or an image in a bufferView
      if (!uri_it->is_string()) fail(path_, where + ".uri", "expected a string");
      const std::string uri = uri_it->get<std::string>();
      if (uri.compare(0, 5, "data:") == 0) {
        const size_t comma = uri.find(',');
        const std::string header = uri.substr(0, comma);
        if (comma == std::string::npos || header.size() < 7 ||
            header.compare(header.size() - 7, 7, ";base64") != 0) {
          fail(path_, where + ".uri", "a data: URI must be base64 (data:...;base64,...)");
        }
        const std::optional<std::vector<uint8_t>> data = decode_base64(uri.substr(comma + 1));
        if (!data) fail(path_, where + ".uri", "the data: URI's payload is not valid base64");
        if (is_buffer) {
          const size_t length = byte_length(entry, where);
          if (data->size() < length || data->size() - length > 3) {
            fail(path_, where + ".uri",
                 "the data: URI holds " + std::to_string(data->size()) +
                     " bytes but byteLength is " + std::to_string(length));
          }
          buffers_[i] = std::string(data->begin(), data->end());
        }
      } else {
        const fs::path file = external_file(path_, where + ".uri", uri);
        if (is_buffer) external_[i] = file;
      }
    }
  }

  size_t byte_length(const json& entry, const std::string& where) {
    const auto it = entry.find("byteLength");
    if (it == entry.end() || !it->is_number_unsigned())
      fail(path_, where + ".byteLength", "expected a whole number >= 0");
    return it->get<size_t>();
  }

  void check_nodes() {
    const size_t n = count_of(path_, doc_, "nodes");
    std::vector<long long> parent(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const json& node = doc_["nodes"][i];
      const std::string where = "nodes[" + std::to_string(i) + "]";
      if (!node.is_object()) fail(path_, where, "expected an object");
      const auto it = node.find("children");
      if (it == node.end()) continue;
      if (!it->is_array()) fail(path_, where + ".children", "expected an array");
      for (size_t k = 0; k < it->size(); ++k) {
        const std::string at = where + ".children[" + std::to_string(k) + "]";
        const size_t c = index_in(path_, at, (*it)[k], n, "nodes");
        if (c == i) fail(path_, at, "a node cannot be its own child");
        if (parent[c] >= 0) {
          fail(path_, at,
               "node " + std::to_string(c) + " is already a child of node " +
                   std::to_string(parent[c]) + " (a node has at most one parent)");
        }
        parent[c] = static_cast<long long>(i);
      }
    }
    // Depth, walking up (no recursion): each node's depth once.
    std::vector<long long> depth(n, 0), walk(n, -1);
    std::vector<size_t> chain;
    for (size_t i = 0; i < n; ++i) {
      chain.clear();
      long long x = static_cast<long long>(i);
      while (x >= 0 && depth[x] == 0) {
        if (walk[x] == static_cast<long long>(i))
          fail(path_, "nodes[" + std::to_string(x) + "]", "the node is its own ancestor (a cycle)");
        walk[x] = static_cast<long long>(i);
        chain.push_back(static_cast<size_t>(x));
        x = parent[x];
      }
      long long d = x < 0 ? 0 : depth[x];
      for (size_t k = chain.size(); k-- > 0;) {
        depth[chain[k]] = ++d;
        if (d > kMaxGltfNodeDepth) {
          fail(path_, "nodes[" + std::to_string(chain[k]) + "]",
               "the node hierarchy is nested deeper than " + std::to_string(kMaxGltfNodeDepth) +
                   " levels");
        }
      }
    }
    const size_t scenes = count_of(path_, doc_, "scenes");
    for (size_t s = 0; s < scenes; ++s) {
      const json& roots = doc_["scenes"][s].is_object()
                              ? doc_["scenes"][s].value("nodes", json::array())
                              : json::array();
      if (!roots.is_array())
        fail(path_, "scenes[" + std::to_string(s) + "].nodes", "expected an array");
      for (size_t k = 0; k < roots.size(); ++k)
        index_in(path_, "scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) + "]",
                 roots[k], n, "nodes");
    }
  }

  void check_animations() {
    const size_t count = count_of(path_, doc_, "animations");
    const size_t nodes = count_of(path_, doc_, "nodes");
    for (size_t a = 0; a < count; ++a) {
      const json& anim = doc_["animations"][a];
      std::string where = "animations[" + std::to_string(a) + "]";
      if (!anim.is_object()) fail(path_, where, "expected an object");
      if (anim.contains("name") && anim["name"].is_string())
        where += " '" + shown(anim["name"].get<std::string>()) + "'";
      const size_t samplers = count_of(path_, anim, "samplers");
      for (size_t s = 0; s < samplers; ++s) {
        const json& sampler = anim["samplers"][s];
        const std::string at = where + ": samplers[" + std::to_string(s) + "]";
        if (!sampler.is_object()) fail(path_, at, "expected an object");
        const auto it = sampler.find("interpolation");
        if (it != sampler.end()) {
          const std::string mode = it->is_string() ? it->get<std::string>() : it->dump();
          if (!it->is_string() || (mode != "LINEAR" && mode != "STEP" && mode != "CUBICSPLINE")) {
            fail(path_, at + ".interpolation",
                 in_quotes(mode) + " is not LINEAR, STEP or CUBICSPLINE");
          }
        }
      }
      const size_t channels = count_of(path_, anim, "channels");
      std::set<size_t> checked;
      for (size_t c = 0; c < channels; ++c) {
        const json& channel = anim["channels"][c];
        const std::string at = where + ": channels[" + std::to_string(c) + "]";
        if (!channel.is_object()) fail(path_, at, "expected an object");
        if (!channel.contains("sampler")) fail(path_, at, "no sampler");
        const size_t s = index_in(path_, at + ".sampler", channel["sampler"], samplers,
                                  "animations[" + std::to_string(a) + "].samplers");
        const auto target = channel.find("target");
        if (target == channel.end() || !target->is_object())
          fail(path_, at + ".target", "expected an object");
        if (target->contains("node"))
          index_in(path_, at + ".target.node", (*target)["node"], nodes, "nodes");
        const std::string what = target->value("path", json()).is_string()
                                     ? (*target)["path"].get<std::string>()
                                     : std::string();
        if (what != "translation" && what != "rotation" && what != "scale" && what != "weights") {
          fail(path_, at + ".target.path",
               "expected translation, rotation, scale or weights (got " +
                   (target->contains("path") ? (*target)["path"].dump() : std::string("none")) +
                   ")");
        }
        if (checked.insert(s).second)
          check_times(anim["samplers"][s], at + " (samplers[" + std::to_string(s) + "])");
      }
    }
  }

  /// The key times of a sampler: its input accessor, FLOAT SCALAR, finite and strictly
  /// increasing.
  void check_times(const json& sampler, const std::string& where) {
    const size_t accessors = count_of(path_, doc_, "accessors");
    if (!sampler.contains("input")) fail(path_, where, "no input accessor");
    const size_t i = index_in(path_, where + ".input", sampler["input"], accessors, "accessors");
    const std::string at = where + ": input accessors[" + std::to_string(i) + "]";
    const json& acc = doc_["accessors"][i];
    if (!acc.is_object()) fail(path_, at, "expected an object");
    if (acc.value("componentType", json()) != json(kFloat) ||
        acc.value("type", json()) != json("SCALAR")) {
      fail(path_, at, "key times must be a FLOAT SCALAR accessor");
    }
    if (acc.contains("sparse")) return;  // assimp applies it; not read here
    const json count_json = acc.value("count", json());
    if (!count_json.is_number_unsigned() || count_json.get<unsigned long long>() == 0)
      fail(path_, at + ".count", "expected a whole number >= 1");
    const size_t count = count_json.get<size_t>();
    if (!acc.contains("bufferView")) {
      if (count > 1) fail(path_, at, "no bufferView: all key times 0, not increasing");
      return;
    }
    const size_t views = count_of(path_, doc_, "bufferViews");
    const size_t v = index_in(path_, at + ".bufferView", acc["bufferView"], views, "bufferViews");
    const json& view = doc_["bufferViews"][v];
    const std::string vat = "bufferViews[" + std::to_string(v) + "]";
    if (!view.is_object()) fail(path_, vat, "expected an object");
    const size_t b = index_in(path_, vat + ".buffer", view.value("buffer", json()),
                              count_of(path_, doc_, "buffers"), "buffers");
    const auto whole = [&](const json& j, const std::string& owner, const char* key,
                           size_t otherwise) -> size_t {
      if (!j.contains(key)) return otherwise;
      if (!j[key].is_number_unsigned())
        fail(path_, owner + "." + key, "expected a whole number >= 0");
      return j[key].get<size_t>();
    };
    const size_t view_offset = whole(view, vat, "byteOffset", 0);
    const size_t view_length = whole(view, vat, "byteLength", 0);
    const size_t stride = whole(view, vat, "byteStride", 4);
    const size_t offset = whole(acc, at, "byteOffset", 0);
    const std::string* data = buffer(b);
    if (data == nullptr) return;  // a missing external file: assimp reports it
    const auto past = [](size_t a, size_t b2, size_t limit) { return a > limit || b2 > limit - a; };
    if (stride < 4 || past(view_offset, view_length, data->size()) ||
        past(offset, 4, view_length) || (count - 1) > (view_length - offset - 4) / stride) {
      fail(path_, at,
           std::to_string(count) + " key times do not fit in " + vat + " (" +
               std::to_string(view_length) + " bytes at " + std::to_string(view_offset) + " of " +
               std::to_string(data->size()) + ")");
    }
    float previous = 0;
    for (size_t k = 0; k < count; ++k) {
      float t;
      std::memcpy(&t, data->data() + view_offset + offset + k * stride, 4);
      if (!std::isfinite(t)) fail(path_, at, "key time " + std::to_string(k) + " is not finite");
      if (k > 0 && !(t > previous)) {
        fail(path_, at,
             "key time " + std::to_string(k) + " (" + std::to_string(t) +
                 " s) is not after key time " + std::to_string(k - 1) + " (" +
                 std::to_string(previous) + " s); glTF requires strictly increasing times");
      }
      previous = t;
    }
  }

  /// The bytes of buffer b, or nullptr when they cannot be read here.
  const std::string* buffer(size_t b) {
    if (const auto it = buffers_.find(b); it != buffers_.end()) return &it->second;
    if (const auto it = external_.find(b); it != external_.end()) {
      std::error_code ec;
      if (!fs::is_regular_file(it->second, ec)) return nullptr;
      return &(buffers_[b] = read_whole_file(it->second.string()));
    }
    if (b == 0 && bin_) return &*bin_;
    if (!doc_["buffers"][b].contains("uri"))
      fail(path_, "buffers[" + std::to_string(b) + "]", "no uri and no GLB BIN chunk");
    return nullptr;
  }

  std::string path_;
  const json& doc_;
  std::optional<std::string> bin_;
  std::map<size_t, std::string> buffers_;
  std::map<size_t, fs::path> external_;
};

}  // namespace

bool is_gltf_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".gltf" || ext == ".glb") return true;
  std::ifstream in(path, std::ios::binary);
  char start[256] = {};
  in.read(start, sizeof start);
  const std::string_view head(start, static_cast<size_t>(in.gcount()));
  if (head.compare(0, 4, "glTF") == 0) return true;
  // A JSON text: assimp's glTF readers take one under any name (clip.txt).
  size_t i = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return i < head.size() && head[i] == '{';
}

void prevalidate_gltf_file(const std::string& path) {
  if (!is_gltf_file(path)) return;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return;  // the reader reports it
  const std::string bytes = read_whole_file(path);
  if (bytes.empty()) return;  // "the file is empty", by the reader
  std::string text;
  std::optional<std::string> bin;
  if (bytes.compare(0, 4, "glTF") == 0 || lower_extension(path) == ".glb") {
    split_glb(path, bytes, text, bin);
  } else {
    text = bytes;
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    fail(path, "", std::string("cannot read (not valid glTF JSON: ") + e.what() + ")");
  }
  try {
    Validator(path, doc, std::move(bin)).run();
  } catch (const json::exception& e) {
    fail(path, "", std::string("glTF JSON: ") + e.what());
  }
}

}  // namespace ovoid::anim
