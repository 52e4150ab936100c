#pragma once
// CPU renderer of the schlickbrdf sphere grid through the C++ path of the library
// (#include <schlickbrdf/schlickbrdf.hpp>): one row per model, one column per specularity n.
//
//  * scene `spheres`: the picture of examples/render_spheres (GPU), same flags, same conventions:
//    one directional light plus a dim constant ambient, float arithmetic like the GLSL twins;
//  * scene `furnace`: white furnace, every sphere of albedo 1 under a uniform white sky of
//    radiance 1; each pixel is a Monte Carlo estimate (double) of the reflected radiance, whose
//    expected value is the directional albedo rho(acos(N.V)) of the core's quadrature.
//
// Conventions, those of render_spheres (docs/cpu_render.md lists them); the grid, its colours and
// labels and the display encoding are the ones of examples/scene/sphere_grid.hpp:
//  * camera space: x right, y up, z toward the viewer; orthographic, V = (0, 0, 1) everywhere;
//  * pixel (x, y), y down, evaluated once at its centre (x + 0.5, y + 0.5);
//  * layout: margins for labels (model names left, "n=..." above, a caption below), square
//    cells of `cell` pixels from (x0, y0), sphere radius 0.45 cell centred in its cell;
//  * on a sphere: d = (centre of pixel - centre of sphere) / radius, N = (d.x, -d.y, sqrt(1 - |d|^2))
//    where |d|^2 < 1, in float, not renormalized;
//  * spheres: radiance = light_color * (brdf(N, L, V) max(N.L, 0)) + ambient_color per channel,
//    light_color = irradiance (1, 0.96, 0.90), ambient (0.020, 0.024, 0.032); background 8-bit
//    (14, 14, 18); n rounded to float; coef = the model's normalization at that n (double,
//    rounded to float; render_spheres evaluates the float twin in its vertex shader);
//  * furnace: radiance = MC mean of f(N, L, V) (N.L) / pdf(L) over the hemisphere of N; background
//    (the sky) 1;
//  * display: e = exposure * radiance, Reinhard e / (1 + e), sRGB (IEC 61966-2-1), 8 bits by
//    round(255 v) like Vulkan's UNORM conversion.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <schlickbrdf/schlickbrdf.hpp>

#include "sphere_grid.hpp"

namespace cpu_render {
namespace sb = schlickbrdf;

// The sphere grid shared with render_spheres and the viewer.
using sbrdf_example::ambient_color;
using sbrdf_example::background_rgb8;
using sbrdf_example::grid_layout;
using sbrdf_example::label_rgb8;
using sbrdf_example::light_color;
using sbrdf_example::srgb_encode;  // float: IEC 61966-2-1 of a linear value clamped to [0, 1]
using sbrdf_example::to_unorm8;    // round(255 x) of x clamped to [0, 1] (Vulkan's UNORM conversion)

enum class scene { spheres, furnace };
// How the furnace picks the direction L of each sample.
//  cosine: cosine-weighted over the hemisphere of N, pdf = N.L / pi (weight = pi f);
//  brdf:   the library's importance sampling (include/schlickbrdf/sampling.hpp);
//  mis:    one sample of either, chosen with probability 1/2, balance heuristic.
enum class sampling { cosine, brdf, mis };
// "cosine", "brdf", "mis".
const char* sampling_name(sampling s);

// Furnace labels: dark, the sky behind them is mid grey (sRGB 188 at exposure 1).
constexpr std::array<std::uint8_t, 3> furnace_label_rgb8{20, 20, 24};

struct options {
  scene kind = scene::spheres;
  int width = 724;  // render_spheres' default size
  int height = 832;
  std::vector<sb::model> models;  // rows, top to bottom; empty = every model in table order
  std::vector<double> ns;         // columns, left to right; empty = default_ns()
  // Normalization of every cell: the model's accurate one unless the model supports this method
  // (so `paper` changes the modified_schlick row only, `blinn8` the blinn_phong row only).
  sb::norm_method method = sb::norm_method::exact;
  // Furnace: the energy form, the conserving normalization (which replaces `method`) and the
  // Kulla-Conty compensation (compensation.hpp); the default is the paper's plain coef * lobe.
  sb::energy_options energy{};
  glm::vec3 light{-0.5f, 0.6f, 1.0f};  // toward the light; normalized by the renderer
  float exposure = 1.0f;
  bool labels = true;

  // furnace
  int spp = 256;  // samples per pixel
  std::uint64_t seed = 1;
  sampling sampler = sampling::brdf;
  bool check = false;  // also compute the quadrature albedo of every sphere pixel
  // Map radiance - 1 to a diverging colour (blue = loss, white = 1, red = gain), saturating at
  // +-false_color_range, instead of grey.
  bool false_color = false;
  float false_color_range = 0.25f;

  int threads = 2;
};

// The default columns: n = 2, 10, 50, 250, 1000.
std::vector<double> default_ns();
// Fills the empty models / ns with the defaults.
options with_defaults(options o);
// Empty when o (after with_defaults) can be rendered, else one line saying what is wrong.
std::string check_options(const options& o);

// Where the grid goes in the image: sbrdf_example::layout_grid of o's size, models and ns (cell 0
// when the image is too small).
grid_layout make_layout(const options& o);

// One cell of the grid: its model, specularity and the coefficient every pixel uses.
struct cell {
  sb::model model;
  double n;
  double coef;  // sb::normalization(model, method, n), or the conserving one, in double, once per cell
  sb::energy_material<double> material;  // the furnace's material: model, form, coef, compensation
};

// True when o asks for more than the plain form with its method's coefficient.
bool uses_energy_options(const options& o);
cell make_cell(const options& o, int row, int col);

// What the pixel (x, y) sees: a sphere (row, col, N) or the background.
struct pixel_hit {
  bool hit = false;
  int row = -1;
  int col = -1;
  glm::vec3 N{0.0f};
};
pixel_hit sphere_at(const grid_layout& g, int x, int y);

// Direct-light radiance of the spheres scene in energy form `form`, in float like the GLSL twin
// (L unit, V = (0, 0, 1)); with a (compensated) material, its BRDF instead, in double.
glm::vec3 direct_radiance(sb::model m, sb::energy_form form, const sb::energy_material<double>* material,
                          const glm::vec3& N, const glm::vec3& L, float n, float coef);

// Monte Carlo estimate of one furnace pixel: mean of the sample weights f (N.L) / pdf and its
// standard error sqrt(s^2 / spp) (s^2 the unbiased sample variance).
struct estimate {
  double mean = 0;
  double std_error = 0;
};
// N unit (double), V = (0, 0, 1); the generator is seeded with `seed` alone, so the estimate
// depends on nothing else (thread, order).
estimate furnace_pixel(sb::model m, const glm::dvec3& N, double n, double coef, int spp,
                       std::uint64_t seed, sampling s);
// The same for a material in an energy form (runtime model dispatch, compensation.hpp).
estimate furnace_pixel(const sb::energy_material<double>& mat, const glm::dvec3& N, int spp, std::uint64_t seed,
                       sampling s);
// The seed of pixel (x, y) of an image of width w, from the image seed.
std::uint64_t pixel_seed(std::uint64_t seed, int x, int y, int w);
// The furnace normal of a hit: the float N of sphere_at, in double and renormalized.
glm::dvec3 furnace_normal(const glm::vec3& N);

struct image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> inside;  // 1 where a sphere is (row-major, y down)
  std::vector<glm::vec3> radiance;   // linear; spheres: 0 off the spheres; furnace: 1 there
  std::vector<float> std_error;      // furnace: per-pixel standard error (0 off the spheres)
  std::vector<float> albedo;         // furnace with check: quadrature rho(acos(N.V)), else empty
  std::vector<std::uint8_t> rgb;     // display, 3 bytes per pixel
};

// Renders o with o.threads std::threads over rows (each pixel depends on (x, y, o) only, so the
// result does not depend on the thread count) and encodes it (labels included).
// progress(rows_done, rows) is called on the calling thread about every 100 ms and once at the
// end; may be empty. o must pass check_options.
image render(const options& o, const std::function<void(int, int)>& progress);

// Display value of one linear radiance: to_unorm8(srgb_encode(reinhard(exposure * radiance))).
std::uint8_t encode_channel(float radiance, float exposure);

// Writes img.rgb as an 8-bit RGB PNG; empty on success, else the reason.
std::string write_png(const std::string& path, const image& img);

// Furnace agreement of one cell with the quadrature albedo (needs options.check).
struct cell_check {
  int row = 0;
  int col = 0;
  int pixels = 0;
  double mean_radiance = 0;
  double mean_albedo = 0;
  double mean_abs_diff = 0;  // mean |radiance - albedo| over the pixels
  double mean_std_error = 0;
  double cell_z = 0;  // (mean radiance - mean albedo) / (sqrt(sum se^2) / pixels)
  double rms_z = 0;   // z = (radiance - albedo) / std_error over pixels with std_error > 0
  double frac_z_gt3 = 0;  // fraction of pixels with |z| > 3 (0.27% for a normal z)
};
std::vector<cell_check> check_cells(const options& o, const image& img);

}  // namespace cpu_render
