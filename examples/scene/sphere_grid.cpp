// See sphere_grid.hpp. Built with -ffp-contract=off (CMakeLists.txt): srgb_encode<float> rounds
// like the GLSL `precise` code only when no a*b+c is fused.
#include "sphere_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "text.hpp"

namespace sbrdf_example {

std::vector<float> default_ns() { return {2, 10, 50, 250, 1000}; }

std::vector<sb::model> all_models() {
  std::vector<sb::model> v;
  for (const sb::model_info& mi : sb::model_table) v.push_back(mi.id);
  return v;
}

grid_layout layout_grid(int width, int height, int rows, int cols) {
  grid_layout g;
  g.width = width;
  g.height = height;
  g.rows = rows;
  g.cols = cols;
  if (rows < 1 || cols < 1) return g;
  // Font units: stb_easy_font glyphs are 9 units tall (descenders included), 12 per line; one
  // font unit per pixel up to 300 px, then 2 and 3.
  g.text_scale = std::clamp(std::min(width, height) / 300, 1, 3);
  const int s = g.text_scale;
  g.line_height = 12 * s;
  int longest = 0;
  for (const sb::model_info& mi : sb::model_table) longest = std::max(longest, text_width(mi.name));
  g.left = (longest + 10) * s;
  g.top = g.line_height + 4 * s;
  g.bottom = g.line_height + 4 * s;
  const int avail_w = width - g.left, avail_h = height - g.top - g.bottom;
  const int cell = std::min(avail_w / cols, avail_h / rows);
  if (cell < 4) return g;
  g.cell = cell;
  g.x0 = g.left + (avail_w - cols * g.cell) / 2;
  g.y0 = g.top + (avail_h - rows * g.cell) / 2;
  g.radius = radius_fraction * static_cast<float>(g.cell);
  return g;
}

namespace {
std::string format_n(float n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "n=%g", static_cast<double>(n));
  return buf;
}
}  // namespace

std::vector<label> grid_labels(const grid_layout& g, const std::vector<sb::model>& models,
                               const std::vector<float>& ns, const label_style& style) {
  const int s = g.text_scale;
  std::vector<label> out;
  for (int r = 0; r < g.rows; ++r) {
    std::string name = sb::info(models[static_cast<std::size_t>(r)]).name;
    const float w = static_cast<float>(text_width(name) * s);
    out.push_back({name, static_cast<float>(g.x0) - 6.0f * static_cast<float>(s) - w,
                   g.center_y(r) - 4.5f * static_cast<float>(s), s});
  }
  // Narrow cells: all "n=..." at scale 1, so that neighbouring labels do not run into each other.
  int cs = s;
  if (style.shrink_to_fit)
    for (float n : ns)
      if (text_width(format_n(n)) * s + 2 * s > g.cell) cs = 1;
  for (int c = 0; c < g.cols; ++c) {
    std::string text = format_n(ns[static_cast<std::size_t>(c)]);
    const float w = static_cast<float>(text_width(text) * cs);
    out.push_back({text, g.center_x(c) - 0.5f * w, static_cast<float>(g.y0 - style.n_label_gap * cs), cs});
  }
  return out;
}

label caption_label(const grid_layout& g, const std::string& text, const label_style& style) {
  // Scale 1 when the line would not fit the width at the layout's scale (it is clipped beyond).
  const bool fits = text_width(text) * g.text_scale + 8 * g.text_scale <= g.width;
  const int s = fits || !style.shrink_to_fit ? g.text_scale : 1;
  return {text, static_cast<float>(4 * g.text_scale), static_cast<float>(g.height - g.bottom + 3 * g.text_scale), s};
}

std::string scene_caption(const glm::vec3& l, float exposure, const sb::energy_options& energy) {
  std::string material;
  if (energy.form != sb::energy_form::plain) material += ", " + std::string(sb::energy_form_name(energy.form)) + " form";
  if (energy.conserving) material += ", conserving";
  if (energy.compensated) material += ", compensated";
  char buf[200];
  std::snprintf(buf, sizeof buf, "light (%.2f, %.2f, %.2f), exposure %g%s, Reinhard x/(1+x), sRGB",
                static_cast<double>(l.x), static_cast<double>(l.y), static_cast<double>(l.z),
                static_cast<double>(exposure), material.c_str());
  return buf;
}

template <class T>
T srgb_encode(T linear) {
  T c = linear > T(0) ? linear : T(0);
  c = c < T(1) ? c : T(1);
  // 0.41666666666666667 = 1/2.4, written as the shader writes it (no constant folding differences).
  return c <= T(0.0031308) ? T(12.92) * c : T(1.055) * std::pow(c, T(0.41666666666666667)) - T(0.055);
}

template float srgb_encode<float>(float);
template double srgb_encode<double>(double);

std::uint8_t to_unorm8(double x) {
  const double c = x > 0 ? (x < 1 ? x : 1) : 0;
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}

}  // namespace sbrdf_example
