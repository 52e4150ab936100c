// A ten-line user of the installed headers: evaluates the paper's model and checks one known value.
#include <schlickbrdf/schlickbrdf.hpp>

#include <cmath>
#include <cstdio>

int main() {
  namespace sb = schlickbrdf;
  const double n = 2.0;
  const double coef = sb::modified_schlick_norm(n);  // 0.59961981330228353 (paper: 0.600)
  const glm::dvec3 N(0, 0, 1), L(0, 0.6, 0.8), V(0, -0.6, 0.8);  // V is the mirror of L: lobe peak
  const double f = sb::brdf<sb::model::modified_schlick>(N, L, V, n, coef);
  std::printf("coef(2) = %.17g, f(mirror) = %.17g\n", coef, f);
  return std::fabs(f - coef * 1.024) < 1e-14 ? 0 : 1;
}
