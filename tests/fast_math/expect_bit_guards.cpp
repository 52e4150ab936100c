// Compiled into the -ffast-math test programs: they test the bit-guard build, so it must be one.
#include <schlickbrdf/detail/float_bits.hpp>

static_assert(schlickbrdf::detail::bit_guards,
              "tests/fast_math must be compiled with -ffast-math (SBRDF_BIT_GUARDS = 1)");
