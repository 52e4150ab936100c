#pragma once
// Pre-generated, seeded inputs shared by every CPU benchmark of one floating type.
//
// Directions: N uniform on the unit sphere; L and V uniform (in solid angle) on N's upper
// hemisphere, strictly above it. They are drawn in double and rounded to T, then renormalized in
// T, so float and double see the same geometry. Cosines are computed from them in T; the lobe
// cosines u (R.V and N.H) by the library's reflect_cosine / half_cosine. About half of the R.V
// values are <= 0 (the lobes clamp them to 0), as for any BRDF evaluated at arbitrary L and V.
// Specularities for the normalization benchmarks: log-uniform in [1, 1000].

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace schlickbrdf::bench {

// Inputs in the pool; each benchmark iteration evaluates the next `chunk` of them, so branchy
// code (libm's pow, scalar selects) cannot learn a short repeating pattern. Powers of two.
constexpr std::size_t pool_size = 32768;
constexpr std::size_t chunk_size = 1024;
// Seed of every generator (std::mt19937_64).
constexpr unsigned long long input_seed = 20240611ull;

template <class T>
struct input_set {
  std::vector<glm::vec<3, T>> N, L, V;  // unit directions, array of structures
  std::vector<T> NoL, NoV, LoV;          // cosines, structure of arrays
  std::vector<T> u_reflect, u_half;      // lobe cosines R.V and N.H
  std::vector<T> specularity;            // n values for the normalization benchmarks
  double fraction_reflect_positive = 0;  // share of R.V > 0
};

template <class T>
const input_set<T>& inputs();

}  // namespace schlickbrdf::bench
