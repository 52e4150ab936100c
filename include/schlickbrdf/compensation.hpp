#pragma once
// Energy-correct materials: a model in an energy form (energy_form.hpp), with the conserving
// normalization and the Kulla-Conty compensation lobe as options; their BRDF, importance sampling
// and pdf. Measured side by side in docs/energy-forms.md.
//
// Conserving normalization: coef = conserving_norm(m, form, n) = <model>_norm(n) times the
// largest scale that keeps the directional albedo at most 1 at every incidence (albedo_fit.hpp).
//
// Compensation (Kulla and Conty 2017, "Revisiting Physically Based Shading at Imageworks",
// SIGGRAPH course "Physically Based Shading in Theory and Practice"): with E(mu) the directional
// albedo of the base (the form with its coefficient) and E_avg = 2 integral_0^1 E(mu) mu dmu,
//     f_ms(L, V) = (1 - E(N.L)) (1 - E(N.V)) / (pi (1 - E_avg)),
// whose own albedo at V is 1 - E(N.V), so base plus f_ms returns all the light at every
// incidence. It needs E <= 1, i.e. a conserving base: where E > 1 (an exact coefficient on a
// broad lobe), 1 - E is taken as 0 and the material keeps the base's gain. E and E_avg come from
// the fit (albedo_fit.hpp), so the furnace albedo is 1 up to the fit's error (1.2e-4, measured in
// tests/test_compensation.cpp). f_ms is symmetric in L and V bit for bit, like every form.
//
// Sampling. plain: the model's sampler (sampling.hpp). neumann: the same directions and pdf; the
// weight carries the 1 / max(N.L, N.V) factor, which is at most 1 / N.V, so it stays bounded.
// compensated: a mixture of the lobe's sampler, chosen with probability P = E(N.V) (the base's
// share of the reflected light), and cosine-weighted directions (density N.L / pi) otherwise;
// xi1 picks the branch and is rescaled to [0, 1) for it, so a sample still takes two numbers.
// The pdf is the mixture's, P pdf_lobe + (1 - P) N.L / pi, and the weight f (N.L) / pdf with f
// the whole BRDF (base plus f_ms), so the estimator is unbiased whichever branch drew L.
// Host code only (albedo_fit.hpp's tables). GLSL twin of the BRDF, the pdf and the sampler:
// shaders/schlickbrdf/compensation.glsl, on the material gpu_material() packs (below).

#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>

#include "albedo_fit.hpp"
#include "energy.hpp"
#include "energy_form.hpp"
#include "models.hpp"
#include "quadrature.hpp"
#include "sampling.hpp"
#include "vector.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// How a material turns its lobe into a BRDF.
struct energy_options {
  energy_form form = energy_form::plain;
  bool conserving = false;   // coef = conserving_norm (else the model's accurate <model>_norm)
  bool compensated = false;  // add the Kulla-Conty lobe f_ms
};

// The options recommended for physically correct use of model m (docs/energy-forms.md, section
// 6): the conserving normalization (no gain anywhere) with the compensation (no loss anywhere), on
// the form that leaves the compensation lobe the least light to carry, so that the material looks
// most like its own lobe. Averaged over n in [1e-6, 1e10] (the report's section 11), that share is
// 0.02 to 0.11 in the Neumann form against 0.26 to 0.29 in the plain form for the reflect models,
// and 0.27 to 0.45 plain against 0.29 to 0.49 Neumann for the half-vector models (kuijk_blake_half:
// 0.32 plain, 0.25 Neumann; the rule keeps plain for it too, one rule per lobe cosine).
SBRDF_FUNC constexpr energy_options physically_correct(model m) {
  return {info(m).param == parametrization::reflect ? energy_form::neumann : energy_form::plain, true, true};
}

template <class T>
struct energy_material {
  model m;
  T n;
  T coef;
  energy_options options;
  albedo_fit<T> fit;
  albedo_column<T> column;  // the fit at n (what base_albedo reads; a shader gets it in gpu_energy_material)
  T albedo_scale;        // coef / <model>_norm(n): the base's E(mu) is albedo_scale * column_albedo(column, mu)
  T compensation_scale;  // 1 / (pi (1 - E_avg)) of the base; 0 without compensation or where E_avg >= 1
  // compensation_scale 2 pi integral_0^1 max(1 - E(mu), 0) mu dmu: the compensation lobe's albedo
  // at N.V = mu_o is this times 1 - E(mu_o); 1 up to quadrature rounding where E <= 1 everywhere.
  T compensation_albedo_factor;
};

namespace detail {

// 1 / (pi (1 - E_avg)), or 0 where E_avg >= 1 - compensation_min_loss: nothing is lost there,
// and the quotient would only amplify the fit's error (1 - E_avg = 1e-6 would scale a 1e-4 error
// in E by 1e6).
template <class T>
inline constexpr T compensation_min_loss = T(1e-6);

template <class T>
T compensation_scale_of(T average) {
  const T loss = T(1) - average;
  return loss > compensation_min_loss<T> ? T(1) / (pi_v<T> * loss) : T(0);
}

// integral_0^1 max(1 - E(mu), 0) mu dmu of a base with E(mu) = albedo_scale * column_albedo(column, mu).
template <class T>
T loss_integral(const albedo_column<T>& column, T albedo_scale) {
  auto loss = [&](T mu) { return nonnegative(T(1) - albedo_scale * column_albedo(column, mu)) * mu; };
  return integrate(loss, T(0), T(1), T(0), fitted_average_rel_tol<T>, 400, quadrature_mode::adaptive).value;
}

}  // namespace detail

// A material with an explicit coefficient (any normalization method).
template <class T>
energy_material<T> make_energy_material(model m, T n, T coef, energy_options options) {
  check_floating<T>();
  const T nc = clamp_specularity(n);
  const albedo_fit<T> fit = make_albedo_fit(m, options.form, nc);
  energy_material<T> mat{m, nc, coef, options, fit, make_albedo_column(fit), T(0), T(0), T(0)};
  mat.albedo_scale = coef / norm(m, nc);
  if (!options.compensated) return mat;
  mat.compensation_scale = detail::compensation_scale_of(mat.albedo_scale * column_average(mat.column));
  if (mat.compensation_scale > T(0))
    mat.compensation_albedo_factor =
        mat.compensation_scale * T(2) * pi_v<T> * detail::loss_integral(mat.column, mat.albedo_scale);
  return mat;
}

// A material with the coefficient its options ask for: conserving_norm or <model>_norm.
template <class T>
energy_material<T> make_energy_material(model m, T n, energy_options options) {
  const T nc = clamp_specularity(n);
  const T coef = options.conserving ? conserving_norm(m, options.form, nc) : norm(m, nc);
  return make_energy_material(m, nc, coef, options);
}

// A material as a shader reads it: the std430 layout of compensation.glsl's sbrdf_energy_material
// (every member 4 bytes, in order; 680 bytes, so an array of them has that stride too). Made on
// the host with gpu_material() and uploaded in a storage buffer.
struct gpu_energy_material {
  std::int32_t model;        // int(model) = SBRDF_MODEL_*
  std::int32_t form;         // int(energy_form) = SBRDF_ENERGY_FORM_*
  std::int32_t compensated;  // 0 or 1
  float n;
  float coef;
  float albedo_scale;
  float compensation_scale;
  std::int32_t count;  // albedo_column<float>, member for member
  float width;
  float y_scale;
  float y[albedo_column_capacity];
  float e[albedo_column_capacity];
};
static_assert(sizeof(gpu_energy_material) == 4 * (10 + 2 * albedo_column_capacity),
              "gpu_energy_material must match the std430 layout of sbrdf_energy_material");

// The shader's copy of a float material (what brdf(mat, ...) in C++ float computes, the shader's
// sbrdf_brdf(mat, ...) computes from this).
inline gpu_energy_material gpu_material(const energy_material<float>& mat) {
  gpu_energy_material g{};
  g.model = static_cast<std::int32_t>(mat.m);
  g.form = static_cast<std::int32_t>(mat.options.form);
  g.compensated = mat.options.compensated ? 1 : 0;
  g.n = mat.n;
  g.coef = mat.coef;
  g.albedo_scale = mat.albedo_scale;
  g.compensation_scale = mat.compensation_scale;
  g.count = mat.column.count;
  g.width = mat.column.width;
  g.y_scale = mat.column.y_scale;
  for (int j = 0; j < albedo_column_capacity; ++j) {
    g.y[j] = mat.column.y[j];
    g.e[j] = mat.column.e[j];
  }
  return g;
}

// The name the command line and the programs give the conserving normalization beside the
// norm_method names ("--method conserving"): it is not a norm_method, since it depends on the form.
inline constexpr const char* conserving_method_name = "conserving";

// The base's directional albedo E(mu) (from the fit's column at n).
template <class T>
T base_albedo(const energy_material<T>& mat, T mu) {
  return mat.albedo_scale * column_albedo(mat.column, mu);
}

namespace detail {

// The Kulla-Conty lobe given the base's albedo at V, e_v = base_albedo(mat, NoV): the sampler
// looks E(N.V) up once for its branch, its density and its weight (each lookup is a binary
// search over the column), and gets the same bits as compensation_brdf.
template <class T>
T compensation_brdf_given(const energy_material<T>& mat, T NoL, T NoV, T e_v) {
  if (!(mat.compensation_scale > T(0)) || !above_horizon(NoL, NoV)) return T(0);
  const T li = nonnegative(T(1) - base_albedo(mat, NoL));
  const T lo = nonnegative(T(1) - e_v);
  return li * lo * mat.compensation_scale;
}

}  // namespace detail

// The Kulla-Conty lobe alone (0 without compensation and below the horizon).
template <class T>
T compensation_brdf(const energy_material<T>& mat, T NoL, T NoV) {
  if (!(mat.compensation_scale > T(0)) || !above_horizon(NoL, NoV)) return T(0);
  return detail::compensation_brdf_given(mat, NoL, NoV, base_albedo(mat, NoV));
}

// The material's BRDF from the three cosines: the form's BRDF plus the compensation lobe.
template <class T>
T brdf(const energy_material<T>& mat, T NoL, T NoV, T LoV) {
  const T base = brdf(mat.m, mat.options.form, NoL, NoV, LoV, mat.n, mat.coef);
  return mat.options.compensated ? base + compensation_brdf(mat, NoL, NoV) : base;
}

template <class T, glm::qualifier Q>
T brdf(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L,
       const glm::vec<3, T, Q>& V) {
  return brdf(mat, detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V));
}

// Albedo of the compensation lobe alone at N.V = mu_o: its cosine-weighted integral over L,
// (1 - E(mu_o)) / (pi (1 - E_avg)) 2 pi integral_0^1 (1 - E(mu)) mu dmu, the integral made once per
// material by quadrature over the fitted E (which makes this 1 - E(mu_o) up to the fit's error).
template <class T>
T compensation_albedo(const energy_material<T>& mat, T mu_o) {
  return nonnegative(T(1) - base_albedo(mat, mu_o)) * mat.compensation_albedo_factor;
}

// Directional albedo of the material at incidence theta_i (radians): the form's by quadrature
// (energy.hpp) plus the compensation lobe's; rel_tol is the base integral's tolerance.
template <class T>
albedo_result<T> material_albedo(const energy_material<T>& mat, T theta_i, T rel_tol) {
  albedo_result<T> r = directional_albedo(mat.m, mat.options.form, mat.n, mat.coef, theta_i, rel_tol);
  if (mat.options.compensated) r.value += compensation_albedo(mat, std::cos(theta_i));
  return r;
}

namespace detail {

// The probability that the compensated sampler draws from the lobe: the base's share E(N.V) of
// the reflected light, in [0, 1].
template <class T>
T lobe_probability(const energy_material<T>& mat, T NoV) {
  return saturate(base_albedo(mat, NoV));
}

// Cosine-weighted direction about N (Malley's method: a uniform point of the unit disk lifted
// to the hemisphere), density N.L / pi.
template <class T, glm::qualifier Q>
glm::vec<3, T, Q> cosine_direction(const glm::vec<3, T, Q>& N, T xi1, T xi2) {
  glm::vec<3, T, Q> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));
  orthonormal_basis(N, b1, b2);
  const T r = std::sqrt(saturate(xi1));
  const T phi = T(2) * pi_v<T> * saturate(xi2);
  const T z = std::sqrt(nonnegative(T(1) - r * r));
  return (r * std::cos(phi)) * b1 + (r * std::sin(phi)) * b2 + z * N;
}

// The mixture's density at L for the lobe probability p.
template <class T, glm::qualifier Q>
T mixture_pdf_given(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                    const glm::vec<3, T, Q>& L, T p) {
  const T cosine = nonnegative(dot3(N, L)) / pi_v<T>;
  return p * pdf(mat.m, N, V, L, mat.n) + (T(1) - p) * cosine;
}

template <class T, glm::qualifier Q>
T mixture_pdf(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
              const glm::vec<3, T, Q>& L) {
  return mixture_pdf_given(mat, N, V, L, lobe_probability(mat, dot3(N, V)));
}

// The compensated sampler's direction: xi1 < p draws from the lobe with xi1 / p, otherwise a
// cosine-weighted direction with (xi1 - p) / (1 - p), so each branch gets a uniform number.
template <class T, glm::qualifier Q>
glm::vec<3, T, Q> mixture_direction(const energy_material<T>& mat, const glm::vec<3, T, Q>& N,
                                    const glm::vec<3, T, Q>& V, T p, T xi1, T xi2) {
  const T x = saturate(xi1);
  if (x < p) return sample(mat.m, N, V, mat.n, mat.coef, x / p, xi2).L;
  const T rest = T(1) - p;
  return cosine_direction(N, rest > T(0) ? (x - p) / rest : T(0), xi2);
}

// The compensated sample at the drawn direction L: the mixture's density, the weight f (N.L) / pdf
// with f the whole BRDF, validity. e_v = base_albedo(mat, N.V), p = saturate(e_v).
template <class T, glm::qualifier Q>
sample_result<T, Q> mixture_result(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                   const glm::vec<3, T, Q>& L, T e_v, T p) {
  const T density = mixture_pdf_given(mat, N, V, L, p);
  const T NoL = dot3(N, L);
  const T NoV = dot3(N, V);
  const bool valid = NoL > T(0) && NoV > T(0) && density > T(0);
  const T f = brdf(mat.m, mat.options.form, NoL, NoV, dot3(L, V), mat.n, mat.coef) +
              compensation_brdf_given(mat, NoL, NoV, e_v);
  const T weight = valid ? f * NoL / density : T(0);
  return finish_sample(N, L, density, weight, valid);
}

}  // namespace detail

// Density of sample(mat, ...) at L.
template <class T, glm::qualifier Q>
T pdf(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
      const glm::vec<3, T, Q>& L) {
  if (!mat.options.compensated) return pdf(mat.m, N, V, L, mat.n);
  const T p = detail::mixture_pdf(mat, N, V, L);
  return detail::finite_value(p) ? p : T(0);
}

// Importance sample of the material (see the file comment): L, its density, the weight
// f (N.L) / pdf and validity, as sample(m, ...) returns them.
template <class T, glm::qualifier Q>
sample_result<T, Q> sample(const energy_material<T>& mat, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                           T xi1, T xi2) {
  const T NoV = detail::dot3(N, V);
  if (!mat.options.compensated) {
    sample_result<T, Q> s = sample(mat.m, N, V, mat.n, mat.coef, xi1, xi2);
    s.weight *= form_scale(mat.options.form, detail::dot3(N, s.L), NoV);
    return s;
  }
  // E(N.V) once: the branch's probability, the density and the compensation lobe all read it.
  const T e_v = base_albedo(mat, NoV);
  const T p = saturate(e_v);
  return detail::mixture_result(mat, N, V, detail::mixture_direction(mat, N, V, p, xi1, xi2), e_v, p);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
