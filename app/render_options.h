// Options shared by the commands that draw (`ovoid render`, `ovoid figures`): image size, camera
// preset, supersampling and the GL context provider, declared on an ArgParser and read back.
#pragma once

#include <optional>
#include <string>

#include "io/options.h"
#include "render/camera.h"
#include "render/renderer.h"

namespace ovoid::cli {

struct DrawOptions {
  int width;
  int height;
  std::optional<render::CameraPreset> camera;  ///< absent: each scene's own choice
  /// "follow" or "fixed" from --camera (clips only, `ovoid render`); absent: the clip's default.
  std::optional<std::string> framing;
  render::RenderOptions render;
};

/// Declares --size WxH, --camera NAME, --supersample S and --context osmesa|egl.
/// camera_default says what happens without --camera (for the help text).
void declare_draw_options(ArgParser& parser, int default_width, int default_height,
                          const std::string& camera_default);

/// Reads them back; a malformed value is a UsageError naming the option. --camera takes a preset,
/// "follow" or "fixed", or a framing and a preset joined by a comma ("follow,side").
DrawOptions read_draw_options(const ArgParser& parser, int default_width, int default_height);

/// Creates the output folder (and parents); throws InputError naming it on failure.
void make_output_dir(const std::string& dir);

}  // namespace ovoid::cli
