#pragma once
// Labels with stb_easy_font (Debian libstb-dev): the font is made of axis-aligned quads, so the
// same rectangles are filled on the CPU (render_spheres into its read-back image, cpu_render into
// its RGB image) and drawn as triangles on the GPU (the viewer's overlay). A pixel takes the label
// colour when its centre lies in one of them.

#include <cstdint>
#include <string>
#include <vector>

namespace sbrdf_example {

struct label;

// Width of text in font units (multiply by the label scale for pixels); ~5.3 units per character.
int text_width(const std::string& text);

// One filled rectangle of a glyph, in pixels: [x0, x1) x [y0, y1).
struct text_rect {
  float x0, y0, x1, y1;
};
std::vector<text_rect> text_rects(const label& l);

// An 8-bit RGBA image, rows top to bottom.
struct rgba_image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4
  std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// Fills every pixel whose centre lies in a glyph rectangle (clipped to the image): opaque in an
// RGBA image, or in an RGB one (3 bytes per pixel, rows top to bottom).
void draw_label(rgba_image& image, const label& l, const std::uint8_t rgb[3]);
void draw_label_rgb(std::uint8_t* rgb_pixels, int width, int height, const label& l, const std::uint8_t rgb[3]);

}  // namespace sbrdf_example
