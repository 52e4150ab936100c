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
#if defined(CONSUMER_VENDORED_GLM)
  std::printf("built against the project's own glm::glm target\n");
#endif
#if defined(CONSUMER_SHADING)
  ok = ok && std::fabs(shading::peak_brdf(n) - f) < 1e-14;
#endif
  return ok ? 0 : 1;
}
