// sbrdf_example_check: the pixel checks of the example ctests.
//
//   sbrdf_example_check pixels IMAGE.png [scene options]
//       Every sphere pixel of a render_spheres image against the C++ twin of the fragment shader
//       (sbrdf_example::shade<float>, same cosines, same BRDF, same tone map), the background
//       between the spheres against the clear colour, and the labels' presence.
//   sbrdf_example_check webgl SCREENSHOT.png [scene options]
//       The same for a screenshot of the WebGL2 page (examples/web): its own tolerance, no labels.
//   sbrdf_example_check compare SCREENSHOT.png HEADLESS.png [scene options]
//       The sphere discs of a viewer screenshot against the headless render of the same settings.
// Scene options are those of render_spheres (--size, --models, --n, --light, --exposure), so the
// layout and every cell are rebuilt exactly as the programs built them. Exit 0 pass, 1 fail, 2 usage.
#include <schlickbrdf/models.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "image_io.hpp"
#include "scene.hpp"
#include "scene_cli.hpp"

namespace ex = sbrdf_example;
namespace sb = schlickbrdf;

namespace {

// GPU (lavapipe) against the C++ float twin after both are quantized to 8 bits: the operations are
// the same and `precise`/-ffp-contract=off keep their order, so the differences left are pow()
// (1.3e-4 relative at n = 1000 on lavapipe, docs/gpu-precision.md), exp() for the Gaussians (up to
// 64 ULP) and the driver's
// float->UNORM rounding; each moves a value by far less than one 8-bit level, so a value that
// lands next to a rounding boundary may flip by 1 and never by 2. Tolerance: 1 level per channel.
constexpr int kTwinToleranceLevels = 1;
// The same check against the double-precision reference is reported, not enforced: the float
// evaluation itself (1 - u near a sharp peak) may move a pixel by a level there.
// Pixels this close to the silhouette (|rr - 1| in radii squared) are skipped: inside/outside
// flips there when a driver's division rounds differently (2.5 ULP allowed by Vulkan).
constexpr double kSilhouetteBand = 1e-4;
// Fewer checked pixels than this per sphere means the layout is broken (a sphere of radius r has
// about pi r^2 of them).
constexpr double kMinCoverage = 0.9;
// Failing spheres printed one line each; the rest are counted.
constexpr long kMaxFailuresShown = 8;

// WebGL2 page in headless Chromium (SwiftShader) against the same C++ float twin: GLSL ES 3.00
// has no `precise`, so the driver may contract and re-associate the page's shading and the
// library's arithmetic, and SwiftShader's pow/exp/log are its own. Each of those moves the shaded
// value by a small relative amount, below one 8-bit level after the tone map, so what changes is
// a value next to a rounding boundary of the output flipping by one level. Tolerance: 1 level per
// channel (measured: 10 of 412,560 values differ by 1 on the default grid, none by 2;
// docs/examples.md).
constexpr int kWebglToleranceLevels = 1;
// Viewer screenshot against the headless render: same device, shaders and settings, the
// swapchain is UNORM as the offscreen image is, so the discs should be equal; what may differ is
// a presentation engine's own conversion. Bounds: mean absolute difference over all disc pixels
// and channels at most 0.5 levels, and no channel more than 2 levels apart.
constexpr double kCompareMeanLevels = 0.5;
constexpr int kCompareMaxLevels = 2;

struct usage_error {
  std::string message;
};

ex::scene_settings parse_scene(int argc, char** argv, int first, std::vector<std::string>& positional) {
  CLI::App app{"sbrdf_example_check"};
  app.name("sbrdf_example_check");
  ex::scene_settings defaults;
  ex::scene_cli raw;
  ex::add_scene_options(app, raw, defaults);
  app.add_option("files", positional)->required();
  std::vector<std::string> rev;
  for (int i = argc - 1; i >= first; --i) rev.push_back(argv[i]);
  try {
    app.parse(rev);
  } catch (const CLI::ParseError& e) {
    throw usage_error{e.what()};
  }
  try {
    if (raw.size.empty()) throw std::invalid_argument("--size is required (the image size)");
    return ex::finish_scene(raw, defaults);
  } catch (const std::invalid_argument& e) {
    throw usage_error{e.what()};
  }
}

// What differs between the image checks: the tolerance, and whether the image has labels.
struct pixel_rules {
  int tolerance_levels;
  bool labels;
};

int check_pixels(const std::string& path, const ex::scene_settings& s, const pixel_rules& rules) {
  const ex::rgba_image img = ex::read_png(path);
  if (img.width != s.width || img.height != s.height) {
    std::printf("FAIL: %s is %dx%d, expected %dx%d\n", path.c_str(), img.width, img.height, s.width, s.height);
    return 1;
  }
  const ex::grid_layout g = ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()),
                                            static_cast<int>(s.ns.size()));
  const std::vector<ex::gpu_cell> cells = ex::make_cells(g, s.models, s.ns, s.energy);
  std::array<long, 4> hist{};  // |GPU - float twin| = 0, 1, 2, >2 levels
  long checked = 0, background = 0, background_bad = 0, silhouette = 0, failures = 0;
  int max_twin = 0, max_double = 0;
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    const ex::gpu_cell& c = cells[ci];
    const float coef_f = ex::cell_coef<float>(c);
    const double coef_d = ex::cell_coef<double>(c);
    // A compensated cell: the material the GPU got (float) and its double reference.
    std::optional<sb::energy_material<float>> mat_f;
    std::optional<sb::energy_material<double>> mat_d;
    if (c.compensated != 0) {
      mat_f = ex::cell_material<float>(c, s.energy);
      mat_d = ex::cell_material<double>(c, s.energy);
    }
    const sb::energy_material<float>* pf = mat_f ? &*mat_f : nullptr;
    const sb::energy_material<double>* pd = mat_d ? &*mat_d : nullptr;
    const int col = static_cast<int>(ci) % g.cols, row = static_cast<int>(ci) / g.cols;
    const int xa = g.x0 + col * g.cell, ya = g.y0 + row * g.cell;
    long in_this = 0;
    int worst = 0, wx = 0, wy = 0;
    for (int y = ya; y < ya + g.cell; ++y)
      for (int x = xa; x < xa + g.cell; ++x) {
        const std::uint8_t* p = img.at(x, y);
        const ex::shaded<float> f = ex::shade<float>(c, coef_f, pf, s.light, s.exposure, x, y);
        if (std::abs(static_cast<double>(f.rr) - 1.0) < kSilhouetteBand) {
          ++silhouette;
          continue;
        }
        if (!f.inside) {
          ++background;
          for (int k = 0; k < 3; ++k)
            if (p[k] != ex::background_rgb8[static_cast<std::size_t>(k)]) {
              ++background_bad;
              break;
            }
          continue;
        }
        const ex::shaded<double> d = ex::shade<double>(c, coef_d, pd, s.light, s.exposure, x, y);
        ++checked;
        ++in_this;
        for (int k = 0; k < 3; ++k) {
          const int diff = std::abs(int(p[k]) - int(ex::to_unorm8(f.rgb[k])));
          const int diff_d = std::abs(int(p[k]) - int(ex::to_unorm8(d.rgb[k])));
          ++hist[static_cast<std::size_t>(std::min(diff, 3))];
          max_double = std::max(max_double, diff_d);
          if (diff > worst) {
            worst = diff;
            wx = x;
            wy = y;
          }
        }
      }
    max_twin = std::max(max_twin, worst);
    const double expected = 3.14159265358979 * double(c.radius) * double(c.radius);
    const bool ok = worst <= rules.tolerance_levels && double(in_this) >= kMinCoverage * expected;
    if (!ok && ++failures <= kMaxFailuresShown) {
      const ex::shaded<float> f = ex::shade<float>(c, coef_f, pf, s.light, s.exposure, wx, wy);
      const std::uint8_t* p = img.at(wx, wy);
      std::printf("FAIL: %s n=%g: %ld pixels (expected ~%.0f), worst %d levels at (%d,%d): GPU %d %d %d, C++ %d %d %d\n",
                  sb::info(static_cast<sb::model>(c.model)).name, double(c.n), in_this, expected, worst, wx, wy, p[0], p[1], p[2],
                  ex::to_unorm8(f.rgb[0]), ex::to_unorm8(f.rgb[1]), ex::to_unorm8(f.rgb[2]));
    }
  }
  // Labels: the left margin must hold label-coloured pixels (model names).
  long label_pixels = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < g.x0; ++x) {
      const std::uint8_t* p = img.at(x, y);
      if (p[0] == ex::label_rgb8[0] && p[1] == ex::label_rgb8[1] && p[2] == ex::label_rgb8[2]) ++label_pixels;
    }
  std::printf("checked %ld sphere pixels x 3 channels in %zu spheres (%zu models x %zu n) of %s\n", checked,
              cells.size(), s.models.size(), s.ns.size(), path.c_str());
  std::printf("|GPU - C++ float twin| in 8-bit levels: 0: %ld, 1: %ld, 2: %ld, >2: %ld (max %d, tolerance %d)\n",
              hist[0], hist[1], hist[2], hist[3], max_twin, rules.tolerance_levels);
  std::printf("|GPU - C++ double reference|: max %d levels (reported only)\n", max_double);
  if (failures > 0) std::printf("%ld of %zu spheres failed\n", failures, cells.size());
  std::printf("background pixels: %ld, not the clear colour: %ld; silhouette band skipped: %ld; label pixels: %ld\n",
              background, background_bad, silhouette, label_pixels);
  const bool pass = failures == 0 && background_bad == 0 && checked > 0 && (label_pixels > 0 || !rules.labels);
  std::printf("%s\n", pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}

int compare(const std::string& shot_path, const std::string& ref_path, const ex::scene_settings& s) {
  const ex::rgba_image shot = ex::read_png(shot_path), ref = ex::read_png(ref_path);
  if (shot.width != ref.width || shot.height != ref.height || shot.width != s.width || shot.height != s.height) {
    std::printf("FAIL: sizes differ: screenshot %dx%d, headless %dx%d, settings %dx%d\n", shot.width, shot.height,
                ref.width, ref.height, s.width, s.height);
    return 1;
  }
  const ex::grid_layout g = ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()),
                                            static_cast<int>(s.ns.size()));
  const std::vector<ex::gpu_cell> cells = ex::make_cells(g, s.models, s.ns, s.energy);
  double sum = 0;
  long values = 0;
  int max_diff = 0, mx = 0, my = 0;
  for (const ex::gpu_cell& c : cells) {
    const int x0 = static_cast<int>(c.center[0] - c.radius) - 1, x1 = static_cast<int>(c.center[0] + c.radius) + 1;
    const int y0 = static_cast<int>(c.center[1] - c.radius) - 1, y1 = static_cast<int>(c.center[1] + c.radius) + 1;
    for (int y = std::max(0, y0); y <= std::min(s.height - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(s.width - 1, x1); ++x) {
        const ex::shaded<float> f = ex::shade<float>(c, 1.0f, nullptr, s.light, s.exposure, x, y);
        if (!f.inside || std::abs(double(f.rr) - 1.0) < kSilhouetteBand) continue;
        for (int k = 0; k < 3; ++k) {
          const int d = std::abs(int(shot.at(x, y)[k]) - int(ref.at(x, y)[k]));
          sum += d;
          ++values;
          if (d > max_diff) {
            max_diff = d;
            mx = x;
            my = y;
          }
        }
      }
  }
  const double mean = values ? sum / double(values) : 0.0;
  std::printf("compared %ld disc pixel values of %s with %s: mean |diff| %.4f levels (bound %.2f), max %d at (%d,%d) (bound %d)\n",
              values, shot_path.c_str(), ref_path.c_str(), mean, kCompareMeanLevels, max_diff, mx, my, kCompareMaxLevels);
  const bool pass = values > 0 && mean <= kCompareMeanLevels && max_diff <= kCompareMaxLevels;
  std::printf("%s\n", pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw usage_error{"usage: sbrdf_example_check pixels IMAGE | webgl SCREENSHOT | compare SHOT HEADLESS [scene options]"};
    const std::string cmd = argv[1];
    std::vector<std::string> files;
    const ex::scene_settings s = parse_scene(argc, argv, 2, files);
    if (cmd == "pixels" && files.size() == 1) return check_pixels(files[0], s, {kTwinToleranceLevels, true});
    if (cmd == "webgl" && files.size() == 1) return check_pixels(files[0], s, {kWebglToleranceLevels, false});
    if (cmd == "compare" && files.size() == 2) return compare(files[0], files[1], s);
    throw usage_error{"usage: sbrdf_example_check pixels IMAGE | webgl SCREENSHOT | compare SHOT HEADLESS [scene options]"};
  } catch (const usage_error& e) {
    std::cerr << "sbrdf_example_check: " << e.message << "\n";
    return ex::exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "sbrdf_example_check: " << e.what() << "\n";
    return ex::exit_failure;
  }
}
