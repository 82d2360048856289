// ovoid::anim::Scene — what `ovoid check` checks: characters with their clips and rigs, the pairs
// to ignore, and a camera for rendering; read from a JSON scene file or made from one clip.
//
// The scene file (format version 1; every key is documented in docs/anim.md, unknown keys are
// errors that name the key's path, e.g. "characters[0].ellipsoids.Head.radius"):
//   { "version": 1, "units": "cm", "fps": 30,
//     "characters": [ { "name": "lead", "clip": "clips/salsa_lead.bvh", "animation": "",
//                       "scale": 1, "generate_rig": true, "rig": "auto",
//                       "skin_weight_threshold": 0.5,
//                       "placement": { "translation": [0, 0, 0], "rotation": [1, 0, 0, 0] },
//                       "ellipsoids": { "LeftForeArm": { "radii_scale": [1, 0.9, 0.9] },
//                                       "Head": { "center": [0, 5, 0], "radii": [9, 12, 10] } },
//                       "extra_ellipsoids": [ { "bone": "RightHand", "center": [0, -10, 0],
//                                               "rotation": [1, 0, 0, 0], "radii": [5, 15, 5] } ] }
//                                               ],
//     "ignore": [ ["lead/LeftHand", "lead/LeftUpLeg"] ],
//     "camera": { "preset": "front" } }
// Issue 13 adds: characters[i].rig "body" (the body model, body_model.h; "auto" picks it for
// human skeletons without a skin) and characters[i].body {"height": H (file units; default: the
// stature estimated from the skeleton), "girth_scale": k (every cross-section), "parts":
// {"thigh": k, ...} (body-part names of to_string(BodyPart)), "bones": {"LeftUpLeg": k, ...}};
// per-bone radii stay the "ellipsoids" key's. "ignore" and the allow-list "check" take [NAME,
// NAME] pairs, [PATTERN, PATTERN] pairs or one PATTERN (every pair with an ellipsoid it
// matches), glob patterns with * and ? (pair_policy.h); they are expanded at load into
// Scene::ignore (with "check", every pair it does not select is ignored).
// Paths are relative to the scene file; offsets and radii are in the clip's units, in bone space
// (the bone's joint frame). Bone and ellipsoid names are resolved once, here: a name that does
// not exist is an error naming it and its key.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/import.h"
#include "anim/rig.h"

namespace ovoid::anim {

struct SceneCharacter {
  std::string name;
  std::string clip;       ///< the clip path as written in the scene (or on the command line)
  std::string clip_path;  ///< the path opened (resolved against the scene file's folder)
  std::string animation;  ///< which animation of the file ("" = the first)
  double scale = 1.0;     ///< uniform scale of the whole character (placement)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Character character;
  Clip clip_data;
  Rig rig;

  /// The character's root transform: translation · rotation · scale.
  Eigen::Affine3d placement() const;
  /// The same as a similarity (rotation normalised), the root of forward_kinematics_similarity.
  Similarity placement_similarity() const {
    return Similarity{rotation.normalized(), translation, scale};
  }
};

/// The preset names a scene's "camera" may give, in render/camera.h's order (anim/ does not see
/// render/; tests/cli/render_clip_cli_test.cpp asserts the two lists are equal).
inline constexpr std::array<const char*, 4> kCameraPresets = {"front", "side", "top", "iso"};

/// The scene file's "camera", validated when the scene is loaded (so `ovoid check` rejects what
/// `ovoid render` would); app/render_clip.cpp maps it to the renderer's camera. Either nothing
/// (the renderer's default framing), a preset (framing the whole clip from a named side), or an
/// explicit view in the scene's world frame, file units.
struct CameraSpec {
  enum class Kind { Default, Preset, LookAt };
  Kind kind = Kind::Default;
  std::string preset;  ///< Preset: one of kCameraPresets
  /// LookAt: the eye, the point looked at (distinct from it) and the up direction (not parallel
  /// to target − position).
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), target = Eigen::Vector3d::Zero(),
                  up = Eigen::Vector3d::UnitY();
  double fov_degrees = 30.0;  ///< LookAt: vertical field of view, in (0, 180)
};

struct Scene {
  std::string path;   ///< the scene file, or the clip when made from a clip
  std::string units;  ///< a label for reports ("" = "file units")
  double fps = 0.0;   ///< 0: the first character's clip rate
  std::vector<SceneCharacter> characters;
  std::vector<std::array<std::string, 2>> ignore;  ///< ellipsoid names, as in reports
  CameraSpec camera;

  /// The name of ellipsoid e of character c in reports: the ellipsoid's own name with one
  /// character, "CHARACTER/NAME" with several.
  std::string ellipsoid_name(int character, int ellipsoid) const;
};

/// Reads a scene file. Throws InputError naming the file and the key path of what is wrong.
Scene load_scene(const std::string& path);

/// The one-character scene of a clip or character file, with its generated rig (RigKind::Auto).
Scene scene_from_clip(const std::string& path);

/// The indices (into Character::clips) of the animations `animation` selects: "" or "all" every
/// one, else the one of that name, else the one of that 0-based index; {-1} (the rest pose) for a
/// file without animations. Throws InputError naming the file and listing its animations when
/// nothing matches.
std::vector<int> pick_animations(const Character& character, const std::string& animation);

/// One scene per animation that `animation` selects (pick_animations) of a clip or character
/// file, each with the generated rig; the file is read once.
std::vector<Scene> scenes_from_clip(const std::string& path, const std::string& animation);

/// The most keys of any track of the clip (its key count, for listings).
int clip_keys(const Clip& clip);

/// load_scene for a .json path, scene_from_clip otherwise.
Scene load_scene_or_clip(const std::string& path);

/// The scene as a scene file with every ellipsoid spelled out ("generate_rig": false), clip paths
/// written relative to the folder of `out_path`. Loading it gives the same ellipsoids.
nlohmann::json scene_to_json(const Scene& scene, const std::string& out_path);

}  // namespace ovoid::anim
