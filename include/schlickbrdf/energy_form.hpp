#pragma once
// Energy forms: how a model's normalized lobe becomes a BRDF (docs/energy-forms.md measures them).
//   plain:   f = coef * lobe(u, n), the paper's form (<model>_brdf);
//   neumann: f = coef * lobe(u, n) / max(N.L, N.V)
//            (Neumann, Neumann and Szirmay-Kalos 1999, "Compact Metallic Reflectance Models",
//            Computer Graphics Forum 18(3)). At normal incidence the max is 1 for every V above
//            the horizon, so a coefficient normalized there (exact, series, ...) carries over. The
//            divisor is symmetric in L and V, so reciprocity holds bit for bit as in the plain form;
//            it removes most of the cos(theta_i) loss of narrow lobes, but gains energy for broad
//            ones (n below about 1 for the reflect lobes), which the conserving normalization and
//            the compensation of compensation.hpp take care of.
// Both forms are exactly 0 when L or V is not strictly above the horizon, like <model>_brdf, and
// finite for finite input: the divisor is floored at neumann_min_cosine.
// GLSL twin: shaders/schlickbrdf/energy_form.glsl.in (the HLSL and GLSL ES twins are the same file).

#include <glm/vec3.hpp>

#include "models.hpp"
#include "vector.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

enum class energy_form : int {
#define SBRDF_X(name, id) name = id,
  SBRDF_ENERGY_FORM_LIST(SBRDF_X)
#undef SBRDF_X
};
#define SBRDF_X(name, id) +1
inline constexpr int energy_form_count = 0 SBRDF_ENERGY_FORM_LIST(SBRDF_X);
#undef SBRDF_X

SBRDF_FUNC constexpr const char* energy_form_name(energy_form f) {
  switch (f) {
#define SBRDF_X(name, id) \
  case energy_form::name: return #name;
    SBRDF_ENERGY_FORM_LIST(SBRDF_X)
#undef SBRDF_X
  }
  return "?";
}

// Floor of the Neumann divisor max(N.L, N.V): 2^-12, so that f <= 4096 coef lobe stays finite when
// both directions graze the horizon (the reflect lobes peak at L = -V there). It changes the form
// only where both cosines are below 2^-12, i.e. both directions within 0.014 degrees of the
// horizon; the albedo at any incidence below 89.98 degrees is unaffected. Written as the exact
// decimal of 2^-12, the same literal as the GLSL twin's.
template <class T>
inline constexpr T neumann_min_cosine = T(0.000244140625);

// The factor a form multiplies the plain BRDF by: 1 (plain) or 1 / max(N.L, N.V, floor) (neumann).
// A form outside the list is plain. Finite for any input: a NaN or negative max reads as the floor
// (detail::greater_than, which stays NaN-safe under -ffast-math).
template <class T>
SBRDF_FUNC T form_scale(energy_form form, T NoL, T NoV) {
  check_floating<T>();
  T m = NoL > NoV ? NoL : NoV;
  m = detail::greater_than(m, neumann_min_cosine<T>) ? m : neumann_min_cosine<T>;
  return form == energy_form::neumann ? T(1) / m : T(1);
}

// BRDF of model m in energy form `form` from the three cosines; plain is brdf(m, ...) bit for bit.
// The product is selected away below the horizon, where the plain BRDF is 0 and a NaN cosine
// could otherwise reach it through the factor (0 * NaN).
template <class T>
SBRDF_FUNC T brdf(model m, energy_form form, T NoL, T NoV, T LoV, T n, T coef) {
  const T f = brdf(m, NoL, NoV, LoV, n, coef) * form_scale(form, NoL, NoV);
  return above_horizon(NoL, NoV) ? f : T(0);
}

// Compile-time model.
template <model M, class T>
SBRDF_FUNC T brdf(energy_form form, T NoL, T NoV, T LoV, T n, T coef) {
  const T f = model_traits<M>::brdf(NoL, NoV, LoV, n, coef) * form_scale(form, NoL, NoV);
  return above_horizon(NoL, NoV) ? f : T(0);
}

// From directions (unit vectors pointing away from the surface, as brdf(m, N, L, V, ...)).
template <class T, glm::qualifier Q>
SBRDF_FUNC T brdf(model m, energy_form form, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L,
                  const glm::vec<3, T, Q>& V, T n, T coef) {
  return brdf(m, form, detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V), n, coef);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
