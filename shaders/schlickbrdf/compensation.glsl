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
// Sampling (C++ sample(material, ...), pdf(material, ...)): sbrdf_sample(material, N, V, xi1, xi2)
// draws plain and Neumann materials with the lobe's sampler (the Neumann weight times
// sbrdf_form_scale) and compensated ones from the mixture of the lobe's sampler, with probability
// P = E(N.V), and cosine-weighted directions; sbrdf_pdf_vec(material, N, V, L) is its density
// (P pdf_lobe + (1 - P) N.L / pi when compensated), for multiple importance sampling against a
// shader's own directions.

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

// The Kulla-Conty lobe given the base's albedo at V, e_v = sbrdf_base_albedo(mat, NoV) (C++
// detail::compensation_brdf_given): the sampler looks E(N.V) up once.
SBRDF_HIGHP float sbrdf_compensation_brdf_given(sbrdf_energy_material mat, SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV,
                                                SBRDF_HIGHP float e_v) {
  if (!(mat.compensation_scale > 0.0) || !sbrdf_above_horizon(NoL, NoV)) return 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float li = sbrdf_nonnegative(1.0 - sbrdf_base_albedo(mat, NoL));
  SBRDF_PRECISE SBRDF_HIGHP float lo = sbrdf_nonnegative(1.0 - e_v);
  SBRDF_PRECISE SBRDF_HIGHP float f = li * lo * mat.compensation_scale;
  return f;
}

// The Kulla-Conty lobe alone (C++ compensation_brdf): 0 without compensation and below the horizon;
// 1 - E is taken as 0 where the base gains (E > 1).
SBRDF_HIGHP float sbrdf_compensation_brdf(sbrdf_energy_material mat, SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV) {
  if (!(mat.compensation_scale > 0.0) || !sbrdf_above_horizon(NoL, NoV)) return 0.0;
  return sbrdf_compensation_brdf_given(mat, NoL, NoV, sbrdf_base_albedo(mat, NoV));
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

// Cosine-weighted direction about N (C++ detail::cosine_direction; Malley's method: a uniform
// point of the unit disk lifted to the hemisphere), density N.L / pi.
SBRDF_HIGHP vec3 sbrdf_cosine_direction(SBRDF_HIGHP vec3 N, SBRDF_HIGHP float xi1, SBRDF_HIGHP float xi2) {
  SBRDF_HIGHP vec3 b1, b2;
  sbrdf_orthonormal_basis(N, b1, b2);
  SBRDF_HIGHP float r = sqrt(sbrdf_saturate(xi1));
  SBRDF_PRECISE SBRDF_HIGHP float phi = 2.0 * sbrdf_pi_v * sbrdf_saturate(xi2);
  SBRDF_PRECISE SBRDF_HIGHP float rr = r * r;
  SBRDF_HIGHP float z = sqrt(sbrdf_nonnegative(1.0 - rr));
  SBRDF_PRECISE SBRDF_HIGHP float rc = r * cos(phi);
  SBRDF_PRECISE SBRDF_HIGHP float rs = r * sin(phi);
  SBRDF_PRECISE SBRDF_HIGHP vec3 L = rc * b1 + rs * b2 + z * N;
  return L;
}

// The compensated mixture's density at L for the lobe probability p (C++ detail::mixture_pdf_given).
SBRDF_HIGHP float sbrdf_mixture_pdf_given(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L,
                                          SBRDF_HIGHP float p) {
  SBRDF_PRECISE SBRDF_HIGHP float cosine = sbrdf_nonnegative(sbrdf_dot3(N, L)) / sbrdf_pi_v;
  SBRDF_PRECISE SBRDF_HIGHP float d = p * sbrdf_pdf_vec(mat.model, N, V, L, mat.n) + (1.0 - p) * cosine;
  return d;
}

// The compensated mixture's density at L (C++ detail::mixture_pdf).
SBRDF_HIGHP float sbrdf_mixture_pdf(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L) {
  return sbrdf_mixture_pdf_given(mat, N, V, L, sbrdf_lobe_probability(mat, sbrdf_dot3(N, V)));
}

// The compensated sampler's direction (C++ detail::mixture_direction): xi1 < p draws from the lobe
// with xi1 / p, otherwise a cosine-weighted direction with (xi1 - p) / (1 - p), so each branch
// gets a uniform number.
SBRDF_HIGHP vec3 sbrdf_mixture_direction(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP float p,
                                         SBRDF_HIGHP float xi1, SBRDF_HIGHP float xi2) {
  SBRDF_HIGHP float x = sbrdf_saturate(xi1);
  if (x < p) {
    SBRDF_PRECISE SBRDF_HIGHP float u = x / p;
    return sbrdf_sample(mat.model, N, V, mat.n, mat.coef, u, xi2).L;
  }
  SBRDF_PRECISE SBRDF_HIGHP float rest = 1.0 - p;
  SBRDF_PRECISE SBRDF_HIGHP float u = (x - p) / rest;  // selected away when rest = 0
  return sbrdf_cosine_direction(N, rest > 0.0 ? u : 0.0, xi2);
}

// Density of C++ sample(material, ...) at L (C++ pdf(material, N, V, L)); 0 where it is not finite.
SBRDF_HIGHP float sbrdf_pdf_vec(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L) {
  if (mat.compensated == 0) return sbrdf_pdf_vec(mat.model, N, V, L, mat.n);
  SBRDF_HIGHP float p = sbrdf_mixture_pdf(mat, N, V, L);
  return sbrdf_finite_value(p) ? p : 0.0;
}

// The compensated sample at the drawn direction L (C++ detail::mixture_result): the mixture's
// density, the weight f (N.L) / pdf with f the whole BRDF, validity; e_v = E(N.V), p = saturate(e_v).
sbrdf_sample_result sbrdf_mixture_result(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP vec3 L,
                                         SBRDF_HIGHP float e_v, SBRDF_HIGHP float p) {
  SBRDF_HIGHP float density = sbrdf_mixture_pdf_given(mat, N, V, L, p);
  SBRDF_HIGHP float NoL = sbrdf_dot3(N, L);
  SBRDF_HIGHP float NoV = sbrdf_dot3(N, V);
  bool valid = NoL > 0.0 && NoV > 0.0 && density > 0.0;
  SBRDF_HIGHP float base = sbrdf_brdf(mat.model, mat.form, NoL, NoV, sbrdf_dot3(L, V), mat.n, mat.coef);
  SBRDF_PRECISE SBRDF_HIGHP float f = base + sbrdf_compensation_brdf_given(mat, NoL, NoV, e_v);
  SBRDF_PRECISE SBRDF_HIGHP float weight = f * NoL / density;  // selected away unless valid
  return sbrdf_finish_sample(N, L, density, valid ? weight : 0.0, valid);
}

// Importance sample of the material (C++ sample(material, N, V, xi1, xi2)): L, its density, the
// weight f (N.L) / pdf with f the whole BRDF, and validity, as sbrdf_sample(model, ...) returns them.
sbrdf_sample_result sbrdf_sample(sbrdf_energy_material mat, SBRDF_HIGHP vec3 N, SBRDF_HIGHP vec3 V, SBRDF_HIGHP float xi1,
                                 SBRDF_HIGHP float xi2) {
  SBRDF_HIGHP float NoV = sbrdf_dot3(N, V);
  if (mat.compensated == 0) {
    sbrdf_sample_result s = sbrdf_sample(mat.model, N, V, mat.n, mat.coef, xi1, xi2);
    SBRDF_PRECISE SBRDF_HIGHP float w = s.weight * sbrdf_form_scale(mat.form, sbrdf_dot3(N, s.L), NoV);
    s.weight = w;
    return s;
  }
  // E(N.V) once: the branch's probability, the density and the compensation lobe all read it.
  SBRDF_HIGHP float e_v = sbrdf_base_albedo(mat, NoV);
  SBRDF_HIGHP float p = sbrdf_saturate(e_v);
  return sbrdf_mixture_result(mat, N, V, sbrdf_mixture_direction(mat, N, V, p, xi1, xi2), e_v, p);
}

#endif  // SBRDF_COMPENSATION_GLSL
