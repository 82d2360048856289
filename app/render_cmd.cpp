// ovoid render INPUT --out DIR [--size WxH] [--camera NAME] [--supersample S] [--context NAME]
//
// Draws each item of INPUT into DIR as PNG. Inputs, each read by its own function into a list of
// named scenes (the drawing and writing below know nothing of where scenes came from):
// - FILE.csv, the pair CSV of `ovoid classify`: one image per pair, pair-NNN.png (NNN the
//   1-based pair number), both ellipsoids translucent in the colour of the certified relation
//   (free / touching / colliding), the Perram–Wertheim contact point and normal, and the
//   separating plane of separated pairs (render::pair_scene).
// TODO(#6): CLIP|SCENE inputs with --frame N | --all | --frames A:B and the contact sheet come with
// the animation work (anim/): add a reader returning std::vector<NamedScene>.
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "app/commands.h"
#include "app/pairs_csv.h"
#include "app/render_options.h"
#include "core/error.h"
#include "render/image.h"
#include "render/stock_scenes.h"

namespace ovoid::cli {
namespace {

/// One image to draw: its file name (without folder), the scene, and what stdout says about it.
struct NamedScene {
  std::string file;
  render::Scene scene;
  std::string summary;  ///< e.g. the relation drawn, "overlapping"
  nlohmann::json json;  ///< the image's entry in the --json report (file added by the writer)
};

// Translucent, so that a contained ellipsoid and the contact point inside an overlap show.
constexpr float kPairOpacity = 0.6f;

std::string zero_padded(std::size_t value, std::size_t count) {
  const std::size_t width = std::max<std::size_t>(3, std::to_string(count).size());
  std::string s = std::to_string(value);
  return std::string(width - std::min(width, s.size()), '0') + s;
}

std::vector<NamedScene> scenes_from_pairs_csv(const std::string& path) {
  const std::vector<PairRow> rows = read_pairs_csv(path);
  std::vector<NamedScene> scenes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    render::PairScene p = render::pair_scene(rows[i].a, rows[i].b, kPairOpacity);
    const std::string relation = to_string(p.relation);
    nlohmann::json entry = {
        {"pair", i + 1},
        {"line", rows[i].line},
        {"relation", relation},
        {"scale", p.contact.scale},
        {"contact_point", {p.contact.point.x(), p.contact.point.y(), p.contact.point.z()}},
        {"normal", {p.contact.normal.x(), p.contact.normal.y(), p.contact.normal.z()}}};
    scenes.push_back(
        {"pair-" + zero_padded(i + 1, rows.size()) + ".png", std::move(p.scene), relation, entry});
  }
  return scenes;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int run_render(const Args& args) {
  ArgParser parser(
      "render", "INPUT --out DIR [--size WxH] [--camera NAME] [--json PATH]",
      "Draws INPUT as PNG images into DIR. INPUT is for now a pair CSV as read by\n"
      "'ovoid classify' (header " +
          pairs_csv_header() +
          "):\n"
          "one image pair-NNN.png per pair, the ellipsoids coloured by the certified relation\n"
          "(blue separated, amber touching, red overlapping), the contact point with its normal,\n"
          "and the separating plane of separated pairs. Prints 'FILE RELATION' per image on\n"
          "stdout. The whole input is validated before anything is drawn.");
  parser.option("--out", "DIR", "output folder (created; required)");
  parser.option("--json", "PATH", "also write the list of images as JSON ('-' for stdout)");
  declare_draw_options(parser, 800, 600, "iso");
  parser.positional("INPUT", 1, 1);
  if (!parser.parse(args, std::cout)) return 0;
  if (!parser.has("--out")) throw UsageError("missing --out DIR (see 'ovoid render --help')");
  const DrawOptions draw = read_draw_options(parser, 800, 600);
  const std::string input = parser.positionals().front(), out_dir = parser.value("--out");

  std::vector<NamedScene> scenes;
  if (ends_with(input, ".csv") || input == "-") {
    scenes = scenes_from_pairs_csv(input);
  } else {
    throw UsageError("input '" + input + "': only pair CSV files (.csv) can be rendered so far");
  }

  make_output_dir(out_dir);
  render::Renderer renderer(draw.render);
  const render::CameraPreset preset = draw.camera.value_or(render::CameraPreset::Iso);
  const double aspect = static_cast<double>(draw.width) / draw.height;
  nlohmann::json images = nlohmann::json::array();
  std::ostringstream lines;
  for (NamedScene& s : scenes) {
    if (!s.scene.camera || draw.camera)
      s.scene.camera = render::frame_scene(s.scene, preset, aspect);
    const std::string path = out_dir + "/" + s.file;
    render::write_png(path, renderer.render(s.scene, draw.width, draw.height));
    lines << path << ' ' << s.summary << '\n';
    s.json["file"] = path;
    images.push_back(s.json);
  }
  const bool json_to_stdout = parser.value("--json") == "-";
  if (!json_to_stdout) std::cout << lines.str() << std::flush;
  std::cerr << "ovoid render: " << scenes.size() << " images of " << draw.width << "x"
            << draw.height << " pixels in " << out_dir << " (" << renderer.description() << ")\n";
  if (parser.has("--json")) {
    const nlohmann::json doc = {{"version", 1},          {"command", "render"},
                                {"input", input},        {"width", draw.width},
                                {"height", draw.height}, {"renderer", renderer.description()},
                                {"images", images}};
    write_text(parser.value("--json"), doc.dump(2) + "\n");
  }
  return 0;
}

}  // namespace ovoid::cli
