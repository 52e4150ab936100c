#pragma once
// The models: everything here is expanded from the one list, model_list.inc (one row per model,
// lobe, lobe cosine and normalization method): the enums, model_table, the per-model BRDFs
// <model>_brdf, model_traits<M> (the compile-time view), for_each_model / visit_model and the
// runtime dispatchers brdf(m, ...), norm(m, n), norm_analytic(m, method, n), supports.
// GLSL twin: shaders/schlickbrdf/models.glsl.in, expanded from the same rows at configure time.
// Adding a model: docs/adding-a-model.md.

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "common.hpp"
#include "fast_norm.hpp"
#include "lobes.hpp"
#include "model_list.inc"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// SBRDF_DETAIL_IF(flag, yes, no): yes when the 0/1 column `flag` of a row is 1, else no; the
// branch not taken is never compiled (a model without a fast normalization has no
// <model>_norm_fast to call).
#define SBRDF_DETAIL_IF_0(yes, no) no
#define SBRDF_DETAIL_IF_1(yes, no) yes
#define SBRDF_DETAIL_IF(flag, yes, no) SBRDF_DETAIL_IF_##flag(yes, no)

// How a normalization coefficient is obtained.
//  exact:   closed form (series branches included), double-precision accurate.
//  series:  convergent series where accurate, fixed quadrature elsewhere (models without a
//           closed form: the Gaussians); double-precision accurate.
//  paper:   the paper's fitted formula (modified_schlick only).
//  blinn8:  (n + 8) / (8 pi) (blinn_phong only).
//  numeric: the adaptive Gauss-Kronrod integral itself (every model; energy.hpp).
//  fast:    the cheap branch-free approximation for shaders (fast_norm.hpp; below 4.5e-5
//           relative on n in [1, 1e4]; not for n < 1 on the reflect lobes).
enum class norm_method : int {
#define SBRDF_X(name, id) name = id,
  SBRDF_NORM_METHOD_LIST(SBRDF_X)
#undef SBRDF_X
};
#define SBRDF_X(name, id) +1
inline constexpr int norm_method_count = 0 SBRDF_NORM_METHOD_LIST(SBRDF_X);
#undef SBRDF_X

enum class lobe_kind : int {
#define SBRDF_X(name, id) name = id,
  SBRDF_LOBE_LIST(SBRDF_X)
#undef SBRDF_X
};
#define SBRDF_X(name, id) +1
inline constexpr int lobe_count = 0 SBRDF_LOBE_LIST(SBRDF_X);
#undef SBRDF_X

enum class parametrization : int {
#define SBRDF_X(name, id) name = id,
  SBRDF_PARAMETRIZATION_LIST(SBRDF_X)
#undef SBRDF_X
};
#define SBRDF_X(name, id) +1
inline constexpr int parametrization_count = 0 SBRDF_PARAMETRIZATION_LIST(SBRDF_X);
#undef SBRDF_X

// Integer ids are shared with GLSL (SBRDF_MODEL_<NAME>): dense and in row order (checked below).
enum class model : int {
#define SBRDF_X(name, id, ...) name = id,
  SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
};
#define SBRDF_X(...) +1
inline constexpr int model_count = 0 SBRDF_MODEL_LIST(SBRDF_X);
#undef SBRDF_X

SBRDF_FUNC constexpr std::uint32_t method_bit(norm_method m) { return 1u << static_cast<int>(m); }

struct model_info {
  model id;
  const char* name;
  lobe_kind lobe;
  parametrization param;
  std::uint32_t methods;       // method_bit() of every supported norm_method
  norm_method default_method;  // the accurate one
  const char* citation;
};

namespace detail {
// The methods column of a row: the six 0/1 flags in norm_method order.
SBRDF_FUNC constexpr std::uint32_t method_bits(int exact, int series, int paper, int blinn8, int numeric, int fast) {
  const int flags[] = {exact, series, paper, blinn8, numeric, fast};
  std::uint32_t bits = 0;
  for (int k = 0; k < 6; ++k) bits |= flags[k] != 0 ? method_bit(static_cast<norm_method>(k)) : 0u;
  return bits;
}
}  // namespace detail

// A plain array (not std::array): CUDA device code may read it in constant expressions, where
// std::array::operator[] is a host function.
inline constexpr model_info model_table[model_count] = {
#define SBRDF_X(name, id, lobe, param, exact, series, paper, blinn8, numeric, fast, default_method, citation) \
  {model::name,                                                                                               \
   #name,                                                                                                      \
   lobe_kind::lobe,                                                                                            \
   parametrization::param,                                                                                     \
   detail::method_bits(exact, series, paper, blinn8, numeric, fast),                                           \
   norm_method::default_method,                                                                                \
   citation},
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
};

namespace detail {
SBRDF_FUNC constexpr bool ids_are_row_numbers() {
  for (int i = 0; i < model_count; ++i)
    if (static_cast<int>(model_table[i].id) != i) return false;
  return true;
}
}  // namespace detail
static_assert(detail::ids_are_row_numbers(), "model_list.inc: model ids must be 0, 1, 2, ... in row order");

SBRDF_FUNC constexpr const model_info& info(model m) { return model_table[static_cast<std::size_t>(m)]; }

SBRDF_FUNC constexpr const char* lobe_name(lobe_kind l) {
  switch (l) {
#define SBRDF_X(name, id) \
  case lobe_kind::name: return #name;
    SBRDF_LOBE_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return "?";
}

SBRDF_FUNC constexpr const char* parametrization_name(parametrization p) {
  switch (p) {
#define SBRDF_X(name, id) \
  case parametrization::name: return #name;
    SBRDF_PARAMETRIZATION_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return "?";
}

SBRDF_FUNC constexpr const char* norm_method_name(norm_method m) {
  switch (m) {
#define SBRDF_X(name, id) \
  case norm_method::name: return #name;
    SBRDF_NORM_METHOD_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return "?";
}

// Lobe value of a lobe kind (0 for a kind outside the list).
template <class T>
SBRDF_FUNC T lobe(lobe_kind l, T u, T n) {
  switch (l) {
#define SBRDF_X(name, id) \
  case lobe_kind::name: return name##_lobe(u, n);
    SBRDF_LOBE_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return T(0);
}

// Lobe cosine of a parametrization from N.L, N.V, L.V; a value outside the list is the last one
// (half), as it always was.
template <class T>
SBRDF_FUNC T lobe_cosine(parametrization p, T NoL, T NoV, T LoV) {
  switch (p) {
#define SBRDF_X(name, id) \
  case parametrization::name: return name##_cosine(NoL, NoV, LoV);
    SBRDF_PARAMETRIZATION_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return half_cosine(NoL, NoV, LoV);
}

// <model>_brdf(NoL, NoV, LoV, n, coef): the BRDF of each model from the three cosines (N.L, N.V,
// L.V of unit vectors pointing away from the surface), coef * <lobe>_lobe(<param>_cosine(...), n),
// and exactly 0 when L or V is not strictly above the horizon (the lobe's header documents the
// lobe, its normalizations and its edges). Written once here for every row.
#define SBRDF_X(name, id, lobe, param, ...)                                                              \
  template <class T>                                                                                     \
  SBRDF_FUNC T name##_brdf(T NoL, T NoV, T LoV, T n, T coef) {                                           \
    check_floating<T>();                                                                                 \
    return detail::product_above_horizon(NoL, NoV, coef, lobe##_lobe(param##_cosine(NoL, NoV, LoV), n)); \
  }
SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X

// Compile-time view of one model: the benchmark and tests instantiate loops per model through
// for_each_model, so no dispatch sits inside a hot loop.
//   brdf(NoL, NoV, LoV, n, coef)   <model>_brdf
//   lobe(u, n)                     the lobe's <lobe>_lobe
//   sample_lobe(xi, n), lobe_pdf(u, n)   the lobe's draw of u and its density (sampling.hpp uses them)
//   norm(n)                        <model>_norm, the accurate normalization (default_method)
//   norm_fast(n)                   <model>_norm_fast, or 0 for the models without one
//   has_fast_norm, fast_accuracy   whether it has one, and <model>_norm_fast_accuracy (beside the lobe)
//   norm_by(method, n)             the analytic method's normalization, 0 where the model lacks it
template <model M>
struct model_traits;

#define SBRDF_X(name, id_, lobe_, param_, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_, cite_) \
  template <>                                                                                                   \
  struct model_traits<model::name> {                                                                            \
    static constexpr model id = model::name;                                                                    \
    static constexpr bool has_fast_norm = has_fast != 0;                                                        \
    static constexpr fast_norm_accuracy fast_accuracy =                                                         \
        SBRDF_DETAIL_IF(has_fast, name##_norm_fast_accuracy, (fast_norm_accuracy{0, 0, 0, 0}));                 \
    template <class T>                                                                                          \
    static SBRDF_FUNC T brdf(T NoL, T NoV, T LoV, T n, T coef) {                                                \
      return name##_brdf(NoL, NoV, LoV, n, coef);                                                               \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC T lobe(T u, T n) {                                                                        \
      return lobe_##_lobe(u, n);                                                                                \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC lobe_sample<T> sample_lobe(T xi, T n) {                                                   \
      return lobe_##_sample_lobe(xi, n);                                                                        \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC T lobe_pdf(T u, T n) {                                                                    \
      return lobe_##_lobe_pdf(u, n);                                                                            \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC T norm(T n) {                                                                             \
      return name##_norm(n);                                                                                    \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC T norm_fast([[maybe_unused]] T n) {                                                       \
      return SBRDF_DETAIL_IF(has_fast, name##_norm_fast(n), T(0));                                                  \
    }                                                                                                           \
    template <class T>                                                                                          \
    static SBRDF_FUNC T norm_by(norm_method method, [[maybe_unused]] T n) {                                     \
      switch (method) {                                                                                         \
        case norm_method::exact: return SBRDF_DETAIL_IF(has_exact, name##_norm(n), T(0));                           \
        case norm_method::series: return SBRDF_DETAIL_IF(has_series, name##_norm(n), T(0));                         \
        case norm_method::paper: return SBRDF_DETAIL_IF(has_paper, name##_norm_paper(n), T(0));                     \
        case norm_method::blinn8: return SBRDF_DETAIL_IF(has_blinn8, name##_norm_blinn8(n), T(0));                  \
        case norm_method::fast: return SBRDF_DETAIL_IF(has_fast, name##_norm_fast(n), T(0));                        \
        case norm_method::numeric: break;                                                                       \
      }                                                                                                         \
      return T(0);                                                                                              \
    }                                                                                                           \
  };
SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X

// Calls f(std::integral_constant<model, M>{}) for every model in row order.
template <class F>
SBRDF_FUNC void for_each_model(F&& f) {
#define SBRDF_X(name, ...) f(std::integral_constant<model, model::name>{});
  SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
}

// Calls f(std::integral_constant<model, M>{}) for the model m and returns its result. An id
// outside the table is the last model, as it always was (and in GLSL).
template <class F>
SBRDF_FUNC constexpr decltype(auto) visit_model(model m, F&& f) {
  switch (m) {
#define SBRDF_X(name, ...) \
  case model::name: return f(std::integral_constant<model, model::name>{});
    SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return f(std::integral_constant<model, static_cast<model>(model_count - 1)>{});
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
  return visit_model(m, [&](auto tag) { return model_traits<decltype(tag)::value>::norm_by(method, n); });
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
