#pragma once
// Adaptive Gauss-Kronrod quadrature on a finite interval, the reference integrator of schlickbrdf.
//
// Piessens, de Doncker-Kapenga, Ueberhuber, Kahaner 1983, "QUADPACK: A Subroutine Package for
// Automatic Integration" (routines dqk15, dqage/QAG, dqagse/QAGS, dqagpe/QAGP, dqelg, dqpsrt);
// Wynn 1956, "On a device for computing the e_m(S_n) transformation" (detail/epsilon_extrapolation.hpp).
// C++-only: no GLSL twin.
//
// What it is
//   gauss_kronrod15(f, a, b): one panel of the 7-point Gauss rule G and its 15-point Kronrod
//   extension K (QUADPACK dqk15 tables). K is exact for polynomials of degree <= 22, G for
//   degree <= 13; the value returned is K.
//   integrate(f, a, b, points, npoints, abs_tol, rel_tol, max_intervals, mode): globally adaptive:
//   start from [a, b] split at the breakpoints, then always bisect the interval with the largest
//   error estimate. mode = quadrature_mode::extrapolate (the default) is QAGS / QAGP: once the
//   smallest intervals carry the largest errors (an endpoint singularity), Wynn's epsilon
//   algorithm extrapolates the sequence of partition sums, level by level; x^-0.95 on [0, 1]
//   takes 165 evaluations to 3.5e-13 (plain bisection: 13,605, and its estimate half the true
//   error). mode = quadrature_mode::adaptive is QAG / QAGP, plain bisection; energy.hpp and
//   conversion.hpp use it (smooth integrands split at the lobe's scales).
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
// What extrapolate adds to QUADPACK's QAGS (each measured on the battery, docs/quadrature.md):
//   - it extrapolates only towards an end of the initial partition (a, b, a breakpoint); with
//     the singularity inside an initial interval the epsilon table can agree on a wrong limit
//     (log|x - 0.7|: 2.4e-14 claimed, 9.5e-13 true), and plain bisection takes over;
//   - each panel's estimate is at least the rounding of its nodes, 4 resasc r^(4/3) with
//     r = eps max(|a|, |b|) / h (h the half-width; see extrapolation_panel), which QUADPACK's
//     floor does not cover: a peak of width 4^-15 at pi/4 then says "not converged, roundoff"
//     instead of claiming 3e-10 with 5e-9 true;
//   - an extrapolated limit must also agree with the previous one, and a partition sum that
//     missed the tolerance reports at least its distance from the extrapolated value;
//   - roundoff (QUADPACK's ier 2, its extrapolation's ier 4 and roundoff in the limit) is
//     reported in integration_result::roundoff, and such a result is never converged; an
//     extrapolated one adds its distance from the previous limit to its estimate.
//   On the battery's 320 runs: the estimate bounds the true error in every run whose features a
//   node saw (313 of 320 in all; the other 7 are peaks no node came near; scipy's QAGS: 287).
//
// Guarantees
//   - No heap allocation and no exceptions: intervals live in arrays of quadrature_capacity
//     entries on the stack (extrapolate mode: about 49 KiB for double, 89 KiB for long double;
//     adaptive: about 40 and 80 KiB).
//   - converged == true means the error estimate is <= max(abs_tol, rel_tol * |value|).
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
//     integrands once panels resolve them and, in extrapolate mode, for endpoint singularities,
//     but a feature narrower than the node spacing is invisible: x^(10^6) on
//     [0, 1] gives value 0 with error 0 and converged == true, because every node of [0, 1] sees
//     a value that underflows. Give breakpoints at the feature (e.g. 1 - 10^-k, k = 1..7) or
//     substitute a variable that makes it smooth (docs/quadrature.md).
//   - The floor covers rounding of f's values, not of its arguments: a node is rounded by up
//     to eps/2 relative, which an integrand of conditioning kappa = |x f'(x)/f(x)| turns into a
//     kappa eps/2 relative error of f that no estimate sees. x^n near x = 1 has kappa = n, so in
//     x it carries about 0.1 n eps of unreported error (observed up to 0.21 n eps); written in
//     t = 1 - x, where points are dense at the peak, it integrates to rounding level.
//   - adaptive mode has no roundoff detection and no extrapolation: a tolerance below the
//     50 eps floor, or a non-integrable singularity, bisects until the interval limit (at most
//     30 * quadrature_capacity evaluations) and reports converged == false; its estimate is
//     optimistic for strong endpoint singularities (x^-0.95: half the true error). extrapolate
//     mode flags the first case as roundoff at once and stops the second with a flag.
//   - Finite limits only; at most quadrature_capacity - 1 distinct interior breakpoints.
//   - The interval search is linear, so the bookkeeping is O(intervals^2); with at most
//     quadrature_capacity intervals it is small next to 15 evaluations per panel.

#include <cmath>
#include <initializer_list>
#include <limits>

#include "common.hpp"
#include "detail/epsilon_extrapolation.hpp"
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
  T error;          // estimate of |value - integral| (see the doc block on top)
  int evaluations;  // number of calls of f
  int intervals;    // number of intervals of the final partition
  bool converged;   // error <= max(abs_tol, rel_tol * |value|) was reached
  bool roundoff;    // rounding limited the accuracy (QUADPACK's ier = 2): converged is false
  bool extrapolated;  // value and error come from the epsilon extrapolation (mode extrapolate)
};

// How integrate() refines: `adaptive` is QUADPACK's QAG / QAGP (bisect the panel of largest
// error until the summed estimate meets the tolerance); `extrapolate` is QAGS / QAGP with Wynn's
// epsilon algorithm over the sequence of partition sums, for integrands with endpoint or interior
// singularities, and the default.
enum class quadrature_mode { adaptive, extrapolate };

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

namespace detail {

// The distinct finite breakpoints strictly inside (lo, hi), sorted, into out[0..]: their count,
// or -1 when there are more than `capacity` of them.
template <class T>
SBRDF_FUNC int sorted_breakpoints(T lo, T hi, const T* points, int npoints, T* out, int capacity) {
  int m = 0;
  for (int i = 0; i < npoints && points != nullptr; ++i) {
    const T p = points[i];
    if (!detail::is_finite(p) || !(p > lo && p < hi)) {  // drops NaN (also under -ffast-math)
      continue;
    }
    int k = m;
    while (k > 0 && out[k - 1] > p) {
      --k;
    }
    if (k > 0 && !(out[k - 1] < p)) {
      continue;  // duplicate: the loop left out[k - 1] <= p, so not < means ==
    }
    if (m == capacity) {
      return -1;
    }
    for (int j = m; j > k; --j) {
      out[j] = out[j - 1];
    }
    out[k] = p;
    ++m;
  }
  return m;
}

// The result before any evaluation: NaN, infinite error, nothing converged.
template <class T>
SBRDF_FUNC integration_result<T> unfinished_result() {
  integration_result<T> res;
  res.value = detail::quiet_nan_v<T>;
  res.error = detail::infinity_v<T>;
  res.evaluations = 0;
  res.intervals = 0;
  res.converged = false;
  res.roundoff = false;
  res.extrapolated = false;
  return res;
}

// dqage's test: an interval [a1, b2] with midpoint mid spans only ~100 representable numbers,
// so the nodes of its halves would collide.
template <class T>
SBRDF_FUNC bool too_narrow(T a1, T b2, T mid) {
  const T eps = detail::epsilon_v<T>;
  const T span = std::fabs(a1) > std::fabs(b2) ? std::fabs(a1) : std::fabs(b2);
  return span <= (T(1) + T(100) * eps) * (std::fabs(mid) + T(1000) * detail::min_v<T>);
}

// QAG / QAGP (quadrature_mode::adaptive) on lo < hi, after integrate()'s argument checks.
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate_adaptive(F&& f, T lo, T hi, bool reversed, const T* points, int npoints,
                                                    T abs_tol, T rel_tol, int max_intervals) {
  const T inf = detail::infinity_v<T>;
  integration_result<T> res = unfinished_result<T>();

  detail::quadrature_interval<T> iv[quadrature_capacity];
  // Distinct interior breakpoints, sorted into iv[].b.
  T ends[quadrature_capacity];
  const int m = sorted_breakpoints(lo, hi, points, npoints, ends, quadrature_capacity - 1);
  if (m < 0) {
    return res;  // more panels than the array holds
  }
  for (int i = 0; i < m; ++i) {
    iv[i].b = ends[i];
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
    if (too_narrow(a1, b2, mid)) {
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


// The workspace of integrate_extrapolated: QUADPACK's arrays, 1-based (entry 0 unused).
template <class T>
struct extrapolation_workspace {
  T alist[quadrature_capacity + 1];
  T blist[quadrature_capacity + 1];
  T rlist[quadrature_capacity + 1];
  T elist[quadrature_capacity + 1];
  int iord[quadrature_capacity + 1];
  int level[quadrature_capacity + 1];
};

// One G7/K15 panel for integrate_extrapolated, its estimate raised to the rounding of its
// nodes. Beyond QUADPACK, whose floor (50 eps resabs) covers the rounding of f's values only: a
// node is computed from the panel's centre, off by up to eps |centre| / 2, which f turns into an
// error of about that times |f'|, and f varies over the panel by at least resasc / h (resasc is
// the panel's integral of |f - mean f|, h its half-width). The worst case, resasc r with
// r = eps max(|a|, |b|) / h, overstates it by far where r is small (the nodes' errors are
// independent and partly cancel), so the floor is 4 resasc r^(4/3): calibrated on the peaks of the
// battery (docs/quadrature.md), where the true error was 1/40 of resasc r at r = 1.7e-6
// (a peak of width 4^-15 at pi/4), 1/500 at r = 1.7e-9 (4^-10) and under 1/3000 at r = 5.5e-13
// (a smooth lobe 8e-4 wide next to u = 1). It matters only where a panel is a few million
// representable numbers wide or less: the 4^-15 peak was claimed to 3e-10 at rel_tol 1e-10 with a
// true error of 5e-9, and now reports roundoff, not converged.
template <class T, class F>
SBRDF_FUNC gk15_result<T> extrapolation_panel(F&& f, T a, T b) {
  gk15_result<T> g = gauss_kronrod15(f, a, b);
  const T h = T(0.5) * std::fabs(b - a);
  const T reach = std::fabs(a) > std::fabs(b) ? std::fabs(a) : std::fabs(b);
  const T r = gk15_epsilon<T>() * reach / h;  // a node's rounding relative to the half-width
  // 4 and the power 4/3: the calibration above (an estimate of the same kind as QUADPACK's
  // 200 and 1.5, not a bound).
  const T nodes = T(4) * g.resasc * r * std::cbrt(r);
  g.error = nodes > g.error ? nodes : g.error;
  return g;
}

// Whether [a1, b1] has an end among ends[0..nint] (sorted): a binary search for each end.
template <class T>
SBRDF_FUNC bool touches_initial_end(T a1, T b1, const T* ends, int nint) {
  for (const T x : {a1, b1}) {
    int lo = 0, hi = nint;
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (ends[mid] < x) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (!(ends[lo] < x) && !(ends[lo] > x)) {
      return true;
    }
  }
  return false;
}

// QAGS / QAGP (quadrature_mode::extrapolate) on lo < hi, after integrate()'s argument checks:
// QUADPACK dqagpe (dqagse with the caller's breakpoints; the "small" intervals are those of the
// deepest bisection level, levmax) on the G7/K15 panel, with the same stopping tests and flags.
// The numbered comments are QUADPACK's labels.
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate_extrapolated(F&& f, T lo, T hi, bool reversed, const T* points,
                                                        int npoints, T abs_tol, T rel_tol, int max_intervals) {
  const T epmach = gk15_epsilon<T>();
  const T oflow = detail::max_v<T>;
  integration_result<T> res = unfinished_result<T>();

  extrapolation_workspace<T> w;
  T* alist = w.alist;
  T* blist = w.blist;
  T* rlist = w.rlist;
  T* elist = w.elist;
  int* iord = w.iord;
  int* level = w.level;

  // The initial partition [lo, breakpoints..., hi] into blist[1..nint].
  const int m = sorted_breakpoints(lo, hi, points, npoints, blist + 1, quadrature_capacity - 1);
  if (m < 0) {
    return res;
  }
  const int nint = m + 1;
  blist[nint] = hi;
  const int limit = max_intervals < quadrature_capacity ? (max_intervals > nint ? max_intervals : nint) : quadrature_capacity;

  // The ends of the initial intervals, sorted: lo, the breakpoints, hi.
  T initial_ends[quadrature_capacity + 1];
  initial_ends[0] = lo;
  for (int i = 1; i <= nint; ++i) {
    initial_ends[i] = blist[i];
  }
  // First approximations, one panel per initial interval.
  T result = T(0);
  T abserr = T(0);
  T resabs = T(0);
  bool finite = true;
  bool whole_panel_error[quadrature_capacity + 1] = {};  // QUADPACK's ndin
  for (int i = 1; i <= nint; ++i) {
    alist[i] = i == 1 ? lo : blist[i - 1];
    const gk15_result<T> g = extrapolation_panel(f, alist[i], blist[i]);
    res.evaluations += 15;
    finite = finite && detail::is_finite(g.value) && detail::is_finite(g.error);
    abserr += g.error;
    result += g.value;
    // An estimate equal to the panel's integral of |f - mean| is no information: the interval gets
    // the total estimate instead (dqagpe).
    whole_panel_error[i] = !(g.error < g.resasc) && !(g.error > g.resasc) && g.error > T(0);
    resabs += g.resabs;
    level[i] = 0;
    elist[i] = g.error;
    rlist[i] = g.value;
    iord[i] = i;
  }
  res.intervals = nint;
  if (!finite || !detail::is_finite(result) || !detail::is_finite(abserr)) {
    res.value = reversed ? -result : result;
    return res;
  }
  T errsum = T(0);
  for (int i = 1; i <= nint; ++i) {
    if (whole_panel_error[i]) {
      elist[i] = abserr;
    }
    errsum += elist[i];
  }
  T dres = std::fabs(result);
  T errbnd = abs_tol > rel_tol * dres ? abs_tol : rel_tol * dres;
  int ier = 0;
  if (abserr <= T(100) * epmach * resabs && abserr > errbnd) {
    ier = 2;  // the first panels already sit at the rounding level above the tolerance
  }
  // iord: the initial intervals in decreasing order of error.
  for (int i = 1; i < nint; ++i) {
    int jlow = i;
    for (int j = i + 1; j <= nint; ++j) {
      if (elist[iord[j]] > elist[iord[jlow]]) {
        jlow = j;
      }
    }
    const int tmp = iord[i];
    iord[i] = iord[jlow];
    iord[jlow] = tmp;
  }
  if (limit < nint + 1) {
    ier = 1;
  }
  if (ier != 0 || abserr <= errbnd) {
    res.value = reversed ? -result : result;
    res.error = abserr;
    res.roundoff = ier == 2;
    res.converged = abserr <= errbnd && !res.roundoff;
    return res;
  }

  // Initialization of the extrapolation.
  epsilon_table<T> table;
  table.n = 1;
  table.epstab[1] = result;
  int maxerr = iord[1];
  T errmax = elist[maxerr];
  T area = result;
  int nrmax = 1;
  int ktmin = 0;
  bool extrap = false;
  bool noext = false;
  T erlarg = errsum;
  T ertest = errbnd;
  int levmax = 1;
  int iroff1 = 0, iroff2 = 0, iroff3 = 0;
  int ierro = 0;
  abserr = oflow;
  T correc = T(0);
  T confirmed = oflow;  // the reported error of the extrapolated result (see below)
  T previous_reseps = T(0);
  bool have_previous = false;
  const int ksgn = dres >= (T(1) - T(50) * epmach) * resabs ? 1 : -1;
  bool use_sum = false;  // QUADPACK's label 190: the result is the sum over the partition
  int last = nint;

  for (last = nint + 1; last <= limit; ++last) {
    // Bisect the interval with the nrmax-th largest error estimate.
    const int levcur = level[maxerr] + 1;
    const T a1 = alist[maxerr];
    const T b1 = T(0.5) * alist[maxerr] + T(0.5) * blist[maxerr];
    const T a2 = b1;
    const T b2 = blist[maxerr];
    const T erlast = errmax;
    const gk15_result<T> g1 = extrapolation_panel(f, a1, b1);
    const gk15_result<T> g2 = extrapolation_panel(f, a2, b2);
    res.evaluations += 30;
    if (!detail::is_finite(g1.value) || !detail::is_finite(g1.error) || !detail::is_finite(g2.value) ||
        !detail::is_finite(g2.error)) {
      res.value = reversed ? -(area + g1.value + g2.value - rlist[maxerr]) : area + g1.value + g2.value - rlist[maxerr];
      res.intervals = last;
      return res;
    }
    const T area12 = g1.value + g2.value;
    const T erro12 = g1.error + g2.error;
    errsum = errsum + erro12 - errmax;
    area = area + area12 - rlist[maxerr];
    // Rounding: the halves did not improve on their parent (QUADPACK's iroff counters; 1e-5 and
    // 0.99 are its constants).
    if (!(g1.resasc <= g1.error) && !(g2.resasc <= g2.error)) {
      if (std::fabs(rlist[maxerr] - area12) <= T(1e-5) * std::fabs(area12) && erro12 >= T(0.99) * errmax) {
        if (extrap) {
          ++iroff2;
        } else {
          ++iroff1;
        }
      }
      if (last > 10 && erro12 > errmax) {
        ++iroff3;
      }
    }
    level[maxerr] = levcur;
    level[last] = levcur;
    rlist[maxerr] = g1.value;
    rlist[last] = g2.value;
    errbnd = abs_tol > rel_tol * std::fabs(area) ? abs_tol : rel_tol * std::fabs(area);
    if (iroff1 + iroff2 >= 10 || iroff3 >= 20) {
      ier = 2;
    }
    if (iroff2 >= 5) {
      ierro = 3;
    }
    if (last == limit) {
      ier = 1;
    }
    if (too_narrow(a1, b2, a2)) {
      ier = 4;
    }
    // Append the new intervals: the one of larger error stays at maxerr.
    if (g2.error > g1.error) {
      alist[maxerr] = a2;
      alist[last] = a1;
      blist[last] = b1;
      rlist[maxerr] = g2.value;
      rlist[last] = g1.value;
      elist[maxerr] = g2.error;
      elist[last] = g1.error;
    } else {
      alist[last] = a2;
      blist[maxerr] = b1;
      blist[last] = b2;
      elist[maxerr] = g1.error;
      elist[last] = g2.error;
    }
    sort_errors(limit, last, maxerr, errmax, elist, iord, nrmax);
    if (errsum <= errbnd) {
      use_sum = true;  // 190
      break;
    }
    if (ier != 0) {
      break;  // 170
    }
    if (noext) {
      continue;
    }
    erlarg = erlarg - erlast;
    if (levcur + 1 <= levmax) {
      erlarg = erlarg + erro12;
    }
    if (!extrap) {
      // Is the interval to bisect next one of the smallest?
      if (level[maxerr] + 1 <= levmax) {
        continue;
      }
      extrap = true;
      nrmax = 2;
    }
    bool bisect_large = false;
    if (ierro != 3 && erlarg > ertest) {
      // 120: the smallest intervals have the largest errors. Before bisecting, decrease the sum of
      // the errors over the larger intervals (erlarg) and extrapolate.
      const int jupbnd = last > 2 + limit / 2 ? limit + 3 - last : last;
      for (int k = nrmax; k <= jupbnd; ++k) {
        maxerr = iord[nrmax];
        errmax = elist[maxerr];
        if (level[maxerr] + 1 <= levmax) {
          bisect_large = true;
          break;
        }
        ++nrmax;
      }
    }
    if (bisect_large) {
      continue;  // 160
    }
    // Beyond QUADPACK: extrapolate only towards a singularity at an end of the initial partition
    // (a, b or a breakpoint), the case the epsilon algorithm's model of the partition sums fits.
    // When the interval of the largest error (iord[1], one of the smallest) sits inside an initial interval (a
    // singularity or peak there, without a breakpoint), the sums need not converge in that
    // pattern and the epsilon table can agree on a wrong limit (log|x - 0.7| on [0, 1]: two
    // limits within 1e-14 of each other, 9.5e-13 from the integral); plain bisection (QAG)
    // takes over, whose estimate stays honest there.
    if (!touches_initial_end(alist[iord[1]], blist[iord[1]], initial_ends, nint)) {
      noext = true;
      maxerr = iord[1];
      errmax = elist[maxerr];
      nrmax = 1;
      continue;
    }
    // 140: extrapolate.
    ++table.n;
    table.epstab[table.n] = area;
    if (table.n > 2) {
      T reseps = T(0);
      T abseps = T(0);
      wynn_epsilon(table, epmach, reseps, abseps);
      ++ktmin;
      if (ktmin > 5 && abserr < T(1e-3) * errsum) {
        ier = 5;  // no progress in the extrapolation
      }
      // Beyond QUADPACK: a limit is only as good as its agreement with the previous
      // extrapolation. dqelg's estimate alone can claim rounding level from a short sequence
      // whose entries happen to agree (log|x - 0.7| at rel_tol 1e-6: 2.4e-14 claimed, 9.5e-13
      // true), so the reported error is at least the distance between the last two limits.
      const T agreement = have_previous ? std::fabs(reseps - previous_reseps) : oflow;
      previous_reseps = reseps;
      have_previous = true;
      if (abseps < abserr) {
        ktmin = 0;
        abserr = abseps;
        result = reseps;
        correc = erlarg;
        confirmed = abseps > agreement ? abseps : agreement;
        ertest = abs_tol > rel_tol * std::fabs(reseps) ? abs_tol : rel_tol * std::fabs(reseps);
        if (confirmed < ertest) {
          break;  // 170
        }
      }
      // 150: prepare the bisection of the smallest interval.
      if (table.n == 1) {
        noext = true;
      }
      if (ier >= 5) {
        break;  // 170
      }
    }
    // 155
    maxerr = iord[1];
    errmax = elist[maxerr];
    nrmax = 1;
    extrap = false;
    ++levmax;
    erlarg = errsum;
  }
  if (last > limit) {
    last = limit;
  }
  res.intervals = last;

  // 170: the final result and error.
  if (!use_sum) {
    bool test_divergence = true;  // 180
    if (!(abserr < oflow)) {
      use_sum = true;  // never extrapolated: 190
    } else if (ier + ierro != 0) {
      if (ierro == 3) {
        abserr += correc;
      }
      if (ier == 0) {
        ier = 3;
      }
      const bool nonzero = (result > T(0) || result < T(0)) && (area > T(0) || area < T(0));
      if (nonzero) {
        use_sum = abserr / std::fabs(result) > errsum / std::fabs(area);  // 175
      } else if (abserr > errsum) {
        use_sum = true;
      } else if (!(area > T(0) || area < T(0))) {
        test_divergence = false;  // 210
      }
    }
    if (!use_sum) {
      res.extrapolated = true;
      abserr = abserr > confirmed ? abserr : confirmed;
      const T larger = std::fabs(result) > std::fabs(area) ? std::fabs(result) : std::fabs(area);
      if (test_divergence && !(ksgn == -1 && larger <= resabs * T(0.01))) {
        // 180: extrapolated and summed values far apart, or the error above the sum itself.
        if (T(0.01) > result / area || result / area > T(100) || errsum > std::fabs(area)) {
          ier = 6;
        }
      }
    }
  }
  if (use_sum) {
    const bool had_limit = abserr < oflow;  // an extrapolated value exists
    const T extrapolated = result;
    compensated_sum<T> sum;
    for (int k = 1; k <= last; ++k) {
      sum.add(rlist[k]);
    }
    result = sum.result();
    abserr = errsum;
    // Beyond QUADPACK: a sum that did not meet the tolerance next to an extrapolated value is
    // off by at least half their distance; the panel estimates of a singular integrand can say
    // less (x^-0.99 at the interval limit: 7.7e-3 summed, 9.2e-2 true).
    if (ier != 0 && had_limit) {
      const T apart = std::fabs(result - extrapolated);
      abserr = abserr > apart ? abserr : apart;
    }
  }
  res.value = reversed ? -result : result;
  // QUADPACK's ier after its final decrement: 0 success, 1 limit, 2 roundoff, 3 bad integrand
  // (too narrow), 4 extrapolation roundoff / no convergence, 5 divergent. Rounding detected in
  // the bisection (ier 2) or in the extrapolation that gave the value (ierro 3, ier 5) means the
  // estimate is at the noise level: never converged then.
  res.roundoff = ier == 2 || ier == 5 || (ierro == 3 && !use_sum);
  if (res.roundoff && res.extrapolated) {
    // Beyond QUADPACK: an extrapolation stopped by rounding has an estimate at the noise level
    // (x^-0.9 log(1/x) asked for 1e-14 relative: 1.5e-12 estimated, 4.2e-12 true); the last
    // limit the table gave is as good a value as the chosen one, so their distance is added.
    const T apart = have_previous ? std::fabs(result - previous_reseps) : T(0);
    abserr = abserr + apart;
  }
  res.error = abserr;
  const T tol = abs_tol > rel_tol * std::fabs(result) ? abs_tol : rel_tol * std::fabs(result);
  res.converged = ier == 0 && abserr <= tol && !res.roundoff;
  return res;
}

}  // namespace detail

// Globally adaptive Gauss-Kronrod integration of f from a to b (see the doc block on top).
// points[0..npoints-1] are breakpoints (discontinuities, peaks, kinks): any order, duplicates
// allowed; those not strictly inside (min(a,b), max(a,b)) are ignored; points may be nullptr
// when npoints == 0. The initial panels are always evaluated; max_intervals (clamped to
// quadrature_capacity) only limits bisection. T is deduced from a and b alone. mode: see
// quadrature_mode (extrapolate unless told otherwise).
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate(F&& f, T a, T b,
                                           const detail::quadrature_identity_t<T>* points,
                                           int npoints, detail::quadrature_identity_t<T> abs_tol,
                                           detail::quadrature_identity_t<T> rel_tol,
                                           int max_intervals, quadrature_mode mode = quadrature_mode::extrapolate) {
  check_floating<T>();
  integration_result<T> res = detail::unfinished_result<T>();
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
  return mode == quadrature_mode::adaptive
             ? detail::integrate_adaptive(f, lo, hi, reversed, points, npoints, abs_tol, rel_tol, max_intervals)
             : detail::integrate_extrapolated(f, lo, hi, reversed, points, npoints, abs_tol, rel_tol, max_intervals);
}

// integrate() without breakpoints.
template <class T, class F>
SBRDF_FUNC integration_result<T> integrate(F&& f, T a, T b,
                                           detail::quadrature_identity_t<T> abs_tol,
                                           detail::quadrature_identity_t<T> rel_tol,
                                           int max_intervals, quadrature_mode mode = quadrature_mode::extrapolate) {
  check_floating<T>();
  return integrate(f, a, b, static_cast<const T*>(nullptr), 0, abs_tol, rel_tol, max_intervals, mode);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
