// ovoid rig CLIP|SCENE --out SCENE.json — the scene with every ellipsoid spelled out, to edit.
#include <iostream>
#include <regex>

#include "anim/scene.h"
#include "app/cli.h"
#include "app/commands.h"

namespace ovoid::cli {

int run_rig(const Args& args) {
  ArgParser parser(
      "rig", "CLIP|SCENE --out SCENE.json",
      "Writes the scene of a clip (its generated rig: one ellipsoid per bone segment)\n"
      "or of a scene file (its rig after overrides and extras) with every ellipsoid\n"
      "spelled out (\"generate_rig\": false), so that it can be edited and checked.\n"
      "Clip paths are written relative to SCENE.json's folder. '-' writes to stdout.");
  parser.option("--out", "SCENE.json", "where to write the scene (required)");
  parser.positional("CLIP|SCENE", 1, 1);
  if (!parser.parse(args, std::cout)) return 0;
  if (!parser.has("--out")) throw UsageError("--out SCENE.json is required");
  const std::string out = parser.value("--out");
  const anim::Scene scene = anim::load_scene_or_clip(parser.positionals().front());
  // Indented JSON, with each numeric array on one line so that a rig reads and edits easily.
  const std::string text = anim::scene_to_json(scene, out == "-" ? "./scene.json" : out).dump(2);
  static const std::regex number_array(
      R"(\[\s+(-?[0-9][-+0-9.eE]*(,\s+-?[0-9][-+0-9.eE]*)*)\s+\])");
  std::string compact;
  std::sregex_iterator it(text.begin(), text.end(), number_array), end;
  size_t last = 0;
  for (; it != end; ++it) {
    compact += text.substr(last, it->position() - last);
    compact += "[" + std::regex_replace(it->str(1), std::regex(R"(,\s+)"), ", ") + "]";
    last = it->position() + it->length();
  }
  compact += text.substr(last);
  write_text(out, compact + "\n");
  size_t count = 0;
  for (const anim::SceneCharacter& c : scene.characters) count += c.rig.ellipsoids.size();
  std::cerr << "ovoid rig: " << scene.characters.size() << " characters, " << count << " ellipsoids"
            << (out == "-" ? "" : " written to " + out) << "\n";
  return 0;
}

}  // namespace ovoid::cli
