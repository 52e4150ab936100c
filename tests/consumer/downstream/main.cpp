// Uses the consumer's installed library and schlickbrdf's installed headers through it.
#include <shading.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const double coef = schlickbrdf::modified_schlick_norm(2.0);
  const double f = shading::peak_brdf(2.0);
  std::printf("downstream: f(mirror) = %.17g\n", f);
  return std::fabs(f - coef * 1.024) < 1e-14 ? 0 : 1;
}
