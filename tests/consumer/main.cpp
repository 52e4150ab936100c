// A user of schlickbrdf in ten lines (README "Using the library"): evaluates the paper's model at
// the mirror direction and checks it against a known value. Built by every consumer_* ctest.
#include <schlickbrdf/schlickbrdf.hpp>

#include <cmath>
#include <cstdio>

#if defined(CONSUMER_SHADING)
#include <shading.hpp>
#endif

static_assert(SCHLICKBRDF_VERSION >= 100, "schlickbrdf 0.1 or later");

int main() {
  namespace sb = schlickbrdf;
  const double n = 2.0;
  const double coef = sb::modified_schlick_norm(n);  // 0.59961981330228353 (paper: 0.600)
  const glm::dvec3 N(0, 0, 1), L(0, 0.6, 0.8), V(0, -0.6, 0.8);  // V is the mirror of L: lobe peak
  const double f = sb::brdf<sb::model::modified_schlick>(N, L, V, n, coef);
  std::printf("schlickbrdf %d.%d.%d: coef(2) = %.17g, f(mirror) = %.17g\n", SCHLICKBRDF_VERSION_MAJOR,
              SCHLICKBRDF_VERSION_MINOR, SCHLICKBRDF_VERSION_PATCH, coef, f);
  bool ok = std::fabs(f - coef * 1.024) < 1e-14;
  // [readme:gpu_material]
  // Once per material: the physically correct options (conserving, compensated, the Neumann form
  // for the reflect models) and the copy a shader reads as sbrdf_energy_material.
  const sb::model m = sb::model::modified_schlick;
  const sb::energy_material<float> mat = sb::make_energy_material(m, 50.0f, sb::physically_correct(m));
  const sb::gpu_energy_material gpu = sb::gpu_material(mat);  // std430, 680 bytes: a storage buffer
  // [/readme]
  ok = ok && gpu.compensated == 1 && gpu.count == mat.column.count && gpu.coef == mat.coef;
#if defined(CONSUMER_VENDORED_GLM)
  std::printf("built against the project's own glm::glm target\n");
#endif
#if defined(CONSUMER_SHADING)
  ok = ok && std::fabs(shading::peak_brdf(n) - f) < 1e-14;
#endif
  return ok ? 0 : 1;
}
