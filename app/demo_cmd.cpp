// ovoid demo [--out DIR] — the built-in demonstration.
//
// Part 1, the classifier: classifies the shipped sample of pairs (assets/pairs/demo_pairs.csv,
// made by assets/pairs/make_demo_pairs.cpp) with the certified classifier and with each thesis
// variant, prints the certified words on stdout and a comparison on stderr, writes DIR/classify.txt
// and DIR/classify.json, and exits 0 when the certified answers are the expected ones
// (assets/pairs/demo_pairs.expected, labelled by the exact oracle).
// Part 2, animation: checks the shipped humanoid clips (assets/clips/demo_*.json, made with their
// expected results by assets/clips/make_demo_clips.cpp, which computes the colliding frames in
// closed form): an arm swing whose right forearm enters the torso, a clap, a clean walk. Prints
// each summary on stderr, writes DIR/<clip>.txt and DIR/<clip>.json, and compares the colliding
// pairs and their frame intervals with assets/clips/demo_expected.json.
// Part 3, a picture: draws the colliding frames of the clap with `ovoid render` into DIR/clap/
// (frame-NNNNN.png and contact-sheet.png, 320x400, front view) and prints their paths on stderr.
// Part 4, a skinned character: checks assets/skinned/demo_reach.glb (made with its expected
// results by assets/skinned/make_demo_reach.cpp, in closed form on the capsules it is meshed
// from) on its deformed skin, prints its report, writes DIR/demo_reach.txt and .json, compares
// its colliding pairs and frames with assets/skinned/demo_reach_expected.json, and draws its
// deepest colliding frame into DIR/reach/ (400x400, through assets/skinned/demo_reach.json,
// which adds a camera: the skin shaded, the colliding regions red).
// Part 5, the review page: DIR/report/index.html (view/report_page.h) for the three clips, as
// `ovoid check --html` writes it; its path printed on stderr.
// Exit 0 when every part gives the expected results, 1 otherwise.
#include <algorithm>
#include <array>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "anim/check.h"
#include "anim/report.h"
#include "anim/scene.h"
#include "app/assets.h"
#include "app/commands.h"
#include "core/classify.h"
#include "core/error.h"
#include "io/options.h"
#include "io/output.h"
#include "io/pairs_csv.h"
#include "render/context.h"
#include "view/report_page.h"

namespace ovoid::cli {
namespace {

std::vector<std::string> read_words(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error(path, 0, "", "cannot open");
  std::vector<std::string> words;
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

/// The expected results of the demo clips (assets/clips/demo_expected.json, written by
/// make_demo_clips): {"clips": {CLIP: [{"a", "b", "intervals"}, ...]}}. Read and checked before
/// the demo prints anything; a file that is not that is an InputError naming it.
nlohmann::json read_expected_clips(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw input_error(path, 0, "", "cannot open");
  nlohmann::json expected;
  try {
    expected = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw input_error(path, 0, "", std::string("not valid JSON (") + e.what() + ")");
  }
  if (!expected.is_object() || !expected.contains("clips") || !expected["clips"].is_object())
    throw input_error(path, 0, "clips", "expected an object of clip names");
  for (auto it = expected["clips"].begin(); it != expected["clips"].end(); ++it) {
    if (!it.value().is_array())
      throw input_error(path, 0, "clips." + it.key(), "expected an array of colliding pairs");
  }
  return expected["clips"];
}

/// The pairs of a check that meet at some frame, collisions and contacts together, with their
/// merged frame intervals: [{"a", "b", "intervals"}, ...] sorted by names, as the expected files
/// give them.
nlohmann::json meeting_pairs(const anim::CheckResult& result) {
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<int, int>>> meeting;
  for (const auto* list : {&result.collisions, &result.contacts}) {
    for (const anim::PairSummary& p : *list) {
      auto& v = meeting[{result.names[p.a], result.names[p.b]}];
      v.insert(v.end(), p.intervals.begin(), p.intervals.end());
    }
  }
  nlohmann::json got = nlohmann::json::array();
  for (auto& [names, v] : meeting) {
    std::sort(v.begin(), v.end());
    nlohmann::json intervals = nlohmann::json::array();
    for (const auto& [first, last] : v) {
      if (!intervals.empty() && intervals.back()[1].get<int>() + 1 >= first) {
        intervals.back()[1] = std::max(intervals.back()[1].get<int>(), last);
      } else {
        intervals.push_back({first, last});
      }
    }
    got.push_back({{"a", names.first}, {"b", names.second}, {"intervals", intervals}});
  }
  return got;
}

/// Checks the demo clips; returns the number whose collisions differ from the expected ones.
int run_animation_demo(const std::string& out_dir, const nlohmann::json& expected_clips) {
  const std::string clips = assets_dir() + "/clips";
  int wrong = 0;
  for (auto it = expected_clips.begin(); it != expected_clips.end(); ++it) {
    const std::string scene_path = clips + "/" + it.key() + ".json";
    const anim::CheckResult result = anim::check_scene(anim::load_scene(scene_path), {});
    const std::string text = anim::report_text(result, scene_path, 0.0);
    write_text(out_dir + "/" + it.key() + ".txt", text);
    write_text(out_dir + "/" + it.key() + ".json",
               anim::report_json(result, scene_path, 0.0).dump(2) + "\n");
    // The generator's closed form gives the frames where the ellipsoids meet: a pair's
    // collision and contact frames together.
    const nlohmann::json got = meeting_pairs(result);
    const bool same = got == it.value();
    std::cerr << "\n" << text;
    std::cerr << "  " << (same ? "as expected" : "DIFFERENT from the expected") << " ("
              << it.value().size()
              << (it.value().size() == 1 ? " meeting pair" : " meeting pairs")
              << " computed in closed form by make_demo_clips)\n";
    if (!same) {
      std::cerr << "  expected: " << it.value().dump() << "\n  got:      " << got.dump() << "\n";
      ++wrong;
    }
  }
  return wrong;
}

/// Draws the colliding frames of the clap (part 3) with `ovoid render`; the paths go to stderr.
void render_clap(const std::string& out_dir) {
  const std::string clap = assets_dir() + "/clips/demo_clap.json";
  const anim::CheckResult result = anim::check_scene(anim::load_scene(clap), {});
  if (result.collisions.empty() && result.contacts.empty()) return;
  int first = result.last_frame, last = result.first_frame;
  for (const anim::PairSummary& p : result.contacts) {
    first = std::min(first, p.intervals.front().first);
    last = std::max(last, p.intervals.back().second);
  }
  for (const anim::PairSummary& p : result.collisions) {
    first = std::min(first, p.intervals.front().first);
    last = std::max(last, p.intervals.back().second);
  }
  std::cerr << "\novoid demo: the colliding frames of the clap, drawn by 'ovoid render " << clap
            << " --frames " << first << ":" << last << "':\n";
  try {
    run_render_to({clap, "--frames", std::to_string(first) + ":" + std::to_string(last), "--out",
                   out_dir + "/clap", "--size", "320x400", "--camera", "front"},
                  std::cerr);
  } catch (const render::RenderError& e) {
    // No OpenGL here: the checks above stand; say why there is no picture.
    std::cerr << "ovoid demo: could not draw the clap (" << e.what() << ")\n";
  }
}

/// Part 4, the skinned character (assets/skinned/demo_reach.glb, made with its expected results
/// by assets/skinned/make_demo_reach.cpp in closed form): checked on its deformed skin as `ovoid
/// check` checks it, its report printed and written (DIR/demo_reach.txt, .json), its pairs and
/// frames compared with assets/skinned/demo_reach_expected.json, and its deepest colliding frame
/// drawn (DIR/reach/frame-NNNNN.png: the skin shaded, the colliding regions red). Returns 1 when
/// the pairs differ from the expected ones or a pair was not decided on the skin, else 0.
int run_skin_demo(const std::string& out_dir, const nlohmann::json& expected_clips) {
  const std::string path = assets_dir() + "/skinned/demo_reach.glb";
  const anim::CheckResult result = anim::check_scene(anim::scenes_from_clip(path, "").front(), {});
  const std::string text = anim::report_text(result, path, 0.0);
  write_text(out_dir + "/demo_reach.txt", text);
  write_text(out_dir + "/demo_reach.json", anim::report_json(result, path, 0.0).dump(2) + "\n");
  const nlohmann::json got = meeting_pairs(result);
  const nlohmann::json& expected = expected_clips.contains("demo_reach")
                                       ? expected_clips["demo_reach"]
                                       : nlohmann::json::array();
  bool on_skin = true;
  for (const auto* list : {&result.collisions, &result.contacts})
    for (const anim::PairSummary& p : *list) on_skin = on_skin && p.skin;
  const bool same = got == expected && on_skin;
  std::cerr << "\novoid demo: the skinned character " << path << " (" << result.frames
            << " frames), checked on its deformed skin:\n"
            << text;
  std::cerr << "  " << (same ? "as expected" : "DIFFERENT from the expected") << " ("
            << expected.size() << (expected.size() == 1 ? " meeting pair" : " meeting pairs")
            << " computed in closed form by make_demo_reach" << (on_skin ? "" : "; not on the skin")
            << ")\n";
  if (!same)
    std::cerr << "  expected: " << expected.dump() << "\n  got:      " << got.dump() << "\n";
  // The deepest colliding frame of the deepest pair.
  const anim::PairSummary* deepest = nullptr;
  for (const anim::PairSummary& p : result.collisions)
    if (deepest == nullptr || p.max_depth > deepest->max_depth) deepest = &p;
  if (deepest != nullptr) {
    // Drawn through the scene file beside the character, which only adds a camera close on the
    // chest (the presets frame the whole clip, arms spread).
    const std::string scene = assets_dir() + "/skinned/demo_reach.json";
    const std::string frame = std::to_string(deepest->deepest_frame);
    std::cerr << "\novoid demo: the deepest colliding frame of the skinned character, drawn by "
                 "'ovoid render "
              << scene << " --frame " << frame << "':\n";
    try {
      run_render_to({scene, "--frame", frame, "--out", out_dir + "/reach", "--size", "400x400"},
                    std::cerr);
    } catch (const render::RenderError& e) {
      std::cerr << "ovoid demo: could not draw the skinned character (" << e.what() << ")\n";
    }
  }
  return same ? 0 : 1;
}

/// Part 5, the review page of the demo clips (view/report_page.h) in DIR/report/; its path on
/// stderr. Without OpenGL the page has no pictures and says so.
void write_demo_page(const std::string& out_dir, const nlohmann::json& expected_clips) {
  std::vector<anim::Scene> scenes;
  std::vector<std::string> paths;
  for (auto it = expected_clips.begin(); it != expected_clips.end(); ++it) {
    paths.push_back(assets_dir() + "/clips/" + it.key() + ".json");
    scenes.push_back(anim::load_scene(paths.back()));
  }
  std::vector<view::ReportSection> sections;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    sections.push_back(
        {anim::report_json(anim::check_scene(scenes[i], {}), paths[i], 0.0), &scenes[i], {}});
  }
  view::ReportPageOptions options;
  options.title = "ovoid demo: the shipped clips";
  view::ReportPage page;
  const std::string dir = out_dir + "/report";
  try {
    page = view::write_report_page(dir, sections, options);
  } catch (const render::RenderError& e) {
    std::cerr << "ovoid demo: no pictures on the report page (" << e.what() << ")\n";
    options.pictures = false;
    page = view::write_report_page(dir, sections, options);
  }
  std::cerr << "\novoid demo: report page " << page.index << "\n";
}

}  // namespace

int run_demo(const Args& args) {
  ArgParser parser(
      "demo", "[--out DIR]",
      "Runs the built-in demonstration: classifies the shipped sample of ellipsoid pairs\n"
      "(near-tangent, touching, nested, needle-thin, far from the origin) with the certified\n"
      "test and the thesis's four plain-double variants, and compares them with the exact\n"
      "answers; then checks the shipped humanoid clips (an arm swing into the torso, a\n"
      "clap, a clean walk) and compares their colliding frames with the ones computed in\n"
      "closed form by assets/clips/make_demo_clips.cpp; then draws the colliding frames of\n"
      "the clap (DIR/clap/frame-NNNNN.png, contact-sheet.png); then checks the shipped\n"
      "skinned character (assets/skinned/demo_reach.glb: the right forearm reaches into the\n"
      "chest) on its deformed skin, compares its colliding frames with the ones computed in\n"
      "closed form by assets/skinned/make_demo_reach.cpp and draws its deepest colliding\n"
      "frame (DIR/reach/frame-NNNNN.png). Exit 0 when all are as expected.");
  parser.option("--out", "DIR", "where to write the results (default output/demo)");
  if (!parser.parse(args, std::cout)) return 0;
  const std::string out_dir = parser.value("--out", "output/demo");

  const std::string pairs_path = assets_dir() + "/pairs/demo_pairs.csv";
  const std::vector<PairRow> rows = read_pairs_csv(pairs_path);
  const std::vector<std::string> expected = read_words(assets_dir() + "/pairs/demo_pairs.expected");
  if (expected.size() != rows.size()) {
    throw input_error(pairs_path, 0, "",
                      std::to_string(rows.size()) + " pairs but " +
                          std::to_string(expected.size()) + " expected labels");
  }
  const nlohmann::json expected_clips =
      read_expected_clips(assets_dir() + "/clips/demo_expected.json");
  const nlohmann::json expected_skin =
      read_expected_clips(assets_dir() + "/skinned/demo_reach_expected.json");
  // The output folder is made and known writable before anything is printed.
  prepare_output_dir(out_dir);

  std::array<int, kMethodCount> wrong{};
  std::ostringstream words;
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    const ClassifyResult certified = classify(rows[i].a, rows[i].b);
    nlohmann::json entry = {{"line", rows[i].line},
                            {"expected", expected[i]},
                            {"decided_by", to_string(certified.decided_by)}};
    for (int m = 0; m < kMethodCount; ++m) {
      const Relation r =
          m == 0 ? certified.relation : classify_with(static_cast<Method>(m), rows[i].a, rows[i].b);
      entry[to_string(static_cast<Method>(m))] = to_string(r);
      if (expected[i] != to_string(r)) ++wrong[m];
    }
    pairs.push_back(entry);
    words << to_string(certified.relation) << '\n';
  }
  std::cout << words.str() << std::flush;
  write_text(out_dir + "/classify.txt", words.str());
  nlohmann::json doc = {{"version", 1}, {"command", "demo"}, {"pairs", pairs}};
  write_text(out_dir + "/classify.json", doc.dump(2) + "\n");

  std::cerr << "ovoid demo: " << rows.size() << " pairs from " << pairs_path << "\n";
  for (int m = 0; m < kMethodCount; ++m) {
    std::string name = to_string(static_cast<Method>(m));
    name.resize(22, ' ');
    std::cerr << "  " << name << (rows.size() - wrong[m]) << " of " << rows.size() << " right\n";
  }
  std::cerr << "  results in " << out_dir << "/classify.txt and classify.json\n";
  const int clips_wrong = run_animation_demo(out_dir, expected_clips);
  std::cerr << "\n  clip reports in " << out_dir << "/demo_*.txt and demo_*.json\n";
  render_clap(out_dir);
  const int skin_wrong = run_skin_demo(out_dir, expected_skin);
  write_demo_page(out_dir, expected_clips);
  if (wrong[0] != 0) {
    std::cerr << "ovoid demo: the certified answers differ from the expected ones\n";
    return 1;
  }
  if (clips_wrong != 0) {
    std::cerr << "ovoid demo: " << clips_wrong << " clips differ from their expected results\n";
    return 1;
  }
  if (skin_wrong != 0) {
    std::cerr << "ovoid demo: the skinned character differs from its expected results\n";
    return 1;
  }
  return 0;
}

}  // namespace ovoid::cli
