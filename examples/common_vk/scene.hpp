#pragma once
// The Vulkan programs' side of the sphere grid (examples/scene/sphere_grid.hpp describes the grid
// itself): the light and camera settings, what the shaders read, and shade(), the CPU twin of the
// fragment shader. Orthographic camera along -z (V = (0, 0, 1) at every pixel), one directional
// light plus a constant ambient term. Everything here is plain C++ (no Vulkan), so the ctest
// checker (tests/examples/check_image.cpp) rebuilds every pixel on the CPU from the same numbers
// the GPU got.
//
// Per pixel (shaders/spheres.frag is the GPU twin of shade()):
//   d        = (pixel centre - sphere centre) / radius, y flipped to point up
//   N        = (d.x, d.y, sqrt(1 - d.x^2 - d.y^2)),  V = (0, 0, 1),  L = the light direction
//   radiance = light_color * brdf(model, form, N, L, V, n, coef) * max(N.L, 0) + ambient
//   colour   = srgb_encode(reinhard(exposure * radiance)),  reinhard(x) = x / (1 + x) per channel
// coef = coef_scale * norm(model, n), norm (the accurate normalization) in the vertex shader on the
// GPU; coef_scale is 1, or with --norm conserving the fitted albedo's conserving scale
// (albedo_fit.hpp, host only), so that coef is conserving_norm(model, form, n).
//
// Exposure: a normalized lobe peaks at coef * lobe(1), from ~0.6 (n = 2) to ~130 (modified
// Schlick, n = 1000) and ~320 (Gaussian, n = 1000). Reinhard maps that whole range below 1
// without clipping: a peak of 0.6 shows as sRGB 0.646 (165/255), 130 as 0.997 (254/255); so with
// exposure 1 every column is visible and the size of the bright spot shows n.

#include <schlickbrdf/compensation.hpp>
#include <schlickbrdf/models.hpp>

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sphere_grid.hpp"

namespace sbrdf_example {

// The light and camera of the picture; the defaults are what docs/examples.md shows.
struct scene_settings {
  int width = 560;
  int height = 760;
  std::vector<sb::model> models;                  // rows, top to bottom
  std::vector<float> ns = default_ns();           // columns, left to right
  glm::vec3 light{-0.5f, 0.6f, 1.0f};             // towards the light; normalized by normalize_light()
  float exposure = 1.0f;
  bool labels = true;
  sb::energy_options energy{};  // --form, --norm conserving, --compensated
};

// Unit light direction (what the GPU gets and the checker uses); throws std::invalid_argument for
// a zero or non-finite vector.
glm::vec3 normalize_light(const glm::vec3& l);

// layout_grid(), but throws std::invalid_argument when the grid has no row or column or the image
// is too small for its cells.
grid_layout make_layout(int width, int height, int rows, int cols);

// One sphere as the shaders read it (std430 struct Cell in spheres.vert / spheres.frag).
struct gpu_cell {
  float center[2];  // pixel coordinates, y down (Vulkan framebuffer)
  float radius;
  std::int32_t model;  // int(schlickbrdf::model) = SBRDF_MODEL_*
  float n;
  std::int32_t form;   // int(schlickbrdf::energy_form) = SBRDF_ENERGY_FORM_*
  float coef_scale;    // coef = coef_scale * norm(model, n)
  std::int32_t compensated;  // 1: shade with the cell's material (make_materials), coef from the host
};
static_assert(sizeof(gpu_cell) == 32, "gpu_cell must match std430 struct Cell");

// The cells of the grid, rows = models, columns = ns, every one in energy.form and, with
// energy.conserving, the conserving scale of its (model, form, n).
std::vector<gpu_cell> make_cells(const grid_layout& layout, const std::vector<sb::model>& models,
                                 const std::vector<float>& ns, const sb::energy_options& energy);

// With energy.compensated, the material of every cell, in cell order, as the fragment shader reads
// it (binding 1); otherwise none.
std::vector<sb::gpu_energy_material> make_materials(const std::vector<gpu_cell>& cells, const sb::energy_options& energy);

// The float or double material of a compensated cell: the float one is what make_materials packs.
template <class T>
sb::energy_material<T> cell_material(const gpu_cell& c, const sb::energy_options& energy);

// The coefficient the vertex shader computes, coef_scale * norm(model, n): in float the CPU twin
// of spheres.vert, in double the reference.
template <class T>
T cell_coef(const gpu_cell& c);

// Push constants of spheres.vert / spheres.frag (block Scene; offsets in the shader).
struct gpu_scene {
  float light_dir[4];    // xyz unit, w unused
  float light_color[4];  // rgb, w = exposure
  float ambient[4];      // rgb, w unused
  float viewport[2];     // framebuffer size in pixels
  float pad[2];
};
static_assert(sizeof(gpu_scene) == 64, "gpu_scene must match the shaders' push constant block");
gpu_scene make_gpu_scene(const glm::vec3& unit_light, float exposure, int width, int height);

// What one pixel of a sphere is. inside is false outside the disc (background there).
template <class T>
struct shaded {
  bool inside = false;
  T rr = 0;  // squared distance from the centre in radii (1 = silhouette)
  T rgb[3] = {0, 0, 0};  // sRGB-encoded, in [0, 1], before 8-bit quantization
};

// The CPU twin of spheres.frag for pixel (px, py) (integer pixel indices, centres at +0.5).
// float: the same operations in the same order as the shader (build with -ffp-contract=off);
// double: the reference. coef is cell_coef<T>(c); material is the cell's (cell_material) when
// it is compensated, else nullptr.
template <class T>
shaded<T> shade(const gpu_cell& c, T coef, const sb::energy_material<T>* material, const glm::vec3& unit_light,
                float exposure, int px, int py);

// The parser of a model name (throws std::invalid_argument listing the valid names).
sb::model parse_model(const std::string& name);

}  // namespace sbrdf_example
