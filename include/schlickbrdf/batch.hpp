#pragma once
// Batch API: structure-of-arrays in, array out, one material (n, coef) per call. The loops call
// the same inline core functions as the scalar API; every lobe is written with selects, so at
// -O3 (-march=native for AVX2/AVX-512) the rational lobes vectorize without -ffast-math
// (docs/performance.md says how that was checked). pow/exp/acos lobes call libm per element.
// The half-vector models' brdf_batch runs in chunks where detail::has_packed_sqrt: the lobe
// cosines of a chunk with the packed square root, then the lobe, so that its loops vectorize
// under -fmath-errno too (detail/packed_sqrt.hpp says why; the same bits as the scalar call).
// C++ only (a shader is already data-parallel).

#include <cstddef>

#include "detail/packed_sqrt.hpp"
#include "ggx.hpp"
#include "models.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

namespace detail {

// Elements per chunk of the half-vector and GGX loops: one array of it on the stack (1 KiB in
// float, 2 KiB in double; GGX three), small enough for L1 next to the inputs, large enough that
// the loop overhead per chunk does not show (256 is 16 AVX-512 vectors of floats).
inline constexpr std::size_t half_batch_chunk = 256;

// brdf_batch of a half-vector model, a chunk at a time in two vectorized loops around the packed
// square roots: |L+V|^2 (half_length2), |L+V| (packed_sqrt), then half_cosine_given, the lobe and
// the horizon, which is half_cosine and <model>_brdf operation for operation.
template <model M, class T>
void half_brdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T n, T coef,
                     T* __restrict out, std::size_t count) {
  T len[half_batch_chunk];
  for (std::size_t start = 0; start < count; start += half_batch_chunk) {
    const std::size_t size = count - start < half_batch_chunk ? count - start : half_batch_chunk;
    const T* l = NoL + start;
    const T* v = NoV + start;
    const T* lv = LoV + start;
    for (std::size_t i = 0; i < size; ++i) len[i] = half_length2(lv[i]);
    packed_sqrt(len, size);
    for (std::size_t i = 0; i < size; ++i) {
      const T u = half_cosine_given(l[i], v[i], lv[i], len[i]);
      out[start + i] = product_above_horizon(l[i], v[i], coef, model_traits<M>::lobe(u, n));
    }
  }
}

// ggx_brdf_batch in chunks: the three square roots of each element (|L+V| and the visibility's
// two) with packed_sqrt, then ggx_brdf's operations.
template <class T>
void ggx_chunked_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T alpha,
                       T* __restrict out, std::size_t count) {
  T len[half_batch_chunk], root_v[half_batch_chunk], root_l[half_batch_chunk];
  const T r = ggx_clamp_alpha(alpha);
  const T a2 = r * r;
  for (std::size_t start = 0; start < count; start += half_batch_chunk) {
    const std::size_t size = count - start < half_batch_chunk ? count - start : half_batch_chunk;
    const T* l = NoL + start;
    const T* v = NoV + start;
    const T* lv = LoV + start;
    for (std::size_t i = 0; i < size; ++i) {
      len[i] = half_length2(lv[i]);
      root_v[i] = ggx_root_argument(v[i], a2);
      root_l[i] = ggx_root_argument(l[i], a2);
    }
    packed_sqrt(len, size);
    packed_sqrt(root_v, size);
    packed_sqrt(root_l, size);
    for (std::size_t i = 0; i < size; ++i) {
      const T d = ggx_distribution(half_cosine_given(l[i], v[i], lv[i], len[i]), alpha);
      out[start + i] = product_above_horizon(l[i], v[i], d, ggx_visibility_given(l[i], v[i], root_v[i], root_l[i]));
    }
  }
}

}  // namespace detail

// out[i] = ggx_brdf(NoL[i], NoV[i], LoV[i], alpha) (ggx.hpp): GGX for comparisons, batched like
// the half-vector models. Arrays must not overlap `out`.
template <class T>
void ggx_brdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T alpha,
                    T* __restrict out, std::size_t count) {
  if constexpr (detail::has_packed_sqrt<T>) {
    detail::ggx_chunked_batch(NoL, NoV, LoV, alpha, out, count);
  } else {
    for (std::size_t i = 0; i < count; ++i) out[i] = ggx_brdf(NoL[i], NoV[i], LoV[i], alpha);
  }
}

// out[i] = BRDF of model M from NoL[i], NoV[i], LoV[i]. Arrays must not overlap `out`.
template <model M, class T>
void brdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T n, T coef,
                T* __restrict out, std::size_t count) {
  if constexpr (info(M).param == parametrization::half && detail::has_packed_sqrt<T>) {
    detail::half_brdf_batch<M>(NoL, NoV, LoV, n, coef, out, count);
  } else {
    for (std::size_t i = 0; i < count; ++i) out[i] = model_traits<M>::brdf(NoL[i], NoV[i], LoV[i], n, coef);
  }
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
