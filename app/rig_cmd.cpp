// ovoid rig CLIP|SCENE --out SCENE.json — the scene with every ellipsoid spelled out, to edit.
#include <cctype>
#include <iostream>

#include "anim/scene.h"
#include "app/commands.h"
#include "io/options.h"
#include "io/output.h"

namespace ovoid::cli {
namespace {

/// Rewrites every JSON array that holds only numbers as "[a, b, c]" on one line.
std::string numeric_arrays_on_one_line(const std::string& text) {
  std::string result;
  size_t i = 0;
  while (i < text.size()) {
    if (text[i] == '[') {
      const size_t close = text.find(']', i);
      bool numeric = close != std::string::npos;
      for (size_t k = i + 1; numeric && k < close; ++k) {
        const char c = text[k];
        numeric = std::isdigit(static_cast<unsigned char>(c)) ||
                  std::isspace(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.' ||
                  c == 'e' || c == 'E' || c == ',';
      }
      if (numeric && close > i + 1) {
        result += '[';
        for (size_t k = i + 1; k < close; ++k) {
          const char c = text[k];
          if (std::isspace(static_cast<unsigned char>(c))) continue;
          result += c;
          if (c == ',') result += ' ';
        }
        result += ']';
        i = close + 1;
        continue;
      }
    }
    result += text[i++];
  }
  return result;
}

}  // namespace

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
  const std::string out = parser.required("--out");
  const anim::Scene scene = anim::load_scene_or_clip(parser.positionals().front());
  OutputFile out_file(out);  // opened before the scene is converted and anything is printed
  // Indented JSON, with each numeric array on one line so that a rig reads and edits easily.
  const std::string compact = numeric_arrays_on_one_line(
      anim::scene_to_json(scene, out == "-" ? "./scene.json" : out).dump(2));
  out_file.write(compact + "\n");
  size_t count = 0;
  for (const anim::SceneCharacter& c : scene.characters) count += c.rig.ellipsoids.size();
  std::cerr << "ovoid rig: " << scene.characters.size() << " characters, " << count << " ellipsoids"
            << (out == "-" ? "" : " written to " + out) << "\n";
  return 0;
}

}  // namespace ovoid::cli
