#pragma once
// The one table of models. Tests, the benchmark, the GLSL parity harness, the CLI and its report
// all iterate this table, so adding a model is one header, one GLSL file and one row here.
// GLSL twin of the ids: shaders/schlickbrdf/models.glsl (SBRDF_MODEL_*; a test checks they agree).

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "common.hpp"
#include "cosine_power.hpp"
#include "fast_norm.hpp"
#include "gaussian.hpp"
#include "modified_schlick.hpp"
#include "schlick.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// Integer ids are shared with GLSL; keep them dense and in table order.
enum class model : int {
  modified_schlick = 0,
  modified_schlick_half = 1,
  schlick = 2,
  schlick_half = 3,
  phong = 4,
  blinn_phong = 5,
  gaussian = 6,
  gaussian_half = 7,
};
inline constexpr int model_count = 8;

enum class lobe_kind : int { modified_schlick = 0, schlick = 1, cosine_power = 2, gaussian = 3 };
enum class parametrization : int { reflect = 0, half = 1 };

// How a normalization coefficient is obtained.
//  exact:   closed form (series branches included), double-precision accurate.
//  series:  convergent series where accurate, fixed quadrature elsewhere (models without a
//           closed form: the Gaussians); double-precision accurate.
//  paper:   the paper's fitted formula (modified_schlick only).
//  blinn8:  (n + 8) / (8 pi) (blinn_phong only).
//  numeric: the adaptive Gauss-Kronrod integral itself (every model; energy.hpp).
//  fast:    the cheap branch-free approximation for shaders (fast_norm.hpp; below 4.5e-5
//           relative on n in [1, 1e4]; not for n < 1 on the reflect lobes).
enum class norm_method : int { exact = 0, series = 1, paper = 2, blinn8 = 3, numeric = 4, fast = 5 };
inline constexpr int norm_method_count = 6;

SBRDF_FUNC constexpr std::uint32_t method_bit(norm_method m) { return 1u << static_cast<int>(m); }

struct model_info {
  model id;
  const char* name;
  lobe_kind lobe;
  parametrization param;
  std::uint32_t methods;       // method_bit() of every supported norm_method
  norm_method default_method;  // the accurate one
  const char* glsl_brdf;       // GLSL twin of the BRDF from cosines
  const char* glsl_norm;       // GLSL twin of the default normalization
  const char* citation;
};

inline constexpr std::uint32_t numeric_bit = method_bit(norm_method::numeric);
inline constexpr std::uint32_t fast_bit = method_bit(norm_method::fast);

// A plain array (not std::array): CUDA device code may read it in constant expressions, where
// std::array::operator[] is a host function.
inline constexpr model_info model_table[model_count] = {
    {model::modified_schlick, "modified_schlick", lobe_kind::modified_schlick,
     parametrization::reflect, method_bit(norm_method::exact) | method_bit(norm_method::paper) | numeric_bit | fast_bit,
     norm_method::exact, "sbrdf_modified_schlick_brdf", "sbrdf_modified_schlick_norm",
     "the modified Schlick paper (see docs/paper.md)"},
    {model::modified_schlick_half, "modified_schlick_half", lobe_kind::modified_schlick,
     parametrization::half, method_bit(norm_method::exact) | numeric_bit | fast_bit, norm_method::exact,
     "sbrdf_modified_schlick_half_brdf", "sbrdf_modified_schlick_half_norm",
     "the modified Schlick paper, half-vector variant"},
    {model::schlick, "schlick", lobe_kind::schlick, parametrization::reflect,
     method_bit(norm_method::exact) | numeric_bit | fast_bit, norm_method::exact, "sbrdf_schlick_brdf",
     "sbrdf_schlick_norm", "Schlick 1994, \"A Fast Alternative to Phong's Specular Model\""},
    {model::schlick_half, "schlick_half", lobe_kind::schlick, parametrization::half,
     method_bit(norm_method::exact) | numeric_bit | fast_bit, norm_method::exact, "sbrdf_schlick_half_brdf",
     "sbrdf_schlick_half_norm", "Schlick 1994, half-vector variant"},
    {model::phong, "phong", lobe_kind::cosine_power, parametrization::reflect,
     method_bit(norm_method::exact) | numeric_bit, norm_method::exact, "sbrdf_phong_brdf",
     "sbrdf_phong_norm", "Phong 1975, \"Illumination for Computer Generated Pictures\""},
    {model::blinn_phong, "blinn_phong", lobe_kind::cosine_power, parametrization::half,
     method_bit(norm_method::exact) | method_bit(norm_method::blinn8) | numeric_bit,
     norm_method::exact, "sbrdf_blinn_phong_brdf", "sbrdf_blinn_phong_norm",
     "Blinn 1977, \"Models of Light Reflection for Computer Synthesized Pictures\""},
    {model::gaussian, "gaussian", lobe_kind::gaussian, parametrization::reflect,
     method_bit(norm_method::series) | numeric_bit | fast_bit, norm_method::series, "sbrdf_gaussian_brdf",
     "sbrdf_gaussian_norm", "Ward 1992, \"Measuring and Modeling Anisotropic Reflection\""},
    {model::gaussian_half, "gaussian_half", lobe_kind::gaussian, parametrization::half,
     method_bit(norm_method::series) | numeric_bit | fast_bit, norm_method::series,
     "sbrdf_gaussian_half_brdf", "sbrdf_gaussian_half_norm", "Ward 1992, half-vector variant"},
};

SBRDF_FUNC constexpr const model_info& info(model m) { return model_table[static_cast<std::size_t>(m)]; }

SBRDF_FUNC constexpr const char* lobe_name(lobe_kind l) {
  switch (l) {
    case lobe_kind::modified_schlick: return "modified_schlick";
    case lobe_kind::schlick: return "schlick";
    case lobe_kind::cosine_power: return "cosine_power";
    case lobe_kind::gaussian: return "gaussian";
  }
  return "?";
}

SBRDF_FUNC constexpr const char* parametrization_name(parametrization p) {
  return p == parametrization::reflect ? "reflect" : "half";
}

SBRDF_FUNC constexpr const char* norm_method_name(norm_method m) {
  switch (m) {
    case norm_method::exact: return "exact";
    case norm_method::series: return "series";
    case norm_method::paper: return "paper";
    case norm_method::blinn8: return "blinn8";
    case norm_method::numeric: return "numeric";
    case norm_method::fast: return "fast";
  }
  return "?";
}

// Lobe value of a lobe kind.
template <class T>
SBRDF_FUNC T lobe(lobe_kind l, T u, T n) {
  switch (l) {
    case lobe_kind::modified_schlick: return modified_schlick_lobe(u, n);
    case lobe_kind::schlick: return schlick_lobe(u, n);
    case lobe_kind::cosine_power: return cosine_power_lobe(u, n);
    case lobe_kind::gaussian: return gaussian_lobe(u, n);
  }
  return T(0);
}

// Lobe cosine of a parametrization from N.L, N.V, L.V.
template <class T>
SBRDF_FUNC T lobe_cosine(parametrization p, T NoL, T NoV, T LoV) {
  return p == parametrization::reflect ? reflect_cosine(NoL, NoV, LoV) : half_cosine(NoL, NoV, LoV);
}

// Compile-time view of one model: the benchmark and tests instantiate loops per model through
// for_each_model, so the dispatch below never sits inside a hot loop.
template <model M>
struct model_traits {
  static constexpr model id = M;
  template <class T>
  static SBRDF_FUNC T brdf(T NoL, T NoV, T LoV, T n, T coef) {
    if constexpr (M == model::modified_schlick) return modified_schlick_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::modified_schlick_half) return modified_schlick_half_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::schlick) return schlick_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::schlick_half) return schlick_half_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::phong) return phong_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::blinn_phong) return blinn_phong_brdf(NoL, NoV, LoV, n, coef);
    else if constexpr (M == model::gaussian) return gaussian_brdf(NoL, NoV, LoV, n, coef);
    else return gaussian_half_brdf(NoL, NoV, LoV, n, coef);
  }
  template <class T>
  static SBRDF_FUNC T lobe(T u, T n) {
    constexpr lobe_kind L = info(M).lobe;
    if constexpr (L == lobe_kind::modified_schlick) return modified_schlick_lobe(u, n);
    else if constexpr (L == lobe_kind::schlick) return schlick_lobe(u, n);
    else if constexpr (L == lobe_kind::cosine_power) return cosine_power_lobe(u, n);
    else return gaussian_lobe(u, n);
  }
  // The accurate normalization (info(M).default_method).
  template <class T>
  static SBRDF_FUNC T norm(T n) {
    if constexpr (M == model::modified_schlick) return modified_schlick_norm(n);
    else if constexpr (M == model::modified_schlick_half) return modified_schlick_half_norm(n);
    else if constexpr (M == model::schlick) return schlick_norm(n);
    else if constexpr (M == model::schlick_half) return schlick_half_norm(n);
    else if constexpr (M == model::phong) return phong_norm(n);
    else if constexpr (M == model::blinn_phong) return blinn_phong_norm(n);
    else if constexpr (M == model::gaussian) return gaussian_norm(n);
    else return gaussian_half_norm(n);
  }
  // The cheap shader normalization (norm_method::fast); 0 for the models without one.
  template <class T>
  static SBRDF_FUNC T norm_fast(T n) {
    if constexpr (M == model::modified_schlick) return modified_schlick_norm_fast(n);
    else if constexpr (M == model::modified_schlick_half) return modified_schlick_half_norm_fast(n);
    else if constexpr (M == model::schlick) return schlick_norm_fast(n);
    else if constexpr (M == model::schlick_half) return schlick_half_norm_fast(n);
    else if constexpr (M == model::gaussian) return gaussian_norm_fast(n);
    else if constexpr (M == model::gaussian_half) return gaussian_half_norm_fast(n);
    else {
      static_cast<void>(n);
      return T(0);  // not T(0) * n, which is NaN for n = NaN or infinity
    }
  }
};

// Calls f(std::integral_constant<model, M>{}) for every model in table order.
template <class F>
SBRDF_FUNC void for_each_model(F&& f) {
  f(std::integral_constant<model, model::modified_schlick>{});
  f(std::integral_constant<model, model::modified_schlick_half>{});
  f(std::integral_constant<model, model::schlick>{});
  f(std::integral_constant<model, model::schlick_half>{});
  f(std::integral_constant<model, model::phong>{});
  f(std::integral_constant<model, model::blinn_phong>{});
  f(std::integral_constant<model, model::gaussian>{});
  f(std::integral_constant<model, model::gaussian_half>{});
}

// Calls f(std::integral_constant<model, M>{}) for the model m and returns its result.
template <class F>
SBRDF_FUNC constexpr decltype(auto) visit_model(model m, F&& f) {
  switch (m) {
    case model::modified_schlick: return f(std::integral_constant<model, model::modified_schlick>{});
    case model::modified_schlick_half: return f(std::integral_constant<model, model::modified_schlick_half>{});
    case model::schlick: return f(std::integral_constant<model, model::schlick>{});
    case model::schlick_half: return f(std::integral_constant<model, model::schlick_half>{});
    case model::phong: return f(std::integral_constant<model, model::phong>{});
    case model::blinn_phong: return f(std::integral_constant<model, model::blinn_phong>{});
    case model::gaussian: return f(std::integral_constant<model, model::gaussian>{});
    case model::gaussian_half: break;
  }
  return f(std::integral_constant<model, model::gaussian_half>{});
}

// True when model m has the normalization method (its `methods` column). The table is read at
// compile time only, so a CUDA device function may call this too (model_table is host data).
SBRDF_FUNC constexpr bool supports(model m, norm_method method) {
  const std::uint32_t methods = visit_model(m, [](auto tag) {
    constexpr std::uint32_t bits = info(decltype(tag)::value).methods;
    return bits;
  });
  return (methods & method_bit(method)) != 0;
}

// Runtime BRDF of any model from the three cosines.
template <class T>
SBRDF_FUNC T brdf(model m, T NoL, T NoV, T LoV, T n, T coef) {
  return visit_model(m, [&](auto tag) { return model_traits<decltype(tag)::value>::brdf(NoL, NoV, LoV, n, coef); });
}

// Runtime accurate normalization of any model.
template <class T>
SBRDF_FUNC T norm(model m, T n) {
  return visit_model(m, [&](auto tag) { return model_traits<decltype(tag)::value>::norm(n); });
}

// Closed-form or fitted normalization by method. `numeric` is not here (it needs the
// integrator: energy.hpp's normalization()); an unsupported (model, method) returns 0, which
// validate.hpp's check_method rejects beforehand with a message.
template <class T>
SBRDF_FUNC T norm_analytic(model m, norm_method method, T n) {
  if (!supports(m, method) || method == norm_method::numeric) return T(0);
  if (method == norm_method::paper) return modified_schlick_norm_paper(n);
  if (method == norm_method::blinn8) return blinn_phong_norm_blinn8(n);
  if (method == norm_method::fast)
    return visit_model(m, [&](auto tag) { return model_traits<decltype(tag)::value>::norm_fast(n); });
  return norm(m, n);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
