#include "render/text.h"

#include <stb_truetype.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.h"

#ifndef OVOID_FONT_FILE
#define OVOID_FONT_FILE ""
#endif

namespace ovoid::render {
namespace {

/// The code points of UTF-8 text; a malformed byte reads as U+FFFD (the font's .notdef glyph).
std::vector<int> code_points(const std::string& text) {
  std::vector<int> out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int length = c < 0x80           ? 1
                 : (c >> 5) == 0x6  ? 2
                 : (c >> 4) == 0xE  ? 3
                 : (c >> 3) == 0x1E ? 4
                                    : 0;
    if (length == 0 || i + length > text.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    int code = length == 1 ? c : c & (0x7F >> length);
    bool ok = true;
    for (int k = 1; k < length; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      ok = ok && (d >> 6) == 0x2;
      code = (code << 6) | (d & 0x3F);
    }
    out.push_back(ok ? code : 0xFFFD);
    i += ok ? length : 1;
  }
  return out;
}

std::uint8_t blend(std::uint8_t under, std::uint8_t over, int alpha) {
  return static_cast<std::uint8_t>((under * (255 - alpha) + over * alpha + 127) / 255);
}

}  // namespace

std::string font_path() {
  const char* env = std::getenv("OVOID_FONT");
  if (env != nullptr && *env != '\0') return env;
  return OVOID_FONT_FILE;
}

bool font_available() {
  const std::string path = font_path();
  std::error_code error;
  return !path.empty() && std::filesystem::is_regular_file(path, error);
}

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
};

Font::Font(const std::string& path) : impl_(std::make_unique<Impl>()) {
  const std::string hint =
      " (the default is DejaVu Sans, Debian's fonts-dejavu-core; $OVOID_FONT "
      "names another TrueType file)";
  if (path.empty()) throw InputError("font: no font file was found at configure time" + hint);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the font file" + hint);
  impl_->data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const int offset = impl_->data.empty() ? -1 : stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&impl_->info, impl_->data.data(), offset))
    throw InputError(path + ": not a TrueType font" + hint);
}

Font::~Font() = default;

const Font& Font::standard() {
  static const Font font(font_path());
  return font;
}

TextBox Font::measure(const std::string& text, int x, int y, int pixel_height) const {
  const float scale = stbtt_ScaleForPixelHeight(&impl_->info, static_cast<float>(pixel_height));
  int pen = 0, previous = 0;
  for (int code : code_points(text)) {
    if (previous != 0) pen += stbtt_GetCodepointKernAdvance(&impl_->info, previous, code);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&impl_->info, code, &advance, &bearing);
    pen += advance;
    previous = code;
  }
  return {x, y, static_cast<int>(std::lround(pen * scale)), pixel_height};
}

void Font::draw(Image& image, int x, int y, const std::string& text, int pixel_height,
                std::array<std::uint8_t, 3> color) const {
  const stbtt_fontinfo& info = impl_->info;
  const float scale = stbtt_ScaleForPixelHeight(&info, static_cast<float>(pixel_height));
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  const int baseline = y + static_cast<int>(std::lround(ascent * scale));
  int pen = 0, previous = 0;  // font units, so rounding does not accumulate
  std::vector<unsigned char> coverage;
  for (int code : code_points(text)) {
    if (previous != 0) pen += stbtt_GetCodepointKernAdvance(&info, previous, code);
    int advance = 0, bearing = 0;
    stbtt_GetCodepointHMetrics(&info, code, &advance, &bearing);
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBox(&info, code, scale, scale, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      coverage.assign(static_cast<std::size_t>(w) * h, 0);
      stbtt_MakeCodepointBitmap(&info, coverage.data(), w, h, w, scale, scale, code);
      const int left = x + static_cast<int>(std::lround(pen * scale)) + x0, top = baseline + y0;
      for (int v = 0; v < h; ++v) {
        const int py = top + v;
        if (py < 0 || py >= image.height) continue;
        for (int u = 0; u < w; ++u) {
          const int px = left + u, alpha = coverage[static_cast<std::size_t>(v) * w + u];
          if (px < 0 || px >= image.width || alpha == 0) continue;
          std::uint8_t* p =
              image.rgb.data() + (static_cast<std::size_t>(py) * image.width + px) * 3;
          for (int c = 0; c < 3; ++c) p[c] = blend(p[c], color[c], alpha);
        }
      }
    }
    pen += advance;
    previous = code;
  }
}

TextBox label_box(int x, int y, const std::string& text, const LabelStyle& style) {
  const TextBox t = Font::standard().measure(text, x, y, style.pixel_height);
  return {x - style.padding, y - style.padding, t.width + 2 * style.padding,
          t.height + 2 * style.padding};
}

TextBox draw_label(Image& image, int x, int y, const std::string& text, const LabelStyle& style) {
  if (text.empty()) return {x, y, 0, 0};
  const TextBox box = label_box(x, y, text, style);
  if (style.backdrop_alpha > 0) {
    const int x0 = std::max(0, box.x), y0 = std::max(0, box.y);
    const int x1 = std::min(image.width, box.x + box.width),
              y1 = std::min(image.height, box.y + box.height);
    for (int v = y0; v < y1; ++v) {
      for (int u = x0; u < x1; ++u) {
        std::uint8_t* p = image.rgb.data() + (static_cast<std::size_t>(v) * image.width + u) * 3;
        for (int c = 0; c < 3; ++c) p[c] = blend(p[c], style.backdrop[c], style.backdrop_alpha);
      }
    }
  }
  Font::standard().draw(image, x, y, text, style.pixel_height, style.color);
  return box;
}

int label_pixel_height(int image_height) {
  return std::max(11, image_height / 36);
}

}  // namespace ovoid::render
