// CPU renderer of the sphere grid (see cpu_render.hpp for the conventions).
#include "cpu_render.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <glm/geometric.hpp>

#include <schlickbrdf/sampling.hpp>

#include "text.hpp"

namespace cpu_render {

namespace {

// splitmix64 (Steele, Lea, Flood 2014, "Fast Splittable Pseudorandom Number Generators"): a
// bijective 64-bit mix, so distinct pixel indices give distinct, well-spread seeds.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// PCG32 (O'Neill 2014, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
// Algorithms for Random Number Generation"), pcg32_srandom_r seeding, one stream.
class pcg32 {
 public:
  explicit pcg32(std::uint64_t seed) {
    next();
    state_ += seed;
    next();
  }
  std::uint32_t next() {
    std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1 - 2^-32]: never 1, so sqrt(1 - xi) > 0 below.
  double uniform() { return next() * 0x1p-32; }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 0xDA3E39CB94B95BDBull;  // PCG's default stream (odd)
};

// Welford's running mean and variance (Welford 1962): stable for the peaked weights of large n.
struct running_stats {
  long long count = 0;
  double mean = 0;
  double m2 = 0;
  void add(double w) {
    ++count;
    const double d = w - mean;
    mean += d / static_cast<double>(count);
    m2 += d * (w - mean);
  }
  estimate result() const {
    estimate e;
    e.mean = mean;
    e.std_error = count > 1 ? std::sqrt(m2 / static_cast<double>(count - 1) / static_cast<double>(count)) : 0.0;
    return e;
  }
};

// Malley's method: a uniform point on the disk lifted to the hemisphere of N (tangents t, b),
// pdf = N.L / pi.
glm::dvec3 cosine_direction(const glm::dvec3& N, const glm::dvec3& t, const glm::dvec3& b, double xi1, double xi2) {
  const double r = std::sqrt(xi1);
  const double phi = 2.0 * sb::pi_v<double> * xi2;
  return r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(1.0 - xi1) * N;
}

// What the furnace estimators need of a BRDF: its value, its importance sample and its pdf. The
// compile-time model (no dispatch in the loop) and a material in an energy form.
template <sb::model M>
struct model_bsdf {
  double n, coef;
  double brdf(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V) const { return sb::brdf<M>(N, L, V, n, coef); }
  sb::sample_result<double> sample(const glm::dvec3& N, const glm::dvec3& V, double xi1, double xi2) const {
    return sb::sample<M>(N, V, n, coef, xi1, xi2);
  }
  double pdf(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L) const { return sb::pdf<M>(N, V, L, n); }
};

struct material_bsdf {
  const sb::energy_material<double>& mat;
  double brdf(const glm::dvec3& N, const glm::dvec3& L, const glm::dvec3& V) const { return sb::brdf(mat, N, L, V); }
  sb::sample_result<double> sample(const glm::dvec3& N, const glm::dvec3& V, double xi1, double xi2) const {
    return sb::sample(mat, N, V, xi1, xi2);
  }
  double pdf(const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& L) const { return sb::pdf(mat, N, V, L); }
};

template <class Bsdf>
estimate furnace_cosine(const Bsdf& bsdf, const glm::dvec3& N, int spp, std::uint64_t seed) {
  const glm::dvec3 V(0.0, 0.0, 1.0);
  glm::dvec3 t, b;
  sb::orthonormal_basis(N, t, b);  // Duff et al. 2017, the library's (sampling.hpp)
  pcg32 rng(seed);
  running_stats stats;
  for (int i = 0; i < spp; ++i) {
    const double xi1 = rng.uniform();
    const double xi2 = rng.uniform();
    const glm::dvec3 L = cosine_direction(N, t, b, xi1, xi2);
    // weight = f (N.L) / pdf = pi f: the sky radiance is 1 in every direction above N.
    stats.add(sb::pi_v<double> * bsdf.brdf(N, L, V));
  }
  return stats.result();
}

// The library's importance sampling: L drawn from the lobe around R (reflect models) or H
// around N (half models), weight = f (N.L) / pdf, exactly 0 for a sample below the horizon
// (valid == false), which keeps the estimator unbiased.
template <class Bsdf>
estimate furnace_brdf(const Bsdf& bsdf, const glm::dvec3& N, int spp, std::uint64_t seed) {
  const glm::dvec3 V(0.0, 0.0, 1.0);
  pcg32 rng(seed);
  running_stats stats;
  for (int i = 0; i < spp; ++i) {
    const double xi1 = rng.uniform();
    const double xi2 = rng.uniform();
    stats.add(bsdf.sample(N, V, xi1, xi2).weight);
  }
  return stats.result();
}

// One-sample multiple importance sampling (Veach and Guibas 1995, "Optimally Combining Sampling
// Techniques for Monte Carlo Rendering"), balance heuristic: each sample picks cosine or brdf
// sampling with probability 1/2 and is weighted by f (N.L) / (pdf_cos / 2 + pdf_brdf / 2), so
// it keeps the low variance of cosine sampling where the lobe is wide (half models at small n)
// and that of brdf sampling where it is narrow.
template <class Bsdf>
estimate furnace_mis(const Bsdf& bsdf, const glm::dvec3& N, int spp, std::uint64_t seed) {
  const glm::dvec3 V(0.0, 0.0, 1.0);
  glm::dvec3 t, b;
  sb::orthonormal_basis(N, t, b);  // Duff et al. 2017, the library's (sampling.hpp)
  pcg32 rng(seed);
  running_stats stats;
  for (int i = 0; i < spp; ++i) {
    const bool cosine = rng.next() < 0x80000000u;
    const double xi1 = rng.uniform();
    const double xi2 = rng.uniform();
    glm::dvec3 L;
    if (cosine) {
      L = cosine_direction(N, t, b, xi1, xi2);
    } else {
      L = bsdf.sample(N, V, xi1, xi2).L;
    }
    const double NoL = glm::dot(N, L);
    const double f = bsdf.brdf(N, L, V);
    const double p = 0.5 * (NoL > 0.0 ? NoL / sb::pi_v<double> : 0.0) + 0.5 * bsdf.pdf(N, V, L);
    // f > 0 needs N.L > 0, where the cosine density alone is > 0: no 0/0.
    stats.add(f > 0.0 ? f * NoL / p : 0.0);
  }
  return stats.result();
}

}  // namespace

const char* sampling_name(sampling s) {
  return s == sampling::brdf ? "brdf" : s == sampling::mis ? "mis" : "cosine";
}

std::vector<double> default_ns() {
  const std::vector<float> ns = sbrdf_example::default_ns();
  return {ns.begin(), ns.end()};
}

options with_defaults(options o) {
  if (o.models.empty()) o.models = sbrdf_example::all_models();
  if (o.ns.empty()) o.ns = default_ns();
  return o;
}

std::string check_options(const options& o) {
  // [16, 16384]: render_spheres' range (16384 is the smallest Vulkan 1.1 desktop image limit).
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384)
    return "image size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is outside [16, 16384]^2";
  if (o.models.empty() || o.ns.empty()) return "the grid needs at least one model and one n";
  if (make_layout(o).cell == 0)
    return "image " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is too small for " +
           std::to_string(o.models.size()) + " x " + std::to_string(o.ns.size()) + " spheres and their labels";
  for (double n : o.ns) {
    std::string why = sb::check_specularity(n);
    if (!why.empty()) return "--n: " + why;
  }
  const float len2 = glm::dot(o.light, o.light);
  if (!std::isfinite(len2) || !(len2 > 0.0f)) return "the light direction must be a finite, non-zero vector x,y,z";
  if (!(o.exposure > 0.0f) || o.exposure > 1e6f) return "exposure must be in (0, 1e6]";
  if (o.spp < 2 || o.spp > 100000000) return "spp must be in [2, 1e8] (the standard error needs two samples)";
  if (o.threads < 1 || o.threads > 256) return "threads must be in [1, 256]";
  if (!(o.false_color_range > 0.0f) || !std::isfinite(o.false_color_range)) return "false colour range must be > 0";
  return {};
}

grid_layout make_layout(const options& o) {
  return sbrdf_example::layout_grid(o.width, o.height, static_cast<int>(o.models.size()),
                                    static_cast<int>(o.ns.size()));
}

cell make_cell(const options& o, int row, int col) {
  cell c;
  c.model = o.models[static_cast<std::size_t>(row)];
  // spheres: n is a float, as in render_spheres' storage buffer (coef then matches its n exactly).
  const double n = o.ns[static_cast<std::size_t>(col)];
  c.n = o.kind == scene::spheres ? static_cast<double>(static_cast<float>(n)) : n;
  const sb::norm_method method = sb::supports(c.model, o.method) ? o.method : sb::info(c.model).default_method;
  c.coef = o.energy.conserving ? sb::conserving_norm(c.model, o.energy.form, c.n) : sb::normalization(c.model, method, c.n);
  c.material = sb::make_energy_material(c.model, c.n, c.coef, o.energy);
  return c;
}

bool uses_energy_options(const options& o) {
  return o.energy.form != sb::energy_form::plain || o.energy.conserving || o.energy.compensated;
}

pixel_hit sphere_at(const grid_layout& g, int x, int y) {
  pixel_hit h;
  if (g.cell == 0 || x < g.x0 || y < g.y0) return h;
  const int col = (x - g.x0) / g.cell;
  const int row = (y - g.y0) / g.cell;
  if (col >= g.cols || row >= g.rows) return h;
  // The sphere lies inside its cell (radius 0.45 cell), so testing the own cell's sphere is enough.
  const float fx = static_cast<float>(x) + 0.5f;
  const float fy = static_cast<float>(y) + 0.5f;
  const float dx = (fx - g.center_x(col)) / g.radius;
  const float dy = (fy - g.center_y(row)) / g.radius;
  const float sx = dx, sy = -dy;  // image y points down, the sphere's y up
  const float rr = sx * sx + sy * sy;
  if (!(rr < 1.0f)) return h;
  h.hit = true;
  h.row = row;
  h.col = col;
  h.N = glm::vec3(sx, sy, std::sqrt(1.0f - rr));
  return h;
}

glm::vec3 direct_radiance(sb::model m, sb::energy_form form, const sb::energy_material<double>* material,
                          const glm::vec3& N, const glm::vec3& L, float n, float coef) {
  const glm::vec3 V(0.0f, 0.0f, 1.0f);
  const float f = material != nullptr
                      ? static_cast<float>(sb::brdf(*material, glm::dvec3(N), glm::dvec3(L), glm::dvec3(V)))
                      : sb::brdf(m, form, N, L, V, n, coef);
  float NoL = glm::dot(N, L);
  NoL = NoL > 0.0f ? NoL : 0.0f;
  const float fNoL = f * NoL;
  return {light_color[0] * fNoL + ambient_color[0], light_color[1] * fNoL + ambient_color[1],
          light_color[2] * fNoL + ambient_color[2]};
}

template <class Bsdf>
estimate furnace_estimate(const Bsdf& bsdf, const glm::dvec3& N, int spp, std::uint64_t seed, sampling s) {
  if (s == sampling::brdf) return furnace_brdf(bsdf, N, spp, seed);
  if (s == sampling::mis) return furnace_mis(bsdf, N, spp, seed);
  return furnace_cosine(bsdf, N, spp, seed);
}

estimate furnace_pixel(sb::model m, const glm::dvec3& N, double n, double coef, int spp,
                       std::uint64_t seed, sampling s) {
  return sb::visit_model(m, [&](auto tag) {
    return furnace_estimate(model_bsdf<decltype(tag)::value>{n, coef}, N, spp, seed, s);
  });
}

estimate furnace_pixel(const sb::energy_material<double>& mat, const glm::dvec3& N, int spp, std::uint64_t seed,
                       sampling s) {
  return furnace_estimate(material_bsdf{mat}, N, spp, seed, s);
}

std::uint64_t pixel_seed(std::uint64_t seed, int x, int y, int w) {
  const auto index = static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(x);
  return splitmix64(seed ^ splitmix64(index));
}

glm::dvec3 furnace_normal(const glm::vec3& N) { return glm::normalize(glm::dvec3(N)); }

std::uint8_t encode_channel(float radiance, float exposure) {
  const float e = exposure * radiance;
  return to_unorm8(srgb_encode(e / (1.0f + e)));  // Reinhard
}

namespace {

std::string caption(const options& o, const glm::vec3& L) {
  char buf[200];
  if (o.kind == scene::spheres) return sbrdf_example::scene_caption(L, o.exposure, o.energy);
  if (o.false_color) {
    std::snprintf(buf, sizeof buf, "furnace, %d spp %s: blue loss, red gain, full at %g",
                  o.spp, sampling_name(o.sampler), static_cast<double>(o.false_color_range));
  } else {
    std::snprintf(buf, sizeof buf, "furnace: sky 1, albedo 1, %d spp %s, exposure %g, Reinhard",
                  o.spp, sampling_name(o.sampler), static_cast<double>(o.exposure));
  }
  return buf;
}

// The grid's labels (model names, "n=..." with n as a float, as render_spheres stores it) and
// the caption line, in cpu_render's own label style.
std::vector<sbrdf_example::label> picture_labels(const options& o, const grid_layout& g, const glm::vec3& L) {
  const std::vector<float> ns(o.ns.begin(), o.ns.end());
  std::vector<sbrdf_example::label> out = sbrdf_example::grid_labels(g, o.models, ns, sbrdf_example::cpu_label_style);
  out.push_back(sbrdf_example::caption_label(g, caption(o, L), sbrdf_example::cpu_label_style));
  return out;
}

void encode(const options& o, const grid_layout& g, const glm::vec3& L, image& img) {
  img.rgb.assign(3 * img.radiance.size(), 0);
  const bool furnace = o.kind == scene::furnace;
  for (std::size_t i = 0; i < img.radiance.size(); ++i) {
    std::uint8_t* px = &img.rgb[3 * i];
    if (!furnace && !img.inside[i]) {
      for (int k = 0; k < 3; ++k) px[k] = background_rgb8[static_cast<std::size_t>(k)];
    } else if (furnace && o.false_color) {
      // Display values, not linear: white at radiance 1, full red / blue at +-range.
      const float t = (img.radiance[i].x - 1.0f) / o.false_color_range;
      const float a = t < 0.0f ? -t : t;
      const std::uint8_t fade = to_unorm8(1.0f - a);
      px[0] = t < 0.0f ? fade : 255;
      px[1] = fade;
      px[2] = t < 0.0f ? 255 : fade;
    } else {
      for (int k = 0; k < 3; ++k) px[k] = encode_channel(img.radiance[i][k], o.exposure);
    }
  }
  if (!o.labels) return;
  const std::array<std::uint8_t, 3>& color = furnace ? furnace_label_rgb8 : label_rgb8;
  for (const sbrdf_example::label& l : picture_labels(o, g, L))
    sbrdf_example::draw_label_rgb(img.rgb.data(), img.width, img.height, l, color.data());
}

}  // namespace

image render(const options& opts, const std::function<void(int, int)>& progress) {
  const options o = with_defaults(opts);
  const grid_layout g = make_layout(o);
  std::vector<cell> cells;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) cells.push_back(make_cell(o, r, c));

  image img;
  img.width = o.width;
  img.height = o.height;
  const auto npix = static_cast<std::size_t>(o.width) * static_cast<std::size_t>(o.height);
  const bool furnace = o.kind == scene::furnace;
  img.inside.assign(npix, 0);
  img.radiance.assign(npix, glm::vec3(furnace ? 1.0f : 0.0f));
  img.std_error.assign(npix, 0.0f);
  if (furnace && o.check) img.albedo.assign(npix, 1.0f);
  const glm::vec3 L = glm::normalize(o.light);
  const bool energy = uses_energy_options(o);

  auto shade_row = [&](int y) {
    for (int x = 0; x < o.width; ++x) {
      const pixel_hit h = sphere_at(g, x, y);
      if (!h.hit) continue;
      const cell& c = cells[static_cast<std::size_t>(h.row * g.cols + h.col)];
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(o.width) + static_cast<std::size_t>(x);
      img.inside[i] = 1;
      if (!furnace) {
        img.radiance[i] = direct_radiance(c.model, o.energy.form, o.energy.compensated ? &c.material : nullptr, h.N, L,
                                          static_cast<float>(c.n), static_cast<float>(c.coef));
        continue;
      }
      const glm::dvec3 N = furnace_normal(h.N);
      const std::uint64_t seed = pixel_seed(o.seed, x, y, o.width);
      const estimate e = energy ? furnace_pixel(c.material, N, o.spp, seed, o.sampler)
                                : furnace_pixel(c.model, N, c.n, c.coef, o.spp, seed, o.sampler);
      img.radiance[i] = glm::vec3(static_cast<float>(e.mean));
      img.std_error[i] = static_cast<float>(e.std_error);
      if (o.check) {
        // theta = acos(N.V) with V = (0, 0, 1); 1e-10: far below any Monte Carlo error.
        const double theta = std::acos(std::min(N.z, 1.0));
        img.albedo[i] = static_cast<float>(sb::material_albedo(c.material, theta, 1e-10).value);
      }
    }
  };

  // Rows go to whichever thread is free (an atomic counter): the furnace's cost varies a lot
  // between rows of margin and rows through spheres, so fixed slices would leave a core idle.
  std::atomic<int> next_row{0};
  std::atomic<int> rows_done{0};
  int workers_done = 0;
  std::mutex mutex;
  std::condition_variable cv;
  std::vector<std::thread> pool;
  const int nthreads = std::min(o.threads, o.height);
  for (int t = 0; t < nthreads; ++t) {
    pool.emplace_back([&] {
      for (int y = next_row++; y < o.height; y = next_row++) {
        shade_row(y);
        ++rows_done;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++workers_done;
      cv.notify_all();
    });
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      // 100 ms: a smooth bar at a negligible cost; the predicate wakes us as soon as all are done.
      const bool done = cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return workers_done == nthreads; });
      if (progress) progress(rows_done.load(), o.height);
      if (done) break;
    }
  }
  for (std::thread& th : pool) th.join();
  encode(o, g, L, img);
  return img;
}

std::vector<cell_check> check_cells(const options& opts, const image& img) {
  const options o = with_defaults(opts);
  const grid_layout g = make_layout(o);
  std::vector<cell_check> out(static_cast<std::size_t>(g.rows * g.cols));
  std::vector<double> sum_z2(out.size(), 0.0), sum_se2(out.size(), 0.0);
  std::vector<int> z_count(out.size(), 0);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      out[static_cast<std::size_t>(r * g.cols + c)].row = r;
      out[static_cast<std::size_t>(r * g.cols + c)].col = c;
    }
  if (img.albedo.empty()) return out;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const pixel_hit h = sphere_at(g, x, y);
      if (!h.hit) continue;
      const std::size_t k = static_cast<std::size_t>(h.row * g.cols + h.col);
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x);
      cell_check& cc = out[k];
      const double v = img.radiance[i].x;
      const double a = img.albedo[i];
      const double se = img.std_error[i];
      ++cc.pixels;
      cc.mean_radiance += v;
      cc.mean_albedo += a;
      cc.mean_abs_diff += std::fabs(v - a);
      cc.mean_std_error += se;
      sum_se2[k] += se * se;
      if (se > 0.0) {
        const double z = (v - a) / se;
        sum_z2[k] += z * z;
        ++z_count[k];
        if (std::fabs(z) > 3.0) cc.frac_z_gt3 += 1.0;
      }
    }
  for (std::size_t k = 0; k < out.size(); ++k) {
    cell_check& cc = out[k];
    if (cc.pixels == 0) continue;
    const double np = cc.pixels;
    const double diff = cc.mean_radiance - cc.mean_albedo;
    cc.mean_radiance /= np;
    cc.mean_albedo /= np;
    cc.mean_abs_diff /= np;
    cc.mean_std_error /= np;
    // Pixels are independent (own seeds), so the cell mean's variance is sum se^2 / pixels^2.
    cc.cell_z = sum_se2[k] > 0.0 ? diff / std::sqrt(sum_se2[k]) : 0.0;
    if (z_count[k] > 0) {
      cc.rms_z = std::sqrt(sum_z2[k] / z_count[k]);
      cc.frac_z_gt3 /= z_count[k];
    }
  }
  return out;
}

}  // namespace cpu_render
