// Behaviour at the edges (README "Behaviour at the edges", docs/edges.md): the documented answer
// of every evaluation and normalization for u <= 0, u > 1, NaN and infinite inputs, n <= 0 and
// n = infinity, below the horizon, and the regressions the hardening work found.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <schlickbrdf/schlickbrdf.hpp>

#include "float_checks.hpp"

namespace sb = schlickbrdf;

namespace {

// Peak of each lobe at u = 1 (the same for every n): 2/c^3 for modified Schlick, 1 otherwise.
template <class T>
T peak(sb::lobe_kind l) {
  return l == sb::lobe_kind::modified_schlick ? T(2) / (T(1.25) * T(1.25) * T(1.25)) : T(1);
}

// Two calls of a function at the same clamped n are bitwise equal in an IEEE build. A -ffast-math
// build (tests/fast_math) may fold a call with a constant argument in another order than the same
// call at run time, so there they agree only to rounding: measured 1 ulp (modified Schlick's paper
// fit, GCC 12); 8 eps allows for other formulas.
template <class T>
bool same_call(T a, T b) {
  const T tol = sb::detail::bit_guards ? T(8) * std::numeric_limits<T>::epsilon() : T(0);
  if (!sbrdf_test::is_finite(a) || !sbrdf_test::is_finite(b)) return sbrdf_test::same(a, b);
  return std::abs(a - b) <= tol * std::abs(b);
}

}  // namespace

TEMPLATE_TEST_CASE("edges: lobes at u <= 0, u > 1, NaN and infinite u", "[edges]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T ns[] = {T(-1), T(0), T(1e-7), T(1), T(100), T(1e11), inf, -inf, nan};
  for (const sb::model_info& mi : sb::model_table) {
    for (T n : ns) {
      CAPTURE(mi.name, n);
      for (T u : {T(-1), -T(0), T(0), -inf, nan}) CHECK(sbrdf_test::same(sb::lobe(mi.lobe, u, n), T(0)));
      // u > 1 (rounding of unit vectors) is u = 1, the peak, for every n.
      for (T u : {T(1), T(1.5), inf}) {
        CHECK(sbrdf_test::is_finite(sb::lobe(mi.lobe, u, n)));
        CHECK(sb::lobe(mi.lobe, u, n) == Approx(peak<T>(mi.lobe)).epsilon(1e-6));
      }
    }
  }
}

// Regression (hardening, issue 7): n = +infinity made n (1 - u) = inf * 0 = NaN at u = 1, so the
// Gaussian lobe returned NaN, modified Schlick 1.7e38 (float) / 9e307 (double) and Schlick 8.5e37
// instead of their peak. lobe_specularity now caps n at the largest finite value.
TEMPLATE_TEST_CASE("edges: n = infinity gives the n -> infinity limit, not NaN (regression)", "[edges][regression]",
                   float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    CHECK(sbrdf_test::same(sb::lobe(mi.lobe, T(1), inf), peak<T>(mi.lobe)));
    CHECK(sbrdf_test::same(sb::lobe(mi.lobe, T(1), inf), sb::lobe(mi.lobe, T(1), std::numeric_limits<T>::max())));
    // Below u = 1 the lobe is 0, or for Schlick's heavy tail u / (n (1 - u)) at n = max: at most
    // 1 / (max eps) = 2.4e-32 (float), 2.5e-293 (double).
    CHECK(sbrdf_test::finite_nonnegative(sb::lobe(mi.lobe, T(0.5), inf)));
    CHECK(sb::lobe(mi.lobe, T(0.5), inf) < std::numeric_limits<T>::min());
    CHECK(sbrdf_test::finite_nonnegative(sb::lobe(mi.lobe, T(1) - std::numeric_limits<T>::epsilon(), inf)));
    if (mi.lobe == sb::lobe_kind::kuijk_blake) {
      // The three-quadratic lobe has no delta limit (b -> 0.2): n = inf is n = specularity_max.
      CHECK(sbrdf_test::same(sb::lobe(mi.lobe, T(1) - std::numeric_limits<T>::epsilon(), inf),
                             sb::lobe(mi.lobe, T(1) - std::numeric_limits<T>::epsilon(), sb::specularity_max<T>)));
    } else {
      CHECK(sb::lobe(mi.lobe, T(1) - std::numeric_limits<T>::epsilon(), inf) < T(1e-30));
    }
    // The BRDF at the mirror / normal configuration stays finite: coef(inf) = coef(1e10).
    const T coef = sb::norm(mi.id, inf);
    CHECK(sbrdf_test::same(coef, sb::norm(mi.id, sb::specularity_max<T>)));
    CHECK(sbrdf_test::is_finite(sb::brdf(mi.id, T(1), T(1), T(1), inf, coef)));
  }
  CHECK(sbrdf_test::same(sb::lobe_specularity(inf), std::numeric_limits<T>::max()));
  CHECK(sbrdf_test::same(sb::lobe_specularity(std::numeric_limits<T>::quiet_NaN()), T(0)));
  CHECK(sbrdf_test::same(sb::lobe_specularity(T(-3)), T(0)));
  CHECK(sbrdf_test::same(sb::lobe_specularity(T(7)), T(7)));
}

TEMPLATE_TEST_CASE("edges: n <= 0 and NaN n behave like n = 0 in a lobe", "[edges]", float, double) {
  using T = TestType;
  for (const sb::model_info& mi : sb::model_table) {
    for (T u : {T(1e-3), T(0.25), T(0.9), T(1)}) {
      CAPTURE(mi.name, u);
      const T at0 = sb::lobe(mi.lobe, u, T(0));
      CHECK(sbrdf_test::same(sb::lobe(mi.lobe, u, T(-5)), at0));
      CHECK(sbrdf_test::same(sb::lobe(mi.lobe, u, std::numeric_limits<T>::quiet_NaN()), at0));
      CHECK(sbrdf_test::same(sb::lobe(mi.lobe, u, -std::numeric_limits<T>::infinity()), at0));
      CHECK(sbrdf_test::is_finite(at0));
    }
  }
}

TEMPLATE_TEST_CASE("edges: normalizations clamp n into [1e-6, 1e10]", "[edges]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (const sb::model_info& mi : sb::model_table) {
    for (int k = 0; k < sb::norm_method_count; ++k) {
      auto m = static_cast<sb::norm_method>(k);
      CAPTURE(mi.name, sb::norm_method_name(m));
      if (!sb::supports(mi.id, m) || m == sb::norm_method::numeric) {
        CHECK(sbrdf_test::same(sb::norm_analytic(mi.id, m, T(10)), T(0)));  // unsupported: 0 (check_method says why)
        continue;
      }
      const T lo = sb::norm_analytic(mi.id, m, sb::specularity_min<T>);
      const T hi = sb::norm_analytic(mi.id, m, sb::specularity_max<T>);
      for (T n : {T(-1), T(0), T(1e-9), nan, -inf}) CHECK(same_call(sb::norm_analytic(mi.id, m, n), lo));
      for (T n : {T(1e11), inf}) CHECK(same_call(sb::norm_analytic(mi.id, m, n), hi));
      CHECK(sbrdf_test::is_finite(lo));
      CHECK(sbrdf_test::is_finite(hi));
      CHECK(lo > 0);
    }
  }
}

// Regression (hardening, issue 7): the numeric normalization did not clamp n, so n = infinity
// gave coef = infinity (double) or NaN (float) while every other method clamps.
TEMPLATE_TEST_CASE("edges: numeric normalization clamps n like the others (regression)", "[edges][regression][energy]",
                   float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    const T at_inf = sb::normalization(mi.id, sb::norm_method::numeric, inf);
    CHECK(sbrdf_test::is_finite(at_inf));
    CHECK(at_inf > 0);
    CHECK(sbrdf_test::same(at_inf, sb::normalization(mi.id, sb::norm_method::numeric, sb::specularity_max<T>)));
    CHECK(sbrdf_test::same(sb::normalization(mi.id, sb::norm_method::numeric, std::numeric_limits<T>::quiet_NaN()),
                           sb::normalization(mi.id, sb::norm_method::numeric, sb::specularity_min<T>)));
  }
}

TEMPLATE_TEST_CASE("edges: a BRDF is 0 below the horizon and for NaN cosines", "[edges]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (const sb::model_info& mi : sb::model_table) {
    const T coef = sb::norm(mi.id, T(10));
    CAPTURE(mi.name);
    for (T below : {T(0), -T(0), T(-0.5), -inf, nan}) {
      CHECK(sbrdf_test::same(sb::brdf(mi.id, below, T(1), T(0), T(10), coef), T(0)));
      CHECK(sbrdf_test::same(sb::brdf(mi.id, T(1), below, T(0), T(10), coef), T(0)));
      // Even an infinite coef gives 0 below the horizon (the select discards it).
      CHECK(sbrdf_test::same(sb::brdf(mi.id, below, T(1), T(0), T(10), inf), T(0)));
    }
    // Above the horizon the result is coef * lobe: a NaN or negative coef passes through (the
    // multiplication is the hardware's, also under -ffast-math).
    CHECK(sbrdf_test::is_nan(sb::brdf(mi.id, T(1), T(1), T(1), T(10), nan)));
    CHECK(sb::brdf(mi.id, T(1), T(1), T(1), T(10), T(-1)) < T(0));
  }
}

TEMPLATE_TEST_CASE("edges: every energy form is 0 below the horizon, finite at grazing, plain outside the list",
                   "[edges][compensation]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T tiny = std::numeric_limits<T>::min();  // both directions at the horizon: the divisor's floor
  const auto outside = static_cast<sb::energy_form>(sb::energy_form_count);
  for (const sb::model_info& mi : sb::model_table) {
    const T coef = sb::norm(mi.id, T(10));
    for (int k = 0; k < sb::energy_form_count; ++k) {
      const auto form = static_cast<sb::energy_form>(k);
      CAPTURE(mi.name, sb::energy_form_name(form));
      for (T below : {T(0), -T(0), T(-0.5), -inf, nan}) {
        CHECK(sbrdf_test::same(sb::brdf(mi.id, form, below, T(1), T(0), T(10), coef), T(0)));
        CHECK(sbrdf_test::same(sb::brdf(mi.id, form, T(1), below, T(0), T(10), inf), T(0)));
      }
      // L = -V at the horizon, where the reflect lobes peak: the Neumann factor is the floor's 4096.
      const T plain = sb::brdf(mi.id, tiny, tiny, T(-1), T(10), coef);
      const T f = sb::brdf(mi.id, form, tiny, tiny, T(-1), T(10), coef);
      CHECK(sbrdf_test::is_finite(f));
      CHECK(same_call(f, form == sb::energy_form::neumann ? plain * T(4096) : plain));
      CHECK(same_call(sb::brdf(mi.id, form, T(0.3), T(0.7), T(-0.2), T(10), coef),
                      sb::brdf(mi.id, form, T(0.7), T(0.3), T(-0.2), T(10), coef)));
    }
    CHECK(same_call(sb::brdf(mi.id, outside, T(0.3), T(0.7), T(0.1), T(10), coef),
                    sb::brdf(mi.id, T(0.3), T(0.7), T(0.1), T(10), coef)));
  }
  CHECK(sbrdf_test::same(sb::form_scale(sb::energy_form::neumann, nan, nan), T(4096)));
  CHECK(sbrdf_test::same(sb::form_scale(sb::energy_form::neumann, T(-1), T(-2)), T(4096)));
  CHECK(sbrdf_test::same(sb::form_scale(sb::energy_form::neumann, T(0.5), T(0.25)), T(2)));
  CHECK(sbrdf_test::same(sb::form_scale(outside, T(0.5), T(0.25)), T(1)));
}

// Regression (hardening, issue 7): half_cosine floored |L+V|^2 with floor_denominator, which maps
// NaN to the floor, so L.V = NaN gave u = 2/sqrt(FLT_MIN), saturated to 1: the half-vector models
// returned their peak where the reflect models (and every other NaN cosine) give 0.
TEMPLATE_TEST_CASE("edges: NaN L.V gives 0 for the half-vector models too (regression)", "[edges][regression]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  // NaN in, NaN out in an IEEE build; 0 under the bit guards (-ffast-math), where NaN is not
  // left to the comparisons. Either reads as 0 in every lobe.
  if (sb::detail::bit_guards)
    CHECK(sbrdf_test::same(sb::half_cosine(T(1), T(1), nan), T(0)));
  else
    CHECK(sbrdf_test::is_nan(sb::half_cosine(T(1), T(1), nan)));
  CHECK(sbrdf_test::same(sb::half_cosine(T(0), T(0), T(-1)), T(0)));  // L = -V: 0/0 floored to 0, not NaN
  CHECK(sbrdf_test::same(sb::half_cosine(T(1), T(1), T(1)), T(1)));
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    CHECK(sbrdf_test::same(sb::brdf(mi.id, T(1), T(1), nan, T(10), sb::norm(mi.id, T(10))), T(0)));
  }
}

TEMPLATE_TEST_CASE("edges: vectors of any length, zero and non-finite vectors", "[edges]", float, double) {
  using T = TestType;
  using vec = glm::vec<3, T>;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const vec N(0, 0, 1), up(0, 0, 1), zero(0);
  for (const sb::model_info& mi : sb::model_table) {
    const T coef = sb::norm(mi.id, T(10));
    CAPTURE(mi.name);
    CHECK(sbrdf_test::same(sb::brdf(mi.id, zero, up, up, T(10), coef), T(0)));
    CHECK(sbrdf_test::same(sb::brdf(mi.id, N, zero, up, T(10), coef), T(0)));
    CHECK(sbrdf_test::same(sb::brdf(mi.id, N, vec(0, 0, -1), up, T(10), coef), T(0)));
    CHECK(sbrdf_test::same(sb::brdf(mi.id, N, vec(0, 0, nan), up, T(10), coef), T(0)));
    // Unnormalized: the BRDF of the dot products it implies (here u >= 1: the peak), finite.
    const T longer = sb::brdf(mi.id, N, vec(0, 0, 2), up, T(10), coef);
    CHECK(sbrdf_test::same(longer, sb::brdf(mi.id, T(2), T(1), T(2), T(10), coef)));
    CHECK(sbrdf_test::is_finite(longer));
    CHECK(sbrdf_test::is_finite(sb::brdf(mi.id, N, vec(0, 0, inf), up, T(10), coef)));
  }
}

// Regression (issue 10): norm_fast of the models without a fast normalization was T(0) * n, NaN
// for n = NaN or infinity, against the README's "always finite".
TEMPLATE_TEST_CASE("edges: norm_fast of phong and blinn_phong is 0 for every n (regression)", "[edges][regression]",
                   float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (T n : {T(-1), T(0), T(10), inf, -inf, nan}) {
    CAPTURE(n);
    CHECK(sbrdf_test::same(sb::model_traits<sb::model::phong>::norm_fast(n), T(0)));
    CHECK(sbrdf_test::same(sb::model_traits<sb::model::blinn_phong>::norm_fast(n), T(0)));
  }
}

namespace {

// A value of type T with the given bit pattern (the low `sizeof` bytes of a little-endian
// machine; x87 long double reads 10 of its 16).
template <class T, class Bits>
T from_bits(Bits b) {
  T x{};
  std::memcpy(&x, &b, sizeof b < sizeof x ? sizeof b : sizeof x);
  return x;
}

using fc = sb::detail::float_class;

}  // namespace

// The bit tests that the -ffast-math builds rely on (detail/float_bits.hpp), on patterns built by
// hand, so the expected class does not come from std::isnan (which those builds fold away).
TEST_CASE("edges: classify_bits on constructed float and double patterns", "[edges]") {
  const std::uint32_t f32[][2] = {{0x00000000u, 0}, {0x80000000u, 0}, {0x00000001u, 0}, {0x007fffffu, 0},
                                  {0x3f800000u, 0}, {0x7f7fffffu, 0}, {0xff7fffffu, 0}, {0x7f800000u, 1},
                                  {0xff800000u, 1}, {0x7fc00000u, 2}, {0x7f800001u, 2}, {0xffffffffu, 2}};
  for (const auto& c : f32) {
    CAPTURE(c[0]);
    CHECK(sb::detail::classify_bits(from_bits<float>(c[0])) == static_cast<fc>(c[1]));
  }
  const std::uint64_t f64[][2] = {{0x0000000000000000u, 0}, {0x8000000000000001u, 0}, {0x3ff0000000000000u, 0},
                                  {0x7fefffffffffffffu, 0}, {0x7ff0000000000000u, 1}, {0xfff0000000000000u, 1},
                                  {0x7ff8000000000000u, 2}, {0x7ff0000000000001u, 2}, {0xfff0000000000abcu, 2}};
  for (const auto& c : f64) {
    CAPTURE(c[0]);
    CHECK(sb::detail::classify_bits(from_bits<double>(c[0])) == static_cast<fc>(c[1]));
  }
}

TEST_CASE("edges: classify_bits on long double", "[edges]") {
  // Values, not patterns: long double layouts differ by platform. The infinities and NaN come from
  // overflow and 0/0 at run time (volatile), not from constants a fast-math build may fold.
  volatile long double big = std::numeric_limits<long double>::max(), zero = 0.0L;
  const long double inf = big * 2.0L, nan = zero / zero;
  CHECK(sb::detail::classify_bits(1.0L) == fc::finite);
  CHECK(sb::detail::classify_bits(std::numeric_limits<long double>::max()) == fc::finite);
  CHECK(sb::detail::classify_bits(std::numeric_limits<long double>::denorm_min()) == fc::finite);
  CHECK(sb::detail::classify_bits(inf) == fc::infinite);
  CHECK(sb::detail::classify_bits(-inf) == fc::infinite);
  CHECK(sb::detail::classify_bits(nan) == fc::nan);
}
