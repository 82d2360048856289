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
#include <optional>
#include <set>
#include <sstream>

#include "anim/bvh.h"
#include "anim/gltf_validate.h"
#include "anim/mesh_validate.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

bool is_synthetic_root(const std::string& name) {
  return name == "$dummy_root" || name == "<ASERoot>" || name == "RootNode" || name == "ROOT" ||
         name.find("$AssimpFbx$") != std::string::npos || name.empty();
}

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

Clip convert_animation(const aiAnimation& anim, const Skeleton& skeleton, const std::string& path) {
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
  clip.fps = implied_fps(clip);
  return clip;
}

/// glTF: the interpolation mode of every sampler, read from the file's JSON (assimp 5.2 drops
/// it). STEP tracks become Step; CUBICSPLINE tracks are reported.
void apply_gltf_interpolation(const std::string& path, const Skeleton& skeleton,
                              std::vector<Clip>& clips) {
  const std::string bytes = read_whole_file(path);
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

/// The names of the bones the file's skins use (none for BVH: its generated stick figure has no
/// skin that belongs to the character).
std::set<std::string> skin_bone_names(const aiScene& scene) {
  std::set<std::string> names;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    for (unsigned b = 0; b < scene.mMeshes[m]->mNumBones; ++b) {
      names.insert(scene.mMeshes[m]->mBones[b]->mName.C_Str());
    }
  }
  return names;
}

/// Skin vertices: each goes to the bone with its largest weight, in that bone's space (assimp's
/// offset matrix maps the mesh's bind-pose space to the bone's).
void add_skinned_vertices(const aiScene& scene, const Skeleton& skeleton,
                          std::vector<SkinVertex>& skin) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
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
      skin.push_back({joint_of[best[v].second], best[v].first, Eigen::Vector3d(p.x, p.y, p.z)});
    }
  }
}

/// Rigid meshes (no bones of their own) hang on their node and move with it: without a skin, the
/// node is the body part; with one, the vertices go to the nearest skin bone above the node
/// (robot_expressive hangs its head and hands this way).
void add_rigid_vertices(const aiScene& scene, const Skeleton& skeleton,
                        const std::set<std::string>& skin_bones, std::vector<SkinVertex>& skin) {
  std::vector<const aiNode*> nodes;
  std::vector<const aiNode*> stack = {scene.mRootNode};
  while (!stack.empty()) {  // the same pre-order as flatten()
    const aiNode* node = stack.back();
    stack.pop_back();
    nodes.push_back(node);
    for (unsigned i = node->mNumChildren; i-- > 0;) stack.push_back(node->mChildren[i]);
  }
  for (int j = 0; j < static_cast<int>(nodes.size()); ++j) {
    const std::string name = nodes[j]->mName.C_Str();
    if (nodes[j]->mNumMeshes == 0 || is_helper(name)) continue;
    RigidOwner owner{j};
    if (!skin_bones.empty()) {
      const std::optional<RigidOwner> above = rigid_mesh_owner(skeleton, skin_bones, j);
      if (!above) continue;  // a mesh outside the skeleton: not part of the body
      owner = *above;
    }
    for (unsigned k = 0; k < nodes[j]->mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[nodes[j]->mMeshes[k]];
      if (mesh.mNumBones > 0) continue;  // skinned: add_skinned_vertices
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        skin.push_back({owner.joint, 1.0, owner.to_owner * Eigen::Vector3d(p.x, p.y, p.z)});
      }
    }
  }
}

/// Which joints are bones and which are end sites (see import.h, "Bones").
void mark_bones(const aiScene& scene, const std::set<std::string>& skin_bones,
                Character& character) {
  const Skeleton& skeleton = character.skeleton;
  const int n = skeleton.size();
  character.is_bone.assign(n, 0);
  character.is_end_site.assign(n, 0);
  const std::vector<std::vector<int>> children = skeleton.children();
  std::set<std::string> animated;
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    for (unsigned c = 0; c < scene.mAnimations[a]->mNumChannels; ++c) {
      animated.insert(scene.mAnimations[a]->mChannels[c]->mNodeName.C_Str());
    }
  }
  std::vector<char> holds_vertices(n, 0);
  for (const SkinVertex& v : character.skin) holds_vertices[v.joint] = 1;
  for (int j = 0; j < n; ++j) {
    const std::string& name = skeleton.joints[j].name;
    const std::string lowered = lower(name);
    const bool leaf = children[j].empty();
    character.is_end_site[j] =
        leaf && lowered.size() >= 3 && lowered.compare(lowered.size() - 3, 3, "nub") == 0;
    if (!skin_bones.empty()) {
      character.is_bone[j] = skin_bones.count(name) > 0;
    } else {
      character.is_bone[j] = animated.count(name) > 0 && !character.is_end_site[j];
    }
    if (!character.skinned && !character.is_end_site[j] && holds_vertices[j])
      character.is_bone[j] = 1;
    if (is_helper(name) || (is_synthetic_root(name) && !character.is_bone[j]))
      character.is_bone[j] = 0;
  }
  if (std::none_of(character.is_bone.begin(), character.is_bone.end(), [](char b) { return b; })) {
    character.warnings.push_back(character.path + ": no bones found (no skin, no animated joints)");
  }
}

/// A BVH character from ovoid's own reader (anim/bvh.h), in double precision. It is what the
/// assimp route made of a BVH, key for key, less the rounding to single precision: the joints in
/// the file's order (End Sites named "EndSite_" + parent), each OFFSET as the rest translation;
/// one clip, "Motion", keyed at every frame k at k / fps seconds: the rotation the product of the
/// joint's rotation channels in the order its CHANNELS line lists them (degrees), the translation
/// its position channels where it has them (replacing the OFFSET's coordinate: assimp did so only
/// for joints with all six channels and ignored the positions of the others), else the OFFSET.
Character bvh_character(const std::string& path) {
  const BvhFile file = read_bvh(path);
  Character character;
  character.path = path;
  character.is_bvh = true;
  const int n = static_cast<int>(file.joints.size());
  character.is_bone.assign(n, 0);
  character.is_end_site.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    const BvhJoint& b = file.joints[j];
    Joint joint;
    joint.name = b.name;
    joint.parent = b.parent;
    joint.rest.translation = b.offset;
    character.skeleton.joints.push_back(joint);
    character.is_end_site[j] = b.end_site;
    character.is_bone[j] = !b.end_site && !is_helper(b.name);
  }
  Clip clip;
  clip.name = "Motion";
  clip.fps = file.count.fps;
  clip.tracks.resize(n);
  const int frames = file.frames();
  const auto key_times = [&](int count) {
    std::vector<double> times(count);
    for (int k = 0; k < count; ++k) times[k] = k / clip.fps;
    return times;
  };
  const std::vector<double> all_times = key_times(frames);
  constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
  for (int j = 0; j < n; ++j) {
    const BvhJoint& b = file.joints[j];
    if (b.end_site) continue;
    JointTrack& track = clip.tracks[j];
    track.scale.times = {0.0};
    track.scale.values = {Eigen::Vector3d::Ones()};
    const bool moves = std::any_of(b.channels.begin(), b.channels.end(),
                                   [](BvhChannel c) { return c <= BvhChannel::Zposition; });
    const bool turns = std::any_of(b.channels.begin(), b.channels.end(),
                                   [](BvhChannel c) { return c >= BvhChannel::Xrotation; });
    track.translation.times = moves ? all_times : std::vector<double>{0.0};
    track.rotation.times = turns ? all_times : std::vector<double>{0.0};
    track.translation.values.assign(track.translation.times.size(), b.offset);
    track.rotation.values.assign(track.rotation.times.size(), Eigen::Quaterniond::Identity());
    for (int k = 0; k < frames && (moves || turns); ++k) {
      const double* row = file.values.data() + static_cast<size_t>(k) * file.channels;
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      for (size_t c = 0; c < b.channels.size(); ++c) {
        const double v = row[b.first_value + c];
        const int axis = static_cast<int>(b.channels[c]) % 3;
        if (b.channels[c] <= BvhChannel::Zposition) {
          track.translation.values[k][axis] = v;
        } else {
          q = q * Eigen::Quaterniond(
                      Eigen::AngleAxisd(v * kRadiansPerDegree, Eigen::Vector3d::Unit(axis)));
        }
      }
      if (turns) track.rotation.values[k] = q.normalized();
    }
    detect_uniform_spacing(track.translation);
    detect_uniform_spacing(track.rotation);
    detect_uniform_spacing(track.scale);
  }
  clip.start = 0.0;
  clip.duration = frames > 1 ? all_times.back() : 0.0;
  if (file.count.declared != file.count.rows) {
    clip.warnings.push_back(
        path + ": header says Frames: " + std::to_string(file.count.declared) + " but " +
        std::to_string(file.count.rows) + " motion rows follow; the first " +
        std::to_string(std::min(file.count.declared, file.count.rows)) + " are used");
  }
  character.clips.push_back(std::move(clip));
  return character;
}

}  // namespace

Character import_character(const std::string& path) {
  if (path.find('\0') != std::string::npos)
    throw InputError(shown(path) + ": the path holds a NUL byte");
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": no such file");
  Character character;
  character.path = path;
  const std::string ext = lower_extension(path);
  // By content, as assimp detects it: a BVH under another name is read, validated and
  // interpreted as a BVH (issue 17).
  character.is_bvh = ext == ".bvh" || is_bvh_file(path);
  // BVH is read by ovoid itself, checked and in double (anim/bvh.h); assimp reads every other
  // format.
  if (character.is_bvh) return bvh_character(path);
  prevalidate_mesh_file(path);
  // glTF / GLB: chunk lengths, external URIs (inside the asset's folder), indices, key times and
  // the hierarchy's depth, before assimp reads (issue 17).
  prevalidate_gltf_file(path);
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
  const std::set<std::string> skin_bones = skin_bone_names(*scene);
  if (!skin_bones.empty()) add_skinned_vertices(*scene, character.skeleton, character.skin);
  add_rigid_vertices(*scene, character.skeleton, skin_bones, character.skin);
  character.skinned = !skin_bones.empty();
  mark_bones(*scene, skin_bones, character);

  for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
    character.clips.push_back(convert_animation(*scene->mAnimations[a], character.skeleton, path));
  }
  if (ext == ".gltf" || ext == ".glb") {
    // The file's own JSON is read leniently (assimp accepted the file): a key of an unexpected
    // type there is an error naming the file, not an internal error.
    try {
      apply_gltf_interpolation(path, character.skeleton, character.clips);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": animations: " + e.what());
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
