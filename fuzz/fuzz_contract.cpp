// build/bin/schlickbrdf_fuzz: feeds random bit patterns and random finite values to every public
// evaluation and normalization function, in float and double, and checks the contract written
// in README "Behaviour at the edges":
//   - finite input gives a finite result, >= 0;
//   - each function stays within its stated bound (lobe maxima below, coef > 0);
//   - a BRDF is 0 unless N.L > 0 and N.V > 0, and f(L, V) == f(V, L) bitwise;
//   - the batch API equals the scalar API;
//   - non-finite input never crashes or hangs (its value is not checked).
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

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {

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
                           T(1) + std::numeric_limits<T>::epsilon()};
        return edges[rng() % 8];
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
                           std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::max(), T(1.25) + T(1e-7)};
        return edges[rng() % 8];
      }
      default: return std::pow(T(10), uniform(T(-8), T(12)));
    }
  }
};

template <class T>
bool finite_all(T a, T b = 0, T c = 0, T d = 0) {
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d);
}

// Stated upper bound of a lobe at specularity n > 0 (README "Behaviour at the edges"):
//  modified Schlick: 2/c^3 = 1.024 for n >= c/2, else its interior maximum 1/(2 c (c - n) n)
//  (attained at u = n / (c - n)); the others are at most 1.
template <class T>
T lobe_bound(sb::lobe_kind l, T n) {
  if (l != sb::lobe_kind::modified_schlick) return T(1);
  const T c = sb::modified_schlick_c<T>;
  T interior = T(1) / (T(2) * c * (c - n) * n);
  return n >= T(0.5) * c ? T(1.024) : (std::isfinite(interior) ? interior : std::numeric_limits<T>::max());
}

// Relative slack on the bounds: the computed lobe carries a few ulps of rounding.
template <class T>
constexpr T bound_slack = T(1) + T(16) * std::numeric_limits<T>::epsilon();

template <class T>
void check_one(generator<T>& g, stats& s) {
  const T u = g.cosine(), n = g.specularity();
  const T NoL = g.cosine(), NoV = g.cosine(), LoV = g.cosine();
  for (const sb::model_info& mi : sb::model_table) {
    // Lobe.
    T l = sb::lobe(mi.lobe, u, n);
    ++s.inputs;
    if (finite_all(u, n)) {
      if (!std::isfinite(l) || l < 0) fail(s, "lobe not finite or negative", mi.name, u, n, T(0), T(0), l);
      if (!(u > 0) && l != 0) fail(s, "lobe not 0 at u <= 0", mi.name, u, n, T(0), T(0), l);
      if (n > 0 && l > lobe_bound(mi.lobe, n) * bound_slack<T>) fail(s, "lobe above its bound", mi.name, u, n, T(0), T(0), l);
    }
    // Normalizations (every analytic method the model has).
    T coef = sb::norm(mi.id, n);
    ++s.inputs;
    if (!std::isfinite(coef) || !(coef > 0)) fail(s, "coef not finite and > 0", mi.name, n, T(0), T(0), T(0), coef);
    for (int k = 0; k < sb::norm_method_count; ++k) {
      auto meth = static_cast<sb::norm_method>(k);
      if (!sb::supports(mi.id, meth) || meth == sb::norm_method::numeric) continue;
      T cm = sb::norm_analytic(mi.id, meth, n);
      ++s.inputs;
      if (!std::isfinite(cm) || !(cm > 0)) fail(s, "method coef not finite and > 0", mi.name, n, T(k), T(0), T(0), cm);
    }
    // BRDF from cosines with the library's coef.
    T f = sb::brdf(mi.id, NoL, NoV, LoV, n, coef);
    T r = sb::brdf(mi.id, NoV, NoL, LoV, n, coef);
    s.inputs += 2;
    if (finite_all(NoL, NoV, LoV, n)) {
      if (!std::isfinite(f) || f < 0) fail(s, "brdf not finite or negative", mi.name, NoL, NoV, LoV, n, f);
      if (!(NoL > 0 && NoV > 0) && f != 0) fail(s, "brdf not 0 below the horizon", mi.name, NoL, NoV, LoV, n, f);
      if (n > 0 && f > coef * lobe_bound(mi.lobe, n) * bound_slack<T>) fail(s, "brdf above coef * lobe bound", mi.name, NoL, NoV, LoV, n, f);
      if (!(f == r)) fail(s, "brdf not reciprocal", mi.name, NoL, NoV, LoV, n, f - r);
      // Batch of one equals the scalar call.
      T out = T(-1);
      sb::brdf_batch(mi.id, &NoL, &NoV, &LoV, n, coef, &out, 1);
      ++s.inputs;
      if (!(out == f)) fail(s, "batch != scalar", mi.name, NoL, NoV, LoV, n, out - f);
    }
  }
  // Helpers with a stated range.
  T a = sb::acos_poly(u);
  ++s.inputs;
  if (std::isfinite(u) && !(a >= 0 && a <= sb::pi_v<T> * bound_slack<T>)) fail(s, "acos_poly outside [0, pi]", "acos_poly", u, T(0), T(0), T(0), a);
  T cl = sb::clamp_specularity(n);
  ++s.inputs;
  if (!(cl >= sb::specularity_min<T> && cl <= sb::specularity_max<T>)) fail(s, "clamp outside the domain", "clamp_specularity", n, T(0), T(0), T(0), cl);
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
      check_one(gf, s);
      check_one(gd, s);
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
