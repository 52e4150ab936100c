// See scene.hpp. Built with -ffp-contract=off (CMakeLists.txt): shade<float> rounds like the
// GLSL `precise` code in shaders/spheres.frag only when no a*b+c is fused.
#include "scene.hpp"

#include <schlickbrdf/validate.hpp>
#include <schlickbrdf/vector.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "text.hpp"

namespace sbrdf_example {

glm::vec3 normalize_light(const glm::vec3& l) {
  const float len2 = glm::dot(l, l);
  if (!std::isfinite(len2) || !(len2 > 0.0f))
    throw std::invalid_argument("the light direction must be a finite, non-zero vector x,y,z");
  return l / std::sqrt(len2);
}

grid_layout make_layout(int width, int height, int rows, int cols) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("the grid needs at least one model and one n");
  grid_layout g;
  g.width = width;
  g.height = height;
  g.rows = rows;
  g.cols = cols;
  // Font units: stb_easy_font glyphs are 9 units tall (descenders included), 12 per line.
  g.text_scale = std::clamp(std::min(width, height) / 300, 1, 3);
  const int s = g.text_scale;
  g.line_height = 12 * s;
  int longest = 0;
  for (const sb::model_info& mi : sb::model_table) longest = std::max(longest, text_width(mi.name));
  g.left = (longest + 10) * s;
  g.top = g.line_height + 4 * s;
  g.bottom = g.line_height + 4 * s;
  const int avail_w = width - g.left, avail_h = height - g.top - g.bottom;
  g.cell = std::min(avail_w / cols, avail_h / rows);
  if (g.cell < 4)
    throw std::invalid_argument("image " + std::to_string(width) + "x" + std::to_string(height) +
                                " is too small for " + std::to_string(rows) + " x " + std::to_string(cols) +
                                " spheres and their labels");
  g.x0 = g.left + (avail_w - cols * g.cell) / 2;
  g.y0 = g.top + (avail_h - rows * g.cell) / 2;
  g.radius = radius_fraction * static_cast<float>(g.cell);
  return g;
}

std::vector<gpu_cell> make_cells(const grid_layout& layout, const std::vector<sb::model>& models,
                                 const std::vector<float>& ns) {
  std::vector<gpu_cell> cells;
  for (int r = 0; r < layout.rows; ++r)
    for (int c = 0; c < layout.cols; ++c) {
      gpu_cell cell{};
      cell.center[0] = layout.center_x(c);
      cell.center[1] = layout.center_y(r);
      cell.radius = layout.radius;
      cell.model = static_cast<std::int32_t>(models[static_cast<std::size_t>(r)]);
      cell.n = ns[static_cast<std::size_t>(c)];
      cells.push_back(cell);
    }
  return cells;
}

gpu_scene make_gpu_scene(const glm::vec3& unit_light, float exposure, int width, int height) {
  gpu_scene s{};
  s.light_dir[0] = unit_light.x;
  s.light_dir[1] = unit_light.y;
  s.light_dir[2] = unit_light.z;
  for (int i = 0; i < 3; ++i) {
    s.light_color[i] = light_color[static_cast<std::size_t>(i)];
    s.ambient[i] = ambient_color[static_cast<std::size_t>(i)];
  }
  s.light_color[3] = exposure;
  s.viewport[0] = static_cast<float>(width);
  s.viewport[1] = static_cast<float>(height);
  return s;
}

namespace {
std::string format_n(float n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "n=%g", static_cast<double>(n));
  return buf;
}
}  // namespace

std::vector<label> grid_labels(const grid_layout& g, const std::vector<sb::model>& models,
                               const std::vector<float>& ns) {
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
  for (float n : ns)
    if (text_width(format_n(n)) * s + 2 * s > g.cell) cs = 1;
  for (int c = 0; c < g.cols; ++c) {
    std::string text = format_n(ns[static_cast<std::size_t>(c)]);
    const float w = static_cast<float>(text_width(text) * cs);
    out.push_back({text, g.center_x(c) - 0.5f * w, static_cast<float>(g.y0 - 10 * cs), cs});
  }
  return out;
}

label caption_label(const grid_layout& g, const std::string& text) {
  // Scale 1 when the line would not fit the width at the layout's scale (it is clipped beyond).
  const int s = text_width(text) * g.text_scale + 8 * g.text_scale <= g.width ? g.text_scale : 1;
  return {text, static_cast<float>(4 * g.text_scale), static_cast<float>(g.height - g.bottom + 3 * g.text_scale), s};
}

std::string scene_caption(const glm::vec3& l, float exposure) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "light (%.2f, %.2f, %.2f), exposure %g, Reinhard x/(1+x), sRGB",
                static_cast<double>(l.x), static_cast<double>(l.y), static_cast<double>(l.z),
                static_cast<double>(exposure));
  return buf;
}

template <class T>
T srgb_encode(T linear) {
  T c = linear > T(0) ? linear : T(0);
  c = c < T(1) ? c : T(1);
  // 0.41666666666666667 = 1/2.4, written as the shader writes it (no constant folding differences).
  return c <= T(0.0031308) ? T(12.92) * c : T(1.055) * std::pow(c, T(0.41666666666666667)) - T(0.055);
}

template <class T>
shaded<T> shade(const gpu_cell& c, T coef, const glm::vec3& unit_light, float exposure, int px, int py) {
  shaded<T> out;
  // gl_FragCoord.xy is the pixel centre; the shader divides the vec2 difference by the radius.
  const T fx = static_cast<T>(px) + T(0.5), fy = static_cast<T>(py) + T(0.5);
  const T dx = (fx - T(c.center[0])) / T(c.radius);
  const T dy = (fy - T(c.center[1])) / T(c.radius);
  const T x = dx, y = -dy;  // framebuffer y points down, the sphere's y up
  out.rr = x * x + y * y;
  if (!(out.rr < T(1))) return out;
  out.inside = true;
  using vec = glm::vec<3, T, glm::defaultp>;
  const vec N(x, y, std::sqrt(T(1) - out.rr));
  const vec V(T(0), T(0), T(1));
  const vec L(T(unit_light.x), T(unit_light.y), T(unit_light.z));
  const T f = sb::brdf(static_cast<sb::model>(c.model), N, L, V, T(c.n), coef);
  T NoL = glm::dot(N, L);
  NoL = NoL > T(0) ? NoL : T(0);
  for (int i = 0; i < 3; ++i) {
    const T radiance = T(light_color[static_cast<std::size_t>(i)]) * (f * NoL) + T(ambient_color[static_cast<std::size_t>(i)]);
    const T e = T(exposure) * radiance;
    out.rgb[i] = srgb_encode(e / (T(1) + e));
  }
  return out;
}

template float srgb_encode<float>(float);
template double srgb_encode<double>(double);
template shaded<float> shade<float>(const gpu_cell&, float, const glm::vec3&, float, int, int);
template shaded<double> shade<double>(const gpu_cell&, double, const glm::vec3&, float, int, int);

std::uint8_t to_unorm8(double x) {
  const double c = x > 0 ? (x < 1 ? x : 1) : 0;
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}

std::vector<sb::model> all_models() {
  std::vector<sb::model> v;
  for (const sb::model_info& mi : sb::model_table) v.push_back(mi.id);
  return v;
}

sb::model parse_model(const std::string& name) {
  if (auto m = sb::find_model(name)) return *m;
  throw std::invalid_argument("unknown model '" + name + "' (models: " + sb::model_names() + ")");
}

}  // namespace sbrdf_example
