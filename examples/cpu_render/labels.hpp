#pragma once
// Labels drawn with stb_easy_font (Debian libstb-dev): its glyphs are axis-aligned quads, and a
// pixel takes the label colour when its centre lies in one (the rule of render_spheres).

#include <cstdint>
#include <string>

namespace cpu_render {

// Text whose top-left corner is at (x, y) pixels, drawn at `scale` pixels per font unit.
struct label {
  std::string text;
  float x = 0, y = 0;
  int scale = 1;
};

// Width of text in font units (multiply by the scale for pixels).
int text_width(const std::string& text);

// Fills every pixel of the RGB image (width x height, 3 bytes per pixel, rows top to bottom)
// whose centre (x + 0.5, y + 0.5) lies in [x0, x1) x [y0, y1) of a glyph quad (clipped).
void draw_label(std::uint8_t* rgb, int width, int height, const label& l, const std::uint8_t color[3]);

}  // namespace cpu_render
