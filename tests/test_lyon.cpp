// Known values of Lyon's lobe (lyon.hpp) and of its closed-form moments and draw: the numbers that
// are the lobe's own. The properties every model shares (energy, sampling, edges, parity) come from
// the model list; the mpmath references of both models are in test_known_values.cpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <schlickbrdf/schlickbrdf.hpp>
#include <schlickbrdf/sampling_efficiency.hpp>

namespace sb = schlickbrdf;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
// Lobe values where every operation is exact in binary (w = n / g and 1 - u are short dyadics).
constexpr double exact_lobe_tol = 0;
// The closed forms cost a few roundings (Horner on positive terms, one divide): 8 eps.
constexpr double closed_form_rel_tol = 8 * eps;
// The two branches of a moment meet at w = 1 (lyon) and w (1 - 1/sqrt2) = 1 (lyon_half). In long
// double at n (1 -+ 1e-16) the two sides differ by the moments' change over that step (1e-16
// relative: d ln I / d ln n is about -1 there), the double rounding of the series' constants
// (1.1e-16) and a few long double roundings: 4e-16.
constexpr double branch_meet_rel_tol = 4e-16;
// A sampled cosine and the exact inverse of the lobe's CDF computed in long double: the draw's
// log, exprel and divide each round once in double, amplified near the support's edge by 1 / 9.
constexpr double inversion_rel_tol = 1e-14;

}  // namespace

TEST_CASE("lyon: the lobe is 1 at u = 1 for every n and g", "[lyon][known_values]") {
  for (double n : {0.0, 1e-3, 1.0, 8.0, 27.3, 1e4, 1e8, 1e300}) {
    CAPTURE(n);
    CHECK(sb::lyon_lobe(1.0, n) == 1.0);
    CHECK(sb::lyon_lobe<1>(1.0, n) == 1.0);
    CHECK(sb::lyon_lobe<2>(1.0, n) == 1.0);
    CHECK(sb::lyon_lobe<64>(1.0, n) == 1.0);
    CHECK(sb::lyon_lobe(1.0f, float(n)) == 1.0f);
  }
}

TEST_CASE("lyon: interior values are the k-fold squares of 1 - n (1 - u) / g", "[lyon][known_values]") {
  // n = 8, u = 1/2: x = 1/2, x^8 = 2^-8.
  CHECK(std::fabs(sb::lyon_lobe(0.5, 8.0) - 0.00390625) <= exact_lobe_tol);
  // n = 4, u = 3/4: x = 7/8, (7/8)^8 = 5764801 / 2^24.
  CHECK(std::fabs(sb::lyon_lobe(0.75, 4.0) - 5764801.0 / 16777216.0) <= exact_lobe_tol);
  // g = 2, n = 1, u = 1/2: x = 3/4, x^2 = 9/16; g = 1 is the linear tent 1 - n (1 - u).
  CHECK(std::fabs(sb::lyon_lobe<2>(0.5, 1.0) - 0.5625) <= exact_lobe_tol);
  CHECK(std::fabs(sb::lyon_lobe<1>(0.75, 2.0) - 0.5) <= exact_lobe_tol);
  // n = 8 makes x = 1 - (1 - u) = u (exact for these u, whose 1 - u is exact): Phong's u^8, up to
  // the three squarings' roundings (and pow's): 8 eps.
  for (double u : {0.125, 0.375, 0.875, 1 - 0x1p-10}) CHECK(sb::lyon_lobe(u, 8.0) == Approx(std::pow(u, 8)).epsilon(8 * eps));
  // float follows double at a float input: x = 1 - w t rounds twice in float (relative error at most
  // u_f (w t / x + 1), u_f = 2^-24), which the power multiplies by 8, and the squarings add 3 u_f.
  for (double u : {0.3, 0.6, 0.95}) {
    const float uf = float(u);
    const double wt = 1.25 * (1 - double(uf)), x = 1 - wt;
    const double float_tol = (8 * (wt / x + 1) + 3) * 0x1p-24;
    CAPTURE(u, float_tol);
    CHECK(double(sb::lyon_lobe(uf, 10.0f)) == Approx(sb::lyon_lobe(double(uf), 10.0)).epsilon(float_tol));
  }
}

TEST_CASE("lyon: the support ends at 1 - u = g / n, and the clamp keeps the lobe 0 beyond", "[lyon][known_values]") {
  // n = 16: the edge is u = 1/2, where x = 0 exactly.
  CHECK(sb::lyon_lobe(0.5, 16.0) == 0.0);
  // Beyond the edge x < 0; without the clamp x^8 would be (-1/2)^8 = 2^-8 at u = 1/4.
  CHECK(sb::lyon_lobe(0.25, 16.0) == 0.0);
  CHECK(sb::lyon_lobe(0.0625, 16.0) == 0.0);
  // Just inside: x = 2 * 2^-20, x^8 = 2^-152.
  CHECK(sb::lyon_lobe(0.5 + 0x1p-20, 16.0) == 0x1p-152);
  // n <= g: the support covers the hemisphere, and lobe(0+) = (1 - n / g)^g > 0.
  CHECK(sb::lyon_lobe(1e-300, 4.0) == Approx(std::pow(0.5, 8)).epsilon(eps));
  CHECK(sb::lyon_lobe(0.0, 4.0) == 0.0);  // u = 0 is below the horizon
}

TEST_CASE("lyon: as g grows the lobe rises monotonically to exp(-n (1 - u))", "[lyon][known_values]") {
  // (1 - a/g)^g increases with g toward exp(-a), a = n (1 - u); the gap is a^2 / (2g) to first order.
  for (double n : {2.0, 10.0, 50.0, 250.0}) {
    for (double u : {0.999, 0.99, 0.95, 0.8}) {
      const double a = n * (1 - u), limit = std::exp(-a);
      const double l2 = sb::lyon_lobe<2>(u, n), l8 = sb::lyon_lobe<8>(u, n), l64 = sb::lyon_lobe<64>(u, n);
      const double l1024 = sb::lyon_lobe<1024>(u, n);
      CAPTURE(n, u, a, l2, l8, l64, l1024, limit);
      CHECK(l2 <= l8);
      CHECK(l8 <= l64);
      CHECK(l64 <= l1024);
      CHECK(l1024 <= limit * (1 + 64 * eps));
      // g = 1024 within its first-order gap (plus rounding of the 10 squarings and of a): where
      // a < 8 the lobe is well above underflow, so the relative gap is measurable.
      if (a < 8) CHECK(std::fabs(l1024 / limit - 1) <= a * a / (2 * 1024) * 1.01 + 2048 * eps * (1 + a));
    }
  }
}

TEST_CASE("lyon: the moments' closed forms", "[lyon][known_values]") {
  // n = 8: the lobe is u^8, so the models are Phong's and Blinn-Phong's at n = 8 exactly. The half
  // case runs through the series of lyon_half_moment (w (1 - 1/sqrt2) = 0.29), an independent check
  // of its coefficients against Giesen's closed form.
  CHECK(sb::lyon_norm(8.0) == Approx(sb::phong_norm(8.0)).epsilon(closed_form_rel_tol));
  CHECK(sb::lyon_half_norm(8.0) == Approx(sb::blinn_phong_norm(8.0)).epsilon(closed_form_rel_tol));
  CHECK(sb::lyon_moment(8.0) == Approx(0.1).epsilon(closed_form_rel_tol));
  // n -> 0: Lambert's lobe, I = 1/2 and J = integral s (2 s^2 - 1) ds = 1/8, so coef = 1 / pi. The
  // lobe is 1 - n t + O(n^2) there, so at n = 1e-6 the moments are within 1e-6 of the limit.
  CHECK(sb::lyon_moment(1e-6) == Approx(0.5).epsilon(1e-6));
  CHECK(sb::lyon_half_moment(1e-6) == Approx(0.125).epsilon(1e-6));
  CHECK(sb::lyon_norm(1e-6) * sb::pi_v<double> == Approx(1.0).epsilon(1e-6));
  // n -> infinity: I = J = 8 / (9 n) (1 + O(1/n)): coef ~ 9 n / (16 pi) and 9 n / (64 pi).
  const double big = 1e8;
  CHECK(sb::lyon_norm(big) == Approx(9 * big / (16 * sb::pi_v<double>)).epsilon(1e-7));
  CHECK(sb::lyon_half_norm(big) == Approx(9 * big / (64 * sb::pi_v<double>)).epsilon(1e-7));
}

TEST_CASE("lyon: the two branches of each moment meet at their switch", "[lyon][known_values]") {
  // lyon: w = 1 (n = 8); lyon_half: w (1 - 1/sqrt2) = 1 (n = 8 / (1 - 1/sqrt2) = 27.31). Either
  // branch is a closed form of the same integral, so at the switch both give the same number.
  using LD = long double;
  const LD rel = 1e-16L;  // LD has 64 bits: n (1 -+ 1e-16) lies on either side of the switch
  {
    const LD centre = 8;
    const LD below = sb::lyon_moment(centre * (1 - rel)), above = sb::lyon_moment(centre * (1 + rel));
    CAPTURE(double(below), double(above));
    CHECK(double(below) == Approx(double(above)).epsilon(branch_meet_rel_tol));
  }
  {
    const LD centre = 8 / sb::detail::lyon_half_t_max<LD>;
    const LD below = sb::lyon_half_moment(centre * (1 - rel)), above = sb::lyon_half_moment(centre * (1 + rel));
    CAPTURE(double(below), double(above));
    CHECK(double(below) == Approx(double(above)).epsilon(branch_meet_rel_tol));
  }
  // The library's own values next to the switch vary smoothly (neighbours 1e-9 apart: ~1e-9).
  for (auto [model_norm, centre] : {std::pair<double (*)(double), double>{&sb::lyon_norm<double>, 8.0},
                                    {&sb::lyon_half_norm<double>, 8 / (1 - 1 / std::sqrt(2.0))}}) {
    const double a = model_norm(centre * (1 - 1e-9)), b = model_norm(centre), c = model_norm(centre * (1 + 1e-9));
    CAPTURE(centre, a, b, c);
    CHECK(a < b);
    CHECK(b < c);
    CHECK(std::fabs(a / b - 1) < 2e-9);
    CHECK(std::fabs(c / b - 1) < 2e-9);
  }
}

TEST_CASE("lyon: the draw inverts the lobe's CDF exactly, also next to u = 1", "[lyon][sampling]") {
  // With y = 1 - w (1 - u), w = n / 8, m = 1 - w for w < 1 (else 0): F = 1 - x means
  // y^9 = p = x + (1 - x) m^9. The inverse in long double: 1 - y = -expm1(L / 9), L = ln p from
  // log1p(-e), e = (1 - x)(1 - m^9), where p is near 1, from log(p) elsewhere (so that x down to
  // 2^-100 keeps its digits: 1 - x rounds to 1 there), then 1 - u = (1 - y) / w.
  sb::detail::splitmix64 rng{0x1e0a93u};
  for (double n : {1e-3, 0.5, 4.0, 8.0, 9.0, 50.0, 1e4, 1e8}) {
    const long double w = n / 8.0L, m = w < 1 ? 1 - w : 0, m9 = std::pow(m, 9);
    for (int i = 0; i < 400; ++i) {
      // xi uniform, then ever closer to 1 (u -> 1) and to 0 (the support's edge)
      const double xi = i < 200 ? rng.uniform() : i < 300 ? 1 - std::ldexp(1.0, -(i - 199) / 2) : std::ldexp(1.0, -(i - 299));
      const sb::lobe_sample<double> s = sb::lyon_sample_lobe(xi, n);
      const long double e = (1 - (long double)xi) * (1 - m9);
      // p floored at the smallest normal double, as the draw does (xi = 0 with m = 0 is the edge)
      const long double p = std::max<long double>(xi + (1 - (long double)xi) * m9, std::numeric_limits<double>::min());
      const long double L = e < 0.5L ? std::log1p(-e) : std::log(p);
      const long double omy = -std::expm1(L / 9), y = std::exp(L / 9);
      const long double t = std::min(omy / w, 1.0L);
      const double omu = 1 - s.cos_theta;
      CAPTURE(n, xi, s.cos_theta, omu, double(t));
      // 1 - u to the tolerance where u is near 1 (1 - u is then computed, not subtracted)
      if (t < 0.5L) CHECK(std::fabs(double(s.sin_theta * s.sin_theta / (1 + s.cos_theta)) / double(t) - 1) <= inversion_rel_tol);
      CHECK(std::fabs(s.cos_theta - double(1 - t)) <= inversion_rel_tol);
      // density = y^8 / ratio from the drawn y itself (not from the rounded u, whose 1 - u loses
      // relative accuracy in y = 1 - w (1 - u) next to the support's edge). Where y = exp(s),
      // s = L / 9, the absolute rounding of s (|s| eps) is y's relative error, which y^8 multiplies
      // by 8: the tolerance grows with |s| (up to 79 at xi = 0, where p is floored at DBL_MIN).
      const long double ratio = (w < 1 ? (1 - m9) / w : 1 / w) / 9;
      const double density_tol = inversion_rel_tol * (1 + double(-L) / 9);
      // next to the support's edge (y < sqrt(eps)) the draw is returned with density 0 (invalid)
      const double expected_density = y < sb::detail::lyon_min_base<double> ? 0.0 : double(std::pow(y, 8) / ratio);
      CHECK(s.density == Approx(expected_density).epsilon(density_tol));
      // lobe / density is the same constant D / (9 w) for every draw
      CHECK(s.ratio == Approx(double(ratio)).epsilon(closed_form_rel_tol));
    }
  }
}

TEST_CASE("lyon: the lobe's density integrates to 1 over its support", "[lyon][sampling]") {
  // p(u) = lobe / (D / (9 w)): integral_0^1 p du = 1 by the same closed forms the draw inverts;
  // checked by the adaptive quadrature at the support's edge as a breakpoint. n <= 1e4: above, the
  // rounding of u next to 1 (spacing 1.1e-16 against a support 8 / n wide) limits any quadrature
  // in u to about 1e-16 n relative; the sphere-wide pdf integral of test_sampling.cpp covers it.
  for (double n : {1e-3, 1.0, 8.0, 30.0, 1e3, 1e4}) {
    const double edge = n > 8 ? 1 - 8 / n : 0;
    const double pts[] = {edge};
    auto f = [n](double u) { return sb::lyon_lobe_pdf(u, n); };
    auto r = sb::integrate(f, 0.0, 1.0, pts, edge > 0 ? 1 : 0, 0.0, 1e-13, 200);
    CAPTURE(n, r.value, r.error);
    REQUIRE(r.converged);
    CHECK(r.value == Approx(1.0).epsilon(1e-12));
  }
}
