// The one table of models: the integer ids shared with C++, runtime dispatch by id, and the
// vector wrappers. Tests, the benchmark, the GLSL parity harness, the CLI and its report all
// iterate the C++ table (model_table), so adding a model is one header, one GLSL file and one row.
// GLSL twin of include/schlickbrdf/models.hpp (ids, lobe, lobe_cosine, brdf, norm, norm_analytic,
// supports, method_bit) and of include/schlickbrdf/vector.hpp (the *_vec wrappers, mirror).
// The ids below equal the C++ enum values (enum class model, lobe_kind, parametrization,
// norm_method); a test checks both sides agree. Strings (names, citations) stay C++-only.

#ifndef SBRDF_MODELS_GLSL
#define SBRDF_MODELS_GLSL

#include "common.glsl"
#include "cosine_power.glsl"
#include "fast_norm.glsl"
#include "gaussian.glsl"
#include "modified_schlick.glsl"
#include "schlick.glsl"

// Integer ids are shared with C++ (enum class model); keep them dense and in table order.
#define SBRDF_MODEL_MODIFIED_SCHLICK 0
#define SBRDF_MODEL_MODIFIED_SCHLICK_HALF 1
#define SBRDF_MODEL_SCHLICK 2
#define SBRDF_MODEL_SCHLICK_HALF 3
#define SBRDF_MODEL_PHONG 4
#define SBRDF_MODEL_BLINN_PHONG 5
#define SBRDF_MODEL_GAUSSIAN 6
#define SBRDF_MODEL_GAUSSIAN_HALF 7
#define SBRDF_MODEL_COUNT 8  // model_count

// enum class lobe_kind
#define SBRDF_LOBE_MODIFIED_SCHLICK 0
#define SBRDF_LOBE_SCHLICK 1
#define SBRDF_LOBE_COSINE_POWER 2
#define SBRDF_LOBE_GAUSSIAN 3

// enum class parametrization
#define SBRDF_PARAMETRIZATION_REFLECT 0
#define SBRDF_PARAMETRIZATION_HALF 1

// How a normalization coefficient is obtained (enum class norm_method).
//  exact:   closed form (series branches included), double-precision accurate in C++.
//  series:  convergent series where accurate, fixed quadrature elsewhere (models without a
//           closed form: the Gaussians).
//  paper:   the paper's fitted formula (modified_schlick only).
//  blinn8:  (n + 8) / (8 pi) (blinn_phong only).
//  numeric: the adaptive Gauss-Kronrod integral itself (every model; C++ energy.hpp only, so a
//           shader never gets it from sbrdf_norm_analytic).
//  fast:    the cheap branch-free approximation for shaders (fast_norm.glsl; below 4.5e-5
//           relative on n in [1, 1e4]; not for n < 1 on the reflect lobes).
#define SBRDF_NORM_METHOD_EXACT 0
#define SBRDF_NORM_METHOD_SERIES 1
#define SBRDF_NORM_METHOD_PAPER 2
#define SBRDF_NORM_METHOD_BLINN8 3
#define SBRDF_NORM_METHOD_NUMERIC 4
#define SBRDF_NORM_METHOD_FAST 5
#define SBRDF_NORM_METHOD_COUNT 6  // norm_method_count

uint sbrdf_method_bit(int m) {
  return 1u << m;
}

// True when model m supports the normalization method (the `methods` column of model_table);
// false for an id outside the table.
bool sbrdf_supports(int m, int method) {
  uint numeric_bit = sbrdf_method_bit(SBRDF_NORM_METHOD_NUMERIC);
  uint fast_bit = sbrdf_method_bit(SBRDF_NORM_METHOD_FAST);
  uint methods = 0u;
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK:
      methods = sbrdf_method_bit(SBRDF_NORM_METHOD_EXACT) | sbrdf_method_bit(SBRDF_NORM_METHOD_PAPER) | numeric_bit | fast_bit;
      break;
    case SBRDF_MODEL_BLINN_PHONG:
      methods = sbrdf_method_bit(SBRDF_NORM_METHOD_EXACT) | sbrdf_method_bit(SBRDF_NORM_METHOD_BLINN8) | numeric_bit;
      break;
    case SBRDF_MODEL_MODIFIED_SCHLICK_HALF:
    case SBRDF_MODEL_SCHLICK:
    case SBRDF_MODEL_SCHLICK_HALF:
      methods = sbrdf_method_bit(SBRDF_NORM_METHOD_EXACT) | numeric_bit | fast_bit;
      break;
    case SBRDF_MODEL_PHONG:
      methods = sbrdf_method_bit(SBRDF_NORM_METHOD_EXACT) | numeric_bit;
      break;
    case SBRDF_MODEL_GAUSSIAN:
    case SBRDF_MODEL_GAUSSIAN_HALF:
      methods = sbrdf_method_bit(SBRDF_NORM_METHOD_SERIES) | numeric_bit | fast_bit;
      break;
    default:
      break;
  }
  return (methods & sbrdf_method_bit(method)) != 0u;
}

// Lobe value of a lobe kind (0 for an unknown kind, as in C++).
float sbrdf_lobe(int l, float u, float n) {
  switch (l) {
    case SBRDF_LOBE_MODIFIED_SCHLICK: return sbrdf_modified_schlick_lobe(u, n);
    case SBRDF_LOBE_SCHLICK: return sbrdf_schlick_lobe(u, n);
    case SBRDF_LOBE_COSINE_POWER: return sbrdf_cosine_power_lobe(u, n);
    case SBRDF_LOBE_GAUSSIAN: return sbrdf_gaussian_lobe(u, n);
    default: break;
  }
  return 0.0;
}

// Lobe cosine of a parametrization from N.L, N.V, L.V (anything but reflect is half, as in C++).
float sbrdf_lobe_cosine(int p, float NoL, float NoV, float LoV) {
  return p == SBRDF_PARAMETRIZATION_REFLECT ? sbrdf_reflect_cosine(NoL, NoV, LoV)
                                            : sbrdf_half_cosine(NoL, NoV, LoV);
}

// Runtime BRDF of any model from the three cosines. An id outside the table evaluates
// gaussian_half, exactly like C++ visit_model (whose switch falls through to its last model).
// In a hot loop with a fixed model call sbrdf_<model>_brdf directly (C++: model_traits<M>).
float sbrdf_brdf(int m, float NoL, float NoV, float LoV, float n, float coef) {
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK: return sbrdf_modified_schlick_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_MODIFIED_SCHLICK_HALF: return sbrdf_modified_schlick_half_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_SCHLICK: return sbrdf_schlick_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_SCHLICK_HALF: return sbrdf_schlick_half_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_PHONG: return sbrdf_phong_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_BLINN_PHONG: return sbrdf_blinn_phong_brdf(NoL, NoV, LoV, n, coef);
    case SBRDF_MODEL_GAUSSIAN: return sbrdf_gaussian_brdf(NoL, NoV, LoV, n, coef);
    default: break;
  }
  return sbrdf_gaussian_half_brdf(NoL, NoV, LoV, n, coef);
}

// Runtime accurate normalization of any model (the table's default_method); an id outside the
// table gives gaussian_half's, as in C++.
float sbrdf_norm(int m, float n) {
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK: return sbrdf_modified_schlick_norm(n);
    case SBRDF_MODEL_MODIFIED_SCHLICK_HALF: return sbrdf_modified_schlick_half_norm(n);
    case SBRDF_MODEL_SCHLICK: return sbrdf_schlick_norm(n);
    case SBRDF_MODEL_SCHLICK_HALF: return sbrdf_schlick_half_norm(n);
    case SBRDF_MODEL_PHONG: return sbrdf_phong_norm(n);
    case SBRDF_MODEL_BLINN_PHONG: return sbrdf_blinn_phong_norm(n);
    case SBRDF_MODEL_GAUSSIAN: return sbrdf_gaussian_norm(n);
    default: break;
  }
  return sbrdf_gaussian_half_norm(n);
}

// The cheap shader normalization of model m (C++ model_traits<M>::norm_fast); 0 for the models
// without one (phong and blinn_phong, whose exact forms are already cheap).
float sbrdf_norm_fast(int m, float n) {
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK: return sbrdf_modified_schlick_norm_fast(n);
    case SBRDF_MODEL_MODIFIED_SCHLICK_HALF: return sbrdf_modified_schlick_half_norm_fast(n);
    case SBRDF_MODEL_SCHLICK: return sbrdf_schlick_norm_fast(n);
    case SBRDF_MODEL_SCHLICK_HALF: return sbrdf_schlick_half_norm_fast(n);
    case SBRDF_MODEL_GAUSSIAN: return sbrdf_gaussian_norm_fast(n);
    case SBRDF_MODEL_GAUSSIAN_HALF: return sbrdf_gaussian_half_norm_fast(n);
    default: break;
  }
  return 0.0;
}

// Closed-form or fitted normalization by method. `numeric` is not here (it needs the adaptive
// integrator, C++ energy.hpp); an unsupported (model, method) returns 0.
float sbrdf_norm_analytic(int m, int method, float n) {
  if (!sbrdf_supports(m, method) || method == SBRDF_NORM_METHOD_NUMERIC) return 0.0;
  if (method == SBRDF_NORM_METHOD_PAPER) return sbrdf_modified_schlick_norm_paper(n);
  if (method == SBRDF_NORM_METHOD_BLINN8) return sbrdf_blinn_phong_norm_blinn8(n);
  if (method == SBRDF_NORM_METHOD_FAST) return sbrdf_norm_fast(m, n);
  return sbrdf_norm(m, n);
}

// ---- vector.hpp: BRDF evaluation from directions ----
// N, L, V are unit vectors pointing away from the surface (normalize them first; unnormalized
// input gives the BRDF of the cosines it implies, always finite). L or V on or below the
// horizon gives 0. The cosines are the built-in dot(), the twin of glm::dot; its internal
// rounding is the driver's, so these match the C++ exactly only where dot() rounds like
// glm::dot ((x x' + y y') + z z' with -ffp-contract=off).

float sbrdf_brdf_vec(int m, vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_brdf(m, NoL, NoV, LoV, n, coef);
}

// Compile-time model (C++ brdf<M>(N, L, V, n, coef)): no dispatch, for renderer inner loops.
float sbrdf_modified_schlick_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_modified_schlick_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_modified_schlick_half_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_modified_schlick_half_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_schlick_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_schlick_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_schlick_half_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_schlick_half_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_phong_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_phong_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_blinn_phong_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_blinn_phong_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_gaussian_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_gaussian_brdf(NoL, NoV, LoV, n, coef);
}

float sbrdf_gaussian_half_brdf_vec(vec3 N, vec3 L, vec3 V, float n, float coef) {
  SBRDF_PRECISE float NoL = dot(N, L);
  SBRDF_PRECISE float NoV = dot(N, V);
  SBRDF_PRECISE float LoV = dot(L, V);
  return sbrdf_gaussian_half_brdf(NoL, NoV, LoV, n, coef);
}

// Mirror direction of L about N: R = 2 (N.L) N - L (GLSL's reflect(-L, N)).
vec3 sbrdf_mirror(vec3 N, vec3 L) {
  SBRDF_PRECISE vec3 R = 2.0 * dot(N, L) * N - L;
  return R;
}

#endif  // SBRDF_MODELS_GLSL
