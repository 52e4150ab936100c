#pragma once
// The GLSL parity suite without a device: which functions it checks on which inputs, the two
// checks and their table rows. A runner supplies the device as a `backend` and calls the
// suite from its Catch2 test cases:
//   tests/vulkan/test_glsl_parity.cpp  Vulkan (lavapipe in CI), the SPIR-V of shaders/*.comp;
//   tests/gles/test_gles_parity.cpp    OpenGL ES 3.2 compute through EGL (llvmpipe in CI), the
//                                      same shaders preprocessed into GLSL ES 3.20.
// Every twinned function is evaluated on the device and compared with
//   check 1 (transcription): the C++ float instantiation of the same function, built with
//           -ffp-contract=off. 0 ULP where only + - * / sqrt and selects are involved; where the
//           driver's exp/exp2/log/pow/sin enter, the value must lie in the interval the same
//           source gives on lvp_float (llvmpipe's measured built-ins, parity_interval.hpp; the
//           Vulkan and the GLES driver share them, and each runner re-measures them);
//   check 2 (accuracy): the interval of results the Vulkan precision rules allow for that
//           expression (the library templates instantiated on vk_float), which must contain
//           the device's value; the relative error against the double instantiation is reported.
//           GLSL ES 3.20's rules are Vulkan's except that ES leaves sin and cos unbounded, so on
//           GLES this is a stricter test than the ES rules (docs/gpu-precision.md).
// docs/parity.md explains the design and records a run. Function ids: shaders/parity_ids.h.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "shaders/parity_ids.h"

namespace schlickbrdf::parity {

// One row of the job table (parity_io.glsl's ParityJob, std430): workgroup row y of a dispatch
// evaluates function `fn` on `count` inputs of `arity` floats from `arg_offset`, writing
// `out_arity` floats per input from `out_offset`.
struct parity_job {
  std::uint32_t fn;
  std::uint32_t arity;
  std::uint32_t out_arity;
  std::uint32_t count;
  std::uint32_t arg_offset;
  std::uint32_t out_offset;
  std::uint32_t pad0;
  std::uint32_t pad1;
};
static_assert(sizeof(parity_job) == 32, "parity_job must match the std430 layout of ParityJob");

// The parity shaders (shaders/parity_<name>.comp): one per group of functions, plus the
// constants and the built-in probe.
enum class group { common, lobes, norms, brdf, vec, fast_norm, sampling, materials, constants, probe };
const char* shader_name(group g);  // "common" for shaders/parity_common.comp, ...

// Milliseconds spent by one run of a backend.
struct run_timing {
  double pipeline_ms = 0;  // shader compile / pipeline creation
  double upload_ms = 0;
  double dispatch_ms = 0;
  double download_ms = 0;
  double total_ms = 0;
};

// A device that runs the parity shaders.
class backend {
 public:
  virtual ~backend() = default;
  // Runs group g's shader once over the job table: workgroup row y evaluates jobs[y] over
  // ceil(max_count / SBRDF_LOCAL_SIZE) workgroups in x. `results` is sized by the caller.
  virtual run_timing run(group g, const std::vector<float>& args, std::vector<float>& results,
                         const std::vector<parity_job>& jobs, std::size_t max_count) = 0;
  // The device and driver, for failure messages.
  virtual std::string describe() const = 0;
  // Messages of the device's own error reporting (validation layer, GL debug output) so far.
  virtual std::vector<std::string> messages() const = 0;
};

// Inputs per function. full: 10^6 (the Vulkan suite's record, docs/parity.md, with
// SCHLICKBRDF_PARITY_SIZE=full); standard: 2.5 10^5 with every special-point neighbourhood and
// probe input of full (the Vulkan GLSL runner's default: the Release stage of scripts/test.sh);
// reduced: 10^5 (the GLES and HLSL runners, and the Vulkan GLSL runner in the sanitizer stage,
// where SCHLICKBRDF_PARITY_SIZE=reduced: the sanitizers look at the harness and the twins, and the
// Release stage gives the numerical coverage); smoke: 1.6 10^4, every edge case with fewer
// neighbours (the HLSL and GLES runners in the sanitizer stage: the Release stage checks their
// numbers at reduced size, and the C++ side is the GLSL runner's, so the sanitizers only need
// every path of their host code).
struct suite_size {
  const char* name;
  std::size_t inputs;           // 1-D lists: grid_side^2
  std::size_t grid_side;        // the (u, n) and (cosine triple, n) grids
  int neighbours;               // consecutive floats on each side of every special specularity
  std::size_t sampling_inputs;  // per sampling function
  std::size_t probe_inputs;     // per built-in of the driver probe
};
suite_size full_size();
suite_size standard_size();
suite_size reduced_size();
suite_size smoke_size();
// SCHLICKBRDF_PARITY_SIZE_<runner> (runner "GLSL", "HLSL" or "GLES"), else SCHLICKBRDF_PARITY_SIZE:
// "full", "standard", "reduced" or "smoke" (both unset: the runner's default `unset`); anything
// else fails the test cases.
suite_size size_from_environment(const char* runner, const suite_size& unset);

using input_set = std::shared_ptr<const std::vector<float>>;

// Check 1's bound: nullptr: exact (0 ULP); else the built-ins the function calls.
struct transcription_bound {
  const char* driver_functions = nullptr;
};

struct function_case {
  int id = 0;
  std::string name;
  group g = group::common;
  int arity = 1;
  int out_arity = 1;
  input_set inputs;
  transcription_bound bound;
  // The intervals (check 2, and check 1 of the transcendental functions where the device and C++
  // differ) are evaluated on the first `edge_block` inputs (edge cases and special-point
  // neighbourhoods come first in every list) and on every `stride`-th input after them.
  std::size_t stride = 1;
  std::size_t edge_block = 0;

  std::size_t count() const { return inputs->size() / std::size_t(arity); }
  const float* args(std::size_t i) const { return inputs->data() + i * std::size_t(arity); }
  bool sampled(std::size_t i) const { return i < edge_block || i % stride == 0; }
};

// The cases of each group (one Catch2 test case each in a runner).
std::vector<function_case> common_cases(const suite_size& z);
std::vector<function_case> lobe_cases(const suite_size& z);
std::vector<function_case> norm_cases(const suite_size& z);
std::vector<function_case> brdf_cases(const suite_size& z);
std::vector<function_case> vec_cases(const suite_size& z);
std::vector<function_case> fast_norm_cases(const suite_size& z);
std::vector<function_case> sampling_cases(const suite_size& z);
// Energy-correct materials (albedo_fit.glsl's column, compensation.glsl): their own shader, whose
// 680-byte material locals would slow every other case of a shared one on lavapipe (4x for brdf).
std::vector<function_case> material_cases(const suite_size& z);

// Runs one group's cases on the device (one dispatch, or a few where the inputs exceed a buffer),
// prints the table rows ("parity: | ...") and checks each function (Catch2 CHECKs).
// With a `twin` (the same functions from another source on the same driver: the GLSL twins beside
// the HLSL ones), the cases run there too, and per function the results not bit-identical between
// the two are printed (+0 and -0 count as different; NaN equals NaN) and checked to be none for
// the functions made only of + - * / sqrt and selects.
void run_cases(backend& device, const std::vector<function_case>& cases, backend* twin = nullptr);
// The constants and the GLSL expansion of the model list against the C++ ones, bit for bit.
void check_constants(backend& device);
// The driver's exp, exp2, log, log2, pow, sin, cos against the lavapipe model behind check 1
// (acos measured only): fails when the device does not behave as measured.
void check_driver_model(backend& device, const suite_size& z);

// Distance in units in the last place between two floats: 0 for bit-identical values and for
// +0 vs -0; UINT32_MAX when either is NaN (NaN never matches, not even itself).
inline std::uint32_t ulp_distance(float a, float b) {
  if (a != a || b != b) return UINT32_MAX;
  std::int32_t ia, ib;
  std::memcpy(&ia, &a, sizeof ia);
  std::memcpy(&ib, &b, sizeof ib);
  // Map the sign-magnitude bit patterns onto a monotonic integer line.
  const std::int64_t la = ia < 0 ? std::int64_t(INT32_MIN) - ia : ia;
  const std::int64_t lb = ib < 0 ? std::int64_t(INT32_MIN) - ib : ib;
  const std::int64_t d = la > lb ? la - lb : lb - la;
  return d > std::int64_t(UINT32_MAX) ? UINT32_MAX : static_cast<std::uint32_t>(d);
}

}  // namespace schlickbrdf::parity
