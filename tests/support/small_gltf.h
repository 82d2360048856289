// The small glTF files the tests write themselves: base64 for a buffer's data: URI, the buffer of
// a translation animation's keys, and a three-node chain animated by them.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ovoid::test {

/// `bytes` in base64 (RFC 4648, with '=' padding), as a data: URI holds them.
inline std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = static_cast<uint32_t>(static_cast<uint8_t>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<uint8_t>(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

/// The buffer of a translation animation: the key times (n floats), then one translation
/// (0, 1 + 0.1 k, 0) (3 floats) for each key k.
inline std::string key_bytes(const std::vector<float>& times) {
  std::string bytes(times.size() * 16, '\0');
  std::memcpy(bytes.data(), times.data(), times.size() * 4);
  for (size_t k = 0; k < times.size(); ++k) {
    const float t[3] = {0.0f, 1.0f + 0.1f * static_cast<float>(k), 0.0f};
    std::memcpy(bytes.data() + times.size() * 4 + k * 12, t, 12);
  }
  return bytes;
}

/// A three-node glTF (a chain "root", "arm", "hand"), its first `animated` nodes translated by the
/// animation "wave" at the key times given (key_bytes); the buffer a data: URI (GLB: no URI, the
/// BIN chunk).
inline nlohmann::json chain_gltf(const std::vector<float>& times, int animated, bool glb = false) {
  const std::string bytes = key_bytes(times);
  const size_t n = times.size();
  nlohmann::json buffer = {{"byteLength", bytes.size()}};
  if (!glb) buffer["uri"] = "data:application/octet-stream;base64," + base64(bytes);
  nlohmann::json channels = nlohmann::json::array();
  for (int node = 0; node < animated; ++node)
    channels.push_back({{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}});
  return {{"asset", {{"version", "2.0"}}},
          {"scene", 0},
          {"scenes", {{{"nodes", {0}}}}},
          {"nodes",
           {{{"name", "root"}, {"children", {1}}},
            {{"name", "arm"}, {"children", {2}}, {"translation", {0, 1, 0}}},
            {{"name", "hand"}, {"translation", {0, 1, 0}}}}},
          {"buffers", {buffer}},
          {"bufferViews",
           {{{"buffer", 0}, {"byteLength", 4 * n}},
            {{"buffer", 0}, {"byteOffset", 4 * n}, {"byteLength", 12 * n}}}},
          {"accessors",
           {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "SCALAR"}},
            {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}}}},
          {"animations",
           {{{"name", "wave"},
             {"channels", channels},
             {"samplers", {{{"input", 0}, {"output", 1}, {"interpolation", "LINEAR"}}}}}}}};
}

}  // namespace ovoid::test
