#include "anim/scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "anim/limits.h"
#include "anim/pair_policy.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Reads JSON values with the file and key path in every error.
struct Reader {
  std::string file;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file + ": key '" + key + "': " + what);
  }

  void only_keys(const json& object, const std::string& key,
                 std::initializer_list<const char*> allowed) const {
    if (!object.is_object()) fail(key, "expected an object");
    for (auto it = object.begin(); it != object.end(); ++it) {
      const bool known =
          std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return it.key() == a; });
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(join(key, it.key()), "unknown key (allowed here: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& key, const std::string& child) {
    return key.empty() ? child : key + "." + child;
  }

  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "not finite");
    return x;
  }

  double positive(const json& v, const std::string& key) const {
    const double x = number(v, key);
    if (!(x > 0)) fail(key, "must be > 0 (got " + std::to_string(x) + ")");
    return x;
  }

  std::string text(const json& v, const std::string& key) const {
    if (!v.is_string()) fail(key, "expected a string");
    return v.get<std::string>();
  }

  Eigen::Vector3d vec3(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 3) fail(key, "expected an array of 3 numbers");
    return {number(v[0], key + "[0]"), number(v[1], key + "[1]"), number(v[2], key + "[2]")};
  }

  Eigen::Vector3d positive3(const json& v, const std::string& key) const {
    const Eigen::Vector3d r = vec3(v, key);
    if (!(r.array() > 0).all()) fail(key, "every value must be > 0");
    // A subnormal semi-axis has no finite reciprocal (the classifier's unit-sphere frame).
    if (!(r.array() >= std::numeric_limits<double>::min()).all())
      fail(key, "every value must be >= 2.2e-308 (a normal double)");
    return r;
  }

  Eigen::Quaterniond quaternion(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 4) fail(key, "expected [w, x, y, z]");
    Eigen::Quaterniond q(number(v[0], key + "[0]"), number(v[1], key + "[1]"),
                         number(v[2], key + "[2]"), number(v[3], key + "[3]"));
    // Scaled by its largest component first, so that neither 1e300 nor 1e-320 over- or
    // underflows the norm.
    const double largest = q.coeffs().cwiseAbs().maxCoeff();
    if (!(largest > 0)) fail(key, "the quaternion is zero");
    q.coeffs() /= largest;
    return q.normalized();
  }
};

json to_json(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json to_json(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond p = q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  return json::array({p.w(), p.x(), p.y(), p.z()});
}

// The scene's "camera" (CameraSpec): a preset, or position + target with optional up and fov;
// the two forms exclude each other, and every key is checked here, not when rendering.
CameraSpec read_camera(const Reader& r, const json& spec) {
  r.only_keys(spec, "camera", {"preset", "position", "target", "up", "fov"});
  CameraSpec camera;
  if (spec.contains("preset")) {
    for (const char* other : {"position", "target", "up", "fov"}) {
      if (spec.contains(other)) r.fail(Reader::join("camera", other), "not allowed with a preset");
    }
    camera.kind = CameraSpec::Kind::Preset;
    camera.preset = r.text(spec["preset"], "camera.preset");
    const bool known = std::any_of(kCameraPresets.begin(), kCameraPresets.end(),
                                   [&](const char* p) { return camera.preset == p; });
    if (!known) {
      std::string list;
      for (const char* p : kCameraPresets) list += (list.empty() ? "" : ", ") + std::string(p);
      r.fail("camera.preset", "'" + camera.preset + "' is not a preset (" + list + ")");
    }
    return camera;
  }
  if (spec.empty()) return camera;
  if (!spec.contains("position")) r.fail("camera.position", "missing (or give a preset)");
  if (!spec.contains("target")) r.fail("camera.target", "missing");
  camera.kind = CameraSpec::Kind::LookAt;
  camera.position = r.vec3(spec["position"], "camera.position");
  camera.target = r.vec3(spec["target"], "camera.target");
  if (spec.contains("up")) camera.up = r.vec3(spec["up"], "camera.up");
  if (spec.contains("fov")) {
    camera.fov_degrees = r.number(spec["fov"], "camera.fov");
    if (!(camera.fov_degrees > 0 && camera.fov_degrees < 180))
      r.fail("camera.fov", "expected degrees in (0, 180)");
  }
  const Eigen::Vector3d view = camera.target - camera.position;
  if (!(view.norm() > 0)) r.fail("camera.target", "coincides with camera.position");
  if (!(camera.up.cross(view).norm() > 0))
    r.fail("camera.up", "zero or parallel to the view direction (target - position)");
  return camera;
}

json camera_to_json(const CameraSpec& camera) {
  if (camera.kind == CameraSpec::Kind::Preset) return {{"preset", camera.preset}};
  return {{"position", to_json(camera.position)},
          {"target", to_json(camera.target)},
          {"up", to_json(camera.up)},
          {"fov", camera.fov_degrees}};
}

void load_character_data(SceneCharacter& c) {
  c.character = import_character(c.clip_path);
  c.clip_data = select_clip(c.character, c.animation);
}

void apply_ellipsoids(const Reader& r, const json& overrides, const std::string& key,
                      SceneCharacter& c) {
  if (!overrides.is_object()) r.fail(key, "expected an object of bone names");
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    const std::string bone = it.key();
    const std::string k = key + "." + bone;
    const json& spec = it.value();
    r.only_keys(spec, k, {"center", "rotation", "radii", "radii_scale", "enabled"});
    const std::optional<int> joint = c.character.skeleton.find_joint(bone);
    if (!joint) r.fail(k, "no joint named '" + bone + "' in " + c.clip_path);
    auto found = std::find_if(c.rig.ellipsoids.begin(), c.rig.ellipsoids.end(),
                              [&](const RigEllipsoid& e) { return e.name == bone; });
    if (spec.contains("enabled")) {
      if (!spec["enabled"].is_boolean()) r.fail(k + ".enabled", "expected true or false");
      if (!spec["enabled"].get<bool>()) {
        if (found != c.rig.ellipsoids.end()) c.rig.ellipsoids.erase(found);
        continue;
      }
    }
    if (found == c.rig.ellipsoids.end()) {
      if (!spec.contains("radii")) {
        r.fail(k, "bone '" + bone + "' has no generated ellipsoid: give its 'radii'");
      }
      RigEllipsoid e;
      e.name = bone;
      e.joint = *joint;
      c.rig.ellipsoids.push_back(e);
      found = c.rig.ellipsoids.end() - 1;
    }
    if (spec.contains("center")) found->center = r.vec3(spec["center"], k + ".center");
    if (spec.contains("rotation"))
      found->rotation = r.quaternion(spec["rotation"], k + ".rotation");
    if (spec.contains("radii")) found->radii = r.positive3(spec["radii"], k + ".radii");
    if (spec.contains("radii_scale")) {
      found->radii =
          found->radii.cwiseProduct(r.positive3(spec["radii_scale"], k + ".radii_scale"));
      if (!found->radii.allFinite() || !(found->radii.minCoeff() > 0)) {
        r.fail(k + ".radii_scale", "the scaled radii overflow or underflow");
      }
    }
  }
}

void apply_extras(const Reader& r, const json& extras, const std::string& key, SceneCharacter& c) {
  if (!extras.is_array()) r.fail(key, "expected an array");
  std::map<std::string, int> count;
  for (const RigEllipsoid& e : c.rig.ellipsoids) {
    const size_t hash = e.name.find('#');
    if (hash != std::string::npos) ++count[e.name.substr(0, hash)];
  }
  if (extras.size() > static_cast<size_t>(kMaxCharacterEllipsoids)) {
    r.fail(key, std::to_string(extras.size()) + " entries, more than a character may hold (" +
                    std::to_string(kMaxCharacterEllipsoids) + ")");
  }
  for (size_t i = 0; i < extras.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    const json& spec = extras[i];
    r.only_keys(spec, k, {"name", "bone", "center", "rotation", "radii"});
    if (!spec.contains("bone")) r.fail(k + ".bone", "missing");
    if (!spec.contains("radii")) r.fail(k + ".radii", "missing");
    const std::string bone = r.text(spec["bone"], k + ".bone");
    const std::optional<int> joint = c.character.skeleton.find_joint(bone);
    if (!joint) r.fail(k + ".bone", "no joint named '" + bone + "' in " + c.clip_path);
    if (spec.contains("name")) r.text(spec["name"], k + ".name");
    RigEllipsoid e;
    e.name = bone + "#" + std::to_string(++count[bone]);
    e.joint = *joint;
    if (spec.contains("center")) e.center = r.vec3(spec["center"], k + ".center");
    if (spec.contains("rotation")) e.rotation = r.quaternion(spec["rotation"], k + ".rotation");
    e.radii = r.positive3(spec["radii"], k + ".radii");
    c.rig.ellipsoids.push_back(e);
  }
}

void check_unique_names(const Scene& scene) {
  std::set<std::string> seen;
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    for (size_t e = 0; e < scene.characters[c].rig.ellipsoids.size(); ++e) {
      const std::string name = scene.ellipsoid_name(static_cast<int>(c), static_cast<int>(e));
      if (!seen.insert(name).second) {
        throw InputError(scene.path + ": two ellipsoids are named '" + name + "'");
      }
    }
  }
}

// --- body measurements and pair patterns (issue 13) ---
/// characters[i].body: {"height": H, "girth_scale": k, "parts": {"thigh": k, ...},
/// "bones": {"LeftUpLeg": k, ...}} (anim/rig.h BodyMeasurements; docs/anim.md).
BodyMeasurements read_body(const Reader& r, const json& spec, const std::string& key) {
  r.only_keys(spec, key, {"height", "girth_scale", "parts", "bones"});
  BodyMeasurements m;
  if (spec.contains("height")) m.height = r.positive(spec["height"], key + ".height");
  if (spec.contains("girth_scale"))
    m.girth_scale = r.positive(spec["girth_scale"], key + ".girth_scale");
  for (const char* table : {"parts", "bones"}) {
    if (!spec.contains(table)) continue;
    const std::string k = key + "." + table;
    if (!spec[table].is_object()) r.fail(k, "expected an object of scale factors");
    for (auto it = spec[table].begin(); it != spec[table].end(); ++it) {
      const double v = r.positive(it.value(), k + "." + it.key());
      (std::string(table) == "parts" ? m.part_girth_scale : m.bone_girth_scale)
          .emplace_back(it.key(), v);
    }
  }
  return m;
}

/// The scene's "ignore" and "check" entries: [NAME, NAME] or [PATTERN, PATTERN] (glob with * and
/// ?, pair_policy.h), or one PATTERN for every pair with an ellipsoid it matches. Each name or
/// pattern must name an ellipsoid. They are expanded here into Scene::ignore: "ignore" adds the
/// pairs it selects; "check" (an allow-list) adds every pair it does not select.
void read_pair_selection(const Reader& r, const json& doc, Scene& scene) {
  std::vector<std::string> names;
  for (size_t c = 0; c < scene.characters.size(); ++c) {
    for (size_t e = 0; e < scene.characters[c].rig.ellipsoids.size(); ++e) {
      names.push_back(scene.ellipsoid_name(static_cast<int>(c), static_cast<int>(e)));
    }
  }
  auto entries = [&](const char* key) {
    std::vector<PairPattern> out;
    if (!doc.contains(key)) return out;
    const json& list = doc[key];
    if (!list.is_array()) r.fail(key, "expected an array of [NAME, NAME] pairs or patterns");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string k = std::string(key) + "[" + std::to_string(i) + "]";
      PairPattern p;
      std::vector<std::pair<std::string, std::string>> parts;  // (text, key)
      if (list[i].is_string()) {
        p.first = r.text(list[i], k);
        parts.emplace_back(p.first, k);
      } else if (list[i].is_array() && list[i].size() == 2) {
        p.first = r.text(list[i][0], k + "[0]");
        p.second = r.text(list[i][1], k + "[1]");
        parts.emplace_back(p.first, k + "[0]");
        parts.emplace_back(p.second, k + "[1]");
      } else {
        r.fail(k, "expected [NAME, NAME] or a pattern");
      }
      for (const std::pair<std::string, std::string>& part : parts) {
        // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda.
        const std::string& text = part.first;
        const std::string& at = part.second;
        if (text.empty()) r.fail(at, "empty name");
        const bool any = std::any_of(names.begin(), names.end(),
                                     [&](const std::string& n) { return matches(text, n); });
        if (!any) {
          r.fail(at, (is_pattern(text) ? "no ellipsoid matches '" : "no ellipsoid named '") + text +
                         "'");
        }
      }
      out.push_back(p);
    }
    return out;
  };
  const std::vector<PairPattern> ignore = entries("ignore"), check = entries("check");
  if (ignore.empty() && check.empty()) return;
  for (size_t i = 0; i < names.size(); ++i) {
    for (size_t j = i + 1; j < names.size(); ++j) {
      auto selected = [&](const std::vector<PairPattern>& list) {
        return std::any_of(list.begin(), list.end(), [&](const PairPattern& p) {
          return pair_matches(p, names[i], names[j]);
        });
      };
      if (selected(ignore) || (doc.contains("check") && !selected(check))) {
        scene.ignore.push_back({names[i], names[j]});
      }
    }
  }
}
// --- end body measurements and pair patterns ---

/// The parsed JSON document at `path`.
json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
}

/// The scene's top-level settings (version, units, fps, camera), before its characters.
Scene read_scene_settings(const Reader& r, const json& doc) {
  r.only_keys(doc, "", {"version", "units", "fps", "characters", "ignore", "check", "camera"});
  if (!doc.contains("version")) r.fail("version", "missing (write \"version\": 1)");
  if (!doc["version"].is_number_integer() || doc["version"] != 1) {  // no get<int>: 2^32 + 1
    r.fail("version", "only version 1 is known");
  }
  Scene scene;
  scene.path = r.file;
  if (doc.contains("units")) scene.units = r.text(doc["units"], "units");
  if (doc.contains("fps")) scene.fps = r.positive(doc["fps"], "fps");
  if (doc.contains("camera")) scene.camera = read_camera(r, doc["camera"]);
  return scene;
}

/// A character's clip, name (unique among `names`, which it joins), animation, scale and
/// placement; the clip path is relative to the scene's `folder`.
SceneCharacter read_character_spec(const Reader& r, const json& spec, const std::string& k,
                                   const fs::path& folder, std::set<std::string>& names) {
  r.only_keys(spec, k,
              {"name", "clip", "animation", "scale", "placement", "generate_rig", "rig",
               "skin_weight_threshold", "ellipsoids", "extra_ellipsoids", "body"});
  SceneCharacter c;
  if (!spec.contains("clip")) r.fail(k + ".clip", "missing");
  c.clip = r.text(spec["clip"], k + ".clip");
  c.clip_path = fs::path(c.clip).is_absolute() ? c.clip : (folder / c.clip).string();
  c.name =
      spec.contains("name") ? r.text(spec["name"], k + ".name") : fs::path(c.clip).stem().string();
  if (c.name.empty() || c.name.find('/') != std::string::npos) {
    r.fail(k + ".name", "must be non-empty and without '/'");
  }
  if (!names.insert(c.name).second)
    r.fail(k + ".name", "two characters are named '" + c.name + "'");
  if (spec.contains("animation")) c.animation = r.text(spec["animation"], k + ".animation");
  if (spec.contains("scale")) {
    c.scale = r.positive(spec["scale"], k + ".scale");
    // A unit conversion spans at most nanometres to metres; beyond, the placed world overflows
    // or underflows: 1e300 gave depth 'inf' (exit 1), 1e-200 an infinite quaternion without the
    // key (issue 17).
    if (!(c.scale >= kMinCharacterScale && c.scale <= kMaxCharacterScale)) {
      std::ostringstream s;
      s << "must be from 1e-09 to 1e+09 (a unit conversion; got " << c.scale << ")";
      r.fail(k + ".scale", s.str());
    }
  }
  if (spec.contains("placement")) {
    const json& p = spec["placement"];
    r.only_keys(p, k + ".placement", {"translation", "rotation"});
    if (p.contains("translation"))
      c.translation = r.vec3(p["translation"], k + ".placement.translation");
    if (p.contains("rotation")) c.rotation = r.quaternion(p["rotation"], k + ".placement.rotation");
  }
  return c;
}

/// A placement so far from the origin that double rounding of the world centres is large against
/// the character's smallest semi-axis loses the answers without a word (a translation of 1e20 cm:
/// the centres round to multiples of 16384 cm, and both collisions of the scene vanished; issue
/// 17). Refused when the rounding, |t| 2^-52 per coordinate, exceeds kMaxPlacementRounding of the
/// smallest semi-axis (scaled).
void check_placement_precision(const Reader& r, const std::string& k, const SceneCharacter& c) {
  constexpr double kMaxPlacementRounding = 1e-6;
  double smallest = std::numeric_limits<double>::infinity();
  for (const RigEllipsoid& e : c.rig.ellipsoids) smallest = std::min(smallest, e.radii.minCoeff());
  if (!std::isfinite(smallest)) return;
  smallest *= c.scale;
  const double far = c.translation.cwiseAbs().maxCoeff();
  if (far * 0x1p-52 > kMaxPlacementRounding * smallest) {
    std::ostringstream s;
    s << "a translation of " << far << " rounds the world centres by up to " << far * 0x1p-52
      << " (double precision), more than 1e-06 of the smallest semi-axis (" << smallest
      << "): the answers would not be those of the scene as written; place the characters "
         "nearer the origin";
    r.fail(k + ".placement.translation", s.str());
  }
}

/// characters[i].generate_rig: true unless given.
bool read_generate_rig(const Reader& r, const json& spec, const std::string& k) {
  if (!spec.contains("generate_rig")) return true;
  if (!spec["generate_rig"].is_boolean()) r.fail(k + ".generate_rig", "expected true or false");
  return spec["generate_rig"].get<bool>();
}

/// characters[i].rig: "auto" unless given.
RigKind read_rig_kind(const Reader& r, const json& spec, const std::string& k) {
  if (!spec.contains("rig")) return RigKind::Auto;
  const std::string name = r.text(spec["rig"], k + ".rig");
  if (name == "auto") return RigKind::Auto;
  if (name == "segments") return RigKind::Segments;
  if (name == "fitted") return RigKind::Fitted;
  if (name == "body") return RigKind::Body;
  r.fail(k + ".rig",
         "expected \"auto\", \"body\", \"segments\" or \"fitted\" (got \"" + name + "\")");
}

/// characters[i].skin_weight_threshold, in (0, 1]; kDefaultSkinWeightThreshold unless given.
double read_skin_weight_threshold(const Reader& r, const json& spec, const std::string& k) {
  if (!spec.contains("skin_weight_threshold")) return kDefaultSkinWeightThreshold;
  const double threshold = r.positive(spec["skin_weight_threshold"], k + ".skin_weight_threshold");
  if (threshold > 1) r.fail(k + ".skin_weight_threshold", "must be in (0, 1]");
  return threshold;
}

/// The character at key `k`, its clip loaded and its rig built and edited. Errors from the clip
/// and the rig builder are re-thrown under this key.
SceneCharacter read_character(const Reader& r, const json& spec, const std::string& k,
                              const fs::path& folder, std::set<std::string>& names) {
  SceneCharacter c = read_character_spec(r, spec, k, folder, names);
  const bool generate = read_generate_rig(r, spec, k);
  try {
    load_character_data(c);
  } catch (const InputError& e) {
    throw InputError(r.file + ": key '" + k + ".clip': " + e.what());
  }
  const RigKind kind = read_rig_kind(r, spec, k);
  const double threshold = read_skin_weight_threshold(r, spec, k);
  if (generate) {
    try {
      const BodyMeasurements body =
          spec.contains("body") ? read_body(r, spec["body"], k + ".body") : BodyMeasurements{};
      c.rig = build_rig(c.character, kind, threshold, body);
    } catch (const InputError& e) {
      throw InputError(r.file + ": key '" + k + ".rig': " + e.what());
    }
  }
  if (spec.contains("ellipsoids")) apply_ellipsoids(r, spec["ellipsoids"], k + ".ellipsoids", c);
  if (spec.contains("extra_ellipsoids")) {
    apply_extras(r, spec["extra_ellipsoids"], k + ".extra_ellipsoids", c);
  }
  check_placement_precision(r, k, c);
  return c;
}

}  // namespace

Eigen::Affine3d SceneCharacter::placement() const {
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear() = rotation.toRotationMatrix() * scale;
  m.translation() = translation;
  return m;
}

std::string Scene::ellipsoid_name(int character, int ellipsoid) const {
  const std::string& name = characters[character].rig.ellipsoids[ellipsoid].name;
  return characters.size() == 1 ? name : characters[character].name + "/" + name;
}

Scene scene_from_clip(const std::string& path) {
  Scene scene;
  scene.path = path;
  SceneCharacter c;
  c.name = fs::path(path).stem().string();
  c.clip = path;
  c.clip_path = path;
  load_character_data(c);
  c.rig = build_rig(c.character, RigKind::Auto);
  scene.characters.push_back(std::move(c));
  return scene;
}

std::vector<Scene> scenes_from_clip(const std::string& path, const std::string& animation) {
  Scene base;
  base.path = path;
  // glTF 2.0 §3.4: "The units for all linear distances are meters." Other formats say nothing
  // ovoid can rely on (BVH has no units; assimp does not report FBX's unit scale).
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext == ".gltf" || ext == ".glb") base.units = "m";
  SceneCharacter c;
  c.name = fs::path(path).stem().string();
  c.clip = path;
  c.clip_path = path;
  c.character = import_character(path);
  c.rig = build_rig(c.character, RigKind::Auto);
  const std::vector<int> picked = pick_animations(c.character, animation);
  // Each scene holds its own clip (clip_data), not the file's others: the clips are moved out of
  // the character before it is copied per animation (a copy of every clip per animation was a
  // tenth of a BVH library's run time).
  std::vector<Clip> clips = std::move(c.character.clips);
  c.character.clips.clear();
  std::vector<Scene> scenes;
  for (size_t p = 0; p < picked.size(); ++p) {
    const int index = picked[p];
    Scene scene = base;
    SceneCharacter one = c;
    if (index < 0) {
      one.clip_data = select_clip(c.character, "");
    } else if (p + 1 == picked.size()) {
      one.clip_data = std::move(clips[index]);
    } else {
      one.clip_data = clips[index];
    }
    one.animation = index < 0 ? "" : one.clip_data.name;
    scene.characters.push_back(std::move(one));
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

std::vector<int> pick_animations(const Character& character, const std::string& animation) {
  const int count = static_cast<int>(character.clips.size());
  if (count == 0) {
    if (animation.empty() || animation == "all") return {-1};
    throw InputError(character.path + ": --animation '" + animation +
                     "': the file has no animation (it is checked in its rest pose)");
  }
  std::vector<int> out;
  if (animation.empty() || animation == "all") {
    for (int i = 0; i < count; ++i) out.push_back(i);
    return out;
  }
  for (int i = 0; i < count; ++i) {
    if (character.clips[i].name == animation) return {i};
  }
  const bool digits = std::all_of(animation.begin(), animation.end(),
                                  [](char ch) { return ch >= '0' && ch <= '9'; });
  if (digits && animation.size() < 9 && std::stoi(animation) < count) return {std::stoi(animation)};
  std::string known;
  for (int i = 0; i < count; ++i)
    known += (i ? ", " : "") + std::to_string(i) + " '" + character.clips[i].name + "'";
  throw InputError(character.path + ": --animation '" + animation +
                   "': no animation of that name or index (the file has " + known + ")");
}

int clip_keys(const Clip& clip) {
  size_t keys = 0;
  for (const JointTrack& t : clip.tracks) {
    keys =
        std::max({keys, t.translation.times.size(), t.rotation.times.size(), t.scale.times.size()});
  }
  return static_cast<int>(keys);
}

Scene load_scene(const std::string& path) {
  const json doc = read_json_file(path);
  const Reader r{path};
  Scene scene = read_scene_settings(r, doc);
  if (!doc.contains("characters")) r.fail("characters", "missing");
  const json& characters = doc["characters"];
  if (!characters.is_array() || characters.empty())
    r.fail("characters", "expected a non-empty array");
  const fs::path folder = fs::path(path).parent_path();
  std::set<std::string> names;
  for (size_t i = 0; i < characters.size(); ++i) {
    const std::string k = "characters[" + std::to_string(i) + "]";
    scene.characters.push_back(read_character(r, characters[i], k, folder, names));
  }
  check_unique_names(scene);
  read_pair_selection(r, doc, scene);
  return scene;
}

Scene load_scene_or_clip(const std::string& path) {
  return lower_extension(path) == ".json" ? load_scene(path) : scene_from_clip(path);
}

json scene_to_json(const Scene& scene, const std::string& out_path) {
  const fs::path out_folder = fs::absolute(fs::path(out_path)).parent_path();
  json doc = {{"version", 1}};
  if (!scene.units.empty()) doc["units"] = scene.units;
  if (scene.fps > 0) doc["fps"] = scene.fps;
  json characters = json::array();
  for (const SceneCharacter& c : scene.characters) {
    json spec;
    spec["name"] = c.name;
    spec["clip"] = fs::proximate(fs::absolute(c.clip_path), out_folder).generic_string();
    if (!c.animation.empty()) spec["animation"] = c.animation;
    if (c.scale != 1.0) spec["scale"] = c.scale;
    spec["placement"] = {{"translation", to_json(c.translation)},
                         {"rotation", to_json(c.rotation)}};
    spec["generate_rig"] = false;
    json ellipsoids = json::object();
    json extras = json::array();
    for (const RigEllipsoid& e : c.rig.ellipsoids) {
      const size_t hash = e.name.find('#');
      json item = {{"center", to_json(e.center)},
                   {"rotation", to_json(e.rotation)},
                   {"radii", to_json(e.radii)}};
      if (hash == std::string::npos) {
        ellipsoids[e.name] = item;
      } else {
        item["bone"] = c.character.skeleton.joints[e.joint].name;
        extras.push_back(item);
      }
    }
    spec["ellipsoids"] = ellipsoids;
    if (!extras.empty()) spec["extra_ellipsoids"] = extras;
    characters.push_back(spec);
  }
  doc["characters"] = characters;
  if (!scene.ignore.empty()) doc["ignore"] = scene.ignore;
  if (scene.camera.kind != CameraSpec::Kind::Default) doc["camera"] = camera_to_json(scene.camera);
  return doc;
}

}  // namespace ovoid::anim
