#pragma once
// Batch API: structure-of-arrays in, array out, one material (n, coef) per call. The loops call
// the same inline core functions as the scalar API; every lobe is written with selects, so at
// -O3 (-march=native for AVX2/AVX-512) the rational lobes vectorize without -ffast-math
// (docs/performance.md says how that was checked). pow/exp/acos lobes call libm per element.
// C++ only (a shader is already data-parallel).

#include <cstddef>

#include "models.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// out[i] = BRDF of model M from NoL[i], NoV[i], LoV[i]. Arrays must not overlap `out`.
template <model M, class T>
void brdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T n, T coef,
                T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = model_traits<M>::brdf(NoL[i], NoV[i], LoV[i], n, coef);
}

// Runtime model: one dispatch per call, then the compile-time loop.
template <class T>
void brdf_batch(model m, const T* NoL, const T* NoV, const T* LoV, T n, T coef, T* out, std::size_t count) {
  visit_model(m, [&](auto tag) { brdf_batch<decltype(tag)::value>(NoL, NoV, LoV, n, coef, out, count); });
}

// out[i] = lobe of model M at the lobe cosine u[i].
template <model M, class T>
void lobe_batch(const T* __restrict u, T n, T* __restrict out, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = model_traits<M>::lobe(u[i], n);
}

template <class T>
void lobe_batch(model m, const T* u, T n, T* out, std::size_t count) {
  visit_model(m, [&](auto tag) { lobe_batch<decltype(tag)::value>(u, n, out, count); });
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
