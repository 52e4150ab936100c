// Energy-correct materials in a shader: a model in an energy form with its coefficient (the
// conserving one, or any), plus the Kulla-Conty compensation lobe. GLSL twin of the BRDF part of
// include/schlickbrdf/compensation.hpp (base_albedo, compensation_brdf, brdf(material, ...),
// pdf(material, ...)).
//
// Kulla and Conty 2017, "Revisiting Physically Based Shading at Imageworks" (SIGGRAPH course
// "Physically Based Shading in Theory and Practice"): with E(mu) the directional albedo of the
// base and E_avg its hemispherical average,
//     f_ms(L, V) = (1 - E(N.L)) (1 - E(N.V)) / (pi (1 - E_avg)),
// so that base plus f_ms reflects all the light at every incidence (within the fit's 1e-4, on a
// conserving base). The material is made on the host, once: C++ make_energy_material(model, n,
// options) and gpu_material(mat) give the std430 layout of sbrdf_energy_material below (680
// bytes; compensation.hpp), with E's column at n, the scale of E for the coefficient, and
// 1 / (pi (1 - E_avg)) (0 without compensation, or where nothing is lost). Upload it in a storage
// buffer (a uniform block would need std140's 16-byte array stride) and pass the struct.
// Sampling: the density of C++ sample(material, ...) is here (sbrdf_pdf_vec(material, ...): the
// lobe's pdf, or for a compensated material the mixture's P pdf_lobe + (1 - P) N.L / pi with
// P = E(N.V)), for multiple importance sampling against a shader's own directions. The mixture
// sampler itself has no twin yet: its branch on xi1 < P puts more than the parity suite's 1024
// decision paths on some inputs (docs/energy-forms.md). Draw plain and Neumann materials with
// sbrdf_sample(model, ...) (the Neumann weight times sbrdf_form_scale).

#ifndef SBRDF_COMPENSATION_GLSL
#define SBRDF_COMPENSATION_GLSL

#include "common.glsl"
#include "albedo_fit.glsl"
#include "energy_form.glsl"
#include "sampling.glsl"

// C++ gpu_energy_material (compensation.hpp), member for member. Ints, not bools: a bool has no
// host layout in a buffer.
struct sbrdf_energy_material {
  SBRDF_HIGHP int model;        // SBRDF_MODEL_*
  SBRDF_HIGHP int form;         // SBRDF_ENERGY_FORM_*
  SBRDF_HIGHP int compensated;  // 1: add f_ms
  SBRDF_HIGHP float n;
  SBRDF_HIGHP float coef;
  SBRDF_HIGHP float albedo_scale;        // coef / sbrdf_norm(model, n): E = albedo_scale * column E
  SBRDF_HIGHP float compensation_scale;  // 1 / (pi (1 - E_avg)), or 0
  sbrdf_albedo_column column;
};

// The base's directional albedo E(mu) (C++ base_albedo).
SBRDF_HIGHP float sbrdf_base_albedo(sbrdf_energy_material mat, SBRDF_HIGHP float mu) {
  SBRDF_PRECISE SBRDF_HIGHP float e = mat.albedo_scale * sbrdf_column_albedo(mat.column, mu);
  return e;
}

// The Kulla-Conty lobe alone (C++ compensation_brdf): 0 without compensation and below the horizon;
// 1 - E is taken as 0 where the base gains (E > 1).
SBRDF_HIGHP float sbrdf_compensation_brdf(sbrdf_energy_material mat, SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV) {
  if (!(mat.compensation_scale > 0.0) || !sbrdf_above_horizon(NoL, NoV)) return 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float li = sbrdf_nonnegative(1.0 - sbrdf_base_albedo(mat, NoL));
  SBRDF_PRECISE SBRDF_HIGHP float lo = sbrdf_nonnegative(1.0 - sbrdf_base_albedo(mat, NoV));
  SBRDF_PRECISE SBRDF_HIGHP float f = li * lo * mat.compensation_scale;
  return f;
}

// The material's BRDF from the three cosines (C++ brdf(material, NoL, NoV, LoV)): the form's BRDF
// plus, when compensated, the compensation lobe.
SBRDF_HIGHP float sbrdf_brdf(sbrdf_energy_material mat, SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV, SBRDF_HIGHP float LoV) {
  SBRDF_HIGHP float base = sbrdf_brdf(mat.model, mat.form, NoL, NoV, LoV, mat.n, mat.coef);
  SBRDF_PRECISE SBRDF_HIGHP float f = base + sbrdf_compensation_brdf(mat, NoL, NoV);
  return mat.compensated != 0 ? f : base;
}

// From directions (C++ brdf(material, N, L, V)).
SBRDF_HIGHP float sbrdf_brdf_vec(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 L, SBRDF_HIGHP vec3 V) {
  SBRDF_PRECISE SBRDF_HIGHP float NoL = sbrdf_dot3(N, L);
  SBRDF_PRECISE SBRDF_HIGHP float NoV = sbrdf_dot3(N, V);
  SBRDF_PRECISE SBRDF_HIGHP float LoV = sbrdf_dot3(L, V);
  return sbrdf_brdf(mat, NoL, NoV, LoV);
}

// The probability that the compensated sampler draws from the lobe (C++ detail::lobe_probability).
SBRDF_HIGHP float sbrdf_lobe_probability(sbrdf_energy_material mat, SBRDF_HIGHP float NoV) {
  return sbrdf_saturate(sbrdf_base_albedo(mat, NoV));
}

// The compensated mixture's density at L (C++ detail::mixture_pdf).
SBRDF_HIGHP float sbrdf_mixture_pdf(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L) {
  SBRDF_HIGHP float p = sbrdf_lobe_probability(mat, sbrdf_dot3(N, V));
  SBRDF_PRECISE SBRDF_HIGHP float cosine = sbrdf_nonnegative(sbrdf_dot3(N, L)) / sbrdf_pi_v;
  SBRDF_PRECISE SBRDF_HIGHP float d = p * sbrdf_pdf_vec(mat.model, N, V, L, mat.n) + (1.0 - p) * cosine;
  return d;
}

// Density of C++ sample(material, ...) at L (C++ pdf(material, N, V, L)); 0 where it is not finite.
SBRDF_HIGHP float sbrdf_pdf_vec(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L) {
  if (mat.compensated == 0) return sbrdf_pdf_vec(mat.model, N, V, L, mat.n);
  SBRDF_HIGHP float p = sbrdf_mixture_pdf(mat, N, V, L);
  return sbrdf_finite_value(p) ? p : 0.0;
}

#endif  // SBRDF_COMPENSATION_GLSL
