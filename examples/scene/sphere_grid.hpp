#pragma once
// The sphere grid, described once for the programs that draw it: render_spheres and the viewer
// (Vulkan, through examples/common_vk) and cpu_render (CPU). One row per model, one column per
// specularity n: the sphere of row r and column c shows models[r] at ns[c], centred in its square
// cell. Plain C++ (no GPU), so cpu_render builds without Vulkan.
//
// What is shared: the colours, the cell layout and sphere radius, the default columns and rows,
// the labels (model names, "n=...", the caption) and the display encoding (sRGB, 8 bits).
// Shading lives with each program: spheres.frag and its C++ twin shade() (common_vk/scene.hpp),
// and cpu_render's direct light and white furnace.

#include <schlickbrdf/compensation.hpp>
#include <schlickbrdf/models.hpp>

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sbrdf_example {

namespace sb = schlickbrdf;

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

// The default columns, n = 2, 10, 50, 250, 1000, and rows, every model in table order.
std::vector<float> default_ns();
std::vector<sb::model> all_models();

// Where the grid and the labels go in a width x height image. Margins hold labels: model names to
// the left, "n = ..." above, a caption line below. The left margin fits the longest model name in
// the whole table, so a grid (or the viewer's single sphere) does not move when the models change.
struct grid_layout {
  int width = 0, height = 0;
  int rows = 0, cols = 0;
  int text_scale = 1;        // stb_easy_font pixels per font unit
  int line_height = 0;       // pixels of one label line
  int left = 0, top = 0, bottom = 0;  // margins
  int cell = 0;              // pixels per cell (square); 0 when the image is too small
  int x0 = 0, y0 = 0;        // top-left corner of the grid
  float radius = 0;          // sphere radius in pixels

  float center_x(int col) const { return static_cast<float>(x0 + col * cell) + 0.5f * static_cast<float>(cell); }
  float center_y(int row) const { return static_cast<float>(y0 + row * cell) + 0.5f * static_cast<float>(cell); }
};
// cell == 0 (and no grid position) when rows or cols < 1 or a cell would be below 4 pixels.
grid_layout layout_grid(int width, int height, int rows, int cols);

// A label: text whose top-left corner is at (x, y) pixels, drawn with stb_easy_font at scale.
struct label {
  std::string text;
  float x = 0, y = 0;
  int scale = 1;
};

// Where the two programs' labels still differ; each keeps its own so that its pictures stay as
// they were. render_spheres and the viewer: the defaults. cpu_render: cpu_label_style.
struct label_style {
  int n_label_gap = 10;        // font units from the top of an "n=..." label to the grid
  bool shrink_to_fit = true;   // scale 1 for "n=..." labels wider than a cell, and for a caption
                               // wider than the image
};
constexpr label_style cpu_label_style{12, false};

// Model names left of the rows, "n=..." above the columns.
std::vector<label> grid_labels(const grid_layout& layout, const std::vector<sb::model>& models,
                               const std::vector<float>& ns, const label_style& style = {});
// One line in the bottom margin.
label caption_label(const grid_layout& layout, const std::string& text, const label_style& style = {});
// "light (-0.41, 0.49, 0.77), exposure 1, Reinhard x/(1+x), sRGB", with ", neumann form",
// ", conserving" and ", compensated" after the exposure where the scene uses them.
std::string scene_caption(const glm::vec3& unit_light, float exposure, const sb::energy_options& energy);

// sRGB OETF (IEC 61966-2-1) of a linear value, clamped to [0, 1] (float: the shader's operations).
template <class T>
T srgb_encode(T linear);

// 8-bit quantization as Vulkan's UNORM conversion does it: round(x * 255) after clamping.
std::uint8_t to_unorm8(double x);

}  // namespace sbrdf_example
