#include "app/render_options.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace ovoid::cli {
namespace {

int parse_positive(const std::string& text, const std::string& option, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < 1 || v > 8192) {
    throw UsageError("option '" + option + "': '" + value +
                     "' is not a whole number of pixels in 1..8192");
  }
  return static_cast<int>(v);
}

/// --camera: a preset, a framing (follow, fixed) or both joined by a comma.
void read_camera(const std::string& value, DrawOptions& o) {
  std::string rest = value;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string token = rest.substr(0, comma);
    if (token == "follow" || token == "fixed") {
      if (o.framing) throw UsageError("option '--camera': two framings in '" + value + "'");
      o.framing = token;
    } else {
      if (o.camera) throw UsageError("option '--camera': two presets in '" + value + "'");
      o.camera = render::parse_camera_preset(token);
      if (!o.camera) {
        throw UsageError("option '--camera': unknown preset '" + token + "' (" +
                         render::camera_preset_names() + "; for a clip also follow or fixed)");
      }
    }
    if (comma == std::string::npos) break;
    rest = rest.substr(comma + 1);
  }
}

}  // namespace

void declare_draw_options(ArgParser& parser, int default_width, int default_height,
                          const std::string& camera_default) {
  parser.option("--size", "WxH",
                "image size in pixels (default " + std::to_string(default_width) + "x" +
                    std::to_string(default_height) + ")");
  parser.option("--camera", "NAME",
                std::string("camera preset: ") + render::camera_preset_names() +
                    "; for a clip also follow or fixed, or both as in follow,side (default " +
                    camera_default + ")");
  parser.option("--supersample", "S", "S x S samples per pixel, 1..4 (default 2)");
  parser.option("--context", "NAME",
                "OpenGL context: osmesa or egl (default $OVOID_GL_CONTEXT, else osmesa)");
}

DrawOptions read_draw_options(const ArgParser& parser, int default_width, int default_height) {
  DrawOptions o{default_width, default_height, std::nullopt, std::nullopt, {}};
  if (parser.has("--size")) {
    const std::string size = parser.value("--size");
    const std::size_t x = size.find('x');
    if (x == std::string::npos)
      throw UsageError("option '--size': '" + size + "' is not WxH (e.g. 800x600)");
    o.width = parse_positive(size.substr(0, x), "--size", size);
    o.height = parse_positive(size.substr(x + 1), "--size", size);
  }
  if (parser.has("--camera")) read_camera(parser.value("--camera"), o);
  if (parser.has("--supersample")) {
    const std::string s = parser.value("--supersample");
    if (s.size() != 1 || s[0] < '1' || s[0] > '4')
      throw UsageError("option '--supersample': '" + s + "' is not 1..4");
    o.render.supersample = s[0] - '0';
  }
  if (parser.has("--context")) {
    o.render.provider = render::parse_context_provider(parser.value("--context"));
    if (!o.render.provider) {
      throw UsageError("option '--context': unknown provider '" + parser.value("--context") +
                       "' (osmesa, egl)");
    }
  }
  return o;
}

void make_output_dir(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw InputError(dir + ": cannot create the output folder (" + error.message() + ")");
  }
}

}  // namespace ovoid::cli
