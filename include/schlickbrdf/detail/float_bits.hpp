#pragma once
// NaN and infinity tests that read the bit pattern, so they keep working where the compiler may
// assume that no NaN or infinity exists (-ffast-math, -ffinite-math-only: GCC and Clang then fold
// std::isnan(x) to false and may turn `x > 0 ? x : 0` into an instruction that passes NaN through).
// C++ only: the GLSL twins compare (a shader cannot be built with those flags; a driver without
// SignedZeroInfNanPreserve is the GPU's version of the problem, docs/edges.md).
//
// SBRDF_BIT_GUARDS (config.hpp) selects how the evaluation guards (saturate, the specularity
// clamps, above_horizon, ...) detect NaN and infinity:
//   0: IEEE comparisons (NaN compares false), the fastest and the form the GLSL twins use;
//   1: these bit tests in front of the comparisons, so the guards give the same answers under
//      -ffast-math (docs/edges.md, "Builds with -ffast-math").
// It is 1 when the compiler says it assumes finite math (__FAST_MATH__ or __FINITE_MATH_ONLY__,
// GCC and Clang), else 0; define it to 1 before the first include for another compiler in such a
// mode. Validation and the integrator's non-finite checks always use the bit tests (they are not
// in any hot loop). Translation units built with and without the flags may be mixed: both forms
// give the same answer for every input.
//
// Formats: IEEE binary32 and binary64 (float, double), x87 80-bit extended (long double on x86)
// and binary128 (long double on AArch64 Linux); a long double of another layout uses comparisons.

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "../config.hpp"

#include "fp_push.hpp"

// The bits of a float or double as an unsigned integer of its size: __builtin_bit_cast (GCC 11,
// Clang 9, nvcc), or std::memcpy where the compiler lacks it (both compile to a register move).
#if defined(__has_builtin)
#if __has_builtin(__builtin_bit_cast)
#define SBRDF_HAS_BUILTIN_BIT_CAST 1
#endif
#endif

namespace schlickbrdf {
namespace detail {

template <class U, class T>
SBRDF_FUNC U bits_of(T x) {
  static_assert(sizeof(U) == sizeof(T), "schlickbrdf: bits_of needs an unsigned type of the same size");
#if defined(SBRDF_HAS_BUILTIN_BIT_CAST)
  return __builtin_bit_cast(U, x);
#else
  U b;
  std::memcpy(&b, &x, sizeof b);
  return b;
#endif
}

// What the exponent and mantissa fields say: finite, infinite or NaN.
enum class float_class : int { finite = 0, infinite = 1, nan = 2 };

// float and double: the bits with the sign cleared compare like the magnitude, and the pattern of
// infinity (exponent all ones, mantissa 0) separates finite (below), infinite (equal) and NaN
// (above). One integer compare per test and no branch, so loops over the guards vectorize
// (a branchy classification on the loop-invariant n made GCC 12 give up on brdf_batch).
template <class T>
inline constexpr bool ieee_binary32_or_64 =
    (sizeof(T) == 4 && std::numeric_limits<T>::digits == 24) || (sizeof(T) == 8 && std::numeric_limits<T>::digits == 53);

template <class T>
SBRDF_FUNC auto ieee_magnitude(T x) {
  if constexpr (sizeof(T) == 4) {
    return bits_of<std::uint32_t>(x) & 0x7fffffffu;
  } else {
    return bits_of<std::uint64_t>(x) & 0x7fffffffffffffffu;
  }
}

template <class T>
SBRDF_FUNC auto ieee_infinity_bits() {
  if constexpr (sizeof(T) == 4) {
    return std::uint32_t{0x7f800000u};
  } else {
    return std::uint64_t{0x7ff0000000000000u};
  }
}

// Classification from the bits of x. The exponent field all ones marks infinity (mantissa 0) or
// NaN (mantissa != 0). x87 keeps an explicit integer bit (bit 63 of the mantissa), which is not
// part of that test.
template <class T>
SBRDF_FUNC float_class classify_bits(T x) {
  static_assert(std::is_floating_point<T>::value, "schlickbrdf: classify_bits needs a floating-point type");
  constexpr int digits = std::numeric_limits<T>::digits;
  if constexpr (ieee_binary32_or_64<T>) {
    const auto m = ieee_magnitude(x);
    const auto inf = ieee_infinity_bits<T>();
    return m < inf ? float_class::finite : (m == inf ? float_class::infinite : float_class::nan);
  } else if constexpr (digits == 64 && sizeof(T) >= 10) {
    // x87 extended, little endian: 64-bit mantissa, then 15-bit exponent and the sign.
    std::uint64_t mantissa;
    std::uint16_t top;
    std::memcpy(&mantissa, &x, sizeof mantissa);
    std::memcpy(&top, reinterpret_cast<const unsigned char*>(&x) + 8, sizeof top);
    if ((top & 0x7fffu) != 0x7fffu) return float_class::finite;
    return (mantissa & 0x7fffffffffffffffu) != 0u ? float_class::nan : float_class::infinite;
  } else if constexpr (digits == 113 && sizeof(T) == 16) {
    // binary128, little endian: the high word holds sign, 15-bit exponent and 48 mantissa bits.
    std::uint64_t lo, hi;
    std::memcpy(&lo, &x, sizeof lo);
    std::memcpy(&hi, reinterpret_cast<const unsigned char*>(&x) + 8, sizeof hi);
    if ((hi & 0x7fff000000000000u) != 0x7fff000000000000u) return float_class::finite;
    return ((hi & 0x0000ffffffffffffu) | lo) != 0u ? float_class::nan : float_class::infinite;
  } else {
    // Any other layout: IEEE comparisons (correct unless the compiler assumes finite math).
    const T m = std::numeric_limits<T>::max();
    if (x >= -m && x <= m) return float_class::finite;
    return x > m || x < -m ? float_class::infinite : float_class::nan;
  }
}

template <class T>
SBRDF_FUNC bool is_nan(T x) {
  if constexpr (ieee_binary32_or_64<T>) {
    return ieee_magnitude(x) > ieee_infinity_bits<T>();
  } else {
    return classify_bits(x) == float_class::nan;
  }
}

template <class T>
SBRDF_FUNC bool is_finite(T x) {
  if constexpr (ieee_binary32_or_64<T>) {
    return ieee_magnitude(x) < ieee_infinity_bits<T>();
  } else {
    return classify_bits(x) == float_class::finite;
  }
}

template <class T>
SBRDF_FUNC bool is_inf(T x) {
  if constexpr (ieee_binary32_or_64<T>) {
    return ieee_magnitude(x) == ieee_infinity_bits<T>();
  } else {
    return classify_bits(x) == float_class::infinite;
  }
}

// The tests the evaluation guards use: the bit tests above when SBRDF_BIT_GUARDS is 1, else the
// constant false, so an IEEE build keeps exactly its comparisons (and the GLSL twins' form). Only
// the std floating-point types are tested; other scalar types (the parity suite's intervals) are
// never built with the guards and always answer false.
inline constexpr bool bit_guards = SBRDF_BIT_GUARDS != 0;

template <class T>
SBRDF_FUNC bool guarded_nan(T x) {
  if constexpr (bit_guards && std::is_floating_point<T>::value) {
    return is_nan(x);
  } else {
    static_cast<void>(x);
    return false;
  }
}

// +-infinity under the bit guards: a finite-math compiler may fold `x < max ? x : max` to x,
// since every finite x satisfies it.
template <class T>
SBRDF_FUNC bool guarded_inf(T x) {
  if constexpr (bit_guards && std::is_floating_point<T>::value) {
    return is_inf(x);
  } else {
    static_cast<void>(x);
    return false;
  }
}

// NaN or +-infinity under the bit guards.
template <class T>
SBRDF_FUNC bool guarded_nonfinite(T x) {
  if constexpr (bit_guards && std::is_floating_point<T>::value) {
    return !is_finite(x);
  } else {
    static_cast<void>(x);
    return false;
  }
}

// x > t for a threshold t >= 0, false for NaN also under the bit guards. There, for float and
// double, one unsigned compare of the bit patterns: x > t >= 0 holds exactly when bits(x) lies in
// (bits(t), bits(+inf)], i.e. bits(x) - bits(t) - 1 < bits(+inf) - bits(t) with wrap-around
// (negative x and NaN have larger patterns). A separate NaN select on the loop-invariant n made
// GCC 12 keep a branch in brdf_batch, which then did not vectorize under -ffast-math.
// A subnormal x counts as 0 there, as the processor reads it once a -ffast-math link has set
// denormals-are-zero (crtfastmath.o): otherwise N.V = 5e-324 was "above the horizon" for the
// guard and 0 for the arithmetic that follows it.
template <class T>
SBRDF_FUNC bool greater_than(T x, T t) {
  if constexpr (bit_guards && std::is_floating_point<T>::value) {
    if constexpr (ieee_binary32_or_64<T>) {
      using U = decltype(ieee_infinity_bits<T>());
      const U bx = bits_of<U>(x);
      const U bt0 = bits_of<U>(t);
      const U below_normal = bits_of<U>(std::numeric_limits<T>::min()) - 1u;
      const U bt = bt0 > below_normal ? bt0 : below_normal;
      return bx - bt - 1u < ieee_infinity_bits<T>() - bt;
    } else {
      return x > t && !is_nan(x);
    }
  } else {
    return x > t;
  }
}

}  // namespace detail
}  // namespace schlickbrdf

#include "fp_pop.hpp"
