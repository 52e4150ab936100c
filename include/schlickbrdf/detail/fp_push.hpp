// No include guard: included at the top of every schlickbrdf header that defines functions, and
// undone by fp_pop.hpp at its end (the pattern of Eigen's DisableStupidWarnings.h).
//
// Under -ffast-math (SBRDF_BIT_GUARDS, config.hpp) Clang re-associates the library's carefully
// ordered formulas: it rewrote the modified Schlick denominator n (1 - u) + c u as n + u (c - n),
// whose c - n rounds away at n ~ 1e8 in float, so the lobe at u = 1 became 2 / FLT_MIN = 1.7e38
// and BRDFs overflowed to infinity (the -ffast-math contract fuzzer, tests/fast_math). Turning
// re-association off for these headers keeps every other fast-math licence (no-NaN, reciprocals,
// contraction, approximate functions), and Clang records it per operation, so inlining into a
// fast-math caller is unaffected. GCC has no such scoped switch (its optimize pragma would stop
// inlining); GCC 12's -ffast-math builds pass the same fuzzer without it (docs/edges.md).
#include "../config.hpp"
#if defined(__clang__) && SBRDF_BIT_GUARDS
#pragma float_control(push)
#pragma clang fp reassociate(off)
#endif
