#include "anim/import.h"

#include <assimp/config.h>
#include <assimp/scene.h>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "anim/mesh_import.h"
#include "core/error.h"

namespace ovoid::anim {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extension(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool is_synthetic_root(const std::string& name) {
  return name == "$dummy_root" || name == "<ASERoot>" || name == "RootNode" || name == "ROOT" ||
         name.find("$AssimpFbx$") != std::string::npos || name.empty();
}

/// Footstep helpers of 3ds Max Biped ("Bip01 Footsteps", German "Bip01 Schritte"): not body parts.
/// 3ds Max Biped helpers: the footsteps ("Bip01 Footsteps", German "Bip01 Schritte") and the
/// root "Bip01" itself (the centre-of-mass marker; its mesh is not a body part).
bool is_helper(const std::string& name) {
  const std::string l = lower(name);
  const bool biped_root = l.size() == 5 && l.compare(0, 3, "bip") == 0 &&
                          std::isdigit(static_cast<unsigned char>(l[3])) &&
                          std::isdigit(static_cast<unsigned char>(l[4]));
  return biped_root || l.find("footsteps") != std::string::npos ||
         l.find("schritte") != std::string::npos;
}

LocalTransform decompose(const aiMatrix4x4& m) {
  aiVector3D scaling, position;
  aiQuaternion rotation;
  m.Decompose(scaling, rotation, position);
  LocalTransform t;
  t.translation = Eigen::Vector3d(position.x, position.y, position.z);
  t.rotation = Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z).normalized();
  t.scale = Eigen::Vector3d(scaling.x, scaling.y, scaling.z);
  return t;
}

void flatten(const std::string& path, const aiNode* node, int parent, Skeleton& skeleton) {
  const int index = skeleton.size();
  Joint joint;
  joint.name = node->mName.C_Str();
  joint.parent = parent;
  const aiMatrix4x4& m = node->mTransformation;
  for (const float v : {m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4,
                        m.d1, m.d2, m.d3, m.d4}) {
    if (!std::isfinite(v))
      throw InputError(path + ": node '" + joint.name + "': its transform is not finite");
  }
  joint.rest = decompose(m);
  skeleton.joints.push_back(joint);
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    flatten(path, node->mChildren[i], index, skeleton);
}

/// A channel's keys must be finite, and its rotation keys non-zero quaternions (a zero one has no
/// rotation; normalising it gives NaN poses).
void check_keys(const std::string& path, const aiAnimation& anim, const aiNodeAnim& ch) {
  const auto fail = [&](const char* what, unsigned k, const std::string& why) {
    throw InputError(path + ": animation '" + anim.mName.C_Str() + "': channel '" +
                     ch.mNodeName.C_Str() + "': " + what + " key " + std::to_string(k) + ": " +
                     why);
  };
  const auto finite3 = [](const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
  };
  for (unsigned k = 0; k < ch.mNumPositionKeys; ++k) {
    if (!std::isfinite(ch.mPositionKeys[k].mTime)) fail("translation", k, "time is not finite");
    if (!finite3(ch.mPositionKeys[k].mValue)) fail("translation", k, "value is not finite");
  }
  for (unsigned k = 0; k < ch.mNumScalingKeys; ++k) {
    if (!std::isfinite(ch.mScalingKeys[k].mTime)) fail("scale", k, "time is not finite");
    if (!finite3(ch.mScalingKeys[k].mValue)) fail("scale", k, "value is not finite");
  }
  for (unsigned k = 0; k < ch.mNumRotationKeys; ++k) {
    const aiQuaternion& q = ch.mRotationKeys[k].mValue;
    if (!std::isfinite(ch.mRotationKeys[k].mTime)) fail("rotation", k, "time is not finite");
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      fail("rotation", k, "quaternion is not finite");
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) fail("rotation", k, "quaternion is zero");
  }
}

template <class Key, class Value, class Convert>
KeyTrack<Value> convert_keys(const Key* keys, unsigned count, double ticks_per_second,
                             Convert convert) {
  KeyTrack<Value> track;
  for (unsigned k = 0; k < count; ++k) {
    const double t = keys[k].mTime / ticks_per_second;
    if (!track.times.empty() && !(t > track.times.back())) continue;  // duplicate key time
    track.times.push_back(t);
    track.values.push_back(convert(keys[k].mValue));
  }
  detect_uniform_spacing(track);
  return track;
}

/// The frame rate a key-based clip implies: 1 / the smallest key interval when that is a
/// plausible frame rate (20–240 fps), else 30.
double implied_fps(const Clip& clip) {
  double step = 0.0;
  auto visit = [&](const std::vector<double>& times) {
    for (size_t k = 1; k < times.size(); ++k) {
      const double d = times[k] - times[k - 1];
      if (d > 0 && (step == 0.0 || d < step)) step = d;
    }
  };
  for (const JointTrack& t : clip.tracks) {
    visit(t.translation.times);
    visit(t.rotation.times);
    visit(t.scale.times);
  }
  if (step > 0.0) {
    const double rate = 1.0 / step;
    if (rate >= 20.0 && rate <= 240.0) return std::round(rate * 1000.0) / 1000.0;
  }
  return 30.0;
}

Clip convert_animation(const aiAnimation& anim, const Skeleton& skeleton, bool is_bvh,
                       const std::string& path) {
  Clip clip;
  clip.name = anim.mName.C_Str();
  clip.tracks.resize(skeleton.joints.size());
  const double tps = anim.mTicksPerSecond > 0 ? anim.mTicksPerSecond : 25.0;
  double first = INFINITY, last = -INFINITY;
  for (unsigned c = 0; c < anim.mNumChannels; ++c) {
    const aiNodeAnim& ch = *anim.mChannels[c];
    const std::optional<int> joint = skeleton.find_joint(ch.mNodeName.C_Str());
    if (!joint) {
      clip.warnings.push_back(path + ": animation channel for unknown node '" +
                              std::string(ch.mNodeName.C_Str()) + "' ignored");
      continue;
    }
    check_keys(path, anim, ch);
    JointTrack& track = clip.tracks[*joint];
    auto vec = [](const aiVector3D& v) { return Eigen::Vector3d(v.x, v.y, v.z); };
    auto quat = [](const aiQuaternion& q) {
      return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
    };
    track.translation =
        convert_keys<aiVectorKey, Eigen::Vector3d>(ch.mPositionKeys, ch.mNumPositionKeys, tps, vec);
    track.rotation = convert_keys<aiQuatKey, Eigen::Quaterniond>(ch.mRotationKeys,
                                                                 ch.mNumRotationKeys, tps, quat);
    track.scale =
        convert_keys<aiVectorKey, Eigen::Vector3d>(ch.mScalingKeys, ch.mNumScalingKeys, tps, vec);
    for (const auto* times :
         {&track.translation.times, &track.rotation.times, &track.scale.times}) {
      if (times->size() > 1) {
        first = std::min(first, times->front());
        last = std::max(last, times->back());
      }
    }
  }
  if (!(first <= last)) first = last = 0.0;
  clip.start = first;
  clip.duration = last - first;
  clip.fps = is_bvh ? tps : implied_fps(clip);
  return clip;
}

/// glTF: the interpolation mode of every sampler, read from the file's JSON (assimp 5.2 drops
/// it). STEP tracks become Step; CUBICSPLINE tracks are reported.
void apply_gltf_interpolation(const std::string& path, const Skeleton& skeleton,
                              std::vector<Clip>& clips) {
  const std::string bytes = slurp(path);
  std::string text;
  if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (20 + static_cast<size_t>(length) > bytes.size()) return;
    text = bytes.substr(20, length);
  } else {
    text = bytes;
  }
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.contains("animations")) return;
  const nlohmann::json& nodes = doc.value("nodes", nlohmann::json::array());
  const nlohmann::json& animations = doc["animations"];
  for (size_t a = 0; a < animations.size() && a < clips.size(); ++a) {
    const nlohmann::json& anim = animations[a];
    const nlohmann::json samplers = anim.value("samplers", nlohmann::json::array());
    int cubic = 0;
    for (const nlohmann::json& channel : anim.value("channels", nlohmann::json::array())) {
      const size_t s = channel.value("sampler", size_t{0});
      if (s >= samplers.size()) continue;
      const std::string mode = samplers[s].value("interpolation", std::string("LINEAR"));
      if (mode == "LINEAR") continue;
      if (mode == "CUBICSPLINE") {
        ++cubic;
        continue;
      }
      if (mode != "STEP") continue;
      const nlohmann::json& target = channel.value("target", nlohmann::json::object());
      const size_t node = target.value("node", nodes.size());
      if (node >= nodes.size()) continue;
      const std::optional<int> joint =
          skeleton.find_joint(nodes[node].value("name", std::string()));
      if (!joint) continue;
      const std::string what = target.value("path", std::string());
      JointTrack& track = clips[a].tracks[*joint];
      if (what == "translation") track.translation.interpolation = Interpolation::Step;
      if (what == "rotation") track.rotation.interpolation = Interpolation::Step;
      if (what == "scale") track.scale.interpolation = Interpolation::Step;
    }
    if (cubic > 0) {
      clips[a].warnings.push_back(path + ": animation '" + clips[a].name +
                                  "': " + std::to_string(cubic) +
                                  " CUBICSPLINE channels sampled linearly (assimp 5.2 drops the "
                                  "tangents)");
    }
  }
}

}  // namespace

namespace {

/// The BVH pre-validator: a tokenizer over the whole text with line numbers, and the grammar
/// assimp's BVH importer reads (one ROOT, nested JOINTs and End Sites, OFFSET and CHANNELS, then
/// MOTION, Frames, Frame Time and the rows). Everything assimp would allocate from is checked
/// against what the file holds before assimp sees it.
class BvhValidator {
 public:
  BvhValidator(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  BvhFrameCount run() {
    expect("HIERARCHY", "HIERARCHY");
    expect("ROOT", "ROOT");
    node(1);
    expect("MOTION", "MOTION");
    if (channels_ == 0) fail(line_, "CHANNELS", "the hierarchy has no channels");
    expect("Frames:", "Frames");
    const int frames_line = line_;
    BvhFrameCount count;
    const long long declared = frame_count(take("Frames"));
    expect("Frame", "Frame Time");
    expect("Time:", "Frame Time");
    const std::string time = take("Frame Time");
    const double seconds = number(time, "Frame Time");
    if (!(seconds > 0)) fail(line_, "Frame Time", "must be > 0 (got " + time + ")");
    // The rows: every non-empty line after Frame Time holds exactly one value per channel.
    skip_to_line_end();
    while (pos_ < text_.size()) {
      const size_t end = std::min(text_.find('\n', pos_), text_.size());
      int values = 0;
      size_t k = pos_;
      while (k < end) {
        while (k < end && is_space(text_[k])) ++k;
        if (k == end) break;
        const size_t begin = k;
        while (k < end && !is_space(text_[k])) ++k;
        ++values;
        if (values <= channels_) {
          number(text_.substr(begin, k - begin), channel_name(values - 1));
        }
      }
      if (values > 0) {
        ++count.rows;
        if (values != channels_) {
          fail(line_, "frame " + std::to_string(count.rows - 1),
               std::to_string(values) + " values, but the hierarchy has " +
                   std::to_string(channels_) + " channels");
        }
      }
      pos_ = end + 1;
      ++line_;
    }
    if (declared == 0) fail(frames_line, "Frames", "the clip has no frames (got 0)");
    if (count.rows < declared) {
      fail(frames_line, "Frames",
           "the header says " + std::to_string(declared) + " frames but only " +
               std::to_string(count.rows) + " motion rows follow");
    }
    count.declared = static_cast<int>(declared);
    return count;
  }

 private:
  static constexpr int kMaxDepth = 1000;
  static constexpr int kMaxChannelsPerJoint = 6;

  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": field '" + field + "': " + what);
  }

  /// The next whitespace-separated token; "" at the end of the text.
  /// As assimp's tokenizer: a token that begins with a brace is that brace alone ("}}Spine" is
  /// "}", "}", "Spine"); otherwise it runs to the next white space. (fuzz_bvh found that a
  /// mismatch here lets a file through that assimp fails on, leaking its nodes.)
  std::string next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t begin = pos_;
    if (pos_ < text_.size() && (text_[pos_] == '{' || text_[pos_] == '}'))
      return text_.substr(pos_++, 1);
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(begin, pos_ - begin);
  }

  std::string take(const std::string& field) {
    std::string token = next();
    if (token.empty()) fail(line_, field, "the file ends here (truncated?)");
    return token;
  }

  void expect(const char* word, const std::string& field) {
    const std::string token = take(field);
    if (token != word)
      fail(line_, field, std::string("expected '") + word + "' (got '" + shown(token) + "')");
  }

  static std::string shown(const std::string& token) {
    std::string s;
    for (char c : token.substr(0, 40)) {
      s +=
          (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
    }
    return token.size() > 40 ? s + "..." : s;
  }

  /// A finite decimal number (what assimp's reader parses: no hexadecimal, inf or nan), with at
  /// most 18 significant digits before the point and 4 in the exponent: assimp's integer parser
  /// throws on 64-bit overflow, and its BVH reader then leaks the nodes it has built (found by
  /// fuzz_bvh, docs/reliability.md).
  double number(const std::string& token, const std::string& field) const {
    size_t i = token[0] == '-' || token[0] == '+' ? 1 : 0;
    bool digits = false;
    while (i < token.size() && token[i] == '0') ++i, digits = true;
    const size_t significant = i;
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])))
      ++i, digits = true;
    if (i - significant > 18)
      fail(line_, field, "more than 18 digits before the point (got '" + shown(token) + "')");
    if (i < token.size() && token[i] == '.') {
      ++i;
      while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i])))
        ++i, digits = true;
    }
    if (digits && i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
      size_t j = i + 1;
      if (j < token.size() && (token[j] == '-' || token[j] == '+')) ++j;
      while (j < token.size() && token[j] == '0') ++j;
      const size_t exponent = j;
      while (j < token.size() && std::isdigit(static_cast<unsigned char>(token[j]))) ++j;
      if (j - exponent > 4)
        fail(line_, field, "an exponent of more than 4 digits (got '" + shown(token) + "')");
      if (j > i + 1 && std::isdigit(static_cast<unsigned char>(token[j - 1]))) i = j;
    }
    if (!digits || i != token.size())
      fail(line_, field, "not a number (got '" + shown(token) + "')");
    const double x = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(x)) fail(line_, field, "not finite (got '" + shown(token) + "')");
    return x;
  }

  /// A whole number >= 0 (up to 18 digits; compared with the rows present afterwards).
  long long frame_count(const std::string& token) const {
    const bool all_digits = std::all_of(token.begin(), token.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c));
    });
    if (!all_digits || token.size() > 18) {
      fail(line_, "Frames", "expected a whole number of frames (got '" + shown(token) + "')");
    }
    return std::stoll(token);
  }

  /// Past the end of the Frame Time line, which must hold nothing more (assimp would read what
  /// follows as the first row, and the rows would be counted one short).
  void skip_to_line_end() {
    const size_t end = std::min(text_.find('\n', pos_), text_.size());
    for (size_t k = pos_; k < end; ++k) {
      if (!is_space(text_[k])) fail(line_, "Frame Time", "more after the frame time on its line");
    }
    pos_ = end == text_.size() ? end : end + 1;
    ++line_;
  }

  std::string channel_name(int k) const { return channel_names_[k]; }

  void offset(const std::string& joint) {
    for (const char* axis : {"x", "y", "z"}) {
      number(take(joint + ".OFFSET"), joint + ".OFFSET." + axis);
    }
  }

  void node(int depth) {
    if (depth > kMaxDepth) fail(line_, "JOINT", "nested deeper than " + std::to_string(kMaxDepth));
    const std::string name = take("JOINT");
    if (name == "{" || name == "}") fail(line_, "JOINT", "a joint needs a name");
    expect("{", name);
    while (true) {
      const std::string token = take(name);
      if (token == "}") return;
      if (token == "OFFSET") {
        offset(name);
      } else if (token == "CHANNELS") {
        const std::string count = take(name + ".CHANNELS");
        if (count.size() != 1 || count[0] < '0' || count[0] > '0' + kMaxChannelsPerJoint) {
          fail(line_, name + ".CHANNELS",
               "expected a channel count from 0 to 6 (got '" + shown(count) + "')");
        }
        for (int c = 0; c < count[0] - '0'; ++c) {
          const std::string channel = take(name + ".CHANNELS");
          static const char* const kChannels[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
          if (std::none_of(std::begin(kChannels), std::end(kChannels),
                           [&](const char* k) { return channel == k; })) {
            fail(line_, name + ".CHANNELS",
                 "unknown channel '" + shown(channel) + "' (expected X/Y/Z position/rotation)");
          }
          channel_names_.push_back(name + "." + channel);
          ++channels_;
        }
      } else if (token == "JOINT") {
        node(depth + 1);
      } else if (token == "End") {
        expect("Site", name + ".End Site");
        expect("{", name + ".End Site");
        std::string t;
        while ((t = take(name + ".End Site")) != "}") {
          if (t != "OFFSET") fail(line_, name + ".End Site", "unexpected '" + shown(t) + "'");
          offset(name + ".End Site");
        }
      } else {
        fail(line_, name,
             "unexpected '" + shown(token) + "' (expected OFFSET, CHANNELS, JOINT, End Site or })");
      }
    }
  }

  const std::string& path_;
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
  int channels_ = 0;
  std::vector<std::string> channel_names_;
};

}  // namespace

BvhFrameCount validate_bvh(const std::string& path) {
  const std::string text = slurp(path);
  return BvhValidator(path, text).run();
}

Character import_character(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  Character character;
  character.path = path;
  const std::string ext = extension(path);
  character.is_bvh = ext == ".bvh";
  // BVH is checked before assimp reads it: assimp allocates what the header declares (Frames:
  // 10^9 with three rows is a bad_alloc or the whole memory) and reads values across row ends.
  BvhFrameCount bvh_count;
  if (character.is_bvh) bvh_count = validate_bvh(path);
  prevalidate_mesh_file(path);
  // assimp 5.2's format detection reads uninitialised memory on an empty file (valgrind).
  std::error_code size_error;
  if (std::filesystem::file_size(path, size_error) == 0 && !size_error)
    throw InputError(path + ": cannot read (the file is empty)");

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path + ": cannot read (" + importer.GetErrorString() + ")");
  }
  flatten(path, scene->mRootNode, -1, character.skeleton);
  Skeleton& skeleton = character.skeleton;
  const int n = skeleton.size();
  character.is_bone.assign(n, 0);
  character.is_end_site.assign(n, 0);
  const std::vector<std::vector<int>> children = skeleton.children();

  std::set<std::string> skin_bones;
  if (!character.is_bvh) {
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b) {
        skin_bones.insert(scene->mMeshes[m]->mBones[b]->mName.C_Str());
      }
    }
  }
  // Skin vertices: each goes to the bone with its largest weight, in that bone's space (assimp's
  // offset matrix maps the mesh's bind-pose space to the bone's).
  if (!skin_bones.empty()) {
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      const aiMesh& mesh = *scene->mMeshes[m];
      std::vector<std::pair<double, int>> best(mesh.mNumVertices, {0.0, -1});
      for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const aiBone& bone = *mesh.mBones[b];
        for (unsigned w = 0; w < bone.mNumWeights; ++w) {
          const aiVertexWeight& vw = bone.mWeights[w];
          if (vw.mVertexId < mesh.mNumVertices && vw.mWeight > best[vw.mVertexId].first) {
            best[vw.mVertexId] = {vw.mWeight, static_cast<int>(b)};
          }
        }
      }
      std::vector<int> joint_of(mesh.mNumBones, -1);
      for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        joint_of[b] = skeleton.find_joint(mesh.mBones[b]->mName.C_Str()).value_or(-1);
      }
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        if (best[v].second < 0 || joint_of[best[v].second] < 0) continue;
        const aiBone& bone = *mesh.mBones[best[v].second];
        const aiVector3D p = bone.mOffsetMatrix * mesh.mVertices[v];
        character.skin.push_back(
            {joint_of[best[v].second], best[v].first, Eigen::Vector3d(p.x, p.y, p.z)});
      }
    }
  }
  // Rigid meshes (no bones of their own) hang on their node and move with it: without a skin,
  // the node is the body part; with one, the vertices go to the nearest skin bone above the node
  // (robot_expressive hangs its head and hands this way). BVH's generated stick figure is not the
  // character.
  if (!character.is_bvh) {
    std::vector<const aiNode*> nodes;
    std::vector<const aiNode*> stack = {scene->mRootNode};
    while (!stack.empty()) {  // the same pre-order as flatten()
      const aiNode* node = stack.back();
      stack.pop_back();
      nodes.push_back(node);
      for (unsigned i = node->mNumChildren; i-- > 0;) stack.push_back(node->mChildren[i]);
    }
    for (int j = 0; j < static_cast<int>(nodes.size()); ++j) {
      const std::string name = nodes[j]->mName.C_Str();
      if (nodes[j]->mNumMeshes == 0 || is_helper(name)) continue;
      int owner = j;
      Eigen::Affine3d to_owner = Eigen::Affine3d::Identity();
      if (!skin_bones.empty()) {
        owner = -1;
        for (int a = j; a >= 0; a = skeleton.joints[a].parent) {
          if (skin_bones.count(skeleton.joints[a].name)) {
            owner = a;
            break;
          }
          to_owner = to_affine(skeleton.joints[a].rest) * to_owner;
        }
        if (owner < 0) continue;  // a mesh outside the skeleton: not part of the body
      }
      for (unsigned k = 0; k < nodes[j]->mNumMeshes; ++k) {
        const aiMesh& mesh = *scene->mMeshes[nodes[j]->mMeshes[k]];
        if (mesh.mNumBones > 0) continue;  // skinned: handled above
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
          const aiVector3D& p = mesh.mVertices[v];
          character.skin.push_back({owner, 1.0, to_owner * Eigen::Vector3d(p.x, p.y, p.z)});
        }
      }
    }
  }
  character.skinned = !skin_bones.empty();
  std::set<std::string> animated;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    for (unsigned c = 0; c < scene->mAnimations[a]->mNumChannels; ++c) {
      animated.insert(scene->mAnimations[a]->mChannels[c]->mNodeName.C_Str());
    }
  }
  for (int j = 0; j < n; ++j) {
    const std::string& name = skeleton.joints[j].name;
    const bool leaf = children[j].empty();
    if (character.is_bvh) {
      character.is_end_site[j] = leaf && name.rfind("EndSite_", 0) == 0;
      character.is_bone[j] = !character.is_end_site[j];
    } else {
      character.is_end_site[j] = leaf && lower(name).size() >= 3 &&
                                 lower(name).compare(lower(name).size() - 3, 3, "nub") == 0;
      if (!skin_bones.empty()) {
        character.is_bone[j] = skin_bones.count(name) > 0;
      } else {
        character.is_bone[j] = animated.count(name) > 0 && !character.is_end_site[j];
      }
    }
    if (!character.skinned && !character.is_bvh && !character.is_end_site[j]) {
      for (const SkinVertex& v : character.skin) {
        if (v.joint == j) {
          character.is_bone[j] = 1;
          break;
        }
      }
    }
    if (is_helper(name) || (is_synthetic_root(name) && !character.is_bone[j]))
      character.is_bone[j] = 0;
  }
  if (std::none_of(character.is_bone.begin(), character.is_bone.end(), [](char b) { return b; })) {
    character.warnings.push_back(path + ": no bones found (no skin, no animated joints)");
  }

  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    character.clips.push_back(
        convert_animation(*scene->mAnimations[a], skeleton, character.is_bvh, path));
  }
  if (ext == ".gltf" || ext == ".glb") {
    // The file's own JSON is read leniently (assimp accepted the file): a key of an unexpected
    // type there is an error naming the file, not an internal error.
    try {
      apply_gltf_interpolation(path, skeleton, character.clips);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": animations: " + e.what());
    }
  }
  if (character.is_bvh && !character.clips.empty()) {
    const BvhFrameCount& count = bvh_count;
    if (count.declared != count.rows) {
      character.clips.front().warnings.push_back(
          path + ": header says Frames: " + std::to_string(count.declared) + " but " +
          std::to_string(count.rows) + " motion rows follow; the first " +
          std::to_string(std::min(count.declared, count.rows)) + " are used");
    }
  }
  return character;
}

Clip select_clip(const Character& character, const std::string& name) {
  if (name.empty()) {
    if (!character.clips.empty()) return character.clips.front();
    Clip rest;
    rest.name = "rest";
    rest.tracks.resize(character.skeleton.joints.size());
    return rest;
  }
  for (const Clip& clip : character.clips) {
    if (clip.name == name) return clip;
  }
  std::string known;
  for (const Clip& clip : character.clips) known += (known.empty() ? "" : ", ") + clip.name;
  throw InputError(character.path + ": no animation named '" + name +
                   "' (the file has: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace ovoid::anim
