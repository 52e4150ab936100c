// See scene.hpp. Built with -ffp-contract=off (CMakeLists.txt): shade<float> rounds like the
// GLSL `precise` code in shaders/spheres.frag only when no a*b+c is fused.
#include "scene.hpp"

#include <schlickbrdf/albedo_fit.hpp>
#include <schlickbrdf/validate.hpp>
#include <schlickbrdf/vector.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <stdexcept>

namespace sbrdf_example {

glm::vec3 normalize_light(const glm::vec3& l) {
  const float len2 = glm::dot(l, l);
  if (!std::isfinite(len2) || !(len2 > 0.0f))
    throw std::invalid_argument("the light direction must be a finite, non-zero vector x,y,z");
  return l / std::sqrt(len2);
}

grid_layout make_layout(int width, int height, int rows, int cols) {
  if (rows < 1 || cols < 1) throw std::invalid_argument("the grid needs at least one model and one n");
  const grid_layout g = layout_grid(width, height, rows, cols);
  if (g.cell == 0)
    throw std::invalid_argument("image " + std::to_string(width) + "x" + std::to_string(height) +
                                " is too small for " + std::to_string(rows) + " x " + std::to_string(cols) +
                                " spheres and their labels");
  return g;
}

std::vector<gpu_cell> make_cells(const grid_layout& layout, const std::vector<sb::model>& models,
                                 const std::vector<float>& ns, const sb::energy_options& energy) {
  std::vector<gpu_cell> cells;
  for (int r = 0; r < layout.rows; ++r)
    for (int c = 0; c < layout.cols; ++c) {
      gpu_cell cell{};
      cell.center[0] = layout.center_x(c);
      cell.center[1] = layout.center_y(r);
      cell.radius = layout.radius;
      cell.model = static_cast<std::int32_t>(models[static_cast<std::size_t>(r)]);
      cell.n = ns[static_cast<std::size_t>(c)];
      cell.form = static_cast<std::int32_t>(energy.form);
      cell.compensated = energy.compensated ? 1 : 0;
      // The scale at the float n the GPU reads, computed in double as conserving_norm does.
      const sb::model m = models[static_cast<std::size_t>(r)];
      cell.coef_scale = energy.conserving
                            ? static_cast<float>(sb::make_albedo_fit(m, energy.form, static_cast<double>(cell.n)).conserving)
                            : 1.0f;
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

std::vector<sb::gpu_energy_material> make_materials(const std::vector<gpu_cell>& cells, const sb::energy_options& energy) {
  std::vector<sb::gpu_energy_material> out;
  if (!energy.compensated) return out;
  for (const gpu_cell& c : cells) out.push_back(sb::gpu_material(cell_material<float>(c, energy)));
  return out;
}

template <class T>
sb::energy_material<T> cell_material(const gpu_cell& c, const sb::energy_options& energy) {
  return sb::make_energy_material(static_cast<sb::model>(c.model), T(c.n), energy);
}

template sb::energy_material<float> cell_material<float>(const gpu_cell&, const sb::energy_options&);
template sb::energy_material<double> cell_material<double>(const gpu_cell&, const sb::energy_options&);

template <class T>
T cell_coef(const gpu_cell& c) {
  return T(c.coef_scale) * sb::norm(static_cast<sb::model>(c.model), T(c.n));
}

template float cell_coef<float>(const gpu_cell&);
template double cell_coef<double>(const gpu_cell&);

template <class T>
shaded<T> shade(const gpu_cell& c, T coef, const sb::energy_material<T>* material, const glm::vec3& unit_light,
                float exposure, int px, int py) {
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
  const T f = material != nullptr
                  ? sb::brdf(*material, N, L, V)
                  : sb::brdf(static_cast<sb::model>(c.model), static_cast<sb::energy_form>(c.form), N, L, V, T(c.n), coef);
  T NoL = glm::dot(N, L);
  NoL = NoL > T(0) ? NoL : T(0);
  for (int i = 0; i < 3; ++i) {
    const T radiance = T(light_color[static_cast<std::size_t>(i)]) * (f * NoL) + T(ambient_color[static_cast<std::size_t>(i)]);
    const T e = T(exposure) * radiance;
    out.rgb[i] = srgb_encode(e / (T(1) + e));
  }
  return out;
}

template shaded<float> shade<float>(const gpu_cell&, float, const sb::energy_material<float>*, const glm::vec3&, float,
                                    int, int);
template shaded<double> shade<double>(const gpu_cell&, double, const sb::energy_material<double>*, const glm::vec3&,
                                      float, int, int);

sb::model parse_model(const std::string& name) {
  if (auto m = sb::find_model(name)) return *m;
  throw std::invalid_argument("unknown model '" + name + "' (models: " + sb::model_names() + ")");
}

}  // namespace sbrdf_example
