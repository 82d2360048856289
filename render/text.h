// Text on images: words drawn into an 8-bit RGB render::Image after the GL read-back, so that
// pictures say what they show (clip name, frame and time, pair names, legend words).
//
// Glyphs are rasterised by stb_truetype (Debian's libstb) from one TrueType file, DejaVu Sans
// (Debian's fonts-dejavu-core), found at configure time (OVOID_FONT_FILE) and overridable at run
// time with $OVOID_FONT. Deterministic: the same text, size and font file give the same pixels
// (stb_truetype's scanline rasteriser, glyphs placed on whole pixels, coverage blended with
// integer rounding). Nothing is loaded until text is first drawn, so images without words need no
// font file; a missing font is an InputError naming the path and the Debian package.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "render/image.h"

namespace ovoid::render {

/// The font file text is drawn with: $OVOID_FONT when set and non-empty, else the file found at
/// configure time (empty when none was found).
std::string font_path();

/// Whether font_path() names a readable file.
bool font_available();

/// A pixel rectangle, x to the right and y down from the image's top left corner.
struct TextBox {
  int x = 0, y = 0, width = 0, height = 0;
};

/// One TrueType font, loaded whole into memory.
class Font {
 public:
  /// Reads and parses the file; throws InputError naming it (and the Debian package that ships
  /// the default) when it is missing or not a TrueType font.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The font of font_path(), loaded on first use (thread-safe) and kept for the process.
  static const Font& standard();

  /// The box of one line of UTF-8 text at the given pixel height (ascent + descent), its top left
  /// at (x, y).
  TextBox measure(const std::string& text, int x, int y, int pixel_height) const;

  /// Draws one line of UTF-8 text, the line box's top left at (x, y), each glyph's coverage
  /// blended over the image in `color`; pixels outside the image are left out.
  void draw(Image& image, int x, int y, const std::string& text, int pixel_height,
            std::array<std::uint8_t, 3> color) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How draw_label writes a line of text.
struct LabelStyle {
  int pixel_height = 14;
  std::array<std::uint8_t, 3> color{20, 20, 20};
  /// A backdrop behind the text so it reads over any picture: the box grown by `padding` pixels,
  /// blended over the image with this colour and opacity (0 for none).
  std::array<std::uint8_t, 3> backdrop{255, 255, 255};
  int backdrop_alpha = 210;  ///< 0..255
  int padding = 2;
};

/// Draws `text` with the standard font, the text's top left at (x, y) (the backdrop extends
/// `padding` beyond it); returns the box covered including the backdrop. Empty text draws nothing.
TextBox draw_label(Image& image, int x, int y, const std::string& text,
                   const LabelStyle& style = {});

/// The box draw_label would cover, without drawing.
TextBox label_box(int x, int y, const std::string& text, const LabelStyle& style = {});

/// The label height in pixels for an image `image_height` pixels high: 1/36 of it, at least 11.
int label_pixel_height(int image_height);

}  // namespace ovoid::render
