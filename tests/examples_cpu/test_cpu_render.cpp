// examples/cpu_render: the furnace against the core's quadrature albedo, the direct-light pixels
// against the library's BRDF, and images that do not depend on the thread count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "cpu_render.hpp"

namespace sb = schlickbrdf;
namespace cr = cpu_render;

namespace {

// Samples per furnace pixel: at n <= 10 the cosine-sampled weight pi f has a relative standard
// deviation below ~1.5, so 1024 samples give standard errors of 0.005 to 0.05, and the ~10^4
// pixels of the test grid take about half a second.
constexpr int furnace_spp = 1024;
// A pixel agrees when |radiance - albedo| <= 4.5 standard errors: for a normal z that fails once
// in 1.5e5 pixels; the seeds are fixed, so the outcome is deterministic anyway.
constexpr double pixel_z_bound = 4.5;
// A cell's mean over all its pixels (each with its own seed, so independent): |z| <= 4.
constexpr double cell_z_bound = 4.0;
// Pixels on every sphere of the test grids (cells of 35 to 37 pixels): enough for the rms of z.
constexpr int min_cell_pixels = 800;
// The root mean square of the per-pixel z is 1 when the estimated standard errors are right;
// over ~1000 pixels it stays within 15% of 1 (the means of skewed weights, e.g. modified_schlick
// at n = 1000 near the rim, give 1.02 at 2048 spp, 1.13 at 256).
constexpr double rms_z_lo = 0.85;
constexpr double rms_z_hi = 1.15;
// Quadrature accuracy of the reference albedo: far below the Monte Carlo error.
constexpr double albedo_rel_tol = 1e-10;
// The grids of every model (one row each) were sized for the eight models of the first release:
// each further row of model_list.inc adds one row of cells of at most 37 pixels, so the cells
// stay as large (and above min_cell_pixels) instead of shrinking.
constexpr int sized_for_models = 8;
constexpr int every_model_row_pixels = 37;
int every_model_height(int height_for_eight) {
  return height_for_eight + (sb::model_count - sized_for_models) * every_model_row_pixels;
}

cr::options small_grid(cr::scene kind, std::vector<sb::model> models, std::vector<double> ns, int w, int h) {
  cr::options o;
  o.kind = kind;
  o.models = std::move(models);
  o.ns = std::move(ns);
  o.width = w;
  o.height = h;
  return cr::with_defaults(o);
}

std::size_t index(const cr::image& img, int x, int y) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x);
}

// Pixel of cell (row, col) at offset (fx, fy) radii from the centre (y up), rounded to a pixel.
void pixel_in_cell(const cr::grid_layout& g, int row, int col, float fx, float fy, int& x, int& y) {
  x = static_cast<int>(std::floor(g.center_x(col) + fx * g.radius));
  y = static_cast<int>(std::floor(g.center_y(row) - fy * g.radius));
}

template <sb::model M>
float expected_direct(const glm::vec3& N, const glm::vec3& L, float n, float coef, int channel) {
  const glm::vec3 V(0.0f, 0.0f, 1.0f);
  const float f = sb::brdf<M>(N, L, V, n, coef);
  const float NoL = glm::dot(N, L);
  const float fNoL = f * (NoL > 0.0f ? NoL : 0.0f);
  return cr::light_color[static_cast<std::size_t>(channel)] * fNoL + cr::ambient_color[static_cast<std::size_t>(channel)];
}

// Renders the furnace grid of o (check on, no labels) and compares it with the quadrature albedo:
// at three pixels of every cell (printed), and over all pixels of every cell.
void check_furnace(cr::options o) {
  o.check = true;
  o.labels = false;
  const cr::image img = cr::render(o, {});
  const cr::grid_layout g = cr::make_layout(o);
  REQUIRE(g.cell > 0);
  const char* sampler = cr::sampling_name(o.sampler);

  // Offsets in radii: the centre (theta 0), half way (~30 degrees) and near the rim (~64 degrees).
  const float offsets[3][2] = {{0.0f, 0.0f}, {0.35f, 0.35f}, {-0.9f, 0.0f}};
  std::printf("furnace, %d spp %s: model n x y theta_deg radiance albedo std_error z\n", o.spp, sampler);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      for (const auto& off : offsets) {
        int x = 0, y = 0;
        pixel_in_cell(g, r, c, off[0], off[1], x, y);
        const cr::pixel_hit h = cr::sphere_at(g, x, y);
        REQUIRE(h.hit);
        const cr::cell cl = cr::make_cell(o, r, c);
        const glm::dvec3 N = cr::furnace_normal(h.N);
        const double theta = std::acos(N.z);
        const double albedo = sb::material_albedo(cl.material, theta, albedo_rel_tol).value;
        const std::size_t i = index(img, x, y);
        const double v = img.radiance[i].x;
        const double se = img.std_error[i];
        const double z = (v - albedo) / se;
        std::printf("  %-21s %5g %4d %4d %6.2f %.6f %.6f %.2e %+.2f\n", sb::info(cl.model).name, cl.n, x, y,
                    theta * 180 / sb::pi_v<double>, v, albedo, se, z);
        INFO(sb::info(cl.model).name << " n = " << cl.n << " pixel (" << x << ", " << y << ") theta = " << theta
                                     << " radiance " << v << " albedo " << albedo << " se " << se);
        CHECK(se > 0.0);
        CHECK(std::fabs(z) <= pixel_z_bound);
        // The image holds what furnace_pixel gives for the pixel's own seed (no thread state).
        const std::uint64_t seed = cr::pixel_seed(o.seed, x, y, o.width);
        const cr::estimate e = cr::uses_energy_options(o) ? cr::furnace_pixel(cl.material, N, o.spp, seed, o.sampler)
                                                          : cr::furnace_pixel(cl.model, N, cl.n, cl.coef, o.spp, seed, o.sampler);
        CHECK(static_cast<float>(e.mean) == img.radiance[i].x);
      }

  std::printf("furnace cells, %d spp %s: model n pixels radiance albedo cell_z rms_z\n", o.spp, sampler);
  for (const cr::cell_check& cc : cr::check_cells(o, img)) {
    const sb::model m = o.models[static_cast<std::size_t>(cc.row)];
    const double n = o.ns[static_cast<std::size_t>(cc.col)];
    std::printf("  %-21s %5g %5d %.6f %.6f %+.2f %.3f\n", sb::info(m).name, n, cc.pixels, cc.mean_radiance,
                cc.mean_albedo, cc.cell_z, cc.rms_z);
    INFO(sb::info(m).name << " n = " << n << " cell_z " << cc.cell_z << " rms_z " << cc.rms_z);
    CHECK(cc.pixels > min_cell_pixels);
    CHECK(std::fabs(cc.cell_z) <= cell_z_bound);
    CHECK(cc.rms_z >= rms_z_lo);
    CHECK(cc.rms_z <= rms_z_hi);
  }
  // The sky behind the spheres is exactly 1.
  CHECK(img.radiance[index(img, 0, 0)].x == 1.0f);
}

}  // namespace

TEST_CASE("furnace pixels agree with the quadrature albedo, cosine sampling", "[cpu_render][furnace]") {
  // Rows and columns where cosine sampling has a moderate variance (n <= 10); larger n needs
  // importance sampling (next test).
  cr::options o = small_grid(cr::scene::furnace,
                             {sb::model::modified_schlick, sb::model::schlick_half, sb::model::phong,
                              sb::model::blinn_phong, sb::model::gaussian_half},
                             {2.0, 10.0}, 200, 240);  // cells of 37 pixels, 973 on each sphere
  o.spp = furnace_spp;
  o.sampler = cr::sampling::cosine;
  check_furnace(o);
}

TEST_CASE("furnace pixels agree with the quadrature albedo, brdf sampling", "[cpu_render][furnace][sampling]") {
  // Every model at the large n, where only importance sampling converges.
  cr::options o = small_grid(cr::scene::furnace, {}, {250.0, 1000.0}, 200, every_model_height(330));  // cells of 35 pixels, 877 on each sphere
  o.spp = furnace_spp;
  o.sampler = cr::sampling::brdf;
  check_furnace(o);
}

TEST_CASE("furnace pixels agree with the quadrature albedo, mis sampling", "[cpu_render][furnace][sampling]") {
  // Every model from a wide lobe to a narrow one: the mixture must converge at both ends.
  cr::options o = small_grid(cr::scene::furnace, {}, {2.0, 50.0, 1000.0}, 300, every_model_height(330));
  o.spp = furnace_spp;
  o.sampler = cr::sampling::mis;
  check_furnace(o);
}

TEST_CASE("furnace pixels of compensated conserving materials are white, every sampler", "[cpu_render][furnace][compensation]") {
  // Both forms, a broad and a narrow lobe of each parametrization: the material path (runtime
  // dispatch, compensation.hpp) against its quadrature albedo, which is 1 within the fit's 1e-4.
  for (sb::energy_form form : {sb::energy_form::plain, sb::energy_form::neumann})
    for (cr::sampling s : {cr::sampling::cosine, cr::sampling::brdf, cr::sampling::mis}) {
      // Cosine sampling only where the lobe is broad enough for it (as in the first test).
      const std::vector<double> ns = s == cr::sampling::cosine ? std::vector<double>{2.0, 10.0} : std::vector<double>{2.0, 250.0};
      cr::options o = small_grid(cr::scene::furnace, {sb::model::modified_schlick, sb::model::blinn_phong}, ns, 200,
                                 240);  // cells of 37 pixels
      o.spp = furnace_spp / 2;
      o.sampler = s;
      o.energy = {form, true, true};
      o = cr::with_defaults(o);
      for (std::size_t c = 0; c < o.ns.size(); ++c) {
        const cr::cell cl = cr::make_cell(o, 0, int(c));
        CHECK(std::fabs(sb::material_albedo(cl.material, 1.0, albedo_rel_tol).value - 1) < 2e-4);
      }
      check_furnace(o);
    }
}

TEST_CASE("direct-light pixels are the library's BRDF times N.L", "[cpu_render][spheres]") {
  cr::options o = small_grid(cr::scene::spheres, {}, {}, 280, every_model_height(380));
  const cr::image img = cr::render(o, {});
  const cr::grid_layout g = cr::make_layout(o);
  REQUIRE(g.cell > 0);
  const glm::vec3 L = glm::normalize(o.light);
  const float offsets[4][2] = {{0.0f, 0.0f}, {-0.3f, 0.35f}, {0.5f, -0.5f}, {-0.8f, 0.1f}};
  int checked = 0;
  float max_abs_diff = 0.0f;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      for (const auto& off : offsets) {
        int x = 0, y = 0;
        pixel_in_cell(g, r, c, off[0], off[1], x, y);
        // N from the pixel centre, written out here (not through sphere_at).
        const float dx = (static_cast<float>(x) + 0.5f - g.center_x(c)) / g.radius;
        const float dy = -((static_cast<float>(y) + 0.5f - g.center_y(r)) / g.radius);
        const float rr = dx * dx + dy * dy;
        REQUIRE(rr < 1.0f);
        const glm::vec3 N(dx, dy, std::sqrt(1.0f - rr));
        const sb::model m = o.models[static_cast<std::size_t>(r)];
        const float n = static_cast<float>(o.ns[static_cast<std::size_t>(c)]);
        const float coef = static_cast<float>(sb::norm(m, static_cast<double>(n)));
        const std::size_t i = index(img, x, y);
        REQUIRE(img.inside[i] == 1);
        for (int k = 0; k < 3; ++k) {
          const float want = sb::visit_model(
              m, [&](auto tag) { return expected_direct<decltype(tag)::value>(N, L, n, coef, k); });
          const float got = img.radiance[i][k];
          INFO(sb::info(m).name << " n = " << n << " pixel (" << x << ", " << y << ") channel " << k << " want "
                                << want << " got " << got);
          CHECK(got == want);
          max_abs_diff = std::max(max_abs_diff, std::fabs(got - want));
          // Display: Reinhard, sRGB, round(255 v).
          const float e = o.exposure * want;
          CHECK(img.rgb[3 * i + static_cast<std::size_t>(k)] == cr::to_unorm8(cr::srgb_encode(e / (1.0f + e))));
        }
        ++checked;
      }
  std::printf("direct light: %d pixels, max |renderer - brdf N.L| = %g\n", checked, static_cast<double>(max_abs_diff));
  // The background is the 8-bit clear colour of render_spheres.
  const std::size_t corner = index(img, o.width - 1, 0);
  CHECK(img.inside[corner] == 0);
  for (int k = 0; k < 3; ++k) CHECK(img.rgb[3 * corner + static_cast<std::size_t>(k)] == cr::background_rgb8[static_cast<std::size_t>(k)]);
}

TEST_CASE("images do not depend on the thread count", "[cpu_render][threads]") {
  for (cr::scene kind : {cr::scene::spheres, cr::scene::furnace}) {
    cr::options o = small_grid(kind, {sb::model::modified_schlick, sb::model::gaussian_half}, {2.0, 250.0}, 120, 140);
    o.spp = 16;  // enough to make every pixel's generator matter, little time
    o.threads = 1;
    const cr::image ref = cr::render(o, {});
    for (int threads : {2, 3, 7}) {
      o.threads = threads;
      int calls = 0, last = -1;
      const cr::image img = cr::render(o, [&](int done, int total) {
        ++calls;
        last = done;
        CHECK(total == o.height);
      });
      INFO((kind == cr::scene::furnace ? "furnace" : "spheres") << " with " << threads << " threads");
      CHECK(calls >= 1);
      CHECK(last == o.height);
      CHECK(img.radiance == ref.radiance);
      CHECK(img.std_error == ref.std_error);
      CHECK(img.rgb == ref.rgb);
    }
  }
}

TEST_CASE("furnace estimates depend on the seed only", "[cpu_render][furnace]") {
  const glm::dvec3 N = glm::normalize(glm::dvec3(0.3, -0.2, 0.9));
  const double coef = sb::norm(sb::model::phong, 10.0);
  const cr::estimate a = cr::furnace_pixel(sb::model::phong, N, 10.0, coef, 64, 42, cr::sampling::cosine);
  const cr::estimate b = cr::furnace_pixel(sb::model::phong, N, 10.0, coef, 64, 42, cr::sampling::cosine);
  const cr::estimate c = cr::furnace_pixel(sb::model::phong, N, 10.0, coef, 64, 43, cr::sampling::cosine);
  CHECK(a.mean == b.mean);
  CHECK(a.std_error == b.std_error);
  CHECK(a.mean != c.mean);
  // Every pixel of an image gets its own seed (splitmix64 is a bijection of the pixel index).
  std::vector<std::uint64_t> seeds;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) seeds.push_back(cr::pixel_seed(1, x, y, 64));
  std::sort(seeds.begin(), seeds.end());
  CHECK(std::adjacent_find(seeds.begin(), seeds.end()) == seeds.end());
}

TEST_CASE("options outside the domain are refused with a message", "[cpu_render][bad_input]") {
  cr::options o = cr::with_defaults(cr::options{});
  CHECK(cr::check_options(o).empty());
  cr::options bad = o;
  bad.width = 15;
  CHECK_FALSE(cr::check_options(bad).empty());
  bad = o;
  bad.ns = {-1.0};
  CHECK_FALSE(cr::check_options(bad).empty());
  bad = o;
  bad.light = glm::vec3(0.0f);
  CHECK_FALSE(cr::check_options(bad).empty());
  bad = o;
  bad.width = 100;  // 8 x 5 spheres and their labels do not fit in 100 x 760
  CHECK_FALSE(cr::check_options(bad).empty());
  bad = o;
  bad.spp = 1;
  CHECK_FALSE(cr::check_options(bad).empty());
  bad = o;
  bad.threads = 0;
  CHECK_FALSE(cr::check_options(bad).empty());
}
