#pragma once
// The bookkeeping of integrate()'s extrapolating mode (quadrature.hpp, quadrature_mode::extrapolate),
// apart from the integrator itself: Wynn's epsilon algorithm over the sequence of partition sums
// (QUADPACK dqelg) and the ordering of the intervals by error (QUADPACK dqpsrt). Translated line
// by line, 1-based as in QUADPACK. Piessens et al. 1983, "QUADPACK: A Subroutine Package for
// Automatic Integration"; Wynn 1956, "On a device for computing the e_m(S_n) transformation".

#include <cmath>

#include "../common.hpp"

#include "fp_push.hpp"

namespace schlickbrdf {
namespace detail {

// Wynn's epsilon algorithm, QUADPACK dqelg: given the sequence of partition sums
// epstab[1..n] (1-based, as in QUADPACK, so the translation can be checked line by line), it
// extends the epsilon table by one diagonal, returns the best limit in `result` and the error
// estimate of dqelg in `abserr` (the sum of the distances to the last three limits; +infinity, as
// QUADPACK's oflow, before there are three), and shortens the table when its entries agree to
// rounding. epmach is the rounding unit of the sums. res3la[1..3] and nres are its memory
// between calls.
template <class T>
struct epsilon_table {
  // QUADPACK's limexp: at most 50 elements; the table holds limexp + 2.
  static constexpr int limexp = 50;
  T epstab[limexp + 3] = {};
  T res3la[4] = {};
  int n = 0;     // elements (numrl2)
  int nres = 0;  // calls so far
};

template <class T>
SBRDF_FUNC void wynn_epsilon(epsilon_table<T>& t, T epmach, T& result, T& abserr) {
  const T oflow = detail::max_v<T>;
  T* e = t.epstab;
  int& n = t.n;
  ++t.nres;
  abserr = oflow;
  result = e[n];
  if (n >= 3) {
    e[n + 2] = e[n];
    const int newelm = (n - 1) / 2;
    e[n] = oflow;
    const int num = n;
    int k1 = n;
    bool done = false;
    for (int i = 1; i <= newelm && !done; ++i) {
      const int k2 = k1 - 1;
      const int k3 = k1 - 2;
      T res = e[k1 + 2];
      const T e0 = e[k3];
      const T e1 = e[k2];
      const T e2 = res;
      const T e1abs = std::fabs(e1);
      const T delta2 = e2 - e1;
      const T err2 = std::fabs(delta2);
      const T tol2 = (std::fabs(e2) > e1abs ? std::fabs(e2) : e1abs) * epmach;
      const T delta3 = e1 - e0;
      const T err3 = std::fabs(delta3);
      const T tol3 = (e1abs > std::fabs(e0) ? e1abs : std::fabs(e0)) * epmach;
      if (err2 <= tol2 && err3 <= tol3) {
        // e0, e1 and e2 are equal to within rounding: convergence is assumed.
        result = res;
        abserr = err2 + err3;
        const T floor_err = T(5) * epmach * std::fabs(result);
        abserr = abserr > floor_err ? abserr : floor_err;
        return;
      }
      const T e3 = e[k1];
      e[k1] = e1;
      const T delta1 = e1 - e3;
      const T err1 = std::fabs(delta1);
      const T tol1 = (e1abs > std::fabs(e3) ? e1abs : std::fabs(e3)) * epmach;
      if (err1 <= tol1 || err2 <= tol2 || err3 <= tol3) {
        n = i + i - 1;  // two elements agree to rounding: omit the rest of the table
        done = true;
        continue;
      }
      const T ss = T(1) / delta1 + T(1) / delta2 - T(1) / delta3;
      const T epsinf = std::fabs(ss * e1);
      // QUADPACK's test for irregular behaviour of the table (its constant 1e-4).
      if (!(epsinf > T(1e-4))) {
        n = i + i - 1;
        done = true;
        continue;
      }
      res = e1 + T(1) / ss;
      e[k1] = res;
      k1 -= 2;
      const T error = err2 + std::fabs(res - e2) + err3;
      if (!(error > abserr)) {
        abserr = error;
        result = res;
      }
    }
    // Shift the table (keep at most limexp elements).
    if (n == epsilon_table<T>::limexp) {
      n = 2 * (epsilon_table<T>::limexp / 2) - 1;
    }
    int ib = num % 2 == 0 ? 2 : 1;
    for (int i = 1; i <= newelm + 1; ++i) {
      e[ib] = e[ib + 2];
      ib += 2;
    }
    if (num != n) {
      int indx = num - n + 1;
      for (int i = 1; i <= n; ++i) {
        e[i] = e[indx];
        ++indx;
      }
    }
    if (t.nres < 4) {
      t.res3la[t.nres] = result;
      abserr = oflow;
    } else {
      abserr = std::fabs(result - t.res3la[3]) + std::fabs(result - t.res3la[2]) + std::fabs(result - t.res3la[1]);
      t.res3la[1] = t.res3la[2];
      t.res3la[2] = t.res3la[3];
      t.res3la[3] = result;
    }
  }
  const T floor_err = T(5) * epmach * std::fabs(result);
  abserr = abserr > floor_err ? abserr : floor_err;
}

// QUADPACK dqpsrt: keeps iord[1..] the indices of the intervals in decreasing order of error
// (only the first jupbn of them: intervals further down can never be bisected before the limit),
// after interval maxerr was bisected into maxerr and last; returns the next maxerr and errmax,
// the interval of the nrmax-th largest error. 1-based, as in QUADPACK.
template <class T>
SBRDF_FUNC void sort_errors(int limit, int last, int& maxerr, T& ermax, const T* elist, int* iord, int& nrmax) {
  if (last <= 2) {
    iord[1] = 1;
    iord[2] = 2;
  } else {
    const T errmax = elist[maxerr];
    // Move up the intervals of the failed extrapolation attempts (nrmax > 1) that now have a
    // smaller error than maxerr.
    const int ido = nrmax - 1;
    for (int i = 1; i <= ido; ++i) {
      const int isucc = iord[nrmax - 1];
      if (errmax <= elist[isucc]) {
        break;
      }
      iord[nrmax] = isucc;
      --nrmax;
    }
    const int jupbn = last > limit / 2 + 2 ? limit + 3 - last : last;
    const T errmin = elist[last];
    // Insert errmax top-down, then errmin bottom-up.
    const int jbnd = jupbn - 1;
    int i = nrmax + 1;
    for (; i <= jbnd; ++i) {
      const int isucc = iord[i];
      if (errmax >= elist[isucc]) {
        break;
      }
      iord[i - 1] = isucc;
    }
    if (i > jbnd) {
      iord[jbnd] = maxerr;
      iord[jupbn] = last;
    } else {
      iord[i - 1] = maxerr;
      int k = jbnd;
      bool placed = false;
      for (int j = i; j <= jbnd; ++j) {
        const int isucc = iord[k];
        if (errmin < elist[isucc]) {
          iord[k + 1] = last;
          placed = true;
          break;
        }
        iord[k + 1] = isucc;
        --k;
      }
      if (!placed) {
        iord[i] = last;
      }
    }
  }
  maxerr = iord[nrmax];
  ermax = elist[maxerr];
}

}  // namespace detail
}  // namespace schlickbrdf

#include "fp_pop.hpp"
