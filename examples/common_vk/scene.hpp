#pragma once
// The picture both example programs draw, described once: a grid of spheres (one row per model,
// one column per specularity n), seen by an orthographic camera along -z (V = (0, 0, 1) at every
// pixel), lit by one directional light plus a constant ambient term. Everything here is plain
// C++ (no Vulkan), so the ctest checker (tests/examples/check_image.cpp) rebuilds every pixel on
// the CPU from the same numbers the GPU got.
//
// Per pixel (shaders/spheres.frag is the GPU twin of shade()):
//   d        = (pixel centre - sphere centre) / radius, y flipped to point up
//   N        = (d.x, d.y, sqrt(1 - d.x^2 - d.y^2)),  V = (0, 0, 1),  L = the light direction
//   radiance = light_color * brdf(model, N, L, V, n, coef) * max(N.L, 0) + ambient
//   colour   = srgb_encode(reinhard(exposure * radiance)),  reinhard(x) = x / (1 + x) per channel
// coef = norm(model, n) (the accurate normalization), in the vertex shader on the GPU.
//
// Exposure: a normalized lobe peaks at coef * lobe(1), from ~0.6 (n = 2) to ~130 (modified
// Schlick, n = 1000) and ~320 (Gaussian, n = 1000). Reinhard maps that whole range below 1
// without clipping: a peak of 0.6 shows as sRGB 0.646 (165/255), 130 as 0.997 (254/255); so with
// exposure 1 every column is visible and the size of the bright spot shows n.

#include <schlickbrdf/models.hpp>

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sbrdf_example {

namespace sb = schlickbrdf;

// The light and camera of the picture; the defaults are what docs/examples.md shows.
struct scene_settings {
  int width = 560;
  int height = 760;
  std::vector<sb::model> models;                  // rows, top to bottom
  std::vector<float> ns{2, 10, 50, 250, 1000};    // columns, left to right
  glm::vec3 light{-0.5f, 0.6f, 1.0f};             // towards the light; normalized by normalize_light()
  float exposure = 1.0f;
  bool labels = true;
};

// Unit light direction (what the GPU gets and the checker uses); throws std::invalid_argument for
// a zero or non-finite vector.
glm::vec3 normalize_light(const glm::vec3& l);

// Colours, linear; the light colour is the irradiance scale E (radiance = E brdf N.L).
constexpr std::array<float, 3> light_color{1.0f, 0.96f, 0.90f};
// "A dim ambient term": radiance added everywhere on a sphere (shows the silhouette where the lobe
// is dark); sRGB about (38, 42, 49).
constexpr std::array<float, 3> ambient_color{0.020f, 0.024f, 0.032f};
// Background (clear colour) as 8-bit values, so that clearing an 8-bit image reproduces them.
constexpr std::array<std::uint8_t, 3> background_rgb8{14, 14, 18};
// Label colour (sRGB, 8-bit).
constexpr std::array<std::uint8_t, 3> label_rgb8{200, 200, 205};

// Sphere radius as a fraction of the cell: leaves 10% of the cell between neighbours.
constexpr float radius_fraction = 0.45f;

// Where the grid and the labels go in a width x height image. Margins hold labels: model names to
// the left, "n = ..." above, a caption line below. The left margin fits the longest model name in
// the whole table, so a grid (or the viewer's single sphere) does not move when the models change.
struct grid_layout {
  int width = 0, height = 0;
  int rows = 0, cols = 0;
  int text_scale = 1;        // stb_easy_font pixels per font unit
  int line_height = 0;       // pixels of one label line
  int left = 0, top = 0, bottom = 0;  // margins
  int cell = 0;              // pixels per cell (square)
  int x0 = 0, y0 = 0;        // top-left corner of the grid
  float radius = 0;          // sphere radius in pixels

  float center_x(int col) const { return static_cast<float>(x0 + col * cell) + 0.5f * static_cast<float>(cell); }
  float center_y(int row) const { return static_cast<float>(y0 + row * cell) + 0.5f * static_cast<float>(cell); }
};
// Throws std::invalid_argument when the image is too small for one pixel per cell.
grid_layout make_layout(int width, int height, int rows, int cols);

// One sphere as the shaders read it (std430 struct Cell in spheres.vert / spheres.frag).
struct gpu_cell {
  float center[2];  // pixel coordinates, y down (Vulkan framebuffer)
  float radius;
  std::int32_t model;  // int(schlickbrdf::model) = SBRDF_MODEL_*
  float n;
  float pad[3];
};
static_assert(sizeof(gpu_cell) == 32, "gpu_cell must match std430 struct Cell");

std::vector<gpu_cell> make_cells(const grid_layout& layout, const std::vector<sb::model>& models,
                                 const std::vector<float>& ns);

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

// A label: text whose top-left corner is at (x, y) pixels, drawn with stb_easy_font at scale.
struct label {
  std::string text;
  float x = 0, y = 0;
  int scale = 1;
};
// Model names left of the rows, "n = ..." above the columns.
std::vector<label> grid_labels(const grid_layout& layout, const std::vector<sb::model>& models,
                               const std::vector<float>& ns);
// One line in the bottom margin (at scale 1 if it does not fit the width at the layout's scale).
label caption_label(const grid_layout& layout, const std::string& text);
// "light (-0.41, 0.49, 0.77), exposure 1, Reinhard, sRGB"
std::string scene_caption(const glm::vec3& unit_light, float exposure);

// What one pixel of a sphere is. inside is false outside the disc (background there).
template <class T>
struct shaded {
  bool inside = false;
  T rr = 0;  // squared distance from the centre in radii (1 = silhouette)
  T rgb[3] = {0, 0, 0};  // sRGB-encoded, in [0, 1], before 8-bit quantization
};

// The CPU twin of spheres.frag for pixel (px, py) (integer pixel indices, centres at +0.5).
// float: the same operations in the same order as the shader (build with -ffp-contract=off);
// double: the reference. coef is the model's normalization at c.n.
template <class T>
shaded<T> shade(const gpu_cell& c, T coef, const glm::vec3& unit_light, float exposure, int px, int py);

// sRGB OETF (IEC 61966-2-1) of a linear value, clamped to [0, 1].
template <class T>
T srgb_encode(T linear);

// 8-bit quantization as Vulkan's UNORM conversion does it: round(x * 255) after clamping.
std::uint8_t to_unorm8(double x);

// The names of every model in table order, and the parser of a name (throws std::invalid_argument
// listing the valid names).
std::vector<sb::model> all_models();
sb::model parse_model(const std::string& name);

}  // namespace sbrdf_example
