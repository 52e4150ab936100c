// Behaviour at the edges (README "Behaviour at the edges", docs/edges.md): the documented answer
// of every evaluation and normalization for u <= 0, u > 1, NaN and infinite inputs, n <= 0 and
// n = infinity, below the horizon, and the regressions the hardening work found.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {

// Peak of each lobe at u = 1 (the same for every n): 2/c^3 for modified Schlick, 1 otherwise.
template <class T>
T peak(sb::lobe_kind l) {
  return l == sb::lobe_kind::modified_schlick ? T(2) / (T(1.25) * T(1.25) * T(1.25)) : T(1);
}

}  // namespace

TEMPLATE_TEST_CASE("edges: lobes at u <= 0, u > 1, NaN and infinite u", "[edges]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T ns[] = {T(-1), T(0), T(1e-7), T(1), T(100), T(1e11), inf, -inf, nan};
  for (const sb::model_info& mi : sb::model_table) {
    for (T n : ns) {
      CAPTURE(mi.name, n);
      for (T u : {T(-1), -T(0), T(0), -inf, nan}) CHECK(sb::lobe(mi.lobe, u, n) == T(0));
      // u > 1 (rounding of unit vectors) is u = 1, the peak, for every n.
      for (T u : {T(1), T(1.5), inf}) CHECK(sb::lobe(mi.lobe, u, n) == Approx(peak<T>(mi.lobe)).epsilon(1e-6));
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
    CHECK(sb::lobe(mi.lobe, T(1), inf) == peak<T>(mi.lobe));
    CHECK(sb::lobe(mi.lobe, T(1), inf) == sb::lobe(mi.lobe, T(1), std::numeric_limits<T>::max()));
    // Below u = 1 the lobe is 0, or for Schlick's heavy tail u / (n (1 - u)) at n = max: at most
    // 1 / (max eps) = 2.4e-32 (float), 2.5e-293 (double).
    CHECK(sb::lobe(mi.lobe, T(0.5), inf) < std::numeric_limits<T>::min());
    CHECK(sb::lobe(mi.lobe, T(1) - std::numeric_limits<T>::epsilon(), inf) < T(1e-30));
    // The BRDF at the mirror / normal configuration stays finite: coef(inf) = coef(1e10).
    const T coef = sb::norm(mi.id, inf);
    CHECK(coef == sb::norm(mi.id, sb::specularity_max<T>));
    CHECK(std::isfinite(sb::brdf(mi.id, T(1), T(1), T(1), inf, coef)));
  }
  CHECK(sb::lobe_specularity(inf) == std::numeric_limits<T>::max());
  CHECK(sb::lobe_specularity(std::numeric_limits<T>::quiet_NaN()) == T(0));
  CHECK(sb::lobe_specularity(T(-3)) == T(0));
  CHECK(sb::lobe_specularity(T(7)) == T(7));
}

TEMPLATE_TEST_CASE("edges: n <= 0 and NaN n behave like n = 0 in a lobe", "[edges]", float, double) {
  using T = TestType;
  for (const sb::model_info& mi : sb::model_table) {
    for (T u : {T(1e-3), T(0.25), T(0.9), T(1)}) {
      CAPTURE(mi.name, u);
      const T at0 = sb::lobe(mi.lobe, u, T(0));
      CHECK(sb::lobe(mi.lobe, u, T(-5)) == at0);
      CHECK(sb::lobe(mi.lobe, u, std::numeric_limits<T>::quiet_NaN()) == at0);
      CHECK(sb::lobe(mi.lobe, u, -std::numeric_limits<T>::infinity()) == at0);
      CHECK(std::isfinite(at0));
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
        CHECK(sb::norm_analytic(mi.id, m, T(10)) == T(0));  // unsupported: 0 (check_method says why)
        continue;
      }
      const T lo = sb::norm_analytic(mi.id, m, sb::specularity_min<T>);
      const T hi = sb::norm_analytic(mi.id, m, sb::specularity_max<T>);
      for (T n : {T(-1), T(0), T(1e-9), nan, -inf}) CHECK(sb::norm_analytic(mi.id, m, n) == lo);
      for (T n : {T(1e11), inf}) CHECK(sb::norm_analytic(mi.id, m, n) == hi);
      CHECK(std::isfinite(lo));
      CHECK(std::isfinite(hi));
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
    CHECK(std::isfinite(at_inf));
    CHECK(at_inf > 0);
    CHECK(at_inf == sb::normalization(mi.id, sb::norm_method::numeric, sb::specularity_max<T>));
    CHECK(sb::normalization(mi.id, sb::norm_method::numeric, std::numeric_limits<T>::quiet_NaN()) ==
          sb::normalization(mi.id, sb::norm_method::numeric, sb::specularity_min<T>));
  }
}

TEMPLATE_TEST_CASE("edges: a BRDF is 0 below the horizon and for NaN cosines", "[edges]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  for (const sb::model_info& mi : sb::model_table) {
    const T coef = sb::norm(mi.id, T(10));
    CAPTURE(mi.name);
    for (T below : {T(0), -T(0), T(-0.5), -inf, nan}) {
      CHECK(sb::brdf(mi.id, below, T(1), T(0), T(10), coef) == T(0));
      CHECK(sb::brdf(mi.id, T(1), below, T(0), T(10), coef) == T(0));
      // Even an infinite coef gives 0 below the horizon (the select discards it).
      CHECK(sb::brdf(mi.id, below, T(1), T(0), T(10), inf) == T(0));
    }
    // Above the horizon the result is coef * lobe: a NaN or negative coef passes through.
    CHECK(std::isnan(sb::brdf(mi.id, T(1), T(1), T(1), T(10), nan)));
    CHECK(sb::brdf(mi.id, T(1), T(1), T(1), T(10), T(-1)) < T(0));
  }
}

// Regression (hardening, issue 7): half_cosine floored |L+V|^2 with floor_denominator, which maps
// NaN to the floor, so L.V = NaN gave u = 2/sqrt(FLT_MIN), saturated to 1: the half-vector models
// returned their peak where the reflect models (and every other NaN cosine) give 0.
TEMPLATE_TEST_CASE("edges: NaN L.V gives 0 for the half-vector models too (regression)", "[edges][regression]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(std::isnan(sb::half_cosine(T(1), T(1), nan)));
  CHECK(sb::half_cosine(T(0), T(0), T(-1)) == T(0));  // L = -V: 0/0 floored to 0, not NaN
  CHECK(sb::half_cosine(T(1), T(1), T(1)) == T(1));
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    CHECK(sb::brdf(mi.id, T(1), T(1), nan, T(10), sb::norm(mi.id, T(10))) == T(0));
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
    CHECK(sb::brdf(mi.id, zero, up, up, T(10), coef) == T(0));
    CHECK(sb::brdf(mi.id, N, zero, up, T(10), coef) == T(0));
    CHECK(sb::brdf(mi.id, N, vec(0, 0, -1), up, T(10), coef) == T(0));
    CHECK(sb::brdf(mi.id, N, vec(0, 0, nan), up, T(10), coef) == T(0));
    // Unnormalized: the BRDF of the dot products it implies (here u >= 1: the peak), finite.
    const T longer = sb::brdf(mi.id, N, vec(0, 0, 2), up, T(10), coef);
    CHECK(longer == sb::brdf(mi.id, T(2), T(1), T(2), T(10), coef));
    CHECK(std::isfinite(longer));
    CHECK(std::isfinite(sb::brdf(mi.id, N, vec(0, 0, inf), up, T(10), coef)));
  }
}
