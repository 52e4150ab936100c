#include "shading.hpp"

namespace shading {
double peak_brdf(double n) {
  return schlickbrdf::modified_schlick_brdf(0.8, 0.8, 0.28, n, schlickbrdf::modified_schlick_norm(n));
}
}  // namespace shading
