#pragma once
// The bench's build modes. bench/CMakeLists.txt builds the bench three times: schlickbrdf_bench
// with the default flags (-O3 -march=native), schlickbrdf_bench_no_math_errno (+ -fno-math-errno)
// and schlickbrdf_bench_fast_math (+ -ffast-math), each its own executable, so no inline function
// of the library is shared between builds with different flags (the linker would keep one copy
// for all). The default bench runs the other two beside it (their brdf_batch and competitors
// cases, as JSON on a pipe) and reports the three side by side.

#include <map>
#include <string>
#include <vector>

#include "registry.hpp"

namespace schlickbrdf::bench {

struct mode_run {
  std::string mode;        // default, no_math_errno, fast_math
  std::string executable;  // the file run ("" for the default: this process)
  std::string flags;       // the build's flags, from its JSON document
  std::string error;       // why there are no figures, when there are none
  std::map<std::string, double> brdf_batch_ns[2];  // float, double: bench model or competitor -> ns
};

// The two other modes, each run once with the settings of cfg (quick, n); an executable that is
// missing or fails gives a mode_run with its error and no figures.
std::vector<mode_run> run_other_modes(const config& cfg);

}  // namespace schlickbrdf::bench
