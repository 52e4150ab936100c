// Importance sampling of every model: draw the direction L for a given V, its solid-angle pdf and
// the weight f * (N.L) / pdf that a path tracer multiplies the incident radiance by.
// Citations: Lafortune and Willems 1994, "Using the Modified Phong Reflectance Model for Physically
// Based Rendering" (cosine powers); Schlick 1994, "An Inexpensive BRDF Model for Physically-based
// Rendering" (the rational proposal); Walter et al. 2007, "Microfacet Models for Refraction through
// Rough Surfaces" (eq. 14, the half-vector Jacobian); Duff et al. 2017, "Building an Orthonormal
// Basis, Revisited".
// GLSL twin of include/schlickbrdf/sampling.hpp: the method, the densities, the edge behaviour
// and the reason for every constant are documented there and in docs/sampling.md; this file
// repeats them only where the GLSL differs. The C++-only parts (batch forms, the efficiency
// estimator) have no twin.
//
// Names: sbrdf_ + the C++ name (detail:: dropped), same parameters in the same order. C++ `struct`
// results are GLSL structs of the same members; the template dispatch sample<M> / pdf<M> is the
// runtime dispatch sbrdf_sample(m, ...) / sbrdf_pdf(m, ...) by model id (SBRDF_MODEL_*), and the
// C++ overload pdf(m, N, V, L, n) is sbrdf_pdf_vec (as brdf(m, N, L, V) is sbrdf_brdf_vec).
// Dot products are sbrdf_dot3 (written out, so both twins round alike: GLSL's dot() may fuse).
// GPU note: exp, log, cos, sin carry the driver's error (GPU.md), which the parity suite bounds;
// exp(x) - 1 and ln(p / q) near their zeros are series in + - * / only, as in C++.

#ifndef SBRDF_SAMPLING_GLSL
#define SBRDF_SAMPLING_GLSL

#include "common.glsl"
#include "cosine_power.glsl"
#include "gaussian.glsl"
#include "models.glsl"
#include "modified_schlick.glsl"
#include "schlick.glsl"

// ---- detail (C++ namespace schlickbrdf::detail) ----

// |argument| below which the series replace exp(x) - 1 and ln(1 + x) (see sampling.hpp).
const float sbrdf_sampling_series_limit = 0.5;
// Fixed term counts of the series for float (C++ exprel_terms(24), atanh_series_terms(24)): the
// remainder at |argument| = 1/2 is below eps/8 of the sum.
const int sbrdf_exprel_terms = 9;
const int sbrdf_atanh_series_terms = 12;

// (exp(x) - 1) / x, 1 at x = 0.
float sbrdf_exprel(float x) {
  float ax = x < 0.0 ? -x : x;
  if (ax < sbrdf_sampling_series_limit) {
    SBRDF_PRECISE float term = 1.0;
    SBRDF_PRECISE float sum = 1.0;
    for (int k = 1; k < sbrdf_exprel_terms; ++k) {
      term = term * x / float(k + 1);
      sum = sum + term;
    }
    return sum;
  }
  SBRDF_PRECISE float r = (exp(x) - 1.0) / x;
  return r;
}

// atanh(z) / z for |z| < 1/2.
float sbrdf_atanh_series(float z) {
  SBRDF_PRECISE float z2 = z * z;
  SBRDF_PRECISE float power = 1.0;
  SBRDF_PRECISE float sum = 1.0;
  for (int k = 1; k < sbrdf_atanh_series_terms; ++k) {
    power = power * z2;
    SBRDF_PRECISE float term = power / float(2 * k + 1);
    sum = sum + term;
  }
  return sum;
}

// ln(p / q) for p, q > 0, accurate also when p / q is near 1.
float sbrdf_log_ratio(float p, float q) {
  SBRDF_PRECISE float z = (p - q) / (p + q);
  float az = z < 0.0 ? -z : z;
  SBRDF_PRECISE float series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE float direct = log(p / q);
  return az < sbrdf_sampling_series_limit ? series : direct;
}

// a.b as (a.x b.x + a.y b.y) + a.z b.z.
float sbrdf_dot3(vec3 a, vec3 b) {
  SBRDF_PRECISE float d = a.x * b.x + a.y * b.y + a.z * b.z;
  return d;
}

// pi^2 / 4: the Gaussian lobe's alpha_max^2.
const float sbrdf_quarter_pi_squared_v = 2.46740110027233965471;

// ---- public ----

// Orthonormal basis (b1, b2) completing the unit vector n (Duff et al. 2017, listing 3).
void sbrdf_orthonormal_basis(vec3 n, out vec3 b1, out vec3 b2) {
  float sign = n.z >= 0.0 ? 1.0 : -1.0;
  SBRDF_PRECISE float a = -1.0 / (sign + n.z);
  SBRDF_PRECISE float b = n.x * n.y * a;
  SBRDF_PRECISE float b1x = 1.0 + sign * n.x * n.x * a;
  SBRDF_PRECISE float b1y = sign * b;
  SBRDF_PRECISE float b1z = -sign * n.x;
  SBRDF_PRECISE float b2y = sign + n.y * n.y * a;
  b1 = vec3(b1x, b1y, b1z);
  b2 = vec3(b, b2y, -n.y);
}

// One draw of the lobe cosine.
struct sbrdf_lobe_sample {
  float cos_theta;  // u, the lobe cosine (R.L or N.H), in [0, 1]
  float sin_theta;  // sqrt(1 - u^2)
  float density;    // p(u) per du
  float ratio;      // lobe(u, n) / p(u)
};

// One sampled direction.
struct sbrdf_sample_result {
  vec3 L;        // the drawn direction
  float pdf;     // its solid-angle density
  float weight;  // f (N.L) / pdf; exactly 0 when !valid
  bool valid;    // N.L > 0, N.V > 0, u >= sbrdf_sampling_min_cosine (V.H > 0), pdf > 0
};

// V.H floor of the half-vector pdf: sqrt(eps) as a power of two, 2^-12 (sampling.hpp: V.H from
// sqrt((1 + L.V) / 2) means nothing below it; keeps the pdf < 4e12).
const float sbrdf_half_pdf_vh_floor = 0.000244140625;

// Smallest lobe cosine of a valid sample, the same 2^-12 (sampling.hpp: below it L's rounded
// cosines do not determine u well enough for pdf(N, V, L) to agree with the drawn density).
const float sbrdf_sampling_min_cosine = 0.000244140625;

// ---- detail ----

struct sbrdf_unit_draw {
  float v;
  float omv;  // 1 - v
};

// v on [0, 1] with the density lambda + 2 (1 - lambda) v.
sbrdf_unit_draw sbrdf_linear_warp(float x, float lambda) {
  SBRDF_PRECISE float oml = 1.0 - lambda;
  SBRDF_PRECISE float den = lambda + sqrt(lambda * lambda + 4.0 * oml * x);
  SBRDF_PRECISE float q = 2.0 * x / den;
  float v = den > 0.0 ? q : 0.0;
  v = v < 1.0 ? v : 1.0;  // the quotient exceeded 1 by one rounding at x = 1
  SBRDF_PRECISE float omv = (1.0 - x) / (oml * (1.0 + v) + lambda);
  return sbrdf_unit_draw(v, omv);
}

float sbrdf_linear_warp_density(float v, float lambda) {
  SBRDF_PRECISE float d = lambda + 2.0 * (1.0 - lambda) * v;
  return d;
}

struct sbrdf_proposal_draw {
  float u;
  float omu;  // 1 - u
  float w;    // n (1 - u) + C u
  float k;    // q(u) = k / w or k / w^2
};

// q(u) = n C / w^2 (MATH.md section 6).
sbrdf_proposal_draw sbrdf_inverse_square_draw(float v, float omv, float n, float C) {
  SBRDF_PRECISE float d = C * omv + v * n;
  SBRDF_PRECISE float u = v * n / d;
  SBRDF_PRECISE float omu = C * omv / d;
  SBRDF_PRECISE float w = n * omu + C * u;
  SBRDF_PRECISE float k = n * C;
  return sbrdf_proposal_draw(u, omu, w, k);
}

// q(u) = k / w, k = (C - n) / l, l = ln(C / n).
sbrdf_proposal_draw sbrdf_inverse_linear_draw(float v, float omv, float n, float C, float l) {
  float e1 = sbrdf_exprel(l);
  SBRDF_PRECISE float vl = v * l;
  float ev = sbrdf_exprel(vl);
  SBRDF_PRECISE float oml = omv * l;
  float eo = sbrdf_exprel(oml);
  SBRDF_PRECISE float omu = omv * (1.0 + vl * ev) * eo / e1;
  SBRDF_PRECISE float u_near_one = 1.0 - omu;  // <= 1 exactly (the quotient left [0, 1] there)
  SBRDF_PRECISE float u_quotient = v * ev / e1;
  float u = omu < 0.5 ? u_near_one : u_quotient;
  SBRDF_PRECISE float w = n * omu + C * u;
  SBRDF_PRECISE float k = (C - n) / l;
  return sbrdf_proposal_draw(u, omu, w, k);
}

float sbrdf_modified_schlick_warp_lambda(float n) {
  const float c = sbrdf_modified_schlick_c;
  SBRDF_PRECISE float hi = (n - c) / (n + 4.0 * c);
  if (n >= c) return hi;
  SBRDF_PRECISE float z = (c - n) / (c + n);
  SBRDF_PRECISE float l = 2.0 * z * sqrt(z);
  return l < 1.0 ? l : 1.0;
}

float sbrdf_schlick_warp_lambda(float n, float L) {
  SBRDF_PRECISE float hi = L * L / (L * L + 3.0 * L + 6.0);
  SBRDF_PRECISE float lo = (1.0 - n) / (1.0 + 5.0 * n);
  return n > 1.0 ? hi : lo;
}

// u in [0, 1] by construction for every draw that ends here (sampling.hpp).
sbrdf_lobe_sample sbrdf_finish_lobe_sample(float u, float omu, float density, float ratio) {
  SBRDF_PRECISE float s = sqrt(omu * (1.0 + u));
  return sbrdf_lobe_sample(u, s, density, ratio);
}

// detail::finite_value: -FLT_MAX <= x <= FLT_MAX, false for +-inf and NaN. Comparisons, not
// isinf/isnan; like every Inf/NaN guard here it relies on a driver that keeps infinities and NaN
// (SignedZeroInfNanPreserve); without that the driver may do anything with them.
bool sbrdf_finite_value(float x) {
  return x >= -sbrdf_float_max && x <= sbrdf_float_max;
}

// detail::finish_sample: weight 0 unless valid; non-finite L, pdf or weight (finite but huge,
// unnormalized N, V) give an invalid sample with weight 0, pdf 0 and L = N. Selects only.
sbrdf_sample_result sbrdf_finish_sample(vec3 N, vec3 L, float pdf, float weight, bool valid) {
  float w = valid ? weight : 0.0;
  SBRDF_PRECISE float sum = pdf + w + L.x + L.y + L.z;  // inf or NaN if any term is
  bool finite = sbrdf_finite_value(sum);
  bool ok = valid && finite;
  return sbrdf_sample_result(finite ? L : N, finite ? pdf : 0.0, ok ? w : 0.0, ok);
}

// ---- per lobe ----

sbrdf_lobe_sample sbrdf_modified_schlick_sample_lobe(float xi, float n) {
  const float c = sbrdf_modified_schlick_c;
  float x = sbrdf_saturate(xi);
  float nc = sbrdf_clamp_specularity(n);
  float lambda = sbrdf_modified_schlick_warp_lambda(nc);
  sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
  float pv = sbrdf_linear_warp_density(dv.v, lambda);
  if (nc >= c) {
    sbrdf_proposal_draw d = sbrdf_inverse_square_draw(dv.v, dv.omv, nc, c);
    SBRDF_PRECISE float density = pv * d.k / (d.w * d.w);
    SBRDF_PRECISE float ratio = 2.0 * d.u / (c * d.k * pv);
    return sbrdf_finish_lobe_sample(d.u, d.omu, density, pv > 0.0 ? ratio : 0.0);  // 0/0 at n = c, v = 0
  }
  SBRDF_PRECISE float w = nc * dv.omv + c * dv.v;
  SBRDF_PRECISE float ratio = 2.0 * dv.v / (c * w * w * pv);
  return sbrdf_finish_lobe_sample(dv.v, dv.omv, pv, pv > 0.0 ? ratio : 0.0);
}

float sbrdf_modified_schlick_lobe_pdf(float u, float n) {
  const float c = sbrdf_modified_schlick_c;
  float uc = sbrdf_saturate(u);
  float nc = sbrdf_clamp_specularity(n);
  float lambda = sbrdf_modified_schlick_warp_lambda(nc);
  float density;
  if (nc >= c) {
    SBRDF_PRECISE float w = nc * (1.0 - uc) + c * uc;
    SBRDF_PRECISE float v = c * uc / w;
    SBRDF_PRECISE float d = sbrdf_linear_warp_density(v, lambda) * (nc * c) / (w * w);
    density = d;
  } else {
    density = sbrdf_linear_warp_density(uc, lambda);
  }
  return uc > 0.0 ? density : 0.0;
}

sbrdf_lobe_sample sbrdf_schlick_sample_lobe(float xi, float n) {
  float x = sbrdf_saturate(xi);
  float nc = sbrdf_clamp_specularity(n);
  if (nc > 1.0) {
    float l = sbrdf_log_ratio(1.0, nc);
    float lambda = sbrdf_schlick_warp_lambda(nc, -l);
    sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
    float pv = sbrdf_linear_warp_density(dv.v, lambda);
    sbrdf_proposal_draw d = sbrdf_inverse_linear_draw(dv.v, dv.omv, nc, 1.0, l);
    SBRDF_PRECISE float density = pv * d.k / d.w;
    SBRDF_PRECISE float ratio = d.u / (d.k * pv);
    return sbrdf_finish_lobe_sample(d.u, d.omu, density, pv > 0.0 ? ratio : 0.0);
  }
  float lambda = sbrdf_schlick_warp_lambda(nc, 0.0);
  sbrdf_unit_draw dv = sbrdf_linear_warp(x, lambda);
  float pv = sbrdf_linear_warp_density(dv.v, lambda);
  SBRDF_PRECISE float w = nc * dv.omv + dv.v;
  SBRDF_PRECISE float ratio = dv.v / (w * pv);
  return sbrdf_finish_lobe_sample(dv.v, dv.omv, pv, pv > 0.0 ? ratio : 0.0);  // 0/0 at n = 1, v = 0
}

float sbrdf_schlick_lobe_pdf(float u, float n) {
  float uc = sbrdf_saturate(u);
  float nc = sbrdf_clamp_specularity(n);
  float density;
  if (nc > 1.0) {
    float l = sbrdf_log_ratio(1.0, nc);
    float lambda = sbrdf_schlick_warp_lambda(nc, -l);
    SBRDF_PRECISE float w = nc * (1.0 - uc) + uc;
    SBRDF_PRECISE float v = sbrdf_log_ratio(w, nc) / l;
    SBRDF_PRECISE float k = (1.0 - nc) / l;
    SBRDF_PRECISE float d = sbrdf_linear_warp_density(v, lambda) * k / w;
    density = d;
  } else {
    density = sbrdf_linear_warp_density(uc, sbrdf_schlick_warp_lambda(nc, 0.0));
  }
  return uc > 0.0 ? density : 0.0;
}

// u = x^(1/(n+1)) (Lafortune and Willems 1994); x floored at FLT_MIN so ln(x) is finite.
sbrdf_lobe_sample sbrdf_cosine_power_sample_lobe(float xi, float n) {
  float x = sbrdf_saturate(xi);
  const float lo = sbrdf_float_min;
  x = x > lo ? x : lo;
  SBRDF_PRECISE float np1 = sbrdf_clamp_specularity(n) + 1.0;
  SBRDF_PRECISE float t = sbrdf_log_ratio(x, 1.0) / np1;
  SBRDF_PRECISE float omu = -t * sbrdf_exprel(t);
  SBRDF_PRECISE float u_series = 1.0 - omu;
  SBRDF_PRECISE float u_exp = exp(t);
  float u = t < -sbrdf_sampling_series_limit ? u_exp : u_series;
  SBRDF_PRECISE float density = np1 * x / u;
  SBRDF_PRECISE float ratio = 1.0 / np1;
  return sbrdf_finish_lobe_sample(u, omu, density, ratio);
}

float sbrdf_cosine_power_lobe_pdf(float u, float n) {
  float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE float d = (nc + 1.0) * sbrdf_cosine_power_lobe(u, nc);
  return d;
}

// alpha^2 = -ln(1 - x K) / n, K = 1 - exp(-n pi^2/4); alpha held at pi/2.
sbrdf_lobe_sample sbrdf_gaussian_sample_lobe(float xi, float n) {
  const float q = sbrdf_quarter_pi_squared_v;
  float x = sbrdf_saturate(xi);
  SBRDF_PRECISE float omx = 1.0 - x;
  float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE float x0 = nc * q;
  SBRDF_PRECISE float G = q * sbrdf_exprel(-x0);
  SBRDF_PRECISE float K = nc * G;
  SBRDF_PRECISE float y = x * K;
  SBRDF_PRECISE float e = omx + x * exp(-x0);
  SBRDF_PRECISE float z = -y / (2.0 - y);
  float az = z < 0.0 ? -z : z;
  SBRDF_PRECISE float lne_series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE float lne_direct = log(e);
  float lne = az < sbrdf_sampling_series_limit ? lne_series : lne_direct;
  SBRDF_PRECISE float a2 = -lne / nc;
  SBRDF_PRECISE float alpha = sqrt(sbrdf_nonnegative(a2));
  const float half_pi = 0.5 * sbrdf_pi_v;
  alpha = alpha < half_pi ? alpha : half_pi;
  SBRDF_PRECISE float cu = cos(alpha);
  float u = sbrdf_saturate(cu);  // cos(float(pi/2)) = -4.4e-8 (xi -> 1): held at 0
  SBRDF_PRECISE float s = sin(alpha);
  SBRDF_PRECISE float rq = alpha / s;
  float r = s > 0.0 ? rq : 1.0;
  SBRDF_PRECISE float density = 2.0 * r * e / G;
  SBRDF_PRECISE float ratio = G / (2.0 * r);
  return sbrdf_lobe_sample(u, s, density, ratio);
}

float sbrdf_gaussian_lobe_pdf(float u, float n) {
  const float q = sbrdf_quarter_pi_squared_v;
  float uc = sbrdf_saturate(u);
  float nc = sbrdf_clamp_specularity(n);
  float alpha = sbrdf_lobe_acos(uc);
  SBRDF_PRECISE float s = sqrt((1.0 - uc) * (1.0 + uc));
  SBRDF_PRECISE float rq = alpha / s;
  float r = s > 0.0 ? rq : 1.0;
  SBRDF_PRECISE float G = q * sbrdf_exprel(-nc * q);
  SBRDF_PRECISE float density = 2.0 * r * sbrdf_gaussian_lobe(uc, nc) / G;
  return uc > 0.0 ? density : 0.0;
}

// ---- detail: directions and solid-angle pdfs ----

sbrdf_sample_result sbrdf_sample_reflect(vec3 N, vec3 V, sbrdf_lobe_sample ls, float coef, float xi2) {
  float NoV = sbrdf_dot3(N, V);
  SBRDF_PRECISE float k = 2.0 * NoV;
  SBRDF_PRECISE vec3 R = k * N - V;
  vec3 b1, b2;
  sbrdf_orthonormal_basis(R, b1, b2);
  SBRDF_PRECISE float phi = sbrdf_pi_v * (2.0 * sbrdf_saturate(xi2) - 1.0);
  float cp = cos(phi);
  float sp = sin(phi);
  SBRDF_PRECISE vec3 L = ls.cos_theta * R + ls.sin_theta * (cp * b1 + sp * b2);
  float NoL = sbrdf_dot3(N, L);
  SBRDF_PRECISE float pdf = ls.density / (2.0 * sbrdf_pi_v);
  SBRDF_PRECISE float weight = coef * (2.0 * sbrdf_pi_v) * ls.ratio * NoL;
  bool valid = NoL > 0.0 && NoV > 0.0 && ls.cos_theta >= sbrdf_sampling_min_cosine && pdf > 0.0;
  return sbrdf_finish_sample(N, L, pdf, weight, valid);
}

sbrdf_sample_result sbrdf_sample_half(vec3 N, vec3 V, sbrdf_lobe_sample ls, float coef, float xi2) {
  float NoV = sbrdf_dot3(N, V);
  vec3 b1, b2;
  sbrdf_orthonormal_basis(N, b1, b2);
  SBRDF_PRECISE float phi = sbrdf_pi_v * (2.0 * sbrdf_saturate(xi2) - 1.0);
  float cp = cos(phi);
  float sp = sin(phi);
  SBRDF_PRECISE vec3 H = ls.cos_theta * N + ls.sin_theta * (cp * b1 + sp * b2);
  float VoH = sbrdf_dot3(V, H);
  SBRDF_PRECISE float k = 2.0 * VoH;
  SBRDF_PRECISE vec3 L = k * H - V;
  float NoL = sbrdf_dot3(N, L);
  float aVoH = VoH < 0.0 ? -VoH : VoH;
  aVoH = aVoH > sbrdf_half_pdf_vh_floor ? aVoH : sbrdf_half_pdf_vh_floor;
  SBRDF_PRECISE float pdf = ls.density / (8.0 * sbrdf_pi_v * aVoH);
  SBRDF_PRECISE float weight = coef * (8.0 * sbrdf_pi_v) * ls.ratio * NoL * VoH;
  bool valid = NoL > 0.0 && NoV > 0.0 && VoH > 0.0 && ls.cos_theta >= sbrdf_sampling_min_cosine && pdf > 0.0;
  return sbrdf_finish_sample(N, L, pdf, weight, valid);
}

float sbrdf_reflect_pdf(float density) {
  SBRDF_PRECISE float p = density / (2.0 * sbrdf_pi_v);
  return p;
}

float sbrdf_half_vh(float LoV) {
  SBRDF_PRECISE float vh = 0.5 * sqrt(sbrdf_nonnegative(2.0 + 2.0 * LoV));
  return vh;
}

float sbrdf_half_abs_cosine(float NoL, float NoV, float LoV) {
  float u = sbrdf_half_cosine(NoL, NoV, LoV);
  return u < 0.0 ? -u : u;
}

float sbrdf_half_pdf(float density, float LoV) {
  float vh = sbrdf_half_vh(LoV);
  vh = vh > sbrdf_half_pdf_vh_floor ? vh : sbrdf_half_pdf_vh_floor;
  SBRDF_PRECISE float p = density / (8.0 * sbrdf_pi_v * vh);
  return p;
}

// ---- per model ----

sbrdf_sample_result sbrdf_modified_schlick_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_reflect(N, V, sbrdf_modified_schlick_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_modified_schlick_half_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_half(N, V, sbrdf_modified_schlick_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_schlick_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_reflect(N, V, sbrdf_schlick_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_schlick_half_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_half(N, V, sbrdf_schlick_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_phong_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_reflect(N, V, sbrdf_cosine_power_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_blinn_phong_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_half(N, V, sbrdf_cosine_power_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_gaussian_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_reflect(N, V, sbrdf_gaussian_sample_lobe(xi1, n), coef, xi2);
}
sbrdf_sample_result sbrdf_gaussian_half_sample(vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  return sbrdf_sample_half(N, V, sbrdf_gaussian_sample_lobe(xi1, n), coef, xi2);
}

float sbrdf_modified_schlick_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_reflect_pdf(sbrdf_modified_schlick_lobe_pdf(sbrdf_reflect_cosine(NoL, NoV, LoV), n));
}
float sbrdf_modified_schlick_half_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_half_pdf(sbrdf_modified_schlick_lobe_pdf(sbrdf_half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
float sbrdf_schlick_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_reflect_pdf(sbrdf_schlick_lobe_pdf(sbrdf_reflect_cosine(NoL, NoV, LoV), n));
}
float sbrdf_schlick_half_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_half_pdf(sbrdf_schlick_lobe_pdf(sbrdf_half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
float sbrdf_phong_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_reflect_pdf(sbrdf_cosine_power_lobe_pdf(sbrdf_reflect_cosine(NoL, NoV, LoV), n));
}
float sbrdf_blinn_phong_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_half_pdf(sbrdf_cosine_power_lobe_pdf(sbrdf_half_abs_cosine(NoL, NoV, LoV), n), LoV);
}
float sbrdf_gaussian_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_reflect_pdf(sbrdf_gaussian_lobe_pdf(sbrdf_reflect_cosine(NoL, NoV, LoV), n));
}
float sbrdf_gaussian_half_pdf(float NoL, float NoV, float LoV, float n) {
  return sbrdf_half_pdf(sbrdf_gaussian_lobe_pdf(sbrdf_half_abs_cosine(NoL, NoV, LoV), n), LoV);
}

// ---- runtime dispatch by model id (C++: sample_lobe<M>, lobe_pdf<M>, sample(m, ...), pdf(m, ...)) ----

// info(m).lobe and info(m).param of the C++ model table (models.hpp), written out; an id outside
// the table is gaussian_half, as in C++ visit_model.
int sbrdf_model_lobe(int m) {
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK:
    case SBRDF_MODEL_MODIFIED_SCHLICK_HALF: return SBRDF_LOBE_MODIFIED_SCHLICK;
    case SBRDF_MODEL_SCHLICK:
    case SBRDF_MODEL_SCHLICK_HALF: return SBRDF_LOBE_SCHLICK;
    case SBRDF_MODEL_PHONG:
    case SBRDF_MODEL_BLINN_PHONG: return SBRDF_LOBE_COSINE_POWER;
    default: break;
  }
  return SBRDF_LOBE_GAUSSIAN;
}

int sbrdf_model_parametrization(int m) {
  switch (m) {
    case SBRDF_MODEL_MODIFIED_SCHLICK:
    case SBRDF_MODEL_SCHLICK:
    case SBRDF_MODEL_PHONG:
    case SBRDF_MODEL_GAUSSIAN: return SBRDF_PARAMETRIZATION_REFLECT;
    default: break;
  }
  return SBRDF_PARAMETRIZATION_HALF;
}

sbrdf_lobe_sample sbrdf_sample_lobe(int m, float xi, float n) {
  int l = sbrdf_model_lobe(m);
  if (l == SBRDF_LOBE_MODIFIED_SCHLICK) return sbrdf_modified_schlick_sample_lobe(xi, n);
  if (l == SBRDF_LOBE_SCHLICK) return sbrdf_schlick_sample_lobe(xi, n);
  if (l == SBRDF_LOBE_COSINE_POWER) return sbrdf_cosine_power_sample_lobe(xi, n);
  return sbrdf_gaussian_sample_lobe(xi, n);
}

float sbrdf_lobe_pdf(int m, float u, float n) {
  int l = sbrdf_model_lobe(m);
  if (l == SBRDF_LOBE_MODIFIED_SCHLICK) return sbrdf_modified_schlick_lobe_pdf(u, n);
  if (l == SBRDF_LOBE_SCHLICK) return sbrdf_schlick_lobe_pdf(u, n);
  if (l == SBRDF_LOBE_COSINE_POWER) return sbrdf_cosine_power_lobe_pdf(u, n);
  return sbrdf_gaussian_lobe_pdf(u, n);
}

sbrdf_sample_result sbrdf_sample(int m, vec3 N, vec3 V, float n, float coef, float xi1, float xi2) {
  sbrdf_lobe_sample ls = sbrdf_sample_lobe(m, xi1, n);
  if (sbrdf_model_parametrization(m) == SBRDF_PARAMETRIZATION_REFLECT)
    return sbrdf_sample_reflect(N, V, ls, coef, xi2);
  return sbrdf_sample_half(N, V, ls, coef, xi2);
}

float sbrdf_pdf(int m, float NoL, float NoV, float LoV, float n) {
  if (sbrdf_model_parametrization(m) == SBRDF_PARAMETRIZATION_REFLECT)
    return sbrdf_reflect_pdf(sbrdf_lobe_pdf(m, sbrdf_reflect_cosine(NoL, NoV, LoV), n));
  return sbrdf_half_pdf(sbrdf_lobe_pdf(m, sbrdf_half_abs_cosine(NoL, NoV, LoV), n), LoV);
}

// detail::half_pdf_vec: the half-model pdf from h = L + V (accurate near L = -V, sampling.hpp).
float sbrdf_half_pdf_vec(int m, vec3 N, vec3 V, vec3 L, float n) {
  SBRDF_PRECISE vec3 h = L + V;
  SBRDF_PRECISE float len = sqrt(sbrdf_dot3(h, h));
  float Noh = sbrdf_dot3(N, h);
  float aNoh = Noh < 0.0 ? -Noh : Noh;
  SBRDF_PRECISE float uq = aNoh / len;
  float u = len > 0.0 ? uq : 0.0;
  SBRDF_PRECISE float vh = 0.5 * len;
  vh = vh > sbrdf_half_pdf_vh_floor ? vh : sbrdf_half_pdf_vh_floor;
  SBRDF_PRECISE float p = sbrdf_lobe_pdf(m, u, n) / (8.0 * sbrdf_pi_v * vh);
  return p;
}

// C++ pdf(m, N, V, L, n).
float sbrdf_pdf_vec(int m, vec3 N, vec3 V, vec3 L, float n) {
  float p = sbrdf_model_parametrization(m) == SBRDF_PARAMETRIZATION_REFLECT
                ? sbrdf_pdf(m, sbrdf_dot3(N, L), sbrdf_dot3(N, V), sbrdf_dot3(L, V), n)
                : sbrdf_half_pdf_vec(m, N, V, L, n);
  return sbrdf_finite_value(p) ? p : 0.0;  // overflowing dot products of huge vectors: 0
}

#endif  // SBRDF_SAMPLING_GLSL
