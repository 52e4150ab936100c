// See text.hpp. stb_easy_font is static functions in a header: this is its one includer.
#include "text.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>

#include "sphere_grid.hpp"

namespace sbrdf_example {
namespace {
// stb_easy_font vertex: x, y, z floats and 4 colour bytes; four per quad.
struct easy_vertex {
  float x, y, z;
  unsigned char rgba[4];
};
static_assert(sizeof(easy_vertex) == 16, "stb_easy_font vertex layout");

// Calls paint(x, y) for every pixel of a width x height image whose centre lies in a glyph
// rectangle of l.
template <class Paint>
void for_each_label_pixel(const label& l, int width, int height, Paint paint) {
  for (const text_rect& r : text_rects(l)) {
    // Pixel x is covered when its centre x + 0.5 lies in [x0, x1).
    const int xa = std::max(0, static_cast<int>(std::ceil(r.x0 - 0.5f)));
    const int xb = std::min(width, static_cast<int>(std::ceil(r.x1 - 0.5f)));
    const int ya = std::max(0, static_cast<int>(std::ceil(r.y0 - 0.5f)));
    const int yb = std::min(height, static_cast<int>(std::ceil(r.y1 - 0.5f)));
    for (int y = ya; y < yb; ++y)
      for (int x = xa; x < xb; ++x) paint(x, y);
  }
}
}  // namespace

int text_width(const std::string& text) {
  std::vector<char> buf(text.begin(), text.end());
  buf.push_back('\0');
  return stb_easy_font_width(buf.data());
}

std::vector<text_rect> text_rects(const label& l) {
  std::vector<char> buf(l.text.begin(), l.text.end());
  buf.push_back('\0');
  // 32 vertices (8 quads) per character: above stb_easy_font's worst case of ~270 bytes a character.
  std::vector<easy_vertex> verts((l.text.size() + 1) * 32);
  const int quads = stb_easy_font_print(0, 0, buf.data(), nullptr, verts.data(),
                                        static_cast<int>(verts.size() * sizeof(easy_vertex)));
  std::vector<text_rect> out;
  const float s = static_cast<float>(l.scale);
  for (int q = 0; q < quads; ++q) {
    const easy_vertex* v = &verts[static_cast<std::size_t>(q) * 4];
    float x0 = v[0].x, x1 = v[0].x, y0 = v[0].y, y1 = v[0].y;
    for (int i = 1; i < 4; ++i) {
      x0 = std::min(x0, v[i].x);
      x1 = std::max(x1, v[i].x);
      y0 = std::min(y0, v[i].y);
      y1 = std::max(y1, v[i].y);
    }
    out.push_back({l.x + s * x0, l.y + s * y0, l.x + s * x1, l.y + s * y1});
  }
  return out;
}

void draw_label(rgba_image& image, const label& l, const std::uint8_t rgb[3]) {
  for_each_label_pixel(l, image.width, image.height, [&](int x, int y) {
    std::uint8_t* p = image.at(x, y);
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
    p[3] = 255;
  });
}

void draw_label_rgb(std::uint8_t* rgb_pixels, int width, int height, const label& l, const std::uint8_t rgb[3]) {
  for_each_label_pixel(l, width, height, [&](int x, int y) {
    std::uint8_t* p = rgb_pixels + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
  });
}

}  // namespace sbrdf_example
