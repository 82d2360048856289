// ovoid render INPUT --out DIR [--frame N | --all | --frames A:B] [--size WxH] [--camera NAME]
//                    [--supersample S] [--context NAME] [--bones] [--only NAMES] [--json PATH]
//
// Draws each item of INPUT into DIR as PNG. Inputs, each read by its own function into a list of
// named scenes (the drawing and writing below know nothing of where scenes came from):
// - FILE.csv, the pair CSV of `ovoid classify`: one image per pair, pair-NNN.png (NNN the
//   1-based pair number), both ellipsoids translucent in the colour of the certified relation
//   (free / touching / colliding), the Perram–Wertheim contact point and normal, and the
//   separating plane of separated pairs (classified_pair, app/render_pair.h).
// - CLIP|SCENE, anything `ovoid check` reads: the clip is checked by anim::check_scene (the same
//   call and the same certified per-frame answers as `ovoid check`) over all its frames, and each
//   frame asked for becomes frame-NNNNN.png: every ellipsoid in the colour of its state in that
//   frame (colliding if in an overlapping pair, touching if only in touching pairs, else free),
//   the contact point and normal of each colliding pair, optionally the bones. A character that
//   check answers on its skin is drawn as its deformed skin instead, shaded, the triangles of its
//   regions red in a collision, amber in a contact, else neutral; its ellipsoids only with
//   --ellipsoids (translucent). The camera frames the box of every ellipsoid over the whole clip
//   (--camera fixed), or follows a character that travels more than its size (--camera follow,
//   the default for such clips: view::frame_cameras, a centred moving average of its path), so a
//   sequence does not jitter. Words (--labels, the default; --no-labels): the clip name, frame and
//   time, and each pair's names and depth beside its contact point. The colliding frames among
//   those drawn are also tiled into contact-sheet.png, each thumbnail with its frame, time and
//   worst pair.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "anim/check.h"
#include "anim/limits.h"
#include "anim/scene.h"
#include "app/commands.h"
#include "app/render_compare.h"
#include "app/render_options.h"
#include "app/render_pair.h"
#include "core/error.h"
#include "io/junit.h"
#include "io/options.h"
#include "io/output.h"
#include "io/pairs_csv.h"
#include "render/camera.h"
#include "render/image.h"
#include "view/clip_view.h"

namespace ovoid::cli {
namespace {

using view::check_clip;
using view::clip_camera;
using view::ClipFrame;
using view::ClipRun;
using view::frame_scene_of;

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
    ClassifiedPair p = classified_pair(rows[i].a, rows[i].b, kPairOpacity);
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

// --- CLIP|SCENE inputs ---------------------------------------------------------------------------

constexpr int kSheetMaxTiles = 24;
constexpr int kSheetColumns = 6;
constexpr int kThumbnailMaxWidth = 320;  ///< pixels; thumbnails are the frames shrunk to this

/// A whole number >= 0 as the whole of `text`, else a UsageError naming the option.
int parse_frame_number(const std::string& option, const std::string& text,
                       const std::string& expected) {
  const std::optional<long> value = parse_integer(text, 0, 100000000);
  if (!value)
    throw UsageError("option '" + option + "': expected " + expected + " (got '" + text + "')");
  return static_cast<int>(*value);
}

/// The frames asked for: exactly one of --frame N, --all, --frames A:B (A:B inclusive, as in
/// `ovoid check`). last = -1 for --all (the clip's last frame).
struct FrameRange {
  int first = 0, last = -1;
  std::string option;  ///< which option gave it, for messages
};

FrameRange read_frame_range(const ArgParser& parser) {
  const int given = int(parser.has("--frame")) + int(parser.has("--all")) +
                    int(parser.has("--frames")) + int(parser.has("--time"));
  if (given != 1) {
    throw UsageError(
        given == 0 ? "a clip or scene needs one of --frame N, --all, --frames A:B, --time T"
                   : "options '--frame', '--all', '--frames', '--time': give exactly one of them");
  }
  FrameRange range;
  if (parser.has("--time")) {
    range.option = "--time";
    range.first = range.last = 1;  // render_clip sets the rate that puts frame 1 at T
  } else if (parser.has("--all")) {
    range.option = "--all";
  } else if (parser.has("--frame")) {
    range.option = "--frame";
    range.first = range.last =
        parse_frame_number("--frame", parser.value("--frame"), "a frame number >= 0");
  } else {
    range.option = "--frames";
    const std::string text = parser.value("--frames");
    const std::size_t colon = text.find(':');
    const std::string expected = "A:B, frame numbers >= 0, B >= A (inclusive)";
    if (colon == std::string::npos)
      throw UsageError("option '--frames': expected " + expected + " (got '" + text + "')");
    range.first = parse_frame_number("--frames", text.substr(0, colon), expected);
    range.last = parse_frame_number("--frames", text.substr(colon + 1), expected);
    if (range.last < range.first)
      throw UsageError("option '--frames': expected " + expected + " (got '" + text + "')");
  }
  return range;
}

std::string frame_state(const ClipFrame& f) {
  if (f.contacts.empty()) return "free";
  const bool collision = std::any_of(f.contacts.begin(), f.contacts.end(),
                                     [](const anim::FrameContact& c) { return c.collision; });
  return std::string(collision ? "colliding " : "contact ") + std::to_string(f.contacts.size()) +
         (f.contacts.size() == 1 ? " pair" : " pairs");
}

/// Indices of at most `cap` of `count` items, evenly spaced, first and last included, ascending.
std::vector<std::size_t> evenly_spaced(std::size_t count, std::size_t cap) {
  std::vector<std::size_t> picked;
  if (count <= cap) {
    for (std::size_t i = 0; i < count; ++i) picked.push_back(i);
    return picked;
  }
  for (std::size_t k = 0; k < cap; ++k)
    picked.push_back((k * (count - 1) + (cap - 1) / 2) / (cap - 1));
  return picked;
}

/// --labels (the default) or --no-labels: whether words are drawn on the frames and thumbnails.
bool read_labels_flag(const ArgParser& parser) {
  if (parser.has("--labels") && parser.has("--no-labels"))
    throw UsageError("options '--labels', '--no-labels': give at most one of them");
  return !parser.has("--no-labels");
}

/// The pairs of a frame in the --json report.
nlohmann::json contacts_json(const ClipFrame& f, const anim::CheckResult& result) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const anim::FrameContact& c : f.contacts) {
    pairs.push_back(
        {{"a", result.names[c.a]},
         {"b", result.names[c.b]},
         {"relation", to_string(c.relation)},
         {"state", c.collision ? "collision" : "contact"},
         {"scale", c.contact.scale},
         {"depth", c.contact.depth},
         {"contact_point", {c.contact.point.x(), c.contact.point.y(), c.contact.point.z()}},
         {"normal", {c.contact.normal.x(), c.contact.normal.y(), c.contact.normal.z()}}});
  }
  return pairs;
}

int render_clip(const ArgParser& parser, const DrawOptions& draw, const std::string& input,
                const std::optional<CompareOptions>& compare, std::ostream& out) {
  FrameRange range = read_frame_range(parser);
  const bool bones = parser.has("--bones");
  const bool ellipsoids = parser.has("--ellipsoids");
  const std::string out_dir = parser.value("--out");
  double fps_option = 0;
  if (parser.has("--fps")) {
    const std::string text = parser.value("--fps");
    const std::optional<double> value = parse_finite(text);
    if (!value || !(*value > 0))
      throw UsageError("option '--fps': expected a number of frames per second > 0 (got '" + text +
                       "')");
    fps_option = *value;
  }
  const anim::Scene scene = anim::load_scene_or_clip(input);
  if (range.option == "--time") {
    // Any instant T (seconds of clip time): frame 1 at the rate 1 / (T - start) is at T (to
    // within the rounding of start + 1 / (1 / (T - start))), T = start is frame 0.
    if (parser.has("--fps")) throw UsageError("options '--time', '--fps': give one of them");
    const std::string text = parser.value("--time");
    const std::optional<double> value = parse_finite(text);
    const anim::Clip& clip = scene.characters.front().clip_data;
    if (!value || *value < clip.start || *value > clip.start + clip.duration) {
      std::ostringstream span;
      span << clip.start << " to " << clip.start + clip.duration;
      throw UsageError("option '--time': expected a time in seconds from " + span.str() +
                       " (the clip's keys; got '" + text + "')");
    }
    if (*value == clip.start) {
      range.first = range.last = 0;
    } else {
      fps_option = 1 / (*value - clip.start);
    }
  }
  // The rate and frame count `ovoid check` uses (--fps, else the scene's, else the first clip's).
  const double fps = anim::check_frame_rate(scene, fps_option);
  const int clip_frames = anim::check_clip_frames(scene, fps);
  const int last = range.last < 0 ? clip_frames - 1 : range.last;
  if (last >= clip_frames || clip_frames == 0) {
    std::ostringstream fps_text;
    fps_text << fps;
    throw UsageError("option '" + range.option + "': frame " + std::to_string(last) +
                     " is beyond the clip (frames 0:" + std::to_string(clip_frames - 1) + ", " +
                     std::to_string(clip_frames) + " at " + fps_text.str() + " fps)");
  }
  const long long drawn = static_cast<long long>(last) - range.first + 1;
  if (drawn > anim::kMaxRenderFrames) {
    std::ostringstream fps_text;
    fps_text << fps;
    throw UsageError(
        "option '" + range.option + "': " + std::to_string(drawn) + " frames to draw (frames " +
        std::to_string(range.first) + ":" + std::to_string(last) + " at " + fps_text.str() +
        " fps), more than ovoid render draws (" + std::to_string(anim::kMaxRenderFrames) +
        "); lower --fps or choose fewer frames with --frames A:B");
  }
  ClipRun run = check_clip(scene, range.first, last, bones, fps_option);
  const anim::CheckResult& result = run.result;
  std::vector<char> shown(result.names.size(), 1);
  if (parser.has("--only")) {
    std::fill(shown.begin(), shown.end(), 0);
    std::stringstream list(parser.value("--only"));
    std::string name;
    while (std::getline(list, name, ',')) {
      const auto it = std::find(result.names.begin(), result.names.end(), name);
      if (it == result.names.end()) {
        throw UsageError("option '--only': no ellipsoid named '" + name + "' in " + input +
                         " (the names are those of 'ovoid check', e.g. '" + result.names.front() +
                         "')");
      }
      shown[it - result.names.begin()] = 1;
    }
  }
  const double aspect = static_cast<double>(draw.width) / draw.height;
  const view::CameraFraming framing =
      draw.framing
          ? (*draw.framing == "follow" ? view::CameraFraming::Follow : view::CameraFraming::Fixed)
          : view::default_framing(scene, run);
  const std::vector<render::Camera> cameras =
      view::frame_cameras(scene, draw.camera, framing, run, aspect);
  const bool labels = read_labels_flag(parser);
  const std::string title = std::filesystem::path(input).filename().string();

  // The contact sheet's frames, known before drawing: the colliding ones among those drawn.
  std::vector<std::size_t> colliding;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    if (!run.frames[i].contacts.empty()) colliding.push_back(i);
  }
  std::vector<std::size_t> sheet_frames;
  for (std::size_t k : evenly_spaced(colliding.size(), kSheetMaxTiles))
    sheet_frames.push_back(colliding[k]);

  render::Renderer renderer(draw.render);
  make_output_dir(out_dir);
  OutputFile junit_out(compare ? parser.value("--junit") : "");
  std::optional<ImageComparer> comparer;
  if (compare) comparer.emplace(*compare, out_dir, input);
  const std::size_t width = std::max<std::size_t>(5, std::to_string(clip_frames).size());
  const int shrink_by = (draw.width + kThumbnailMaxWidth - 1) / kThumbnailMaxWidth;
  std::vector<render::Image> thumbnails;
  nlohmann::json images = nlohmann::json::array();
  std::ostringstream lines;
  double draw_seconds = 0, png_seconds = 0;
  std::size_t next_tile = 0;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const ClipFrame& f = run.frames[i];
    std::string number = std::to_string(f.frame);
    number.insert(0, width - std::min(width, number.size()), '0');
    const std::string file = "frame-" + number + ".png", path = out_dir + "/" + file;
    const auto t0 = std::chrono::steady_clock::now();
    render::Scene frame_scene =
        frame_scene_of(f, shown, bones, cameras[i], run.marker_length, ellipsoids);
    render::Image image = renderer.render(frame_scene, draw.width, draw.height);
    const render::Image unlabelled = labels ? image : render::Image{};
    if (labels) {
      frame_scene.labels = view::frame_labels(f, result, shown, title, draw.height);
      render::paint_scene_labels(image, frame_scene);
    }
    const auto t1 = std::chrono::steady_clock::now();
    render::write_png(path, image);
    draw_seconds += std::chrono::duration<double>(t1 - t0).count();
    png_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (next_tile < sheet_frames.size() && sheet_frames[next_tile] == i) {
      thumbnails.push_back(render::shrink(labels ? unlabelled : image, shrink_by));
      if (labels) view::label_thumbnail(thumbnails.back(), f, result);
      ++next_tile;
    }
    const std::string state = frame_state(f);
    lines << path << ' ' << state << '\n';
    images.push_back({{"file", path},
                      {"frame", f.frame},
                      {"time", result.time_of(f.frame)},
                      {"state", state.substr(0, state.find(' '))},
                      {"pairs", contacts_json(f, result)}});
    if (comparer)
      images.back()["compare"] = comparer->compare(file, image, "frame " + std::to_string(f.frame),
                                                   std::chrono::duration<double>(t1 - t0).count());
    if ((i + 1) % 100 == 0)
      std::cerr << "ovoid render: frame " << i + 1 << " of " << run.frames.size() << "\n";
  }

  nlohmann::json sheet = nullptr;
  std::string sheet_note;
  if (thumbnails.empty()) {
    sheet_note = "no frame drawn collides: no contact sheet";
  } else {
    render::TileLayout layout;
    layout.columns = kSheetColumns;
    const std::string path = out_dir + "/contact-sheet.png";
    render::write_png(path, render::tile_images(thumbnails, layout));
    const int columns = std::min<int>(kSheetColumns, static_cast<int>(thumbnails.size()));
    nlohmann::json tiles = nlohmann::json::array();
    std::ostringstream list;
    for (std::size_t k = 0; k < sheet_frames.size(); ++k) {
      const int frame = run.frames[sheet_frames[k]].frame;
      tiles.push_back({{"frame", frame},
                       {"row", static_cast<int>(k) / columns},
                       {"column", static_cast<int>(k) % columns}});
      list << (k == 0 ? "" : " ") << frame;
    }
    lines << path << " contact sheet of frames " << list.str() << '\n';
    sheet = {{"file", path}, {"columns", columns}, {"tiles", tiles}};
    if (colliding.size() > sheet_frames.size()) {
      sheet_note = "contact sheet: " + std::to_string(sheet_frames.size()) + " of the " +
                   std::to_string(colliding.size()) + " colliding frames, evenly spaced";
    }
  }

  const bool json_to_stdout = parser.value("--json") == "-";
  if (comparer) lines << comparer->lines();
  if (!json_to_stdout) out << lines.str() << std::flush;
  const double n = static_cast<double>(std::max<std::size_t>(1, run.frames.size()));
  std::ostringstream times;
  times << std::fixed << std::setprecision(1) << 1000 * draw_seconds / n << " ms, PNG "
        << 1000 * png_seconds / n << " ms";
  std::cerr << "ovoid render: " << run.frames.size()
            << (run.frames.size() == 1 ? " frame of " : " frames of ") << input << " ("
            << colliding.size() << " colliding) at " << draw.width << "x" << draw.height
            << " pixels in " << out_dir << "; draw " << times.str() << " a frame ("
            << renderer.description() << ")\n";
  if (!sheet_note.empty()) std::cerr << "ovoid render: " << sheet_note << "\n";
  if (comparer) std::cerr << comparer->summary();
  if (parser.has("--json")) {
    nlohmann::json doc = {{"version", 1},
                                {"command", "render"},
                                {"input", input},
                                {"width", draw.width},
                                {"height", draw.height},
                                {"renderer", renderer.description()},
                                {"fps", result.fps},
                                {"clip_frames", clip_frames},
                                {"first_frame", range.first},
                                {"last_frame", last},
                                {"ellipsoids", result.names},
                                {"images", images},
                                {"contact_sheet", sheet},
                                {"camera", view::to_string(framing)},
                                {"labels", labels}};
    if (comparer) doc["compare"] = comparer->json();
    write_text(parser.value("--json"), doc.dump(2) + "\n");
  }
  if (!comparer) return 0;
  junit_out.write(junit_xml({comparer->junit()}));
  return comparer->all_match() ? 0 : 1;
}

}  // namespace

int run_render_to(const Args& args, std::ostream& out) {
  ArgParser parser(
      "render",
      "INPUT --out DIR [--frame N | --all | --frames A:B] [--size WxH] [--camera NAME] "
      "[--labels|--no-labels] [--fps F] [--bones] [--ellipsoids] [--only NAMES] [--json PATH] "
      "[--compare REFDIR [--pixel-tolerance N] [--max-differing F] [--junit PATH]]",
      "Draws INPUT as PNG images into DIR. INPUT is either\n"
      "- a pair CSV as read by 'ovoid classify' (header " +
          pairs_csv_header() +
          "):\n"
          "  one image pair-NNN.png per pair, the ellipsoids coloured by the certified relation\n"
          "  (blue separated, amber touching, red overlapping), the contact point with its\n"
          "  normal, and the separating plane of separated pairs; or\n"
          "- a clip or scene as read by 'ovoid check' (.bvh .gltf .glb .fbx .dae .x .ase, or a\n"
          "  scene .json) with one of --frame N, --all, --frames A:B (0-based, A:B inclusive as\n"
          "  in check): frame-NNNNN.png per frame, every ellipsoid coloured by its state in\n"
          "  that frame as 'ovoid check' reports it (red colliding, amber touching, blue free),\n"
          "  the contact points and normals of the colliding pairs, the clip name, frame and\n"
          "  time and the colliding pairs' names written on it (--no-labels: no words), a\n"
          "  camera framing the whole clip or following a travelling character (a skinned\n"
          "  character is drawn as its deformed skin, the triangles of its colliding regions\n"
          "  red, of touching ones amber, the rest grey; --ellipsoids adds its ellipsoids,\n"
          "  translucent); and contact-sheet.png, the colliding frames\n"
          "  among those drawn as thumbnails (at most 24, evenly spaced), row by row in frame\n"
          "  order.\n"
          "Prints 'FILE STATE' per image on stdout. The whole input is validated before\n"
          "anything is drawn.\n"
          "--compare REFDIR: each image is compared with the same-named PNG in REFDIR (a\n"
          "pixel differs when a channel is more than N levels off; an image matches when at\n"
          "most the fraction F of its pixels differ: the rule of ovoid's golden-image tests);\n"
          "a differing image gets DIR/diff-NNNNN.png (the reference dimmed, differences\n"
          "magenta) and a line on stdout, as does a missing reference.\n"
          "Exit 0: drawn (and with --compare, every image matches); 1: with --compare, an\n"
          "image differs or its reference is missing; 2: error.");
  parser.option("--out", "DIR", "output folder (created; required)");
  parser.option("--frame", "N", "clip: draw frame N (0-based)");
  parser.flag("--all", "clip: draw every frame");
  parser.option("--frames", "A:B", "clip: draw frames A to B (0-based, inclusive)");
  parser.option("--time", "T",
                "clip: draw the instant T (seconds of clip time), also between frames (e.g. a "
                "between-frames contact at its deepest_time)");
  parser.option("--fps", "F", "clip: sample at F frames per second, as 'ovoid check --fps'");
  parser.flag("--bones", "clip: also draw the bones as lines (ellipsoids translucent)");
  parser.flag("--ellipsoids", "clip: also draw a skinned character's ellipsoids (translucent)");
  parser.option("--only", "NAMES",
                "clip: draw only these ellipsoids (comma-separated, as named by check)");
  parser.flag("--labels",
              "clip: write the clip name, frame and time, and the colliding pairs' names beside "
              "their contact points on each frame and thumbnail (the default)");
  parser.flag("--no-labels", "clip: draw no words");
  parser.option("--json", "PATH", "also write the list of images as JSON ('-' for stdout)");
  declare_compare_options(parser);
  declare_draw_options(parser, 800, 600,
                       "the scene's camera, else iso; a clip whose character travels more "
                       "than its size is followed (follow), others framed once (fixed)");
  parser.positional("INPUT", 1, 1);
  if (!parser.parse(args, out)) return 0;
  if (!parser.has("--out")) throw UsageError("missing --out DIR (see 'ovoid render --help')");
  const DrawOptions draw = read_draw_options(parser, 800, 600);
  const std::string input = parser.positionals().front(), out_dir = parser.value("--out");
  const std::optional<CompareOptions> compare = read_compare_options(parser, out_dir);

  std::vector<NamedScene> scenes;
  if (ends_with(input, ".csv") || input == "-") {
    for (const char* clip_only : {"--frame", "--all", "--frames", "--time", "--fps", "--bones",
                                  "--ellipsoids", "--only", "--labels", "--no-labels"}) {
      if (parser.has(clip_only))
        throw UsageError(std::string("option '") + clip_only + "': only for a clip or scene");
    }
    if (draw.framing) throw UsageError("option '--camera': follow and fixed are for a clip");
    scenes = scenes_from_pairs_csv(input);
  } else {
    return render_clip(parser, draw, input, compare, out);
  }

  render::Renderer renderer(draw.render);
  make_output_dir(out_dir);
  OutputFile junit_out(compare ? parser.value("--junit") : "");
  std::optional<ImageComparer> comparer;
  if (compare) comparer.emplace(*compare, out_dir, input);
  const render::CameraPreset preset = draw.camera.value_or(render::CameraPreset::Iso);
  const double aspect = static_cast<double>(draw.width) / draw.height;
  nlohmann::json images = nlohmann::json::array();
  std::ostringstream lines;
  for (NamedScene& s : scenes) {
    if (!s.scene.camera || draw.camera)
      s.scene.camera = render::frame_scene(s.scene, preset, aspect);
    const std::string path = out_dir + "/" + s.file;
    const auto t0 = std::chrono::steady_clock::now();
    const render::Image image = renderer.render(s.scene, draw.width, draw.height);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    render::write_png(path, image);
    lines << path << ' ' << s.summary << '\n';
    s.json["file"] = path;
    if (comparer) s.json["compare"] = comparer->compare(s.file, image, s.file, seconds);
    images.push_back(s.json);
  }
  const bool json_to_stdout = parser.value("--json") == "-";
  if (comparer) lines << comparer->lines();
  if (!json_to_stdout) out << lines.str() << std::flush;
  std::cerr << "ovoid render: " << scenes.size() << " images of " << draw.width << "x"
            << draw.height << " pixels in " << out_dir << " (" << renderer.description() << ")\n";
  if (comparer) std::cerr << comparer->summary();
  if (parser.has("--json")) {
    nlohmann::json doc = {{"version", 1},          {"command", "render"},
                          {"input", input},        {"width", draw.width},
                          {"height", draw.height}, {"renderer", renderer.description()},
                          {"images", images}};
    if (comparer) doc["compare"] = comparer->json();
    write_text(parser.value("--json"), doc.dump(2) + "\n");
  }
  if (!comparer) return 0;
  junit_out.write(junit_xml({comparer->junit()}));
  return comparer->all_match() ? 0 : 1;
}

int run_render(const Args& args) {
  return run_render_to(args, std::cout);
}

}  // namespace ovoid::cli
