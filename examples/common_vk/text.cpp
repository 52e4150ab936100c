// See text.hpp.
#include "text.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "scene.hpp"

namespace sbrdf_example {
namespace {
// stb_easy_font vertex: x, y, z floats and 4 colour bytes; four per quad.
struct easy_vertex {
  float x, y, z;
  unsigned char rgba[4];
};
static_assert(sizeof(easy_vertex) == 16, "stb_easy_font vertex layout");
}  // namespace

int text_width(const std::string& text) {
  std::vector<char> buf(text.begin(), text.end());
  buf.push_back('\0');
  return stb_easy_font_width(buf.data());
}

std::vector<text_rect> text_rects(const label& l) {
  std::vector<char> buf(l.text.begin(), l.text.end());
  buf.push_back('\0');
  // The header's own estimate is ~270 bytes per character; 4 quads of 64 bytes is its worst case.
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
  for (const text_rect& r : text_rects(l)) {
    // Pixel x is covered when its centre x + 0.5 lies in [x0, x1).
    const int xa = std::max(0, static_cast<int>(std::ceil(r.x0 - 0.5f)));
    const int xb = std::min(image.width, static_cast<int>(std::ceil(r.x1 - 0.5f)));
    const int ya = std::max(0, static_cast<int>(std::ceil(r.y0 - 0.5f)));
    const int yb = std::min(image.height, static_cast<int>(std::ceil(r.y1 - 0.5f)));
    for (int y = ya; y < yb; ++y)
      for (int x = xa; x < xb; ++x) {
        std::uint8_t* p = image.at(x, y);
        p[0] = rgb[0];
        p[1] = rgb[1];
        p[2] = rgb[2];
        p[3] = 255;
      }
  }
}

}  // namespace sbrdf_example
