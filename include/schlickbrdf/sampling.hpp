#pragma once
// Importance sampling of every model: draw the direction L for a given V, its solid-angle pdf and
// the weight f * (N.L) / pdf that a path tracer multiplies the incident radiance by.
// GLSL twin: shaders/schlickbrdf/sampling.glsl. Choices and measurements: docs/sampling.md.
//
// How a sample is made (V given, L drawn; every BRDF here is symmetric in L and V)
//  1. The lobe cosine u in [0, 1] is drawn from xi1 with a density p(u) (per du) close to
//     lobe(u, n): `<lobe>_sample_lobe(xi1, n)` returns u, sqrt(1 - u^2), p(u) and lobe / p.
//     With the azimuth phi = pi (2 xi2 - 1) uniform, the direction around the lobe axis has the
//     solid-angle density p(u) / (2 pi), since d(omega) = du d(phi).
//  2. reflect models (u = R.V): the axis is R = 2 (N.V) N - V, the mirror of V, because
//     R_L.V = R_V.L; L is the drawn direction itself, pdf(L) = p(u) / (2 pi).
//     half models (u = N.H): H is drawn around N and L = 2 (V.H) H - V, the mirror of V about H;
//     d(omega_L) = 4 |V.H| d(omega_H) (Walter et al. 2007, "Microfacet Models for Refraction
//     through Rough Surfaces", eq. 14), so pdf(L) = p(u) / (8 pi |V.H|).
//  3. The weight is computed from the drawn u, with lobe / p cancelled analytically:
//        reflect: coef * 2 pi * (lobe/p) * N.L,   half: coef * 8 pi * (lobe/p) * N.L * V.H.
//
// Densities p(u) (lobe(u, n) / p(u) is bounded for each; docs/sampling.md has the variances)
//  modified_schlick, lobe 2u / (c w^2), w = n (1 - u) + c u, c = 1.25:
//     n >= c: p = n c / w^2            (docs/sampling.md; CDF c u / w, u = xi n / (c (1 - xi) + xi n))
//     n <  c: p = k / w, k = (c - n) / ln(c / n)   (CDF ln(w / n) / ln(c / n))
//  schlick, lobe u / w, w = n (1 - u) + u:
//     n >  1: p = k / w, k = (1 - n) / ln(1 / n)
//     n <= 1: p = 1 (uniform in u)
//  cosine_power (phong, blinn_phong), lobe u^n: p = (n + 1) u^n, u = xi^(1/(n+1)) exactly
//     (Lafortune and Willems 1994, "Using the Modified Phong Reflectance Model for Physically Based
//     Rendering").
//  gaussian, lobe exp(-n alpha^2), u = cos(alpha): alpha is drawn from 2 n alpha exp(-n alpha^2) / K
//     on [0, pi/2], K = 1 - exp(-n pi^2 / 4), i.e. alpha^2 = -ln(1 - xi K) / n; in u that is
//     p = 2 (alpha / sin alpha) exp(-n alpha^2) / (K / n), and lobe / p = (K / n) sin(alpha) / (2 alpha)
//     lies in [(K/n) / pi, (K/n) / 2].
//
// Edges and guarantees
//  - N and V are unit vectors pointing away from the surface (unnormalized input gives finite but
//    meaningless results, as for brdf()). xi1, xi2 are in [0, 1); values outside are clamped into
//    [0, 1] and NaN is read as 0.
//  - n is clamped into [specularity_min, specularity_max] = [1e-6, 1e10] like the normalizations;
//    there pdf and weight agree with brdf() (docs/sampling.md); below 1e-6 the rational lobes are
//    not normalizable (n = 0 gives lobe ~ 1/u).
//  - A sample is valid when N.L > 0, N.V > 0, u >= sampling_min_cosine (and V.H > 0 for half
//    models) and p(u) > 0. An invalid sample (typically L below the horizon: the lobe cone around R
//    crosses it, or the mirror about H does) has weight exactly 0 and valid == false; its L and pdf
//    are still the drawn direction and its density. The pdf integrates to 1 over the whole sphere,
//    the part below the horizon included, so that an estimator that counts invalid samples as 0 is
//    unbiased, except for the band u < sampling_min_cosine (next point).
//  - u below sampling_min_cosine = sqrt(eps) (2^-12 in float, 2^-26 in double) is invalid: L's
//    cosines carry an absolute rounding of a few eps, so from L such a u is known only to a relative
//    few eps / u, and a density that vanishes at u = 0 (u^n; the rational draws near n = c) read
//    back at the recomputed u differs from the drawn one by n eps / u: at xi1 = 0, where the cosine
//    power draw floors xi1 at the smallest normal number, pdf(N, V, L) was 0.1 (n = 20) to 1e94
//    (n = 0.5) off in double before this rule. The lost band carries at most sampling_min_cosine^(n+1)
//    of a cosine power's samples and a fraction measured in docs/sampling.md for the others.
//  - pdf(N, V, L) is the density of exactly this procedure: for half models it uses |N.h| with
//    h = (L + V) / |L + V| (the map H -> L is one-to-one from the hemisphere N.H >= 0 onto the
//    sphere), so it is > 0 for directions with a valid BRDF value 0, as the sampler produces them.
//  - Every result is finite for finite input: denominators are floored (V.H at half_pdf_vh_floor),
//    the series below replace the cancelling exp(x) - 1 and ln(1 + x), and 0/0 is selected away.
//    Unnormalized input gives finite but meaningless results: where finite N, V are so long that
//    the products overflow (above about 5e12 in float: 2 (N.V) N grows like the cube), a sample
//    whose L, pdf or weight would not be finite is returned invalid with weight 0, pdf 0 and
//    L = N, and pdf(N, V, L) returns 0 where it would not be finite (selects after the
//    arithmetic, in both twins).
//  - The lobe cosine u of sample_lobe is in [0, 1] and sin_theta in [0, 1] (held where each draw
//    forms u, which could leave [0, 1] by one rounding in float).
//  - Double accuracy at very high n: sample().pdf and .weight equal pdf(N, V, L) and
//    f (N.L) / pdf(N, V, L) recomputed at the returned L to about 1e-12 for n <= 1e4, but the
//    recomputation goes through L's rounded components, and a 1-ulp change of u moves the lobe by
//    about n eps relative (u within 1/n of 1): the difference grows like n (docs/sampling.md has
//    the measured numbers). The sampler's own pdf and weight are the consistent pair.
//  - Near L = -V (half models) the pdf from the cosines is only as accurate as 1 + L.V (relative
//    error about eps / (1 + L.V)); pdf(N, V, L) from the directions reaches eps / |L + V| and is
//    the one to use there. Both hold V.H at half_pdf_vh_floor = sqrt(eps); such L lie below the
//    horizon unless V is grazing.
//
// Float accuracy and the GLSL twin: every transcendental the twin calls (exp, log, sqrt, cos, sin)
// appears here in the same place; exp(x) - 1 and ln(p / q) near their zeros are series in + - * /
// only (the driver's exp/log are least accurate there, docs/gpu-precision.md). Build the C++ with
// -ffp-contract=off to compare with the GLSL `precise` code.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

#include "common.hpp"
#include "detail/sampling_math.hpp"
#include "models.hpp"
#include "vector.hpp"  // detail::dot3

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// Orthonormal basis (b1, b2) completing the unit vector n to a right-handed frame (b1 x b2 = n).
// Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin 2017, "Building an Orthonormal Basis,
// Revisited" (JCGT 6(1)), listing 3: branch-free apart from the sign select, no normalization,
// error about 1e-7 in float for every n (no singularity at n.z = -1, unlike Frisvad 2012).
// |sign + n.z| >= 1, so the division is always finite, also for unnormalized or zero n.
template <class T, glm::qualifier Q>
SBRDF_FUNC void orthonormal_basis(const glm::vec<3, T, Q>& n, glm::vec<3, T, Q>& b1, glm::vec<3, T, Q>& b2) {
  check_floating<T>();
  T sign = n.z >= T(0) ? T(1) : T(-1);
  T a = T(-1) / (sign + n.z);
  T b = n.x * n.y * a;
  b1 = glm::vec<3, T, Q>(T(1) + sign * n.x * n.x * a, sign * b, -sign * n.x);
  b2 = glm::vec<3, T, Q>(b, sign + n.y * n.y * a, -n.y);
}

// One sampled direction.
template <class T, glm::qualifier Q = glm::defaultp>
struct sample_result {
  glm::vec<3, T, Q> L;  // the drawn direction (unit for unit N, V)
  T pdf;                // its solid-angle density, = pdf(N, V, L, n)
  T weight;             // f(L, V) (N.L) / pdf; exactly 0 when !valid
  bool valid;           // N.L > 0, N.V > 0, u >= sampling_min_cosine (V.H > 0), pdf > 0
};

namespace detail {
// 2^-(digits / 2), the largest power of two whose square is <= epsilon = 2^(1 - digits): 2^-12 for
// float, 2^-26 for double. Computed in double from numeric_limits<T>::digits, so it is a constant
// expression also for the parity suite's interval types (whose digits are float's).
constexpr double sqrt_epsilon_power_of_two(int digits) {
  double x = 1;
  for (int k = 0; k < digits / 2; ++k) x *= 0.5;
  return x;
}
}  // namespace detail

// V.H floor in the half-vector pdf p(u) / (8 pi V.H). V.H -> 0 only for L -> -V, where the density
// of L has an integrable 1/|L + V| singularity. pdf() gets V.H from the cosines as
// sqrt((1 + L.V) / 2), and 1 + L.V carries an absolute rounding error of a few eps, so V.H is
// meaningless below about sqrt(eps): there the pdf from the cosines would be any value up to
// p / (8 pi sqrt(FLT_MIN)), and a quadrature of it over the sphere gives nonsense (measured: the
// integral came out 10^4 at n = 1000 with a floor of 1e-18). Below the floor both the sampler and
// pdf() hold V.H at sqrt(eps) (2^-12 in float, 2^-26 in double), which changes the pdf only within
// |L + V| < 2 sqrt(eps) of -V: the mass there is below 2 sqrt(eps) max p(u) / 4, under 1e-5 in
// double for n <= 1e3, and such L are below the horizon unless V is within 2 sqrt(eps) of it, so
// no valid sample's weight changes. The float pdf stays <= 2e10 / (8 pi 2^-12) < 4e12.
template <class T>
inline constexpr T half_pdf_vh_floor = T(detail::sqrt_epsilon_power_of_two(std::numeric_limits<T>::digits));

// Smallest lobe cosine u of a valid sample: sqrt(eps) as a power of two, 2^-12 in float, 2^-26 in
// double (the edges list in the file comment says why). Below it the sample is invalid (weight 0).
template <class T>
inline constexpr T sampling_min_cosine = T(detail::sqrt_epsilon_power_of_two(std::numeric_limits<T>::digits));

namespace detail {

// -max <= x <= max (the largest finite value): false for +-inf and NaN, as comparisons (no
// isfinite, so it is the same in the GLSL twin and works for the parity suite's interval type);
// under -ffast-math the bit test decides first (detail/float_bits.hpp).
// Not |x| <= max: the select forming |x| is a decision at x = 0, which the parity suite's
// interval model cannot decide for the many results near 0.
template <class T>
SBRDF_FUNC bool finite_value(T x) {
  const T m = detail::max_v<T>;
  const bool within = x >= -m && x <= m;
  return guarded_nonfinite(x) ? false : within;
}

// The last step of every sample: the weight is 0 unless valid, and a sample whose L, pdf or
// weight is not finite (finite but unnormalized N, V longer than about 5e12 in float overflow in
// the dot products) is invalid with weight 0, pdf 0 and L = N. Selects only, after the arithmetic.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> finish_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L, T pdf,
                                             T weight, bool valid) {
  T w = valid ? weight : T(0);
  // One test of the sum: an inf or NaN term makes it inf or NaN; finite terms overflow it only
  // near the largest finite value, where the sample means nothing anyway (one decision, not
  // five, for the parity suite's interval model).
  bool finite = finite_value(pdf + w + L.x + L.y + L.z);
  bool ok = valid && finite;
  return {finite ? L : N, finite ? pdf : T(0), ok ? w : T(0), ok};
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Directions from a lobe sample, and solid-angle pdfs from the three cosines.

namespace detail {

// reflect models: L around R = 2 (N.V) N - V.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample_reflect(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                              const lobe_sample<T>& ls, T coef, T xi2) {
  T NoV = dot3(N, V);
  T k = T(2) * NoV;
  glm::vec<3, T, Q> R = k * N - V;
  glm::vec<3, T, Q> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));  // initialized: glm::vec has no default constructor for some T
  orthonormal_basis(R, b1, b2);
  T phi = pi_v<T> * (T(2) * saturate(xi2) - T(1));
  T cp = std::cos(phi);
  T sp = std::sin(phi);
  glm::vec<3, T, Q> L = ls.cos_theta * R + ls.sin_theta * (cp * b1 + sp * b2);
  T NoL = dot3(N, L);
  T pdf = ls.density / (T(2) * pi_v<T>);
  T weight = coef * (T(2) * pi_v<T>) * ls.ratio * NoL;
  bool valid = NoL > T(0) && NoV > T(0) && ls.cos_theta >= sampling_min_cosine<T> && pdf > T(0);
  return finish_sample(N, L, pdf, weight, valid);
}

// half models: H around N, L = 2 (V.H) H - V.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample_half(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V,
                                           const lobe_sample<T>& ls, T coef, T xi2) {
  T NoV = dot3(N, V);
  glm::vec<3, T, Q> b1(T(0), T(0), T(0)), b2(T(0), T(0), T(0));  // initialized: glm::vec has no default constructor for some T
  orthonormal_basis(N, b1, b2);
  T phi = pi_v<T> * (T(2) * saturate(xi2) - T(1));
  T cp = std::cos(phi);
  T sp = std::sin(phi);
  glm::vec<3, T, Q> H = ls.cos_theta * N + ls.sin_theta * (cp * b1 + sp * b2);
  T VoH = dot3(V, H);
  T k = T(2) * VoH;
  glm::vec<3, T, Q> L = k * H - V;
  T NoL = dot3(N, L);
  T aVoH = VoH < T(0) ? -VoH : VoH;
  aVoH = aVoH > half_pdf_vh_floor<T> ? aVoH : half_pdf_vh_floor<T>;
  T pdf = ls.density / (T(8) * pi_v<T> * aVoH);
  T weight = coef * (T(8) * pi_v<T>) * ls.ratio * NoL * VoH;
  bool valid = NoL > T(0) && NoV > T(0) && VoH > T(0) && ls.cos_theta >= sampling_min_cosine<T> && pdf > T(0);
  return finish_sample(N, L, pdf, weight, valid);
}

// Solid-angle pdf of a reflect model from its density of u: p(R.V) / (2 pi).
template <class T>
SBRDF_FUNC T reflect_pdf(T density) {
  return density / (T(2) * pi_v<T>);
}

// V.H = sqrt((1 + L.V) / 2) for unit L, V (V.(L + V) / |L + V|), >= 0.
template <class T>
SBRDF_FUNC T half_vh(T LoV) {
  return T(0.5) * std::sqrt(nonnegative(T(2) + T(2) * LoV));
}

// |N.h| for h = (L + V) / |L + V|: the lobe cosine of the half-vector sampler's preimage of L.
template <class T>
SBRDF_FUNC T half_abs_cosine(T NoL, T NoV, T LoV) {
  T u = half_cosine(NoL, NoV, LoV);
  return u < T(0) ? -u : u;
}

// Solid-angle pdf of a half model from its density of u at |N.h|: p / (8 pi V.H).
template <class T>
SBRDF_FUNC T half_pdf(T density, T LoV) {
  T vh = half_vh(LoV);
  vh = vh > half_pdf_vh_floor<T> ? vh : half_pdf_vh_floor<T>;
  return density / (T(8) * pi_v<T> * vh);
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------
// Compile-time and runtime model dispatch.

// Draw of the lobe cosine and its density for model M's lobe kind (the lobe's <lobe>_sample_lobe
// and <lobe>_lobe_pdf, through model_traits).
template <model M, class T>
SBRDF_FUNC lobe_sample<T> sample_lobe(T xi, T n) {
  return model_traits<M>::sample_lobe(xi, n);
}

template <model M, class T>
SBRDF_FUNC T lobe_pdf(T u, T n) {
  return model_traits<M>::lobe_pdf(u, n);
}

// Sample of model M: no dispatch, for renderer inner loops.
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef, T xi1,
                                      T xi2) {
  if constexpr (info(M).param == parametrization::reflect)
    return detail::sample_reflect(N, V, sample_lobe<M>(xi1, n), coef, xi2);
  else
    return detail::sample_half(N, V, sample_lobe<M>(xi1, n), coef, xi2);
}

// Solid-angle pdf of model M from the cosines.
template <model M, class T>
SBRDF_FUNC T pdf(T NoL, T NoV, T LoV, T n) {
  check_floating<T>();
  if constexpr (info(M).param == parametrization::reflect)
    return detail::reflect_pdf(lobe_pdf<M>(reflect_cosine(NoL, NoV, LoV), n));
  else
    return detail::half_pdf(lobe_pdf<M>(detail::half_abs_cosine(NoL, NoV, LoV), n), LoV);
}

namespace detail {

// Half-model pdf from the directions: with h = L + V (|h| = 2 V.H for unit L, V), u = |N.h| / |h|
// and V.H = |h| / 2. Near L = -V this is accurate to eps / |L + V| relative, where the form from
// the cosines, sqrt((1 + L.V) / 2), only reaches eps / |L + V|^2 (its N.h can even exceed 1 there
// and take the lobe's peak density: the sphere integral of the pdf at n = 1000, theta_i = 80 deg
// came out 1 + 1.4e-6 from the cosines, 1 + 1e-12 from the vectors).
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T half_pdf_vec(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  glm::vec<3, T, Q> h = L + V;
  T len = std::sqrt(dot3(h, h));
  T Noh = dot3(N, h);
  T aNoh = Noh < T(0) ? -Noh : Noh;
  T u = len > T(0) ? aNoh / len : T(0);
  T vh = T(0.5) * len;
  vh = vh > half_pdf_vh_floor<T> ? vh : half_pdf_vh_floor<T>;
  return lobe_pdf<M>(u, n) / (T(8) * pi_v<T> * vh);
}

}  // namespace detail

// Solid-angle pdf of model M from the directions (N, V given, L drawn). Half models use
// detail::half_pdf_vec (more accurate than the cosine form near L = -V).
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T pdf(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  check_floating<T>();
  T p = T(0);
  if constexpr (info(M).param == parametrization::reflect)
    p = pdf<M>(detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V), n);
  else
    p = detail::half_pdf_vec<M>(N, V, L, n);
  return detail::finite_value(p) ? p : T(0);  // overflowing dot products of huge vectors: 0
}

// <model>_sample(N, V, n, coef, xi1, xi2) and <model>_pdf(NoL, NoV, LoV, n) for every row of
// model_list.inc: sample<M> and pdf<M> under the names the GLSL twins have.
#define SBRDF_X(name, ...)                                                                                  \
  template <class T, glm::qualifier Q>                                                                      \
  SBRDF_FUNC sample_result<T, Q> name##_sample(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, \
                                               T coef, T xi1, T xi2) {                                      \
    return sample<model::name>(N, V, n, coef, xi1, xi2);                                                    \
  }                                                                                                         \
  template <class T>                                                                                        \
  SBRDF_FUNC T name##_pdf(T NoL, T NoV, T LoV, T n) {                                                       \
    return pdf<model::name>(NoL, NoV, LoV, n);                                                              \
  }
SBRDF_MODEL_LIST(SBRDF_X)
#undef SBRDF_X

// Runtime model.
template <class T, glm::qualifier Q>
SBRDF_FUNC sample_result<T, Q> sample(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, T n, T coef,
                                      T xi1, T xi2) {
  return visit_model(m, [&](auto tag) { return sample<decltype(tag)::value>(N, V, n, coef, xi1, xi2); });
}

template <class T>
SBRDF_FUNC T pdf(model m, T NoL, T NoV, T LoV, T n) {
  return visit_model(m, [&](auto tag) { return pdf<decltype(tag)::value>(NoL, NoV, LoV, n); });
}

template <class T, glm::qualifier Q>
SBRDF_FUNC T pdf(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& V, const glm::vec<3, T, Q>& L, T n) {
  return visit_model(m, [&](auto tag) { return pdf<decltype(tag)::value>(N, V, L, n); });
}

// ---------------------------------------------------------------------------------------------
// Batch forms (C++ only), one material (n, coef) per call, like batch.hpp: out[i] is the sample
// for N[i], V[i], xi1[i], xi2[i]; pdf_batch takes the cosines as brdf_batch does.

template <model M, class T, glm::qualifier Q>
void sample_batch(const glm::vec<3, T, Q>* __restrict N, const glm::vec<3, T, Q>* __restrict V,
                  const T* __restrict xi1, const T* __restrict xi2, T n, T coef, sample_result<T, Q>* __restrict out,
                  std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = sample<M>(N[i], V[i], n, coef, xi1[i], xi2[i]);
}

template <class T, glm::qualifier Q>
void sample_batch(model m, const glm::vec<3, T, Q>* N, const glm::vec<3, T, Q>* V, const T* xi1, const T* xi2, T n,
                  T coef, sample_result<T, Q>* out, std::size_t count) {
  visit_model(m, [&](auto tag) { sample_batch<decltype(tag)::value>(N, V, xi1, xi2, n, coef, out, count); });
}

template <model M, class T>
void pdf_batch(const T* __restrict NoL, const T* __restrict NoV, const T* __restrict LoV, T n, T* __restrict out,
               std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) out[i] = pdf<M>(NoL[i], NoV[i], LoV[i], n);
}

template <class T>
void pdf_batch(model m, const T* NoL, const T* NoV, const T* LoV, T n, T* out, std::size_t count) {
  visit_model(m, [&](auto tag) { pdf_batch<decltype(tag)::value>(NoL, NoV, LoV, n, out, count); });
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
