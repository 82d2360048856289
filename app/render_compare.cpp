#include "app/render_compare.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/error.h"

namespace ovoid::cli {
namespace {

namespace fs = std::filesystem;

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f %%", 100 * fraction);
  return buffer;
}

std::string diff_name(const std::string& file) {
  const std::string prefix = "frame-";
  return "diff-" + (file.rfind(prefix, 0) == 0 ? file.substr(prefix.size()) : file);
}

std::string rule_text(const render::ImageTolerance& t) {
  return "a pixel differs beyond " + std::to_string(t.channel_levels) +
         " levels in a channel, at most " + percent(t.max_differing_fraction) + " of pixels may";
}

}  // namespace

void declare_compare_options(ArgParser& parser) {
  parser.option("--compare", "REFDIR",
                "compare each image with the same-named PNG in REFDIR; exit 1 when one differs "
                "or is missing (diff images DIR/diff-NNNNN.png)");
  const render::ImageTolerance defaults;
  parser.option("--pixel-tolerance", "N",
                "with --compare: a pixel differs when a channel is more than N levels (0..255) "
                "off (default " +
                    std::to_string(defaults.channel_levels) + ")");
  std::ostringstream fraction;
  fraction << defaults.max_differing_fraction;
  parser.option("--max-differing", "F",
                "with --compare: an image matches when at most the fraction F (0..1) of its "
                "pixels differ (default " +
                    fraction.str() + ")");
  parser.option("--junit", "PATH", "with --compare: write a JUnit XML report, a case per image");
}

std::optional<CompareOptions> read_compare_options(const ArgParser& parser,
                                                   const std::string& out_dir) {
  if (!parser.has("--compare")) {
    for (const char* option : {"--pixel-tolerance", "--max-differing", "--junit"}) {
      if (parser.has(option)) throw option_error(option, "only with --compare REFDIR");
    }
    return std::nullopt;
  }
  CompareOptions o;
  o.reference_dir = parser.required("--compare");
  if (!fs::is_directory(o.reference_dir))
    throw option_error("--compare", "no such folder of reference images", o.reference_dir);
  std::error_code ec;
  if (fs::exists(out_dir) && fs::equivalent(out_dir, o.reference_dir, ec)) {
    throw option_error("--compare",
                       "the reference folder is the output folder (the references would be "
                       "overwritten)",
                       o.reference_dir);
  }
  if (parser.has("--pixel-tolerance")) {
    const std::optional<long> n = parse_integer(parser.value("--pixel-tolerance"), 0, 255);
    if (!n)
      throw option_error("--pixel-tolerance", "expected a whole number of levels in 0..255",
                         parser.value("--pixel-tolerance"));
    o.tolerance.channel_levels = static_cast<int>(*n);
  }
  if (parser.has("--max-differing")) {
    const std::optional<double> f = parse_finite(parser.value("--max-differing"));
    if (!f || *f < 0 || *f > 1)
      throw option_error("--max-differing", "expected a fraction of the pixels in 0..1",
                         parser.value("--max-differing"));
    o.tolerance.max_differing_fraction = *f;
  }
  return o;
}

ImageComparer::ImageComparer(CompareOptions options, std::string out_dir, std::string input)
    : options_(std::move(options)), out_dir_(std::move(out_dir)), input_(std::move(input)) {}

nlohmann::json ImageComparer::compare(const std::string& file, const render::Image& image,
                                      const std::string& label, double seconds) {
  const std::string reference = (fs::path(options_.reference_dir) / file).string();
  const std::string diff_path = (fs::path(out_dir_) / diff_name(file)).string();
  ++compared_;
  JUnitCase c{
      "ovoid.render." + fs::path(input_).filename().string(), file, seconds, false, "", "", ""};
  nlohmann::json entry = {{"reference", reference}};
  std::error_code ec;
  if (!fs::exists(reference)) {
    ++missing_;
    lines_ += label + ": missing reference " + reference + "\n";
    entry["status"] = "missing";
    entry["diff"] = nullptr;
    c.failed = true;
    c.failure_type = "missing-reference";
    c.failure_message = label + ": no reference image " + reference;
    c.failure_text = c.failure_message;
    fs::remove(diff_path, ec);
    cases_.push_back(c);
    return entry;
  }
  const render::ImageComparison result =
      render::compare_images(image, render::read_png(reference), options_.tolerance);
  entry["same_size"] = result.same_size;
  entry["differing_pixels"] = result.differing_pixels;
  entry["differing_fraction"] = result.differing_fraction;
  entry["max_channel_difference"] = result.max_channel_difference;
  if (result.matches) {
    entry["status"] = "match";
    entry["diff"] = nullptr;
    fs::remove(diff_path, ec);
    cases_.push_back(c);
    return entry;
  }
  ++differing_;
  render::write_png(diff_path, result.diff);
  entry["status"] = "differs";
  entry["diff"] = diff_path;
  std::ostringstream line;
  if (!result.same_size) {
    line << label << ": differs: size " << image.width << "x" << image.height
         << " pixels, the reference's is not; diff " << diff_path;
  } else {
    line << label << ": differs: " << percent(result.differing_fraction) << " of pixels ("
         << result.differing_pixels << ") beyond " << options_.tolerance.channel_levels
         << " levels (at most " << percent(options_.tolerance.max_differing_fraction)
         << " may), largest difference " << result.max_channel_difference << " levels; diff "
         << diff_path;
  }
  lines_ += line.str() + "\n";
  c.failed = true;
  c.failure_type = "image-differs";
  c.failure_message = line.str();
  c.failure_text = "rendered " + (fs::path(out_dir_) / file).string() + "\nreference " + reference +
                   "\ndiff " + diff_path + "\n";
  cases_.push_back(c);
  return entry;
}

std::string ImageComparer::summary() const {
  std::ostringstream s;
  s << "ovoid render: compared " << compared_ << (compared_ == 1 ? " image" : " images") << " with "
    << options_.reference_dir << ": " << compared_ - differing_ - missing_ << " match, "
    << differing_ << " differ, " << missing_
    << (missing_ == 1 ? " missing reference" : " missing references") << " ("
    << rule_text(options_.tolerance) << ")\n";
  return s.str();
}

nlohmann::json ImageComparer::json() const {
  return {{"reference_dir", options_.reference_dir},
          {"pixel_tolerance", options_.tolerance.channel_levels},
          {"max_differing", options_.tolerance.max_differing_fraction},
          {"compared", compared_},
          {"matching", compared_ - differing_ - missing_},
          {"differing", differing_},
          {"missing", missing_}};
}

JUnitSuite ImageComparer::junit() const {
  return {"ovoid render --compare " + input_, cases_};
}

}  // namespace ovoid::cli
