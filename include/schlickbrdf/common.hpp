#pragma once
// Shared helpers of the schlickbrdf core: the function qualifier, constants, the
// selects every lobe uses, and the two lobe-cosine parametrizations.
// GLSL twin: shaders/schlickbrdf/common.glsl

#include <cmath>
#include <limits>
#include <type_traits>

// Single place to add __host__ __device__, [[nodiscard]] or force-inline later.
#define SBRDF_FUNC inline

namespace schlickbrdf {

// pi to 21 significant digits; T(...) rounds decimal -> double -> T exactly as glslang does
// for a GLSL literal, so both twins see the same constant (no f-suffixed literals here).
template <class T>
constexpr T pi_v = T(3.14159265358979323846);

template <class T>
SBRDF_FUNC void check_floating() {
  static_assert(std::is_floating_point<T>::value, "schlickbrdf: T must be a floating-point type");
}

// Clamp written as selects (not std::fmax/std::fmin): compilers turn these into blend
// instructions, so loops over the lobes vectorize, and NaN-free inputs give the same result
// as a clamp. A NaN input compares false and yields `lo` for saturate: see README "Behaviour at
// the edges".
template <class T>
SBRDF_FUNC T saturate(T x) {
  check_floating<T>();
  T y = x < T(1) ? x : T(1);
  return y > T(0) ? y : T(0);
}

// Lobe cosine of the reflection parametrization: u = R.V with R = 2(N.L)N - L the mirror of L
// about N; expanded, R.V = 2 (N.L)(N.V) - L.V, so it needs only the three cosines.
// Phong 1975 and the paper use this one.
template <class T>
SBRDF_FUNC T reflect_cosine(T NoL, T NoV, T LoV) {
  check_floating<T>();
  return T(2) * NoL * NoV - LoV;
}

// Lobe cosine of the half-vector parametrization: u = N.H with H = (L+V)/|L+V|;
// |L+V| = sqrt(2 + 2 L.V) for unit L and V. Blinn 1977 uses this one.
// The denominator is floored at the smallest normal number: L = -V gives |L+V| = 0, and then
// N.L + N.V = 0 too, so the floor turns 0/0 into 0 instead of NaN.
template <class T>
SBRDF_FUNC T half_cosine(T NoL, T NoV, T LoV) {
  check_floating<T>();
  T len2 = T(2) + T(2) * LoV;
  T floor_len2 = std::numeric_limits<T>::min();
  len2 = len2 > floor_len2 ? len2 : floor_len2;
  return (NoL + NoV) / std::sqrt(len2);
}

// True when both directions are strictly above the horizon; a BRDF is 0 otherwise.
template <class T>
SBRDF_FUNC bool above_horizon(T NoL, T NoV) {
  check_floating<T>();
  return NoL > T(0) && NoV > T(0);
}

}  // namespace schlickbrdf
