// build/bin/schlickbrdf_fuzz: feeds random bit patterns and random finite values to every public
// evaluation and normalization function, in float and double, and checks the contract written
// in README "Behaviour at the edges":
//   - finite input gives a finite result, >= 0;
//   - each function stays within its stated bound (lobe maxima below, coef > 0);
//   - a BRDF is 0 unless N.L > 0 and N.V > 0, and f(L, V) == f(V, L) bitwise;
//   - the batch API equals the scalar API;
//   - non-finite input never crashes or hangs; lobes, and BRDFs with the library's coef, stay
//     finite even then (n = +infinity acts as the largest finite n, NaN cosines give 0);
//   - fast normalizations within their stated error on [1, 1e4]; the quadrature and albedo
//     results finite, converged only within tolerance; validation accepts exactly its domain.
// Covered: lobe, norm, norm_analytic (exact, series, paper, blinn8, fast), brdf from cosines,
// brdf_batch and lobe_batch, brdf and brdf<M> from vectors, mirror, acos_poly,
// clamp_specularity, the moments and Gaussian energies, directional_albedo, the numeric
// normalization, integrate, check_specularity and check_incidence_deg; sampling.hpp's sample,
// pdf (cosines and vectors), sample_batch, pdf_batch and sample_lobe (docs/fuzzing.md).
// Built twice: as schlickbrdf_fuzz (IEEE) and, with -ffast-math, as schlickbrdf_fuzz_fast_math
// (tests/fast_math), where the checks read NaN through bit tests (tests/float_checks.hpp) and the
// bit-for-bit identities between call sites are not checked (exact_identities below).
// Usage: schlickbrdf_fuzz [--seconds S] [--count N] [--seed K]. The short run inside
// scripts/test.sh uses --seconds; the long run for the record uses --count 100000000.
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <schlickbrdf/sampling.hpp>
#include <schlickbrdf/schlickbrdf.hpp>

#include "float_checks.hpp"

namespace sb = schlickbrdf;

namespace {

// Bit-for-bit identities between differently compiled call sites: batch = scalar, the vector API
// = the BRDF of its dot products, reciprocity through vectors, mirror() within 16 eps. An IEEE
// build without FMA contraction promises them (ctest fuzz_contract_native: -march=native with
// -ffp-contract=off; docs/edges.md, "FMA contraction"); a -ffast-math build (tests/fast_math
// compiles this file with it) does not:
// the compiler may contract, reorder or vectorize each site differently, and GLM's own vector
// operators are compiled with the user's flags (docs/edges.md, "Builds with -ffast-math").
// Reciprocity from the cosines holds in both (the product N.L N.V is formed once).
inline constexpr bool exact_identities = !sb::detail::bit_guards;
// Rounding allowance of the accuracy bounds, in eps: a -ffast-math build may replace sqrt by a
// reciprocal-square-root estimate (Clang 14 put acos_poly 4.2 eps off acos at x = -0.047 in float).
inline constexpr double rounding_eps = sb::detail::bit_guards ? 8 : 4;

struct stats {
  std::uint64_t inputs = 0;     // function evaluations checked
  std::uint64_t failures = 0;
};

template <class T>
const char* type_name() {
  return std::is_same<T, float>::value ? "float" : "double";
}

// One failure line with the inputs; the first few are printed, all are counted.
template <class T>
void fail(stats& s, const char* what, const char* fn, T a, T b, T c, T d, T value) {
  if (s.failures++ < 20)
    std::fprintf(stderr, "FAIL %s<%s>: %s (inputs %.9g %.9g %.9g %.9g -> %.9g)\n", fn, type_name<T>(), what,
                 double(a), double(b), double(c), double(d), double(value));
}

// Random value generator: half raw bit patterns (every float or double, NaN and Inf included),
// half finite values drawn from the interesting ranges (cosines around [-1, 1], n over decades).
template <class T>
struct generator {
  using bits_t = typename std::conditional<std::is_same<T, float>::value, std::uint32_t, std::uint64_t>::type;
  std::mt19937_64 rng;
  explicit generator(std::uint64_t seed) : rng(seed) {}

  T bits() {
    bits_t b = static_cast<bits_t>(rng());
    T x;
    std::memcpy(&x, &b, sizeof x);
    return x;
  }
  T uniform(T lo, T hi) { return std::uniform_real_distribution<T>(lo, hi)(rng); }
  // A cosine: mostly [-1.2, 1.2], some exact edges, some raw bits.
  T cosine() {
    switch (rng() % 8) {
      case 0: return bits();
      case 1: {
        const T edges[] = {T(0), -T(0), T(1), T(-1), std::numeric_limits<T>::denorm_min(),
                           std::numeric_limits<T>::min(), T(1) - std::numeric_limits<T>::epsilon(),
                           T(1) + std::numeric_limits<T>::epsilon(), std::numeric_limits<T>::quiet_NaN(),
                           std::numeric_limits<T>::infinity(), -std::numeric_limits<T>::infinity(),
                           std::numeric_limits<T>::max()};
        return edges[rng() % 12];
      }
      default: return uniform(T(-1.2), T(1.2));
    }
  }
  // A specularity: log-uniform over [1e-8, 1e12], some negatives, edges and raw bits.
  T specularity() {
    switch (rng() % 8) {
      case 0: return bits();
      case 1: return -std::pow(T(10), uniform(T(-8), T(12)));
      case 2: {
        const T edges[] = {T(0), T(1), T(1.25), sb::specularity_min<T>, sb::specularity_max<T>,
                           std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::max(), T(1.25) + T(1e-7),
                           std::numeric_limits<T>::infinity(), -std::numeric_limits<T>::infinity(),
                           std::numeric_limits<T>::quiet_NaN(), T(-1)};
        return edges[rng() % 12];
      }
      default: return std::pow(T(10), uniform(T(-8), T(12)));
    }
  }
};

template <class T>
bool finite_all(T a, T b = 0, T c = 0, T d = 0) {
  return sbrdf_test::is_finite(a) && sbrdf_test::is_finite(b) && sbrdf_test::is_finite(c) && sbrdf_test::is_finite(d);
}

// Stated upper bound of a lobe at specularity n > 0 (README "Behaviour at the edges"):
//  modified Schlick: 2/c^3 = 1.024 for n >= c/2, else its interior maximum 1/(2 c (c - n) n)
//  (attained at u = n / (c - n)); the others are at most 1.
template <class T>
T lobe_bound(sb::lobe_kind l, T n) {
  if (l != sb::lobe_kind::modified_schlick) return T(1);
  const T c = sb::modified_schlick_c<T>;
  T interior = T(1) / (T(2) * c * (c - n) * n);
  return n >= T(0.5) * c ? T(1.024) : (sbrdf_test::is_finite(interior) ? interior : std::numeric_limits<T>::max());
}

// Relative slack on the bounds: the computed lobe carries a few ulps of rounding.
template <class T>
constexpr T bound_slack = T(1) + T(16) * std::numeric_limits<T>::epsilon();

// Stated relative-error bound of each fast normalization against the exact one on n in [1, 1e4]
// (<model>_norm_fast_accuracy beside each lobe; 0 for the models without a fast normalization),
// plus 1% for points between the 12001 grid points the bounds were measured on.
inline double fast_norm_bound(sb::model m) {
  return sb::visit_model(m, [](auto tag) { return sb::model_traits<decltype(tag)::value>::fast_accuracy.in_range * 1.01; });
}

// Lobes, every analytic normalization, the BRDF from cosines, reciprocity, the helpers.
template <class T>
void check_scalar(generator<T>& g, stats& s) {
  const T u = g.cosine(), n = g.specularity();
  const T NoL = g.cosine(), NoV = g.cosine(), LoV = g.cosine();
  for (const sb::model_info& mi : sb::model_table) {
    // Lobe.
    T l = sb::lobe(mi.lobe, u, n);
    ++s.inputs;
    if (finite_all(u, n)) {
      if (!sbrdf_test::is_finite(l) || l < 0) fail(s, "lobe not finite or negative", mi.name, u, n, T(0), T(0), l);
      if (!sbrdf_test::positive(u) && !sbrdf_test::same(l, T(0))) fail(s, "lobe not 0 at u <= 0", mi.name, u, n, T(0), T(0), l);
      if (n > 0 && l > lobe_bound(mi.lobe, n) * bound_slack<T>) fail(s, "lobe above its bound", mi.name, u, n, T(0), T(0), l);
    }
    if (sbrdf_test::is_nan(u) && !sbrdf_test::same(l, T(0))) fail(s, "lobe not 0 at u = NaN", mi.name, u, n, T(0), T(0), l);
    // Since lobe_specularity, also infinite and NaN u and n give a finite lobe within its bound.
    if (!sbrdf_test::is_finite(l) || l < 0 || l > T(2) / std::numeric_limits<T>::min())
      fail(s, "lobe not finite for non-finite input", mi.name, u, n, T(0), T(0), l);
    // Normalizations: the accurate one and every analytic method the model has (fast included).
    T coef = sb::norm(mi.id, n);
    ++s.inputs;
    if (!sbrdf_test::is_finite(coef) || !(coef > 0)) fail(s, "coef not finite and > 0", mi.name, n, T(0), T(0), T(0), coef);
    for (int k = 0; k < sb::norm_method_count; ++k) {
      auto meth = static_cast<sb::norm_method>(k);
      T cm = sb::norm_analytic(mi.id, meth, n);
      ++s.inputs;
      if (!sb::supports(mi.id, meth) || meth == sb::norm_method::numeric) {
        if (!sbrdf_test::same(cm, T(0))) fail(s, "unsupported method coef not 0", mi.name, n, T(k), T(0), T(0), cm);
        continue;
      }
      if (!sbrdf_test::is_finite(cm) || !(cm > 0)) fail(s, "method coef not finite and > 0", mi.name, n, T(k), T(0), T(0), cm);
      // The fast normalizations within their stated relative error of the exact one (double).
      if (meth == sb::norm_method::fast && sbrdf_test::is_finite(n) && n >= T(1) && n <= T(1e4)) {
        double exact = sb::norm(mi.id, double(n));
        double rel = std::abs(double(cm) / exact - 1);
        if (!(rel <= fast_norm_bound(mi.id))) fail(s, "fast norm outside its stated error", mi.name, n, T(0), T(0), T(0), T(rel));
      }
    }
    // BRDF from cosines with the library's coef.
    T f = sb::brdf(mi.id, NoL, NoV, LoV, n, coef);
    T r = sb::brdf(mi.id, NoV, NoL, LoV, n, coef);
    s.inputs += 2;
    if (finite_all(NoL, NoV, LoV, n)) {
      if (!sbrdf_test::is_finite(f) || f < 0) fail(s, "brdf not finite or negative", mi.name, NoL, NoV, LoV, n, f);
      if (n > 0 && f > coef * lobe_bound(mi.lobe, n) * bound_slack<T>) fail(s, "brdf above coef * lobe bound", mi.name, NoL, NoV, LoV, n, f);
      if (!sbrdf_test::same(f, r)) fail(s, "brdf not reciprocal", mi.name, NoL, NoV, LoV, n, f - r);
    }
    // With the library's coef (finite for every n) the BRDF is finite for every input.
    if (!sbrdf_test::is_finite(f) || f < 0) fail(s, "brdf not finite for non-finite input", mi.name, NoL, NoV, LoV, n, f);
    // Below the horizon, or with any NaN cosine, the BRDF is 0 for any n.
    if ((!sbrdf_test::positive(NoL) || !sbrdf_test::positive(NoV) || sbrdf_test::is_nan(LoV)) && !sbrdf_test::same(f, T(0))) fail(s, "brdf not 0 below the horizon or with a NaN cosine", mi.name, NoL, NoV, LoV, n, f);
  }
  // Helpers with a stated range.
  T a = sb::acos_poly(u);
  ++s.inputs;
  if (sbrdf_test::is_finite(u) && !(a >= 0 && a <= sb::pi_v<T> * bound_slack<T>)) fail(s, "acos_poly outside [0, pi]", "acos_poly", u, T(0), T(0), T(0), a);
  if (sbrdf_test::is_finite(u) && u >= T(-1) && u <= T(1) && !(std::abs(double(a) - std::acos(double(u))) <= 2.2e-8 + rounding_eps * double(std::numeric_limits<T>::epsilon())))
    fail(s, "acos_poly off acos by more than 2.2e-8 + rounding", "acos_poly", u, T(0), T(0), T(0), a);
  T cl = sb::clamp_specularity(n);
  ++s.inputs;
  if (!(cl >= sb::specularity_min<T> && cl <= sb::specularity_max<T>)) fail(s, "clamp outside the domain", "clamp_specularity", n, T(0), T(0), T(0), cl);
  // The cheap energy functions (moments of the closed forms, the Gaussian energies): finite and
  // > 0 for every n, NaN and infinities included (they clamp n).
  const T moments[8] = {sb::modified_schlick_moment(n), sb::modified_schlick_half_moment(n), sb::schlick_moment(n),
                        sb::schlick_half_moment(n), sb::gaussian_energy(n), sb::gaussian_half_energy(n),
                        sb::lyon_moment(n), sb::lyon_half_moment(n)};
  const char* moment_names[8] = {"modified_schlick_moment", "modified_schlick_half_moment", "schlick_moment",
                                 "schlick_half_moment", "gaussian_energy", "gaussian_half_energy",
                                 "lyon_moment", "lyon_half_moment"};
  for (int k = 0; k < 8; ++k) {
    ++s.inputs;
    if (!sbrdf_test::is_finite(moments[k]) || !(moments[k] > 0)) fail(s, "energy not finite and > 0", moment_names[k], n, T(0), T(0), T(0), moments[k]);
  }
}

using sbrdf_test::same;


// The batch API equals the scalar API element by element, for any input (NaN included), at a
// length that exercises the vectorized body and the remainder loop.
template <class T>
void check_batch(generator<T>& g, stats& s) {
  constexpr std::size_t len = 19;
  T NoL[len], NoV[len], LoV[len], u[len], out[len], lout[len];
  for (std::size_t i = 0; i < len; ++i) {
    NoL[i] = g.cosine();
    NoV[i] = g.cosine();
    LoV[i] = g.cosine();
    u[i] = g.cosine();
  }
  const T n = g.specularity();
  for (const sb::model_info& mi : sb::model_table) {
    const T coef = sb::norm(mi.id, n);
    sb::brdf_batch(mi.id, NoL, NoV, LoV, n, coef, out, len);
    sb::lobe_batch(mi.id, u, n, lout, len);
    s.inputs += 2 * len;
    for (std::size_t i = 0; i < len; ++i) {
      T f = sb::brdf(mi.id, NoL[i], NoV[i], LoV[i], n, coef);
      if (exact_identities && !same(out[i], f)) fail(s, "brdf_batch != brdf", mi.name, NoL[i], NoV[i], LoV[i], n, out[i] - f);
      T l = sb::lobe(mi.lobe, u[i], n);
      if (exact_identities && !same(lout[i], l)) fail(s, "lobe_batch != lobe", mi.name, u[i], n, T(0), T(0), lout[i] - l);
    }
  }
}

// A direction for the vector API: unit (most), unnormalized (scaled over 40 decades), zero,
// or raw bits per component.
template <class T>
glm::vec<3, T> direction(generator<T>& g) {
  glm::vec<3, T> v(g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1)), g.uniform(T(-1), T(1)));
  switch (g.rng() % 8) {
    case 0: return glm::vec<3, T>(g.bits(), g.bits(), g.bits());
    case 1: return glm::vec<3, T>(T(0));
    case 2: return v * std::pow(T(10), g.uniform(T(-20), T(20)));
    default: {
      T len = glm::length(v);
      return len > T(1e-3) ? v / len : glm::vec<3, T>(T(0), T(0), T(1));
    }
  }
}

template <class T>
bool finite_vec(const glm::vec<3, T>& v) {
  return sbrdf_test::is_finite(v.x) && sbrdf_test::is_finite(v.y) && sbrdf_test::is_finite(v.z);
}

// vector.hpp: the BRDF from N, L, V equals the BRDF of the three dot products (runtime and
// compile-time model), is finite and >= 0 for finite vectors of any length, 0 with L or V below
// the horizon, symmetric in L and V; mirror() keeps N.R = N.L for unit vectors.
template <class T>
void check_vectors(generator<T>& g, stats& s) {
  const glm::vec<3, T> N = direction(g), L = direction(g), V = direction(g);
  const T n = g.specularity();
  const bool finite_in = finite_vec(N) && finite_vec(L) && finite_vec(V) && sbrdf_test::is_finite(n);
  const T NoL = glm::dot(N, L), NoV = glm::dot(N, V), LoV = glm::dot(L, V);
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    const char* name = sb::info(M).name;
    const T coef = sb::norm(M, n);
    T f = sb::brdf(M, N, L, V, n, coef);
    T fc = sb::brdf<M>(N, L, V, n, coef);
    T r = sb::brdf(M, N, V, L, n, coef);
    s.inputs += 3;
    T ref = sb::brdf(M, NoL, NoV, LoV, n, coef);
    if (exact_identities && !same(f, ref)) fail(s, "brdf(vectors) != brdf(dot products)", name, NoL, NoV, LoV, n, f - ref);
    if (exact_identities && !same(fc, f)) fail(s, "brdf<M>(vectors) != brdf(m, vectors)", name, NoL, NoV, LoV, n, fc - f);
    if (finite_in) {
      if (!sbrdf_test::is_finite(f) || f < 0) fail(s, "brdf(vectors) not finite or negative", name, NoL, NoV, LoV, n, f);
      if (exact_identities && !same(f, r)) fail(s, "brdf(vectors) not reciprocal", name, NoL, NoV, LoV, n, f - r);
    }
    if ((!sbrdf_test::positive(NoL) || !sbrdf_test::positive(NoV)) && !same(f, T(0))) fail(s, "brdf(vectors) not 0 below the horizon", name, NoL, NoV, LoV, n, f);
  });
  // mirror(): for unit N, L the mirror R has N.R = N.L up to rounding and |R| = 1.
  const T lN = glm::length(N), lL = glm::length(L);
  if (exact_identities && std::abs(lN - T(1)) < T(1e-6) && std::abs(lL - T(1)) < T(1e-6)) {
    glm::vec<3, T> R = sb::mirror(N, L);
    ++s.inputs;
    const T tol = T(16) * std::numeric_limits<T>::epsilon();
    if (!(std::abs(glm::dot(N, R) - NoL) <= tol) || !(std::abs(glm::length(R) - T(1)) <= tol))
      fail(s, "mirror not a unit reflection", "mirror", NoL, glm::dot(N, R), glm::length(R), T(0), glm::length(R) - T(1));
  }
}

// The expensive C++-only energy functions, a few per round: directional_albedo, the numeric
// normalization and integrate() on a lobe. Contract: finite value and error, error >= 0, value
// >= 0 for a non-negative integrand, converged implies error <= max(abs_tol, rel_tol |value|),
// swapping the limits negates the value.
template <class T>
void check_energy(generator<T>& g, stats& s) {
  const sb::model_info& mi = sb::model_table[g.rng() % sb::model_count];
  // n over the stated domain [1e-3, 1e8], sometimes any bit pattern.
  const T n = g.rng() % 4 == 0 ? g.specularity() : std::pow(T(10), g.uniform(T(-3), T(8)));
  const T theta = g.uniform(T(0), T(0.5) * sb::pi_v<T>) * (T(1) - std::numeric_limits<T>::epsilon());
  const T coef = sb::norm(mi.id, n);
  const T tol = std::is_same<T, float>::value ? T(1e-5) : T(1e-9);
  sb::albedo_result<T> a = sb::directional_albedo(mi.id, n, coef, theta, tol);
  ++s.inputs;
  if (!sbrdf_test::is_finite(a.value) || !(a.value >= 0) || !sbrdf_test::is_finite(a.error) || !(a.error >= 0))
    fail(s, "albedo not finite and >= 0", mi.name, n, theta, a.error, T(a.converged), a.value);
  if (a.converged && !(a.error <= tol * std::abs(a.value))) fail(s, "albedo converged above its tolerance", mi.name, n, theta, a.error, T(0), a.value);
  T cn = sb::normalization(mi.id, sb::norm_method::numeric, n);
  ++s.inputs;
  if (!sbrdf_test::is_finite(cn) || !(cn > 0)) fail(s, "numeric normalization not finite and > 0", mi.name, n, T(0), T(0), T(0), cn);
  // integrate() on [lo, hi] inside [-2, 2] of the lobe (0 below u = 0) and back.
  T lo = g.uniform(T(-2), T(2)), hi = g.uniform(T(-2), T(2));
  auto f = [&](T x) { return sb::lobe(mi.lobe, x, n); };
  sb::integration_result<T> q = sb::integrate(f, lo, hi, T(0), tol, 200);
  sb::integration_result<T> qr = sb::integrate(f, hi, lo, T(0), tol, 200);
  s.inputs += 2;
  if (!sbrdf_test::is_finite(q.value) || !sbrdf_test::is_finite(q.error) || !(q.error >= 0))
    fail(s, "integrate not finite", mi.name, lo, hi, n, q.error, q.value);
  if (lo <= hi && !(q.value >= 0)) fail(s, "integrate of a lobe negative", mi.name, lo, hi, n, q.error, q.value);
  if (q.converged && !(q.error <= tol * std::abs(q.value))) fail(s, "integrate converged above its tolerance", mi.name, lo, hi, n, q.error, q.value);
  if (!(qr.value == -q.value) || !(qr.error == q.error)) fail(s, "integrate(b, a) != -integrate(a, b)", mi.name, lo, hi, n, qr.error, qr.value + q.value);
}

// validate.hpp: check_specularity and check_incidence_deg accept exactly their stated domains,
// and a rejection is one non-empty line.
void check_validation(generator<double>& g, stats& s) {
  const double n = g.specularity();
  std::string e = sb::check_specularity(n);
  ++s.inputs;
  bool valid = sbrdf_test::is_finite(n) && n >= sb::specularity_min<double> && n <= sb::specularity_max<double>;
  if (e.empty() != valid || e.find('\n') != std::string::npos) fail(s, "check_specularity disagrees with its domain", "check_specularity", n, 0.0, 0.0, 0.0, double(e.size()));
  const double th = g.rng() % 4 == 0 ? g.bits() : g.uniform(-10, 100);
  e = sb::check_incidence_deg(th);
  ++s.inputs;
  valid = sbrdf_test::is_finite(th) && th >= 0 && th < 90;
  if (e.empty() != valid || e.find('\n') != std::string::npos) fail(s, "check_incidence_deg disagrees with its domain", "check_incidence_deg", th, 0.0, 0.0, 0.0, double(e.size()));
}

// sampling.hpp (contract in its header): for finite input every sample has a finite L, pdf and
// weight, pdf >= 0 and weight >= 0; an invalid sample weighs exactly 0; a valid one has N.L > 0,
// N.V > 0 and pdf > 0, its pdf equals pdf(m, N, V, L, n) and its weight f(L, V) (N.L) / pdf
// (relative tolerance below; unit N, V and n in the stated domain). pdf from cosines is finite
// and >= 0; the batch forms equal the single calls bit for bit.
template <class T>
T sampling_rel_tol() {
  // Float: the weight is formed from the drawn u with lobe / p cancelled analytically, the
  // reference from L's rounded cosines; u near 1 at n = 1e8 moves by 1 ulp of L, i.e. up to
  // n * eps relative in the lobe. Checked only for n <= 1e4 (float) and 1e8 (double), where
  // n eps <= 1.2e-3 and 2.2e-8.
  return std::is_same<T, float>::value ? T(5e-3) : T(1e-6);  // float: not used (see below)
}

template <class T>
T xi(generator<T>& g) {
  switch (g.rng() % 16) {
    case 0: return g.bits();
    case 1: {
      const T edges[] = {T(0), T(1) - std::numeric_limits<T>::epsilon() / 2, T(1), T(-0.5), T(1.5),
                         std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(), T(0.5)};
      return edges[g.rng() % 8];
    }
    default: return g.uniform(T(0), T(1));
  }
}

template <class T>
void check_sampling(generator<T>& g, stats& s) {
  using vec = glm::vec<3, T>;
  const vec N = direction(g), V = direction(g);
  const T n = g.specularity(), x1 = xi(g), x2 = xi(g);
  // The finiteness contract holds for every finite vector (zero, 10^+-20 and raw bits included):
  // where the sampler's dot products overflow the sample is invalid, weight 0, pdf 0, L = N.
  // (Until the fix, vectors longer than about 5e12 in float gave inf weights and NaN directions.)
  const bool finite_in = finite_vec(N) && finite_vec(V) && sbrdf_test::is_finite(n) && sbrdf_test::is_finite(x1) && sbrdf_test::is_finite(x2);
  const bool unit = finite_in && std::abs(glm::length(N) - T(1)) < T(1e-5) && std::abs(glm::length(V) - T(1)) < T(1e-5);
  // Above n = 1e4 the double relations drift like n eps (u within 1/n of 1 recomputed from L's
  // rounded components; with exactly unit N, V about 3.4 n eps for the pdf and 15 n eps for the
  // weight, 7.6e-6 and 3.1e-5 at n = 1e10, docs/sampling.md; the fuzzer's N, V are unit only to
  // 1e-5, which adds more): inherent, not a contract; tests/test_sampling.cpp owns the accuracy.
  const T n_hi = T(1e4);
  const bool in_domain = n >= T(1e-3) && n <= n_hi;
  const T tol = sampling_rel_tol<T>();
  const T NoL = g.cosine(), NoV = g.cosine(), LoV = g.cosine();
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    const char* name = sb::info(M).name;
    const T coef = sb::norm(M, n);
    sb::sample_result<T> r = sb::sample<M>(N, V, n, coef, x1, x2);
    sb::sample_result<T> rr = sb::sample(M, N, V, n, coef, x1, x2);
    s.inputs += 2;
    if (exact_identities && !(same(r.pdf, rr.pdf) && same(r.weight, rr.weight) && r.valid == rr.valid))
      fail(s, "sample(m) != sample<M>", name, n, x1, x2, T(0), r.weight - rr.weight);
    if (finite_in) {
      if (!finite_vec(r.L) || !sbrdf_test::is_finite(r.pdf) || !(r.pdf >= 0) || !sbrdf_test::is_finite(r.weight) || !(r.weight >= 0))
        fail(s, "sample not finite or negative", name, n, x1, x2, r.pdf, r.weight);
      if (!r.valid && !same(r.weight, T(0))) fail(s, "invalid sample with weight != 0", name, n, x1, x2, r.pdf, r.weight);
      const T pv = sb::pdf<M>(N, V, r.L, n);
      ++s.inputs;
      if (!(sbrdf_test::is_finite(pv) && pv >= 0)) fail(s, "pdf(N, V, L) not finite or negative", name, n, x1, x2, pv, r.pdf);
      const T nl = glm::dot(N, r.L), nv = glm::dot(N, V);
      if (r.valid && !(r.pdf > 0 && nl > 0 && nv > 0)) fail(s, "valid sample below the horizon or with pdf 0", name, n, x1, x2, nl, r.pdf);
      // The relations, in double only, where the drawn lobe cosine is not at an end of [0, 1]
      // (xi1 in [1e-6, 1 - 1e-6], pdf >= 1e-3: a u of 1e-300, drawn at xi1 = 1e-308 with n = 0.003,
      // cannot be recomputed from L's cosines, whose absolute rounding is 1e-16) and L is off the
      // horizon. Float differs by up to a few percent at n ~ 1e3 near grazing (the lobe
      // recomputed through L's rounded cosines), which tests/test_sampling.cpp bounds itself.
      if (std::is_same<T, double>::value && unit && in_domain && r.valid && r.pdf >= T(1e-3) && x1 >= T(1e-6) &&
          x1 <= T(1) - T(1e-6)) {
        const T p = sb::pdf<M>(N, V, r.L, n);
        ++s.inputs;
        if (!(std::abs(p - r.pdf) <= tol * r.pdf)) fail(s, "sample pdf != pdf(N, V, L)", name, n, x1, x2, p, r.pdf);
        const T f = sb::brdf<M>(N, r.L, V, n, coef);
        const T w = f * nl / r.pdf;
        // Where f underflows or L sits at the horizon the relative comparison means nothing.
        if (f > std::numeric_limits<T>::min() * T(1e6) && nl > T(1e-3) && !(std::abs(w - r.weight) <= tol * r.weight))
          fail(s, "weight != f N.L / pdf", name, n, x1, x2, w, r.weight);
      }
    }
    // pdf from cosines.
    T pc = sb::pdf<M>(NoL, NoV, LoV, n);
    ++s.inputs;
    if (finite_all(NoL, NoV, LoV, n) && !(sbrdf_test::is_finite(pc) && pc >= 0)) fail(s, "pdf not finite or negative", name, NoL, NoV, LoV, n, pc);
    // Batch forms.
    sb::sample_result<T> b;
    sb::sample_batch<M>(&N, &V, &x1, &x2, n, coef, &b, 1);
    T pb = T(-1);
    sb::pdf_batch(M, &NoL, &NoV, &LoV, n, &pb, 1);
    s.inputs += 2;
    if (exact_identities && !(same(b.pdf, r.pdf) && same(b.weight, r.weight) && b.valid == r.valid)) fail(s, "sample_batch != sample", name, n, x1, x2, b.pdf, r.pdf);
    if (exact_identities && !same(pb, pc)) fail(s, "pdf_batch != pdf", name, NoL, NoV, LoV, n, pb - pc);
    // The lobe-cosine draw: u in [0, 1], density and ratio finite and >= 0.
    sb::lobe_sample<T> ls = sb::sample_lobe<M>(x1, n);
    ++s.inputs;
    // u in [0, 1] exactly: it left [0, 1] by one rounding (1 + 2^-23 for schlick in float at
    // n ~ 1e9, cos(float(pi/2)) = -4.4e-8 for the gaussian in float at xi -> 1) until it was clamped.
    // (xi <= 0 at the removable singularity, n = 1.25 modified Schlick and n = 1 Schlick, gave
    // ratio = 0/0 = NaN until 1b2e6ca; every xi is checked again since.)
    if (finite_all(x1, n) && !(ls.cos_theta >= 0 && ls.cos_theta <= 1 && sbrdf_test::is_finite(ls.density) &&
                               ls.density >= 0 && sbrdf_test::is_finite(ls.ratio) && ls.ratio >= 0 && ls.sin_theta >= 0 &&
                               ls.sin_theta <= 1))
      fail(s, "sample_lobe outside its ranges", name, x1, n, ls.cos_theta, ls.density, ls.ratio);
  });
}

// Energy forms and materials (energy_form.hpp, albedo_fit.hpp, compensation.hpp): for finite
// cosines every form's BRDF is finite, >= 0, reciprocal bit for bit and 0 below the horizon; the
// fitted albedo and a material's albedo column are finite and >= 0 for any mu; a compensated conserving material's BRDF, sample
// and pdf are finite and >= 0, for any n (the material clamps it). Materials cost a quadrature of
// the fit (E_avg), so they are made every 64th round.
template <class T>
void check_forms(generator<T>& g, stats& s, std::uint64_t round) {
  using vec = glm::vec<3, T>;
  const T n = g.specularity(), mu = g.cosine();
  const T NoL = g.cosine(), NoV = g.cosine(), LoV = g.cosine();
  const bool finite_in = finite_all(NoL, NoV, LoV, n);
  for (const sb::model_info& mi : sb::model_table)
    for (int k = 0; k < sb::energy_form_count; ++k) {
      const auto form = static_cast<sb::energy_form>(k);
      const T coef = sb::norm(mi.id, n);
      const T f = sb::brdf(mi.id, form, NoL, NoV, LoV, n, coef), r = sb::brdf(mi.id, form, NoV, NoL, LoV, n, coef);
      const auto fit = sb::make_albedo_fit(mi.id, form, n);
      const T e = sb::fitted_albedo(fit, mu);
      s.inputs += 3;
      if (finite_in && (!sbrdf_test::is_finite(f) || f < 0)) fail(s, "form brdf not finite or negative", mi.name, NoL, NoV, LoV, n, f);
      if (finite_in && !same(f, r)) fail(s, "form brdf not reciprocal", mi.name, NoL, NoV, LoV, n, f - r);
      if ((!sbrdf_test::positive(NoL) || !sbrdf_test::positive(NoV)) && !same(f, T(0)))
        fail(s, "form brdf not 0 below the horizon", mi.name, NoL, NoV, LoV, n, f);
      if (!sbrdf_test::is_finite(e) || e < 0) fail(s, "fitted albedo not finite or negative", mi.name, mu, n, T(k), T(0), e);
      if (round % 8 == 0) {  // the column (what materials and shaders read): 160 values per make
        const T ec = sb::column_albedo(sb::make_albedo_column(fit), mu);
        s.inputs += 1;
        if (!sbrdf_test::is_finite(ec) || ec < 0) fail(s, "albedo column not finite or negative", mi.name, mu, n, T(k), T(0), ec);
      }
      if (round % 64 != 0) continue;
      const sb::energy_material<T> mat = sb::make_energy_material(mi.id, n, sb::energy_options{form, true, true});
      const vec N = direction(g), V = direction(g);
      const T x1 = xi(g), x2 = xi(g);
      const sb::sample_result<T> smp = sb::sample(mat, N, V, x1, x2);
      const T fm = sb::brdf(mat, NoL, NoV, LoV), p = sb::pdf(mat, N, V, smp.L);
      s.inputs += 3;
      if (finite_in && (!sbrdf_test::is_finite(fm) || fm < 0)) fail(s, "material brdf not finite or negative", mi.name, NoL, NoV, LoV, n, fm);
      if (finite_vec(N) && finite_vec(V) && finite_all(x1, x2) &&
          (!finite_vec(smp.L) || !sbrdf_test::is_finite(smp.weight) || !(smp.weight >= 0) || !sbrdf_test::is_finite(p) || !(p >= 0)))
        fail(s, "material sample or pdf not finite or negative", mi.name, n, x1, x2, smp.weight, p);
    }
}

template <class T>
void check_one(generator<T>& g, stats& s, std::uint64_t round) {
  check_scalar(g, s);
  if (round % 4 == 0) check_batch(g, s);
  check_vectors(g, s);
  if (round % 4096 == 0) check_energy(g, s);
  check_sampling(g, s);
  check_forms(g, s, round);
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 0;
  std::uint64_t count = 0, seed = 1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "schlickbrdf_fuzz: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seconds") seconds = std::atof(value());
    else if (a == "--count") count = std::strtoull(value(), nullptr, 10);
    else if (a == "--seed") seed = std::strtoull(value(), nullptr, 10);
    else {
      std::fprintf(stderr, "schlickbrdf_fuzz: unknown option '%s' (use --seconds S, --count N, --seed K)\n", a.c_str());
      return 2;
    }
  }
  if (seconds <= 0 && count == 0) seconds = 3;
  generator<float> gf(seed);
  generator<double> gd(seed ^ 0x9e3779b97f4a7c15ull);
  stats s;
  auto start = std::chrono::steady_clock::now();
  std::uint64_t rounds = 0;
  for (;;) {
    for (int k = 0; k < 256; ++k) {
      check_one(gf, s, rounds + k);
      check_one(gd, s, rounds + k);
      check_validation(gd, s);
    }
    rounds += 256;
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (count > 0 ? s.inputs >= count : elapsed >= seconds) break;
  }
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("schlickbrdf_fuzz: %" PRIu64 " inputs (%" PRIu64 " rounds, float and double, seed %" PRIu64
              ") in %.1f s, %" PRIu64 " contract violations\n",
              s.inputs, rounds * 2, seed, elapsed, s.failures);
  return s.failures == 0 ? 0 : 1;
}
