#pragma once
// Adaptive Gauss-Kronrod quadrature on a finite interval, the reference integrator of schlickbrdf.
//
// Piessens, de Doncker-Kapenga, Ueberhuber, Kahaner 1983, "QUADPACK: A Subroutine Package for
// Automatic Integration" (routines dqk15, dqage/QAG and dqagpe/QAGP). C++-only: no GLSL twin.
//
// What it is
//   gauss_kronrod15(f, a, b): one panel of the 7-point Gauss rule G and its 15-point Kronrod
//   extension K (QUADPACK dqk15 tables). K is exact for polynomials of degree <= 22, G for
//   degree <= 13; the value returned is K.
//   integrate(f, a, b, points, npoints, abs_tol, rel_tol, max_intervals): globally adaptive
//   (QAG, with QAGP's user breakpoints): start from [a, b] split at the breakpoints, then always
//   bisect the interval with the largest error estimate.
//
// Error estimate of one panel (h = half-width, w_k the Kronrod weights, f_k the 15 values):
//   err    = |K - G|
//   resabs = |h| sum_k w_k |f_k|                      (approximates integral of |f|)
//   resasc = |h| sum_k w_k |f_k - K/(2h)|             (approximates integral of |f - mean f|)
//   err    = resasc * min(1, (200 err / resasc)^1.5)   if resasc != 0
//   err    = max(50 eps resabs, err)                   if resabs > uflow / (50 eps)
//   exactly as in dqk15. The ^1.5 makes the estimate conservative when |K - G| is large and
//   close to |K - I| when the rules agree well; the floor is the rounding level. eps is the
//   machine epsilon of T, except that it is never below double's: the tables are written as
//   T(decimal literal), which rounds decimal -> double -> T (the convention of common.hpp), so a
//   long double rule is only double-accurate and the floor says so.
//   The global estimate is the sum of the panel estimates; the global value is the (compensated)
//   sum of the panel values.
//
// Guarantees
//   - No heap allocation and no exceptions: intervals live in an array of
//     quadrature_capacity entries on the stack (about 32 KiB for double, 64 KiB for long double).
//   - converged == true means the summed error estimate is <= max(abs_tol, rel_tol * |value|).
//     converged == false means one of: the interval count reached
//     min(max_intervals, quadrature_capacity); an interval became too narrow to bisect
//     (dqage's test: max(|a1|, |b2|) <= (1 + 100 eps) (|mid| + 1000 uflow)); f returned a
//     non-finite value; the arguments were unusable (non-finite limits, too many breakpoints).
//     The value and error of a non-converged result are the best available, not a bound.
//   - a > b gives minus the integral over [b, a] (same error); a == b gives 0 with error 0,
//     converged, no evaluation.
//   - Non-finite integrand values: integration stops at the first panel that produced a
//     non-finite value or estimate (or once the sum overflows), with converged = false and
//     error = +infinity; value is then the sum including that panel, typically NaN or
//     +-infinity. Nothing crashes or loops.
//   - evaluations counts calls of f: 15 per panel, so 15 (k + 1) + 30 (bisections) with k
//     breakpoints used.
//
// Limits
//   - The estimate is QUADPACK's heuristic, not a rigorous bound. It is reliable for smooth
//     integrands once panels resolve them and pessimistic for integrable endpoint singularities
//     (x^-1/2, log x), but a feature narrower than the node spacing is invisible: x^(10^6) on
//     [0, 1] gives value 0 with error 0 and converged == true, because every node of [0, 1] sees
//     a value that underflows. Give breakpoints at the feature (e.g. 1 - 10^-k, k = 1..7) or
//     substitute a variable that makes it smooth (docs/quadrature.md).
//   - The floor covers rounding of f's values, not of its arguments: a node is rounded by up
//     to eps/2 relative, which an integrand of conditioning kappa = |x f'(x)/f(x)| turns into a
//     kappa eps/2 relative error of f that no estimate sees. x^n near x = 1 has kappa = n, so in
//     x it carries about 0.1 n eps of unreported error (observed up to 0.21 n eps); written in
//     t = 1 - x, where points are dense at the peak, it integrates to rounding level.
//   - No roundoff detection (dqage's ier = 2) and no extrapolation (QAGS): a tolerance below
//     the 50 eps floor, or a non-integrable singularity, bisects until the interval limit
//     (at most 30 * quadrature_capacity evaluations) and reports converged == false.
//   - Finite limits only; at most quadrature_capacity - 1 distinct interior breakpoints.
//   - The interval search is linear, so the bookkeeping is O(intervals^2); with at most
//     quadrature_capacity intervals it is small next to 15 evaluations per panel.

#include <cmath>
#include <limits>

#include "common.hpp"
#include "detail/float_bits.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// Maximum number of intervals integrate() holds (the size of its stack array).
inline constexpr int quadrature_capacity = 1000;

template <class T>
struct gk15_result {
  T value;   // K15 estimate of the integral over [a, b] (sign follows b - a)
  T error;   // QUADPACK error estimate, >= 0 (NaN if f returned NaN)
  T resabs;  // K15 estimate of the integral of |f| over [a, b], >= 0
  T resasc;  // K15 estimate of the integral of |f - mean(f)| over [a, b], >= 0
};

template <class T>
struct integration_result {
  T value;          // estimate of the integral from a to b
  T error;          // estimate of |value - integral|: sum of the panel estimates
  int evaluations;  // number of calls of f
  int intervals;    // number of intervals of the final partition
  bool converged;   // error <= max(abs_tol, rel_tol * |value|) was reached
};

namespace detail {

// Makes a parameter a non-deduced context, so integrate(f, 0.0f, 1.0f, nullptr, 0, 1e-6, ...)
// deduces T = float from a and b alone (std::type_identity is C++20).
template <class T>
struct quadrature_identity {
  using type = T;
};
template <class T>
using quadrature_identity_t = typename quadrature_identity<T>::type;

// Gauss-Kronrod G7/K15 tables on [-1, 1], symmetric: a node x is used as +x and -x.
// Source: Piessens et al. 1983, QUADPACK dqk15 (arrays xgk, wgk, wg), rounded to 21 significant
// digits; checked against mpmath: K15 integrates x^k with relative error < 1e-26 for k <= 22,
// G7 < 1e-32 for k <= 13. Reusable by fixed composite rules. Used as a constexpr object
// (`constexpr gk15_table<T> table{};`), not through static members: a CUDA device function may not
// index a host array at run time, but it may index its own constexpr local.
template <class T>
struct gk15_table {
  // Kronrod abscissae, QUADPACK dqk15 xgk: xgk[1], xgk[3], xgk[5] are the Gauss abscissae,
  // the others the Kronrod additions; xgk[7] = 0 is the centre.
  T xgk[8] = {
      T(0.991455371120812639207),
      T(0.949107912342758524526),
      T(0.864864423359769072790),
      T(0.741531185599394439864),
      T(0.586087235467691130294),
      T(0.405845151377397166907),
      T(0.207784955007898467601),
      T(0.0),
  };
  // Kronrod weights, QUADPACK dqk15 wgk, one per entry of xgk (wgk[7] belongs to the centre).
  T wgk[8] = {
      T(0.0229353220105292249637),
      T(0.0630920926299785532907),
      T(0.104790010322250183840),
      T(0.140653259715525918745),
      T(0.169004726639267902827),
      T(0.190350578064785409913),
      T(0.204432940075298892414),
      T(0.209482141084727828013),
  };
  // Gauss weights, QUADPACK dqk15 wg: wg[j] belongs to xgk[2j+1] (j = 0..2), wg[3] to the centre.
  T wg[4] = {
      T(0.129484966168869693271),
      T(0.279705391489276667901),
      T(0.381830050505118944950),
      T(0.417959183673469387755),
  };
};

// Epsilon of the rule: eps of T, but not below double's, because the tables above are
// double-rounded (see the doc block on top).
template <class T>
SBRDF_FUNC T gk15_epsilon() {
  check_floating<T>();
  T e = detail::epsilon_v<T>;
  T ed = T(detail::epsilon_v<double>);
  return e > ed ? e : ed;
}

// One entry of integrate()'s interval list.
template <class T>
struct quadrature_interval {
  T a;
  T b;
  T value;
  T error;
};

// Neumaier's compensated sum, so a value summed over up to quadrature_capacity intervals keeps
// its rounding error at a few ulps instead of growing with the count.
template <class T>
struct compensated_sum {
  T sum = T(0);
  T carry = T(0);
  SBRDF_FUNC void add(T x) {
    T t = sum + x;
    bool sum_larger = std::fabs(sum) >= std::fabs(x);
    carry += sum_larger ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  SBRDF_FUNC T result() const { return sum + carry; }
};

}  // namespace detail

// One G7/K15 panel on [a, b] with the QUADPACK dqk15 error estimate (see the doc block on top).
// a > b gives a negative value for a positive f; a == b gives all zeros. Makes 15 calls of f;
// a non-finite value of f propagates into value and error.
template <class T, class F>
SBRDF_FUNC gk15_result<T> gauss_kronrod15(F&& f, T a, T b) {
  check_floating<T>();
  constexpr detail::gk15_table<T> table{};
  const T epmach = detail::gk15_epsilon<T>();
  const T uflow = detail::min_v<T>;

  // Written as half-sums, so a = -max, b = max does not overflow.
  const T centr = T(0.5) * a + T(0.5) * b;
  const T hlgth = T(0.5) * b - T(0.5) * a;
  const T dhlgth = std::fabs(hlgth);

  T fv1[7] = {};
  T fv2[7] = {};
  const T fc = static_cast<T>(f(centr));
  T resg = fc * table.wg[3];
  T resk = fc * table.wgk[7];
  T resabs = std::fabs(resk);
  for (int j = 0; j < 3; ++j) {  // Gauss abscissae, shared by both rules
    const int jtw = 2 * j + 1;
    const T absc = hlgth * table.xgk[jtw];
    const T fval1 = static_cast<T>(f(centr - absc));
    const T fval2 = static_cast<T>(f(centr + absc));
    fv1[jtw] = fval1;
    fv2[jtw] = fval2;
    const T fsum = fval1 + fval2;
    resg += table.wg[j] * fsum;
    resk += table.wgk[jtw] * fsum;
    resabs += table.wgk[jtw] * (std::fabs(fval1) + std::fabs(fval2));
  }
  for (int j = 0; j < 4; ++j) {  // Kronrod-only abscissae
    const int jtwm1 = 2 * j;
    const T absc = hlgth * table.xgk[jtwm1];
    const T fval1 = static_cast<T>(f(centr - absc));
    const T fval2 = static_cast<T>(f(centr + absc));
    fv1[jtwm1] = fval1;
    fv2[jtwm1] = fval2;
    const T fsum = fval1 + fval2;
    resk += table.wgk[jtwm1] * fsum;
    resabs += table.wgk[jtwm1] * (std::fabs(fval1) + std::fabs(fval2));
  }
  const T reskh = resk * T(0.5);  // mean of f on the panel: K/(2h) in the notation above
  T resasc = table.wgk[7] * std::fabs(fc - reskh);
  for (int j = 0; j < 7; ++j) {
    resasc += table.wgk[j] * (std::fabs(fv1[j] - reskh) + std::fabs(fv2[j] - reskh));
  }

  gk15_result<T> r;
  r.value = resk * hlgth;
  r.resabs = resabs * dhlgth;
  r.resasc = resasc * dhlgth;
  T abserr = std::fabs((resk - resg) * hlgth);
  if (r.resasc > T(0)) {  // resasc >= 0: the same test as QUADPACK's resasc != 0
    // 200 and the power 1.5 are QUADPACK's empirical constants; x^1.5 = x sqrt(x).
    const T ratio = T(200) * abserr / r.resasc;
    const T scale = ratio * std::sqrt(ratio);
    abserr = r.resasc * (scale < T(1) ? scale : T(1));
  }
  // The rounding-level floor; skipped where 50 eps resabs would underflow.
  if (r.resabs > uflow / (T(50) * epmach)) {
    const T floor_err = T(50) * epmach * r.resabs;
    abserr = floor_err > abserr ? floor_err : abserr;
  }
  r.error = abserr;
  return r;
}

// Globally adaptive Gauss-Kronrod integration of f from a to b (see the doc block on top).
// points[0..npoints-1] are breakpoints (discontinuities, peaks, kinks): any order, duplicates
// allowed; those not strictly inside (min(a,b), max(a,b)) are ignored; points may be nullptr
// when npoints == 0. The initial panels are always evaluated; max_intervals (clamped to
// quadrature_capacity) only limits bisection. T is deduced from a and b alone.
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate(F&& f, T a, T b,
                                           const detail::quadrature_identity_t<T>* points,
                                           int npoints, detail::quadrature_identity_t<T> abs_tol,
                                           detail::quadrature_identity_t<T> rel_tol,
                                           int max_intervals) {
  check_floating<T>();
  const T inf = detail::infinity_v<T>;
  const T nan = detail::quiet_nan_v<T>;
  const T eps = detail::epsilon_v<T>;  // of T: bisection is about representable points
  const T uflow = detail::min_v<T>;

  integration_result<T> res;
  res.value = nan;
  res.error = inf;
  res.evaluations = 0;
  res.intervals = 0;
  res.converged = false;

  if (!detail::is_finite(a) || !detail::is_finite(b)) {
    return res;
  }
  if (!(a < b) && !(b < a)) {  // a == b, written without == (-Wfloat-equal)
    res.value = T(0);
    res.error = T(0);
    res.converged = true;
    return res;
  }
  const bool reversed = a > b;
  const T lo = reversed ? b : a;
  const T hi = reversed ? a : b;

  detail::quadrature_interval<T> iv[quadrature_capacity];

  // Distinct interior breakpoints, insertion-sorted into iv[].b (no second array).
  int m = 0;
  for (int i = 0; i < npoints && points != nullptr; ++i) {
    const T p = points[i];
    if (!detail::is_finite(p) || !(p > lo && p < hi)) {  // drops NaN (also under -ffast-math)
      continue;
    }
    int k = m;
    while (k > 0 && iv[k - 1].b > p) {
      --k;
    }
    if (k > 0 && !(iv[k - 1].b < p)) {
      continue;  // duplicate: the loop left iv[k - 1].b <= p, so not < means ==
    }
    if (m == quadrature_capacity - 1) {
      return res;  // more panels than the array holds
    }
    for (int j = m; j > k; --j) {
      iv[j].b = iv[j - 1].b;
    }
    iv[k].b = p;
    ++m;
  }
  iv[m].b = hi;  // closes the partition
  int n = m + 1;

  // Initial panels.
  for (int i = 0; i < n; ++i) {
    iv[i].a = i == 0 ? lo : iv[i - 1].b;
    const gk15_result<T> g = gauss_kronrod15(f, iv[i].a, iv[i].b);
    res.evaluations += 15;
    iv[i].value = g.value;
    iv[i].error = g.error;
  }

  const int limit = max_intervals < quadrature_capacity ? max_intervals : quadrature_capacity;
  for (;;) {
    // One pass: totals, the interval of largest error, and the non-finite check.
    detail::compensated_sum<T> value_sum;
    T error_sum = T(0);
    int worst = 0;
    bool finite = true;
    for (int i = 0; i < n; ++i) {
      value_sum.add(iv[i].value);
      error_sum += iv[i].error;
      finite = finite && detail::is_finite(iv[i].value) && detail::is_finite(iv[i].error);
      worst = iv[i].error > iv[worst].error ? i : worst;
    }
    res.value = reversed ? -value_sum.result() : value_sum.result();
    // Finite panels can still sum to an overflow; that is no result either.
    finite = finite && detail::is_finite(res.value) && detail::is_finite(error_sum);
    res.error = finite ? error_sum : inf;
    res.intervals = n;
    if (!finite) {
      return res;  // converged stays false
    }
    const T tol_rel = rel_tol * std::fabs(res.value);
    const T tol = abs_tol > tol_rel ? abs_tol : tol_rel;
    if (res.error <= tol) {
      res.converged = true;
      return res;
    }
    if (n >= limit) {
      return res;
    }
    const T a1 = iv[worst].a;
    const T b2 = iv[worst].b;
    const T mid = T(0.5) * a1 + T(0.5) * b2;
    // dqage's test: the interval spans only ~100 representable numbers around its midpoint, so
    // the nodes of its halves would collide.
    const T span = std::fabs(a1) > std::fabs(b2) ? std::fabs(a1) : std::fabs(b2);
    if (span <= (T(1) + T(100) * eps) * (std::fabs(mid) + T(1000) * uflow)) {
      return res;
    }
    const gk15_result<T> left = gauss_kronrod15(f, a1, mid);
    const gk15_result<T> right = gauss_kronrod15(f, mid, b2);
    res.evaluations += 30;
    iv[worst].b = mid;
    iv[worst].value = left.value;
    iv[worst].error = left.error;
    iv[n].a = mid;
    iv[n].b = b2;
    iv[n].value = right.value;
    iv[n].error = right.error;
    ++n;
  }
}

// integrate() without breakpoints.
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate(F&& f, T a, T b,
                                           detail::quadrature_identity_t<T> abs_tol,
                                           detail::quadrature_identity_t<T> rel_tol,
                                           int max_intervals) {
  check_floating<T>();
  return integrate(f, a, b, static_cast<const T*>(nullptr), 0, abs_tol, rel_tol, max_intervals);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
