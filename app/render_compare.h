// `ovoid render --compare REFDIR`: each image render writes is compared with the same-named PNG in
// REFDIR under render::ImageTolerance (the golden tests' rule, one implementation), a differing
// one gets DIR/diff-NAME.png (render::ImageComparison::diff: the reference dimmed, the differing
// pixels magenta), and the run's figures go to stdout, --json and --junit.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/junit.h"
#include "io/options.h"
#include "render/image.h"

namespace ovoid::cli {

struct CompareOptions {
  std::string reference_dir;
  render::ImageTolerance tolerance;
};

/// Declares --compare REFDIR, --pixel-tolerance N, --max-differing F and --junit PATH.
void declare_compare_options(ArgParser& parser);

/// Reads them back (nullopt without --compare); a bad value, tolerance options or --junit without
/// --compare, a missing REFDIR or REFDIR the same folder as out_dir are UsageErrors naming the
/// option.
std::optional<CompareOptions> read_compare_options(const ArgParser& parser,
                                                   const std::string& out_dir);

/// The comparisons of one render run, image by image.
class ImageComparer {
 public:
  ImageComparer(CompareOptions options, std::string out_dir, std::string input);

  /// Compares `image`, written as out_dir/file, with reference_dir/file; `label` names it in
  /// messages ("frame 12"); seconds, the time drawing it took, is its JUnit case's. Writes
  /// out_dir/diff-NAME.png for a differing image (NAME: file without its "frame-" prefix) and
  /// removes a stale one for a matching image. Returns the image's "compare" entry for the --json
  /// report. Throws InputError for an unreadable reference.
  nlohmann::json compare(const std::string& file, const render::Image& image,
                         const std::string& label, double seconds);

  /// One line per differing or missing image (stdout).
  std::string lines() const { return lines_; }
  /// "compared with REFDIR: N images, M differ, K missing references (...)" (stderr).
  std::string summary() const;
  /// The run's figures for the --json report.
  nlohmann::json json() const;
  /// The JUnit suite: one case per image.
  JUnitSuite junit() const;
  bool all_match() const { return differing_ == 0 && missing_ == 0; }

 private:
  CompareOptions options_;
  std::string out_dir_, input_, lines_;
  int compared_ = 0, differing_ = 0, missing_ = 0;
  std::vector<JUnitCase> cases_;
};

}  // namespace ovoid::cli
