#pragma once
// The C++ side of the GLSL parity shaders: parity_eval<T>(fn, args) evaluates the C++ function
// with id fn (tests/parity/shaders/parity_ids.h) on the inputs of one invocation, exactly as the
// shader's switch does for the GLSL twin. T = float is the transcription reference, T = double
// the accuracy reference, T = parity::vk_float the set of results the Vulkan rules allow and
// T = parity::lvp_float the set of results lavapipe's measured behaviour allows.
//
// parity_interval.hpp comes first: its std:: overloads must be visible where the core's
// templates are defined (see that file).

#include "parity_interval.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <utility>

#include "schlickbrdf/common.hpp"
#include "schlickbrdf/quadrature.hpp"

namespace schlickbrdf::parity {

// gauss_kronrod15 on the interval types, found by argument-dependent lookup from
// gaussian_panel_integral and preferred there as the more specialized overload: the library's
// own gauss_kronrod15, run in a quiet_scope. gaussian_panel_integral (and its GLSL twin, which
// computes only the Kronrod sum) uses only .value, and no comparison lies on the path to it;
// the comparisons of QUADPACK's error estimate would otherwise multiply the decision paths
// (up to 2^4 per panel) without changing the value.
template <rules R, class F>
gk15_result<basic_vk_float<R>> gauss_kronrod15(F&& f, basic_vk_float<R> a, basic_vk_float<R> b) {
  interval_detail::quiet_scope quiet;
  return schlickbrdf::gauss_kronrod15<basic_vk_float<R>>(std::forward<F>(f), a, b);
}

}  // namespace schlickbrdf::parity

#include "schlickbrdf/detail/rational_moment.hpp"
#include "schlickbrdf/lobes.hpp"
#include "schlickbrdf/models.hpp"
#include "schlickbrdf/vector.hpp"
#include "schlickbrdf/energy_form.hpp"
#include "schlickbrdf/compensation.hpp"
#include "schlickbrdf/sampling.hpp"
#include "schlickbrdf/fast_norm.hpp"  // the forms the fast normalizations share
#include "schlickbrdf/ggx.hpp"
#include "schlickbrdf/conversion.hpp"

#include "shaders/parity_ids.h"

namespace schlickbrdf::parity {

// A buffer float as the shader sees it: the value itself, or for an interval type an input
// interval (under the Vulkan rules a subnormal may be flushed on use).
template <class T>
T as_input(float x) {
  if constexpr (is_interval<T>::value)
    return T::input(x);
  else
    return static_cast<T>(x);
}

// Integers (model ids, k, panel counts, exponents) travel as exact float values.
inline int as_int(float x) { return static_cast<int>(x); }

template <class T>
glm::vec<3, T> as_vec3(const float* a) {
  return glm::vec<3, T>(as_input<T>(a[0]), as_input<T>(a[1]), as_input<T>(a[2]));
}

// Twin of parity_common.comp.
template <class T>
T parity_eval_common(int fn, const float* a) {
  auto x = [a](int k) { return as_input<T>(a[k]); };
  switch (fn) {
    case SBRDF_PARITY_SATURATE: return saturate(x(0));
    case SBRDF_PARITY_NONNEGATIVE: return nonnegative(x(0));
    case SBRDF_PARITY_CLAMP_SPECULARITY: return clamp_specularity(x(0));
    case SBRDF_PARITY_FLOOR_DENOMINATOR: return floor_denominator(x(0));
    case SBRDF_PARITY_ACOS_POLY: return acos_poly(x(0));
    case SBRDF_PARITY_LOBE_ACOS: return lobe_acos(x(0));
    case SBRDF_PARITY_REFLECT_COSINE: return reflect_cosine(x(0), x(1), x(2));
    case SBRDF_PARITY_HALF_COSINE: return half_cosine(x(0), x(1), x(2));
    case SBRDF_PARITY_ABOVE_HORIZON: return above_horizon(x(0), x(1)) ? T(1) : T(0);
    case SBRDF_PARITY_INTEGER_POWER: return detail::integer_power(x(0), as_int(a[1]));
    case SBRDF_PARITY_RATIONAL_MOMENT_2: {
      const T p[3] = {x(0), x(1), x(2)};
      return detail::rational_moment<T, 2>(p, x(3), x(4), as_int(a[5]), x(6));
    }
    case SBRDF_PARITY_RATIONAL_MOMENT_4: {
      const T p[5] = {x(0), x(1), x(2), x(3), x(4)};
      return detail::rational_moment<T, 4>(p, x(5), x(6), as_int(a[7]), x(8));
    }
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Twin of parity_lobes.comp.
template <class T>
T parity_eval_lobes(int fn, const float* a) {
  auto x = [a](int k) { return as_input<T>(a[k]); };
  switch (fn) {
#define SBRDF_X(name, id) \
  case SBRDF_PARITY_LOBE_OF(id): return name##_lobe(x(0), x(1));
    SBRDF_LOBE_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_LOBE: return lobe(static_cast<lobe_kind>(as_int(a[0])), x(1), x(2));
    case SBRDF_PARITY_LOBE_COSINE:
      return lobe_cosine(static_cast<parametrization>(as_int(a[0])), x(1), x(2), x(3));
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Twin of parity_norms.comp.
template <class T>
T parity_eval_norms(int fn, const float* a) {
  auto x = [a](int k) { return as_input<T>(a[k]); };
  const T n = x(0);
  switch (fn) {
    case SBRDF_PARITY_MODIFIED_SCHLICK_MOMENT: return modified_schlick_moment(n);
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_MOMENT: return modified_schlick_half_moment(n);
    case SBRDF_PARITY_SCHLICK_MOMENT: return schlick_moment(n);
    case SBRDF_PARITY_SCHLICK_HALF_MOMENT: return schlick_half_moment(n);
    case SBRDF_PARITY_GAUSSIAN_ENERGY: return gaussian_energy(n);
    case SBRDF_PARITY_GAUSSIAN_HALF_ENERGY: return gaussian_half_energy(n);
    case SBRDF_PARITY_GAUSSIAN_DAWSON_SERIES: return detail::gaussian_dawson_series(n, x(1));
    case SBRDF_PARITY_GAUSSIAN_PANEL_INTEGRAL: return detail::gaussian_panel_integral(n, x(1), x(2), as_int(a[3]));
#define SBRDF_X(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, ...) \
  case SBRDF_PARITY_NORM_OF(id): return name##_norm(n);                                                   \
    SBRDF_DETAIL_IF(has_paper, case SBRDF_PARITY_NORM_PAPER_OF(id) : return name##_norm_paper(n);, )       \
    SBRDF_DETAIL_IF(has_blinn8, case SBRDF_PARITY_NORM_BLINN8_OF(id) : return name##_norm_blinn8(n);, )
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_NORM: return norm(static_cast<model>(as_int(a[1])), n);
    case SBRDF_PARITY_NORM_ANALYTIC:
      return norm_analytic(static_cast<model>(as_int(a[1])), static_cast<norm_method>(as_int(a[2])), n);
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// An albedo column and a material from a row's floats (parity_io.glsl's parity_column and
// parity_material): the layouts of albedo_column<float> and gpu_energy_material.
template <class T>
albedo_column<T> parity_column(const float* a) {
  albedo_column<T> c{as_int(a[0]), as_input<T>(a[1]), as_input<T>(a[2]), {}, {}};
  for (int j = 0; j < albedo_column_capacity; ++j) {
    c.y[j] = as_input<T>(a[3 + j]);
    c.e[j] = as_input<T>(a[3 + albedo_column_capacity + j]);
  }
  return c;
}

// The material's fields that its BRDF reads (the fit itself is host data: left empty).
template <class T>
energy_material<T> parity_material(const float* a) {
  energy_material<T> m{};
  m.m = static_cast<model>(as_int(a[0]));
  m.options = energy_options{static_cast<energy_form>(as_int(a[1])), false, as_int(a[2]) != 0};
  m.n = as_input<T>(a[3]);
  m.coef = as_input<T>(a[4]);
  m.albedo_scale = as_input<T>(a[5]);
  m.compensation_scale = as_input<T>(a[6]);
  m.column = parity_column<T>(a + 7);
  return m;
}

// Twin of parity_brdf.comp.
template <class T>
T parity_eval_brdf(int fn, const float* a) {
  const T NoL = as_input<T>(a[0]), NoV = as_input<T>(a[1]), LoV = as_input<T>(a[2]);
  const T n = as_input<T>(a[3]), coef = as_input<T>(a[4]);
  switch (fn) {
#define SBRDF_X(name, id, ...) \
  case SBRDF_PARITY_BRDF_OF(id): return name##_brdf(NoL, NoV, LoV, n, coef);
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_BRDF: return brdf(static_cast<model>(as_int(a[5])), NoL, NoV, LoV, n, coef);
#define SBRDF_X(name, id, ...) \
  case SBRDF_PARITY_BRDF_FORM_OF(id): return brdf<model::name>(static_cast<energy_form>(as_int(a[5])), NoL, NoV, LoV, n, coef);
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_FORM_SCALE: return form_scale(static_cast<energy_form>(as_int(a[5])), NoL, NoV);
    case SBRDF_PARITY_BRDF_FORM:
      return brdf(static_cast<model>(as_int(a[6])), static_cast<energy_form>(as_int(a[5])), NoL, NoV, LoV, n, coef);
    case SBRDF_PARITY_GGX_DISTRIBUTION: return ggx_distribution(NoL, n);
    case SBRDF_PARITY_GGX_VISIBILITY: return ggx_visibility(NoL, NoV, n);
    case SBRDF_PARITY_GGX_BRDF: return ggx_brdf(NoL, NoV, LoV, n);
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Twin of parity_vec.comp (scalar results; SBRDF_PARITY_MIRROR is parity_eval_mirror).
template <class T>
T parity_eval_vec(int fn, const float* a) {
  const glm::vec<3, T> N = as_vec3<T>(a), L = as_vec3<T>(a + 3), V = as_vec3<T>(a + 6);
  const T n = as_input<T>(a[9]), coef = as_input<T>(a[10]);
  switch (fn) {
    case SBRDF_PARITY_BRDF_VEC: return brdf(static_cast<model>(as_int(a[11])), N, L, V, n, coef);
    case SBRDF_PARITY_BRDF_FORM_VEC:
      return brdf(static_cast<model>(as_int(a[11])), static_cast<energy_form>(as_int(a[12])), N, L, V, n, coef);
#define SBRDF_X(name, id, ...) \
  case SBRDF_PARITY_BRDF_VEC_OF(id): return brdf<model::name>(N, L, V, n, coef);
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Component c of a sample_result as parity_io.glsl's store_result writes it.
template <class T>
T sample_component(const sample_result<T>& s, int c) {
  if (c < 3) return s.L[c];
  if (c == 3) return s.pdf;
  if (c == 4) return s.weight;
  return s.valid ? T(1) : T(0);
}

// Decision paths one merged step of material_sample() may explore (kMaxPaths in parity_suite.cpp
// bounds a whole evaluation): the lobe's sampler on an interval xi (x / P, with P = E(N.V) itself
// an interval) and the Gaussian pdf at an interval L take more than 1024 on some inputs (84 of
// the 93,750 results at 1024, none at 16384).
constexpr int kMaxStepPaths = 16384;

// sample(material, ...). On the interval types, a compensated material's sample is composed as
// the library's sample() and detail::mixture_result() compose it (E(N.V), the direction, then at
// it the density, the base BRDF and the compensation lobe), each step merged over its own
// decision paths (merged_paths): their binary searches and branches would otherwise multiply
// past any path budget (870 of 93,750 results capped at 1024 paths with the plain composition,
// 738 with only E(N.V) and the direction merged). The union of a step forgets only how its
// result correlates with the other steps, so the interval is wider, never wrong.
template <class T, glm::qualifier Q>
sample_result<T, Q> material_sample(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                    T xi1, T xi2) {
  if constexpr (is_interval<T>::value) {
    if (mat.options.compensated) {
      auto merged = [](auto&& step) { return merged_paths<T>(step, kMaxStepPaths); };
      const T NoV = detail::dot3(N, V);
      const T e_v = merged([&] { return base_albedo(mat, NoV); });
      const T p = saturate(e_v);
      glm::vec<3, T, Q> L = N;
      for (int c = 0; c < 3; ++c) L[c] = merged([&] { return detail::mixture_direction(mat, N, V, p, xi1, xi2)[c]; });
      const T density = merged([&] { return detail::mixture_pdf_given(mat, N, V, L, p); });
      const T NoL = detail::dot3(N, L);
      const T base = merged([&] { return brdf(mat.m, mat.options.form, NoL, NoV, detail::dot3(L, V), mat.n, mat.coef); });
      const T comp = merged([&] { return detail::compensation_brdf_given(mat, NoL, NoV, e_v); });
      const bool valid = NoL > T(0) && NoV > T(0) && density > T(0);
      const T weight = valid ? (base + comp) * NoL / density : T(0);
      return detail::finish_sample(N, L, density, weight, valid);
    }
  }
  return sample(mat, N, V, xi1, xi2);
}

// Twin of parity_materials.comp: component c of the result of id fn.
template <class T>
T parity_eval_materials(int fn, int c, const float* a) {
  const T NoL = as_input<T>(a[0]), NoV = as_input<T>(a[1]), LoV = as_input<T>(a[2]);
  switch (fn) {
    case SBRDF_PARITY_MATERIAL_SAMPLE:
      return sample_component(material_sample(parity_material<T>(a + 8), as_vec3<T>(a), as_vec3<T>(a + 3),
                                              as_input<T>(a[6]), as_input<T>(a[7])),
                              c);
    case SBRDF_PARITY_MATERIAL_PDF: return pdf(parity_material<T>(a + 9), as_vec3<T>(a), as_vec3<T>(a + 3), as_vec3<T>(a + 6));
    case SBRDF_PARITY_COLUMN_ALBEDO: return column_albedo(parity_column<T>(a + 1), NoL);
    case SBRDF_PARITY_COMPENSATION_BRDF: return compensation_brdf(parity_material<T>(a + 3), NoL, NoV);
    case SBRDF_PARITY_MATERIAL_BRDF: return brdf(parity_material<T>(a + 3), NoL, NoV, LoV);
    case SBRDF_PARITY_MATERIAL_BRDF_VEC: return brdf(parity_material<T>(a + 9), as_vec3<T>(a), as_vec3<T>(a + 3), as_vec3<T>(a + 6));
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Component c of mirror(N, L) (SBRDF_PARITY_MIRROR writes three floats per input).
template <class T>
T parity_eval_mirror(int c, const float* a) {
  return mirror(as_vec3<T>(a), as_vec3<T>(a + 3))[c];
}

// Twin of parity_fast_norm.comp.
template <class T>
T parity_eval_fast_norm(int fn, const float* a) {
  const T n = as_input<T>(a[0]);
  switch (fn) {
#define SBRDF_X(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, ...) \
  SBRDF_DETAIL_IF(has_fast, case SBRDF_PARITY_NORM_FAST_OF(id) : return name##_norm_fast(n);, )
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_CONVERSION_FAST:
      return conversion_fast(static_cast<model>(as_int(a[1])), static_cast<conversion_kind>(as_int(a[2])), n);
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

// Twin of parity_sampling.comp: component c of the result of id fn.
template <class T>
T parity_eval_sampling(int fn, int c, const float* a) {
  auto x = [a](int k) { return as_input<T>(a[k]); };
  auto lobe_component = [c](const lobe_sample<T>& s) {
    return c == 0 ? s.cos_theta : c == 1 ? s.sin_theta : c == 2 ? s.density : s.ratio;
  };
  auto result_component = [c](const sample_result<T>& s) { return sample_component(s, c); };
  // N and V of the ids with inputs (model, N, V, ...), read only by those.
  auto N = [a] { return as_vec3<T>(a + 1); };
  auto V = [a] { return as_vec3<T>(a + 4); };
  switch (fn) {
    case SBRDF_PARITY_EXPREL: return detail::exprel(x(0));
    case SBRDF_PARITY_LOG_RATIO: return detail::log_ratio(x(0), x(1));
    case SBRDF_PARITY_ORTHONORMAL_BASIS: {
      glm::vec<3, T> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));
      orthonormal_basis(as_vec3<T>(a), b1, b2);
      return c < 3 ? b1[c] : b2[c - 3];
    }
    case SBRDF_PARITY_LINEAR_WARP: {
      detail::unit_draw<T> d = detail::linear_warp(x(0), x(1));
      return c == 0 ? d.v : d.omv;
    }
#define SBRDF_X(name, id)                                                                   \
  case SBRDF_PARITY_SAMPLE_LOBE_OF(id): return lobe_component(name##_sample_lobe(x(0), x(1))); \
  case SBRDF_PARITY_LOBE_PDF_OF(id): return name##_lobe_pdf(x(0), x(1));
    SBRDF_LOBE_LIST(SBRDF_X)
#undef SBRDF_X
#define SBRDF_X(name, id, ...)                                                                               \
  case SBRDF_PARITY_SAMPLE_OF(id): return result_component(name##_sample(N(), V(), x(7), x(8), x(9), x(10))); \
  case SBRDF_PARITY_PDF_OF(id): return name##_pdf(x(1), x(2), x(3), x(4));
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
    case SBRDF_PARITY_SAMPLE:
      return result_component(sample(static_cast<model>(as_int(a[0])), N(), V(), x(7), x(8), x(9), x(10)));
    case SBRDF_PARITY_SAMPLE_LOBE:
      return visit_model(static_cast<model>(as_int(a[0])),
                         [&](auto tag) { return lobe_component(sample_lobe<decltype(tag)::value>(x(1), x(2))); });
    case SBRDF_PARITY_LOBE_PDF:
      return visit_model(static_cast<model>(as_int(a[0])),
                         [&](auto tag) { return lobe_pdf<decltype(tag)::value>(x(1), x(2)); });
    case SBRDF_PARITY_PDF: return pdf(static_cast<model>(as_int(a[0])), x(1), x(2), x(3), x(4));
    case SBRDF_PARITY_PDF_VEC: return pdf(static_cast<model>(as_int(a[0])), N(), V(), as_vec3<T>(a + 7), x(10));
    default: break;
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace schlickbrdf::parity
