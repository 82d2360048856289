#include "anim/skin.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <unordered_map>

#include "core/error.h"

namespace ovoid::anim {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d a;
  a << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  Eigen::Affine3d t;
  t.matrix() = a;
  return t;
}

/// The bytes of the doubles, for exact-value keys.
void append_bits(std::string& key, const double* values, size_t count) {
  key.append(reinterpret_cast<const char*>(values), count * sizeof(double));
}

struct SlotTable {
  std::vector<BindSlot> slots;
  std::map<std::string, int> index;

  int add(int joint, const Eigen::Affine3d& inverse_bind) {
    std::string key;
    const double j = joint;
    append_bits(key, &j, 1);
    append_bits(key, inverse_bind.matrix().data(), 16);
    const auto [it, inserted] = index.emplace(key, static_cast<int>(slots.size()));
    if (inserted) slots.push_back({joint, inverse_bind});
    return it->second;
  }
};

using VertexWeights = std::vector<std::vector<std::pair<int, double>>>;

/// Welds one mesh's weighted vertices into the skin: a vertex joins an earlier one with the same
/// position and influence set. Returns the skin vertex of each mesh vertex (-1: no joint weight)
/// and warns, once per mesh, of weights that do not sum to one and of unweighted vertices.
std::vector<int> weld_vertices(Skin& skin, std::unordered_map<std::string, int>& welded,
                               const SkinMeshInput& mesh, const std::string& path) {
  const int n = static_cast<int>(mesh.positions.size());
  std::vector<int> index(n, -1);
  int off_sum = 0, unweighted = 0;
  double worst_sum = 1.0;
  for (int v = 0; v < n; ++v) {
    // Merge repeated slots, drop zero weights, sort by slot: the key of an influence set.
    std::map<int, double> merged;
    for (const auto& [slot, w] : mesh.weights[v]) {
      if (w > 0) merged[slot] += w;
    }
    double sum = 0;
    for (const auto& sw : merged) sum += sw.second;
    if (merged.empty() || !(sum > 0) || !std::isfinite(sum)) {
      ++unweighted;
      continue;
    }
    if (std::abs(sum - 1.0) > kWeightSumTolerance) {
      ++off_sum;
      if (std::abs(sum - 1.0) > std::abs(worst_sum - 1.0)) worst_sum = sum;
    }
    std::string key;
    append_bits(key, mesh.positions[v].data(), 3);
    std::vector<SkinInfluence> influences;
    for (const auto& [slot, w] : merged) {
      const double normalised = w / sum;
      influences.push_back({slot, normalised});
      const double s = slot;
      append_bits(key, &s, 1);
      append_bits(key, &normalised, 1);
    }
    const auto [it, inserted] = welded.emplace(key, skin.vertex_count());
    if (inserted) {
      skin.bind_positions.push_back(mesh.positions[v]);
      skin.influences.insert(skin.influences.end(), influences.begin(), influences.end());
      skin.influence_begin.push_back(static_cast<int>(skin.influences.size()));
    }
    index[v] = it->second;
  }
  if (off_sum > 0) {
    skin.warnings.push_back(path + ": mesh '" + mesh.name + "': " + std::to_string(off_sum) +
                            " vertices' weights do not sum to one (the worst sums to " +
                            std::to_string(worst_sum) + "); normalised");
  }
  if (unweighted > 0) {
    skin.warnings.push_back(path + ": mesh '" + mesh.name + "': " + std::to_string(unweighted) +
                            " vertices have no joint weight; they and their triangles are left "
                            "out");
  }
  return index;
}

/// Adds one mesh's triangles over its welded vertices `index`, dropping (and warning of) those
/// with a corner out of range, repeated or collinear corners; those on unweighted vertices are
/// dropped silently, as weld_vertices has already warned of them.
void add_triangles(Skin& skin, const SkinMeshInput& mesh, const std::vector<int>& index,
                   const std::string& path) {
  const int n = static_cast<int>(index.size());
  int degenerate = 0;
  for (const std::array<int, 3>& t : mesh.triangles) {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n) {
      ++degenerate;
      continue;
    }
    const std::array<int, 3> w{index[t[0]], index[t[1]], index[t[2]]};
    if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;  // counted as unweighted above
    const Eigen::Vector3d &p = skin.bind_positions[w[0]], &q = skin.bind_positions[w[1]],
                          &r = skin.bind_positions[w[2]];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2] ||
        CGAL::collinear(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Point_3(q.x(), q.y(), q.z()),
                        Kernel::Point_3(r.x(), r.y(), r.z()))) {
      ++degenerate;
      continue;
    }
    skin.triangles.push_back(w);
  }
  if (degenerate > 0) {
    skin.warnings.push_back(path + ": mesh '" + mesh.name + "': " + std::to_string(degenerate) +
                            " degenerate triangles (repeated or collinear corners) dropped");
  }
}

/// The triangles around each vertex, as offsets (vertex_triangle_begin) into vertex_triangles.
void index_vertex_triangles(Skin& skin) {
  const int nv = skin.vertex_count();
  skin.vertex_triangle_begin.assign(nv + 1, 0);
  for (const std::array<int, 3>& t : skin.triangles)
    for (int v : t) ++skin.vertex_triangle_begin[v + 1];
  for (int v = 0; v < nv; ++v) skin.vertex_triangle_begin[v + 1] += skin.vertex_triangle_begin[v];
  skin.vertex_triangles.resize(skin.vertex_triangle_begin[nv]);
  std::vector<int> fill(skin.vertex_triangle_begin.begin(), skin.vertex_triangle_begin.end() - 1);
  for (int f = 0; f < static_cast<int>(skin.triangles.size()); ++f)
    for (int v : skin.triangles[f]) skin.vertex_triangles[fill[v]++] = f;
}

/// Dominant joints: the largest total weight per joint (slots of one joint add up).
void assign_dominant_joints(Skin& skin) {
  const int nv = skin.vertex_count();
  skin.dominant_joint.assign(nv, -1);
  for (int v = 0; v < nv; ++v) {
    std::map<int, double> per_joint;
    for (int k = skin.influence_begin[v]; k < skin.influence_begin[v + 1]; ++k)
      per_joint[skin.bind_slots[skin.influences[k].slot].joint] += skin.influences[k].weight;
    double best = -1;
    for (const auto& [joint, w] : per_joint) {
      if (w > best) best = w, skin.dominant_joint[v] = joint;  // ascending joints: lower wins ties
    }
  }
}

/// Regions: a triangle belongs to each distinct dominant joint of its corners; two regions are
/// adjacent when they share a vertex.
void build_regions(Skin& skin, int joint_count) {
  skin.region_of_joint.assign(joint_count, -1);
  std::set<int> joints;
  for (const std::array<int, 3>& t : skin.triangles)
    for (int v : t) joints.insert(skin.dominant_joint[v]);
  for (int j : joints) {
    skin.region_of_joint[j] = static_cast<int>(skin.regions.size());
    skin.regions.push_back({j, {}, {}, {}});
  }
  std::vector<std::vector<int>> regions_of_vertex(skin.vertex_count());
  for (int f = 0; f < static_cast<int>(skin.triangles.size()); ++f) {
    const std::array<int, 3>& t = skin.triangles[f];
    std::array<int, 3> r{skin.region_of_joint[skin.dominant_joint[t[0]]],
                         skin.region_of_joint[skin.dominant_joint[t[1]]],
                         skin.region_of_joint[skin.dominant_joint[t[2]]]};
    std::sort(r.begin(), r.end());
    for (int k = 0; k < 3; ++k) {
      if (k > 0 && r[k] == r[k - 1]) continue;
      SkinRegion& region = skin.regions[r[k]];
      region.triangles.push_back(f);
      for (int v : t) region.vertices.push_back(v);
    }
  }
  for (int r = 0; r < static_cast<int>(skin.regions.size()); ++r) {
    std::vector<int>& vs = skin.regions[r].vertices;
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    for (int v : vs) regions_of_vertex[v].push_back(r);
  }
  std::vector<std::set<int>> adjacent(skin.regions.size());
  for (const std::vector<int>& rs : regions_of_vertex) {
    for (int a : rs)
      for (int b : rs)
        if (a != b) adjacent[a].insert(b);
  }
  for (size_t r = 0; r < skin.regions.size(); ++r)
    skin.regions[r].adjacent.assign(adjacent[r].begin(), adjacent[r].end());
}

/// The skin of a BVH, which has no mesh (assimp's generated stick figure is not one).
Skin empty_skin(const std::string& path, const Character& character) {
  Skin none;
  none.path = path;
  none.influence_begin = {0};
  none.vertex_triangle_begin = {0};
  none.region_of_joint.assign(character.skeleton.size(), -1);
  return none;
}

/// The nodes in the pre-order of import_character's flatten(): node k is joint k.
std::vector<const aiNode*> preorder_nodes(const aiScene& scene) {
  std::vector<const aiNode*> nodes;
  std::vector<const aiNode*> stack = {scene.mRootNode};
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    nodes.push_back(node);
    for (unsigned i = node->mNumChildren; i-- > 0;) stack.push_back(node->mChildren[i]);
  }
  return nodes;
}

/// The names of the nodes that some mesh's skin binds to.
std::set<std::string> skin_bone_names(const aiScene& scene) {
  std::set<std::string> skin_bones;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    for (unsigned b = 0; b < scene.mMeshes[m]->mNumBones; ++b)
      skin_bones.insert(scene.mMeshes[m]->mBones[b]->mName.C_Str());
  }
  return skin_bones;
}

/// What build_skin takes, gathered from the file's meshes: the bind slots and the meshes.
struct SkinInputs {
  SlotTable slots;
  std::vector<SkinMeshInput> meshes;
};

/// Adds one mesh, its triangles only (points and lines are not skin), with the given weights.
void add_mesh(SkinInputs& inputs, const aiMesh& mesh, VertexWeights weights) {
  SkinMeshInput input;
  input.name =
      mesh.mName.length > 0 ? mesh.mName.C_Str() : "#" + std::to_string(inputs.meshes.size());
  input.positions.resize(mesh.mNumVertices);
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    const aiVector3D& p = mesh.mVertices[v];
    input.positions[v] = Eigen::Vector3d(p.x, p.y, p.z);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines are not skin
    input.triangles.push_back({static_cast<int>(face.mIndices[0]),
                               static_cast<int>(face.mIndices[1]),
                               static_cast<int>(face.mIndices[2])});
  }
  input.weights = std::move(weights);
  inputs.meshes.push_back(std::move(input));
}

/// Skinned meshes, each once (a skinned mesh's vertices do not depend on the node that holds it).
void add_skinned_meshes(SkinInputs& inputs, const aiScene& scene, const Skeleton& skeleton,
                        const std::string& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    if (mesh.mNumBones == 0) continue;
    VertexWeights weights(mesh.mNumVertices);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const std::optional<int> joint = skeleton.find_joint(bone.mName.C_Str());
      if (!joint) {
        throw InputError(path + ": mesh '" + mesh.mName.C_Str() + "': its skin names the node '" +
                         bone.mName.C_Str() + "', which the file does not have");
      }
      const int slot = inputs.slots.add(*joint, to_eigen(bone.mOffsetMatrix));
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& vw = bone.mWeights[w];
        if (vw.mVertexId < mesh.mNumVertices) weights[vw.mVertexId].push_back({slot, vw.mWeight});
      }
    }
    add_mesh(inputs, mesh, std::move(weights));
  }
}

/// Rigid meshes hang on their node (the same owners as import_character gives their vertices).
void add_rigid_meshes(SkinInputs& inputs, const aiScene& scene, const Character& character,
                      const std::vector<const aiNode*>& nodes,
                      const std::set<std::string>& skin_bones) {
  const Skeleton& skeleton = character.skeleton;
  for (int j = 0; j < static_cast<int>(nodes.size()); ++j) {
    if (nodes[j]->mNumMeshes == 0) continue;
    RigidOwner owner{j};
    if (!skin_bones.empty()) {
      const std::optional<RigidOwner> above = rigid_mesh_owner(skeleton, skin_bones, j);
      if (!above) continue;  // a mesh outside the skeleton: not part of the body
      owner = *above;
    } else if (!character.is_bone[j]) {
      continue;  // a helper (Biped footsteps) or an end site: not a body part
    }
    for (unsigned k = 0; k < nodes[j]->mNumMeshes; ++k) {
      const aiMesh& mesh = *scene.mMeshes[nodes[j]->mMeshes[k]];
      if (mesh.mNumBones > 0) continue;
      const int slot = inputs.slots.add(owner.joint, owner.to_owner);
      add_mesh(inputs, mesh, VertexWeights(mesh.mNumVertices, {{slot, 1.0}}));
    }
  }
}

/// Morph targets are not applied: warns of each animation that drives them.
void warn_of_morph_targets(Skin& skin, const aiScene& scene, const std::string& path) {
  for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
    const aiAnimation& anim = *scene.mAnimations[a];
    if (anim.mNumMorphMeshChannels > 0) {
      skin.warnings.push_back(path + ": animation '" + anim.mName.C_Str() + "' drives the morph " +
                              "targets of " + std::to_string(anim.mNumMorphMeshChannels) +
                              " meshes; they are not applied (the skin is checked without them)");
    }
  }
}

}  // namespace

Skin build_skin(const std::string& path, const std::vector<BindSlot>& slots,
                const std::vector<SkinMeshInput>& meshes, int joint_count) {
  Skin skin;
  skin.path = path;
  skin.bind_slots = slots;
  skin.influence_begin.push_back(0);
  std::unordered_map<std::string, int> welded;
  for (const SkinMeshInput& mesh : meshes) {
    const std::vector<int> index = weld_vertices(skin, welded, mesh, path);
    add_triangles(skin, mesh, index, path);
  }
  index_vertex_triangles(skin);
  assign_dominant_joints(skin);
  build_regions(skin, joint_count);
  return skin;
}

Skin import_skin(const std::string& path, const Character& character) {
  if (character.is_bvh) return empty_skin(path, character);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path + ": cannot read (" + importer.GetErrorString() + ")");
  }
  const std::vector<const aiNode*> nodes = preorder_nodes(*scene);
  if (static_cast<int>(nodes.size()) != character.skeleton.size()) {
    throw InputError(path + ": the node tree differs from the character's (was it loaded from " +
                     character.path + "?)");
  }
  SkinInputs inputs;
  add_skinned_meshes(inputs, *scene, character.skeleton, path);
  add_rigid_meshes(inputs, *scene, character, nodes, skin_bone_names(*scene));
  Skin skin = build_skin(path, inputs.slots.slots, inputs.meshes, character.skeleton.size());
  warn_of_morph_targets(skin, *scene, path);
  return skin;
}

void deform(const Skin& skin, const std::vector<Eigen::Affine3d>& joint_world,
            std::vector<Eigen::Vector3d>& out) {
  using Matrix34 = Eigen::Matrix<double, 3, 4>;
  // J_j · IBM_j once per slot, then the per-vertex blend of the 3×4 matrices (glTF 2.0 §3.7.3.3).
  thread_local std::vector<Matrix34> skinning;
  skinning.resize(skin.bind_slots.size());
  for (size_t s = 0; s < skin.bind_slots.size(); ++s) {
    const BindSlot& slot = skin.bind_slots[s];
    skinning[s] = (joint_world[slot.joint] * slot.inverse_bind).matrix().topRows<3>();
  }
  const int n = skin.vertex_count();
  out.resize(n);
  for (int v = 0; v < n; ++v) {
    const int begin = skin.influence_begin[v], end = skin.influence_begin[v + 1];
    const Eigen::Vector3d& p = skin.bind_positions[v];
    if (end - begin == 1) {
      const Matrix34& m = skinning[skin.influences[begin].slot];
      out[v] = m.leftCols<3>() * p + m.col(3);
      continue;
    }
    Matrix34 blend = skin.influences[begin].weight * skinning[skin.influences[begin].slot];
    for (int k = begin + 1; k < end; ++k)
      blend += skin.influences[k].weight * skinning[skin.influences[k].slot];
    out[v] = blend.leftCols<3>() * p + blend.col(3);
  }
}

std::vector<Eigen::Vector3d> rest_positions(const Skin& skin, const Skeleton& skeleton,
                                            const Eigen::Affine3d& root_transform) {
  std::vector<Eigen::Vector3d> out;
  deform(skin, forward_kinematics(skeleton, rest_pose(skeleton), root_transform), out);
  return out;
}

}  // namespace ovoid::anim
