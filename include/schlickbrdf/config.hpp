#pragma once
// Configuration macros of schlickbrdf. Each may be defined by the user before the first include
// of any schlickbrdf header (or on the command line); README "Add it to your project" lists them.
//
// SBRDF_FUNC: the qualifier in front of every core function (lobes, normalizations, BRDFs,
// sampling, the integrator's panel rule). Default `inline`. A CUDA or HIP renderer defines
// `#define SBRDF_FUNC __host__ __device__ inline` so the same functions run in kernels
// (tests/cuda compiles every model's evaluation, normalization and sampling to PTX that way).
//
// SBRDF_BIT_GUARDS: how the evaluation guards detect NaN and infinity, 0 (IEEE comparisons) or
// 1 (bit-pattern tests that survive -ffast-math); the default follows the compiler's
// __FAST_MATH__ / __FINITE_MATH_ONLY__ (detail/float_bits.hpp says why and what it costs).
// SBRDF_PACKED_SQRT: 1 where the batch API takes the square roots of its half-vector loops with
// the packed SSE/AVX instructions, so that those loops vectorize without -fno-math-errno
// (detail/packed_sqrt.hpp; the same results). Default 1 for x86 with SSE2 (GCC, Clang, MSVC)
// outside CUDA, unless __NO_MATH_ERRNO__ (-fno-math-errno, -ffast-math) says the plain loop
// vectorizes anyway; 0 elsewhere. Define it to 0 to keep the one plain loop.
// GLSL: the twins have their own macros (SBRDF_PRECISE in common.glsl).

#ifndef SBRDF_FUNC
#define SBRDF_FUNC inline
#endif

#ifndef SBRDF_BIT_GUARDS
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#define SBRDF_BIT_GUARDS 1
#else
#define SBRDF_BIT_GUARDS 0
#endif
#endif

#ifndef SBRDF_PACKED_SQRT
#if !defined(__CUDACC__) && !defined(__NO_MATH_ERRNO__) && \
    (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#define SBRDF_PACKED_SQRT 1
#else
#define SBRDF_PACKED_SQRT 0
#endif
#endif
