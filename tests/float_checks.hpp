#pragma once
// Value checks that mean the same in an IEEE build and in the -ffast-math builds of the edge and
// contract tests (tests/fast_math): there GCC and Clang fold std::isnan and std::isfinite to
// constants and may evaluate `NaN == 0` as true, so a check written with them could not fail.
// These read the bit pattern through the library's detail::classify_bits, which the test
// "edges: classify_bits ..." (test_edges.cpp) checks on constructed bit patterns in both builds.
#include <schlickbrdf/detail/float_bits.hpp>

namespace sbrdf_test {

template <class T>
bool is_nan(T x) {
  return schlickbrdf::detail::is_nan(x);
}

template <class T>
bool is_finite(T x) {
  return schlickbrdf::detail::is_finite(x);
}

// x > 0, false for NaN.
template <class T>
bool positive(T x) {
  return !is_nan(x) && x > T(0);
}

// a == b for numbers, and both NaN counts as the same (a bitwise comparison would tell NaN
// payloads apart); false when only one is NaN.
template <class T>
bool same(T a, T b) {
  if (is_nan(a) || is_nan(b)) return is_nan(a) && is_nan(b);
  return a == b;
}

// Finite and >= 0.
template <class T>
bool finite_nonnegative(T x) {
  return is_finite(x) && x >= T(0);
}

}  // namespace sbrdf_test
