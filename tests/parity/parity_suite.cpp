// The GLSL parity suite without a device (parity_suite.hpp says what it checks and how).

#include "parity_functions.hpp"  // first: parity_interval.hpp must precede the core headers
#include "parity_inputs.hpp"
#include "parity_suite.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace schlickbrdf::parity {

const char* shader_name(group g) {
  switch (g) {
    case group::common: return "common";
    case group::lobes: return "lobes";
    case group::norms: return "norms";
    case group::brdf: return "brdf";
    case group::vec: return "vec";
    case group::fast_norm: return "fast_norm";
    case group::sampling: return "sampling";
    case group::materials: return "materials";
    case group::constants: return "constants";
    case group::probe: return "probe";
  }
  return "";
}

// full: 10^6 inputs (1000 x 1000 grids where two parameters are swept), 2000 floats on each side
// of the special specularities (series switch points, 1, 1.25, the Gaussian thresholds, the clamp
// ends), 2^20 inputs per sampling function and per probed built-in. standard: a quarter of full's
// stratified inputs (500 x 500 grids, 2^18 per sampling function) but all of its neighbourhoods
// (the 48,012 floats around the special points, now a fifth of each 1-D list) and its 2^20 probe
// inputs per built-in, on which the lavapipe model's constants were measured: the same checks on
// the same edge cases in about a third of the time (the check-1 intervals of the mismatches and
// the dispatches grow with the inputs; the neighbourhoods' intervals and the pipelines do not).
// reduced: a tenth (320 x 320 grids, at least the 10^5 inputs per function the GLES run must
// cover), 2^17. smoke: 128 x 128 grids, 50 floats, 2^14 (the sampling lists' fixed 256
// specularities times 64 draws, the first 32 of the cosine lists their edge cases), for the
// sanitizer stage's HLSL and GLES runs (parity_suite.hpp).
suite_size full_size() { return {"full", 1000000, 1000, 2000, std::size_t(1) << 20, std::size_t(1) << 20}; }
suite_size standard_size() { return {"standard", 500 * 500, 500, 2000, std::size_t(1) << 18, std::size_t(1) << 20}; }
suite_size reduced_size() { return {"reduced", 320 * 320, 320, 200, std::size_t(1) << 17, std::size_t(1) << 17}; }
suite_size smoke_size() { return {"smoke", 128 * 128, 128, 50, std::size_t(1) << 14, std::size_t(1) << 14}; }

suite_size size_from_environment(const char* runner, const suite_size& unset) {
  std::string variable = std::string("SCHLICKBRDF_PARITY_SIZE_") + runner;
  const char* v = std::getenv(variable.c_str());
  if (v == nullptr || *v == '\0') {
    variable = "SCHLICKBRDF_PARITY_SIZE";
    v = std::getenv(variable.c_str());
  }
  if (v == nullptr || *v == '\0') return unset;
  const std::string name = v;
  if (name == "full") return full_size();
  if (name == "standard") return standard_size();
  if (name == "reduced") return reduced_size();
  if (name == "smoke") return smoke_size();
  FAIL(variable << " is \"" << name << "\"; expected \"full\", \"standard\", \"reduced\" or \"smoke\"");
  return unset;
}

namespace {

// Fewer neighbours of the special specularities (suite_size::neighbours) in the n axis of the
// grids, so the grid stays mostly stratified.
constexpr int kGridNeighbours = 2;
// Ambiguous comparisons: at most this many decision paths per input (2^10); more is reported
// as "capped" and fails. 2^6 was enough until the three-quadratic draw: at n <= n_min (a = b)
// and xi ~ 0 the comparisons on b - a (its floors) and on sin(alpha) ~ 0 are all ambiguous, and
// 364 of its inputs needed more than 64 paths (none more than 1024; the group's time grew 0.2 s).
constexpr int kMaxPaths = 1024;
// Interval sampling strides (see function_case::stride): every input where an interval costs
// at most a few microseconds; 1 in kMomentStride for the rational moments and normalizations
// (about 5 us per interval), 1 in kGaussianStride for the Gaussian energies below their series
// thresholds (about 50 us: 4 or 8 panels of 15 exp and sin), 1 in kDispatchStride for the
// norm dispatchers (a quarter of their inputs are Gaussian). Keeps the suite under a minute.
constexpr std::size_t kMomentStride = 8;
constexpr std::size_t kGaussianStride = 64;
constexpr std::size_t kDispatchStride = 16;
// 1 in kMaterialStride for the materials: the binary search over the column's nodes makes every
// comparison near a node ambiguous, so an interval takes about 1 ms (tens of paths through
// locate_interval and the lobe); the first kMaterialEdges rows (the cosine lists' edge cases) are
// all checked.
constexpr std::size_t kMaterialStride = 32;
constexpr std::size_t kMaterialEdges = 64;
// Threads for the CPU side (float, double, intervals): the 2 cores of the CI machine.
constexpr unsigned kThreads = 2;
// Floats per storage buffer of one dispatch: 96 MiB, within lavapipe's maxStorageBufferRange (the runner checks
// every buffer against the device's limit, docs/gpu-precision.md);
// a group whose inputs are larger is split into several dispatches.
constexpr std::size_t kMaxBufferFloats = std::size_t(24) << 20;
constexpr std::uint32_t kSeed = 0x9a417e5u;

// Check 1 bound. Exact functions (only + - * / sqrt and selects, which lavapipe rounds
// correctly): 0 ULP. Functions that call the driver's exp/exp2/log/pow/sin: the GPU value must
// equal the C++ float value or lie in the interval that the same source gives on lvp_float,
// i.e. with every + - * / sqrt correctly rounded and every built-in call off by at most
// lavapipe's measured error (parity_interval.hpp, re-measured by the probe test case). A fixed
// ULP bound cannot work there: the closed-form moments cancel (a 2-ulp log error becomes 400+
// ulp of the result) and pow(u, n) = exp2(n log2 u) carries n times log2's absolute error.
const transcription_bound kExact{};
const transcription_bound kLog{"log"};
const transcription_bound kExp{"exp"};
const transcription_bound kExp2{"exp2"};
const transcription_bound kPow{"pow"};
const transcription_bound kExpSin{"exp, sin"};
const transcription_bound kAll{"log, pow, exp, exp2, sin"};
const transcription_bound kLogExp{"log, exp"};
const transcription_bound kSampling{"log, pow, exp, exp2, sin, cos"};
const transcription_bound kSinCos{"sin, cos"};

input_set share(std::vector<float> v) { return std::make_shared<const std::vector<float>>(std::move(v)); }

template <class T>
T eval_component(group g, int fn, int c, const float* a) {
  switch (g) {
    case group::common: return parity_eval_common<T>(fn, a);
    case group::lobes: return parity_eval_lobes<T>(fn, a);
    case group::norms: return parity_eval_norms<T>(fn, a);
    case group::brdf: return parity_eval_brdf<T>(fn, a);
    case group::vec: return fn == SBRDF_PARITY_MIRROR ? parity_eval_mirror<T>(c, a) : parity_eval_vec<T>(fn, a);
    case group::fast_norm:
      return parity_eval_fast_norm<T>(fn, a);
    case group::sampling:
      return parity_eval_sampling<T>(fn, c, a);
    case group::materials:
      return parity_eval_materials<T>(fn, c, a);
    case group::constants:
    case group::probe: break;  // checked by check_constants and check_driver_model
  }
  return T(std::numeric_limits<double>::quiet_NaN());
}

template <class V>
path_union<V> interval_of(const function_case& f, std::size_t i, int c) {
  const float* a = f.args(i);
  return evaluate_all_paths<V>([&] { return eval_component<V>(f.g, f.id, c, a); }, kMaxPaths);
}

// Subnormal results: equal within FLT_MIN (a driver may flush them, docs/gpu-precision.md).
bool equal_within_flt_min(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(double(a) - double(b)) <= FLT_MIN;
}

// Statistics of one function over a range of inputs (merged across threads).
struct stats {
  std::size_t count = 0;
  std::size_t sampled = 0;  // inputs with intervals
  // check 1
  std::uint32_t max_ulp = 0;
  double max_rel_cpu = 0;
  std::size_t mismatches = 0;  // not bit-identical (after the FLT_MIN rule)
  std::size_t check1_fail = 0;
  std::uint32_t worst_check1_ulp = 0;
  std::size_t worst_check1_at = SIZE_MAX;
  std::size_t model_checked = 0;    // mismatches decided by the lavapipe model
  std::uint32_t max_model_ulp = 0;  // widest model interval used (ulp from the C++ float value)
  std::size_t model_unbounded = 0;
  // check 2
  std::size_t outside = 0;
  double worst_outside = -1;
  std::size_t worst_outside_at = SIZE_MAX;
  std::size_t subnormal_log = 0;  // outside, with a subnormal log/pow argument (driver deviation)
  std::size_t subnormal_log_at = SIZE_MAX;
  std::size_t ambiguous = 0;
  std::size_t capped = 0;
  std::size_t unbounded = 0;
  double max_rel_bound = 0;
  std::vector<float> rel_bounds;
  // vs double
  double max_rel_double = 0;
  std::size_t nan_results = 0;

  void merge(const stats& o) {
    count += o.count;
    sampled += o.sampled;
    max_ulp = std::max(max_ulp, o.max_ulp);
    max_rel_cpu = std::max(max_rel_cpu, o.max_rel_cpu);
    mismatches += o.mismatches;
    if (o.check1_fail && (check1_fail == 0 || o.worst_check1_ulp > worst_check1_ulp)) {
      worst_check1_ulp = o.worst_check1_ulp;
      worst_check1_at = o.worst_check1_at;
    }
    check1_fail += o.check1_fail;
    model_checked += o.model_checked;
    max_model_ulp = std::max(max_model_ulp, o.max_model_ulp);
    model_unbounded += o.model_unbounded;
    if (o.worst_outside > worst_outside) {
      worst_outside = o.worst_outside;
      worst_outside_at = o.worst_outside_at;
    }
    outside += o.outside;
    if (subnormal_log == 0) subnormal_log_at = o.subnormal_log_at;
    subnormal_log += o.subnormal_log;
    ambiguous += o.ambiguous;
    capped += o.capped;
    unbounded += o.unbounded;
    max_rel_bound = std::max(max_rel_bound, o.max_rel_bound);
    rel_bounds.insert(rel_bounds.end(), o.rel_bounds.begin(), o.rel_bounds.end());
    max_rel_double = std::max(max_rel_double, o.max_rel_double);
    nan_results += o.nan_results;
  }
};

void compare_one(const function_case& f, const std::vector<float>& gpu, std::size_t i, int c, stats& s) {
  const std::size_t k = i * std::size_t(f.out_arity) + std::size_t(c);
  const float* a = f.args(i);
  const float g = gpu[k];
  const float cpu = eval_component<float>(f.g, f.id, c, a);
  const bool sampled = f.sampled(i);
  // The double reference on the interval sample only (it costs as much as the float twin).
  const double ref = sampled ? eval_component<double>(f.g, f.id, c, a) : 0.0;
  ++s.count;
  if (std::isnan(g)) ++s.nan_results;

  // Check 1: transcription.
  const std::uint32_t ulps = equal_within_flt_min(g, cpu) ? 0 : ulp_distance(g, cpu);
  bool pass1 = ulps == 0;
  if (!pass1) {
    ++s.mismatches;
    double rel = std::fabs(double(g) - double(cpu)) / std::max(std::fabs(double(cpu)), double(FLT_MIN));
    s.max_rel_cpu = std::max(s.max_rel_cpu, std::isnan(rel) ? 1e300 : rel);
    s.max_ulp = std::max(s.max_ulp, ulps);
    if (f.bound.driver_functions) {
      // Every mismatch is decided by its own lavapipe-model interval (a few microseconds
      // each; mismatches are a few percent of the inputs), not by extrapolating from the
      // sampled ones, which undercounts the cancellation of the closed-form moments.
      ++s.model_checked;
      const lvp_float m = interval_of<lvp_float>(f, i, c).value;
      pass1 = m.contains(double(g));
      if (m.is_unbounded()) {
        ++s.model_unbounded;
      } else {
        const std::uint32_t wide = std::max(ulp_distance(float(m.lo), cpu), ulp_distance(float(m.hi), cpu));
        s.max_model_ulp = std::max(s.max_model_ulp, wide);
      }
    }
  }
  if (!pass1) {
    if (s.check1_fail == 0 || ulps > s.worst_check1_ulp) {
      s.worst_check1_ulp = ulps;
      s.worst_check1_at = k;
    }
    ++s.check1_fail;
  }

  // Check 2: the Vulkan precision rules.
  if (sampled) {
    ++s.sampled;
    const path_union<vk_float> u = interval_of<vk_float>(f, i, c);
    const vk_float& v = u.value;
    if (u.paths > 1) ++s.ambiguous;
    if (u.capped) ++s.capped;
    if (v.is_unbounded()) {
      ++s.unbounded;
    } else {
      if (!v.contains(double(g))) {
        if (u.subnormal_log_argument) {
          if (s.subnormal_log == 0) s.subnormal_log_at = k;
          ++s.subnormal_log;
        } else {
          const double width = std::max(v.hi - v.lo, double(FLT_TRUE_MIN));
          const double dist = std::isnan(g) ? 1e300 : std::max(v.lo - double(g), double(g) - v.hi) / width;
          if (dist > s.worst_outside) {
            s.worst_outside = dist;
            s.worst_outside_at = k;
          }
          ++s.outside;
        }
      }
      const double scale = std::max(std::fabs(ref), double(FLT_MIN));
      const double rb = std::max(std::fabs(v.hi - ref), std::fabs(ref - v.lo)) / scale;
      if (std::isfinite(rb)) s.max_rel_bound = std::max(s.max_rel_bound, rb);
      s.rel_bounds.push_back(float(std::min(rb, 1e30)));
    }
  }

  if (!sampled) return;
  // Against the double reference.
  double rel_d = std::fabs(double(g) - ref) / std::max(std::fabs(ref), double(FLT_MIN));
  if (std::isnan(rel_d)) rel_d = std::isnan(ref) && std::isnan(g) ? 0 : 1e300;
  s.max_rel_double = std::max(s.max_rel_double, rel_d);
}

// SCHLICKBRDF_PARITY_CPU_STRIDE=k (a positive integer, default 1): the CPU side (the C++ twins
// and the intervals) checks the edge block and every k-th input after it; the GPU still
// evaluates every input. The asan-ubsan test preset sets 64: there the sanitizers look for memory
// and undefined-behaviour errors in the harness and the twins, and the Release run gives the full
// numerical coverage. 0 means the variable is set but invalid (the test cases then fail).
std::size_t cpu_stride() {
  static const std::size_t stride = [] {
    const char* v = std::getenv("SCHLICKBRDF_PARITY_CPU_STRIDE");
    if (v == nullptr || *v == '\0') return std::size_t(1);
    char* end = nullptr;
    const long k = std::strtol(v, &end, 10);
    return *end == '\0' && k >= 1 && k <= 1000000 ? std::size_t(k) : std::size_t(0);
  }();
  return stride;
}

stats compare_range(const function_case& f, const std::vector<float>& gpu, std::size_t begin, std::size_t end) {
  stats s;
  const std::size_t stride = cpu_stride();
  for (std::size_t i = begin; i < end; ++i) {
    if (i >= f.edge_block && i % stride != 0) continue;
    for (int c = 0; c < f.out_arity; ++c) compare_one(f, gpu, i, c, s);
  }
  return s;
}

std::string describe_input(const function_case& f, std::size_t k) {
  const std::size_t i = k / std::size_t(f.out_arity);
  std::ostringstream s;
  s.precision(9);
  s << f.name << "(";
  for (int j = 0; j < f.arity; ++j) s << (j ? ", " : "") << f.args(i)[j];
  s << ")";
  if (f.out_arity > 1) s << "[" << k % std::size_t(f.out_arity) << "]";
  return s.str();
}

// The worst input of a failure: the input, GPU, C++ float and double values and both intervals.
std::string describe_values(const function_case& f, const std::vector<float>& gpu, std::size_t k) {
  if (k == SIZE_MAX) return "-";
  const std::size_t i = k / std::size_t(f.out_arity);
  const int c = int(k % std::size_t(f.out_arity));
  const float cpu = eval_component<float>(f.g, f.id, c, f.args(i));
  const double ref = eval_component<double>(f.g, f.id, c, f.args(i));
  const path_union<vk_float> v = interval_of<vk_float>(f, i, c);
  std::ostringstream s;
  s.precision(9);
  s << describe_input(f, k) << ": gpu " << gpu[k] << ", cpu float " << cpu << " (" << ulp_distance(gpu[k], cpu)
    << " ulp), double " << std::setprecision(17) << ref << ", Vulkan-allowed [" << v.value.lo << ", " << v.value.hi
    << "] (" << v.paths << " path(s))";
  if (f.bound.driver_functions) {
    const lvp_float m = interval_of<lvp_float>(f, i, c).value;
    s << ", lavapipe model [" << m.lo << ", " << m.hi << "]";
  }
  return s.str();
}

std::string format_bound(const transcription_bound& b) {
  return b.driver_functions ? std::string("lavapipe model (") + b.driver_functions + ")" : std::string("0 ulp");
}

// SCHLICKBRDF_PARITY_TIMING=1: one dispatch per function, each timed (slower: one pipeline each).
bool per_function_timing() {
  const char* v = std::getenv("SCHLICKBRDF_PARITY_TIMING");
  return v && std::string(v) == "1";
}

// Runs every case of one group on the GPU: one dispatch (or a few, if the inputs exceed
// kMaxBufferFloats), one job per case, cases sharing an input set share its region.
std::vector<std::vector<float>> run_group(backend& device, const std::vector<function_case>& cases, run_timing& timing) {
  std::vector<std::vector<float>> results(cases.size());
  std::size_t first = 0;
  while (first < cases.size()) {
    std::vector<float> args;
    std::vector<parity_job> jobs;
    std::map<const std::vector<float>*, std::size_t> offsets;
    std::size_t out_floats = 0, last = first, max_count = 0;
    for (; last < cases.size(); ++last) {
      const function_case& f = cases[last];
      const bool known = offsets.count(f.inputs.get()) != 0;
      const std::size_t add_in = known ? 0 : f.inputs->size(), add_out = f.count() * std::size_t(f.out_arity);
      if (last > first && (args.size() + add_in > kMaxBufferFloats || out_floats + add_out > kMaxBufferFloats)) break;
      if (last > first && per_function_timing()) break;
      if (!known) {
        offsets[f.inputs.get()] = args.size();
        args.insert(args.end(), f.inputs->begin(), f.inputs->end());
      }
      jobs.push_back({std::uint32_t(f.id), std::uint32_t(f.arity), std::uint32_t(f.out_arity),
                      std::uint32_t(f.count()), std::uint32_t(offsets[f.inputs.get()]), std::uint32_t(out_floats), 0, 0});
      out_floats += add_out;
      max_count = std::max(max_count, f.count());
    }
    std::vector<float> out(out_floats, std::numeric_limits<float>::quiet_NaN());
    const std::clock_t c0 = std::clock();
    const run_timing t = device.run(cases[first].g, args, out, jobs, max_count);
    if (per_function_timing())
      std::printf("parity: GPU %s: pipeline %.0f ms, dispatch %.0f ms, %.0f ms of process CPU time\n", cases[first].name.c_str(),
                  t.pipeline_ms, t.dispatch_ms, 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    timing.pipeline_ms += t.pipeline_ms;
    timing.upload_ms += t.upload_ms;
    timing.dispatch_ms += t.dispatch_ms;
    timing.download_ms += t.download_ms;
    timing.total_ms += t.total_ms;
    for (std::size_t j = first; j < last; ++j) {
      const std::size_t off = jobs[j - first].out_offset, n = cases[j].count() * std::size_t(cases[j].out_arity);
      results[j].assign(out.begin() + std::ptrdiff_t(off), out.begin() + std::ptrdiff_t(off + n));
    }
    first = last;
  }
  return results;
}

// Evaluates the three C++ instantiations for one case, checks and prints its table row.
void check_function(const function_case& f, const std::vector<float>& gpu) {
  if (cpu_stride() == 0) FAIL("SCHLICKBRDF_PARITY_CPU_STRIDE is not a positive integer up to 10^6");
  const std::size_t count = f.count();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<stats> parts(kThreads);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] { parts[t] = compare_range(f, gpu, count * t / kThreads, count * (t + 1) / kThreads); });
  for (std::thread& th : threads) th.join();
  stats s;
  for (const stats& p : parts) s.merge(p);
  const double cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  double median_bound = 0;
  if (!s.rel_bounds.empty()) {
    auto mid = s.rel_bounds.begin() + std::ptrdiff_t(s.rel_bounds.size() / 2);
    std::nth_element(s.rel_bounds.begin(), mid, s.rel_bounds.end());
    median_bound = *mid;
  }
  std::string model = "-";
  if (f.bound.driver_functions) {
    std::ostringstream m;
    m << s.model_checked << " decided, width " << s.max_model_ulp << " ulp";
    if (s.model_unbounded) m << ", " << s.model_unbounded << " unbounded";
    model = m.str();
  }
  std::printf("parity: | %s | %zu | %u | %.2g | %zu | %s | %s | %zu | %.3g / %.3g | %zu | %zu | %zu | %zu | %.3g | %.0f ms |\n",
              f.name.c_str(), s.count, s.max_ulp, s.max_rel_cpu, s.mismatches, format_bound(f.bound).c_str(), model.c_str(),
              s.sampled, median_bound, s.max_rel_bound, s.outside, s.subnormal_log, s.ambiguous, s.unbounded,
              s.max_rel_double, cpu_ms);
  std::fflush(stdout);

  INFO("function " << f.name << " (id " << f.id << "), " << s.count << " results");
  {
    INFO("check 1 (GPU vs C++ float), bound " << format_bound(f.bound) << ": " << s.check1_fail
         << " input(s) over the bound, " << s.mismatches << " not bit-identical; worst: "
         << describe_values(f, gpu, s.worst_check1_at));
    CHECK(s.check1_fail == 0);
  }
  {
    INFO("check 2 (GPU inside the Vulkan-allowed interval): " << s.outside << " outside; worst: "
         << describe_values(f, gpu, s.worst_outside_at));
    CHECK(s.outside == 0);
  }
  if (s.subnormal_log) {
    // lavapipe's log2 (and pow through it) treats a subnormal argument neither as itself nor as
    // 0 (the two choices the Vulkan rules allow); counted, not failed (docs/parity.md).
    std::printf("parity:   %s: %zu input(s) outside the Vulkan interval with a subnormal log/pow argument, "
                "first: %s\n",
                f.name.c_str(), s.subnormal_log, describe_values(f, gpu, s.subnormal_log_at).c_str());
  }
  CHECK(s.capped == 0);
  CHECK(s.nan_results == 0);
}

// Fails the test case with every message the device's error reporting has given so far.
void check_no_device_messages(const backend& device) {
  const std::vector<std::string> messages = device.messages();
  for (const std::string& m : messages) UNSCOPED_INFO(m);
  CHECK(messages.empty());
}

}  // namespace

namespace {

// A float to 9 significant digits (its round trip).
std::string float_text(float v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

// Prints per function how many results of two devices are not bit-identical (+0 and -0 count as
// different; NaN equals NaN) and checks that there are none for the functions made only of
// + - * / sqrt and selects (a: the device, b: its twin).
void compare_results(const std::vector<function_case>& cases, const std::vector<std::vector<float>>& a,
                     const std::vector<std::vector<float>>& b) {
  std::printf("parity: | function | results | not bit-identical | max ulp |\n");
  for (std::size_t j = 0; j < cases.size(); ++j) {
    const function_case& f = cases[j];
    std::size_t differ = 0, first_at = SIZE_MAX;
    std::uint32_t max_ulp = 0;
    for (std::size_t k = 0; k < a[j].size(); ++k) {
      const bool both_nan = std::isnan(a[j][k]) && std::isnan(b[j][k]);
      const std::uint32_t u = both_nan ? 0 : ulp_distance(a[j][k], b[j][k]);
      if (u == 0 && std::signbit(a[j][k]) == std::signbit(b[j][k])) continue;
      if (differ++ == 0) first_at = k;
      max_ulp = std::max(max_ulp, u);
    }
    std::printf("parity: | %s | %zu | %zu | %u |\n", f.name.c_str(), a[j].size(), differ, max_ulp);
    INFO("function " << f.name << " (id " << f.id << "): " << differ << " of " << a[j].size()
         << " results differ between the two devices; first: "
         << (differ ? describe_input(f, first_at) + ": " + float_text(a[j][first_at]) + " vs " +
                          float_text(b[j][first_at])
                    : std::string("-")));
    // Functions of + - * / sqrt and selects only: any difference is a transcription difference.
    // Those that call the driver's built-ins are bounded by each device's own run against the
    // C++ (run_cases); here their differences are counted (an optimizer may simplify exp(log x)).
    if (f.bound.driver_functions == nullptr) CHECK(differ == 0);
  }
}

}  // namespace

void run_cases(backend& device, const std::vector<function_case>& cases, backend* twin) {
  run_timing t;
  const std::clock_t c0 = std::clock();
  const std::vector<std::vector<float>> gpu = run_group(device, cases, t);
  const double gpu_cpu_ms = 1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf("parity: group of %zu functions: GPU %.0f ms (pipeline creation %.0f, upload %.0f, dispatch %.0f, "
              "download %.0f), %.0f ms of process CPU time\n",
              cases.size(), t.total_ms, t.pipeline_ms, t.upload_ms, t.dispatch_ms, t.download_ms, gpu_cpu_ms);
  std::printf("parity: | function | inputs | max ulp vs C++ float | max rel vs C++ float | not bit-identical | "
              "check-1 bound | lavapipe model | inputs with intervals | Vulkan-allowed rel (median / max) | outside | "
              "subnormal log arg | ambiguous | unbounded | max rel vs double | cpu time |\n");
  for (std::size_t j = 0; j < cases.size(); ++j) check_function(cases[j], gpu[j]);
  check_no_device_messages(device);
  if (twin == nullptr) return;
  // The twin on the same inputs: the device's results are reused, so comparing the two sources
  // costs one more dispatch of the group instead of two (the separate comparison test case ran
  // every group on both devices again).
  run_timing tt;
  const std::vector<std::vector<float>> other = run_group(*twin, cases, tt);
  std::printf("parity: the same group on the twin: GPU %.0f ms (pipeline creation %.0f, dispatch %.0f)\n", tt.total_ms,
              tt.pipeline_ms, tt.dispatch_ms);
  compare_results(cases, gpu, other);
  check_no_device_messages(*twin);
}

namespace {

function_case make_case(int id, std::string name, group g, int arity, input_set inputs, transcription_bound bound = kExact,
                        std::size_t stride = 1, std::size_t edge_block = 0, int out_arity = 1) {
  function_case f;
  f.id = id;
  f.name = std::move(name);
  f.g = g;
  f.arity = arity;
  f.out_arity = out_arity;
  f.inputs = std::move(inputs);
  f.bound = bound;
  f.stride = stride;
  f.edge_block = edge_block;
  return f;
}

// What each lobe's GLSL functions call besides + - * / sqrt: it decides how the checks hold them
// (kExact: bit for bit against the C++ float twin) and how densely the expensive intervals are
// sampled. A lobe of model_list.inc missing here gets the widest bounds: its functions are still
// checked against the Vulkan rules on every input (check 2), only not bit for bit
// (docs/adding-a-model.md).
enum class norm_cost { plain, moment, panels };  // stride choice of a normalization's intervals
struct lobe_parity {
  transcription_bound lobe = kAll;         // <lobe>_lobe, and every BRDF built on it
  transcription_bound sample_lobe = kSampling;
  transcription_bound lobe_pdf = kSampling;
  transcription_bound norm[2] = {kAll, kAll};  // <model>_norm of the reflect and the half model
  norm_cost cost = norm_cost::plain;
  transcription_bound norm_fast = kAll;
};

lobe_parity parity_of(lobe_kind l) {
  switch (l) {
    case lobe_kind::modified_schlick: return {kExact, kExact, kExact, {kLog, kLog}, norm_cost::moment, kLog};
    case lobe_kind::schlick: return {kExact, kLogExp, kLog, {kLog, kLog}, norm_cost::moment, kLog};
    case lobe_kind::cosine_power: return {kPow, kLogExp, kPow, {kExact, kExp2}, norm_cost::plain, kAll};
    case lobe_kind::gaussian: return {kExp, kSampling, kExp, {kExpSin, kExpSin}, norm_cost::panels, kExact};
    case lobe_kind::lyon: return {kExact, kLogExp, kExact, {kExact, kExact}, norm_cost::plain, kAll};
    // acos_poly, + - * / sqrt and selects everywhere but the sampler's sin and cos; the
    // normalizations' series loop like a moment (no fast normalization: kExact is unused).
    case lobe_kind::kuijk_blake: return {kExact, kSinCos, kExact, {kExact, kExact}, norm_cost::moment, kExact};
  }
  return {};
}

lobe_parity parity_of(model m) { return parity_of(info(m).lobe); }

// ---------------------------------------------------------------------------------------------
// Inputs per function.

// Edge cases and special-point neighbourhoods at the head of specularity_list(z.inputs, ...).
std::size_t specularity_edge_block(int neighbours) {
  return specularity_edges().size() + specularity_special_points().size() * std::size_t(2 * neighbours + 1);
}

std::vector<float> grid_u_n(const suite_size& z) {
  const std::vector<float> u = cosine_list(z.grid_side, kSeed + 1);
  const std::vector<float> n = specularity_list(z.grid_side, kGridNeighbours, kSeed + 2);
  std::vector<float> out;
  out.reserve(2 * z.grid_side * z.grid_side);
  for (float ni : n)
    for (float ui : u) out.insert(out.end(), {ui, ni});
  return out;
}

std::vector<float> triples_flat(std::size_t total) {
  std::vector<float> out;
  for (const cosine_triple& t : cosine_triples(total, kSeed + 3)) out.insert(out.end(), {t.NoL, t.NoV, t.LoV});
  return out;
}

// (NoL, NoV, LoV, n, coef[, model]) on the grid triples x n.
std::vector<float> brdf_inputs(const suite_size& z, bool with_model) {
  const std::vector<cosine_triple> t = cosine_triples(z.grid_side, kSeed + 4);
  const std::vector<float> n = specularity_list(z.grid_side, kGridNeighbours, kSeed + 5);
  std::vector<float> out;
  std::size_t i = 0;
  for (float ni : n)
    for (const cosine_triple& c : t) {
      out.insert(out.end(), {c.NoL, c.NoV, c.LoV, ni, coefficient_for(i)});
      if (with_model) out.push_back(float(i % model_count));
      ++i;
    }
  return out;
}

// The energy form of input row i: plain and neumann alternating, and every eighth row a form
// outside the list (read as plain by both twins).
float form_of_row(std::size_t i) { return float(i % 8 == 7 ? energy_form_count : int(i % 2)); }

// brdf_inputs with the energy form of the row (form_of_row) appended after the coefficient (before
// the model id when with_model).
std::vector<float> brdf_form_inputs(const suite_size& z, bool with_model) {
  const std::vector<float> plain = brdf_inputs(z, with_model);
  const std::size_t arity = with_model ? 6 : 5;
  std::vector<float> out;
  out.reserve(plain.size() / arity * (arity + 1));
  for (std::size_t i = 0; i * arity < plain.size(); ++i) {
    const float* row = plain.data() + i * arity;
    out.insert(out.end(), row, row + 5);
    out.push_back(form_of_row(i));
    if (with_model) out.push_back(row[5]);
  }
  return out;
}

// The materials of the material rows, made by the library in float as a renderer's host makes
// them: every model and form at n from the ends of the range through the middle, compensated on
// the conserving coefficient (the recommended material), compensated on the exact one (where the
// form gains, 1 - E is clamped at 0 and E_avg may exceed 1) and plain. Made once per process.
const std::vector<gpu_energy_material>& parity_materials() {
  static const std::vector<gpu_energy_material> materials = [] {
    std::vector<gpu_energy_material> out;
    for (const model_info& mi : model_table)
      for (int f = 0; f < energy_form_count; ++f)
        for (float n : {1e-6f, 0.05f, 0.7f, 3.0f, 50.0f, 2000.0f, 1e7f, 1e10f})
          for (const energy_options o : {energy_options{energy_form(f), true, true}, energy_options{energy_form(f), false, true},
                                         energy_options{energy_form(f), false, false}})
            out.push_back(gpu_material(make_energy_material<float>(mi.id, n, o)));
    return out;
  }();
  return materials;
}

void append_column(std::vector<float>& out, const gpu_energy_material& g) {
  out.insert(out.end(), {float(g.count), g.width, g.y_scale});
  out.insert(out.end(), g.y, g.y + albedo_column_capacity);
  out.insert(out.end(), g.e, g.e + albedo_column_capacity);
}

void append_material(std::vector<float>& out, const gpu_energy_material& g) {
  out.insert(out.end(), {float(g.model), float(g.form), float(g.compensated), g.n, g.coef, g.albedo_scale,
                         g.compensation_scale});
  append_column(out, g);
}

constexpr int kColumnArity = 3 + 2 * albedo_column_capacity;
constexpr int kMaterialArity = 7 + kColumnArity;

// Material rows: a sixteenth of the inputs (a row carries 170 floats of material), the materials
// cycling over the cosines so that every material meets edge cases and stratified directions.
std::size_t material_rows(const suite_size& z) { return z.inputs / 16; }

// (mu, column) rows: mu from the cosine list (edges, NaN and values outside [0, 1] first).
std::vector<float> column_inputs(const suite_size& z) {
  const std::vector<gpu_energy_material>& mats = parity_materials();
  const std::vector<float> mu = cosine_list(material_rows(z), kSeed + 70);
  std::vector<float> out;
  for (std::size_t i = 0; i < mu.size(); ++i) {
    out.push_back(mu[i]);
    append_column(out, mats[i % mats.size()]);
  }
  return out;
}

// (NoL, NoV, LoV, material) rows on the cosine triples.
std::vector<float> material_inputs(const suite_size& z) {
  const std::vector<gpu_energy_material>& mats = parity_materials();
  const std::vector<cosine_triple> t = cosine_triples(material_rows(z), kSeed + 71);
  std::vector<float> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    out.insert(out.end(), {t[i].NoL, t[i].NoV, t[i].LoV});
    append_material(out, mats[i % mats.size()]);
  }
  return out;
}

// (NoL, NoV, LoV, alpha, unused) for GGX: the grid triples x alphas, geometric over
// [ggx_alpha_min, 1] (a GGX alpha a is the exponent 2 / a^2 - 2 of a specularity list) plus the
// clamp's edges and hostile values (0, negative, above 1, NaN, +inf).
std::vector<float> ggx_inputs(const suite_size& z) {
  const std::vector<cosine_triple> t = cosine_triples(z.grid_side, kSeed + 60);
  std::vector<float> alphas = {0.0f, -0.5f, 1.5f, std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::infinity(), ggx_alpha_min<float>, 1.0f};
  const double lo = std::log(double(ggx_alpha_min<float>));
  for (std::size_t k = 0; k < z.grid_side; ++k)
    alphas.push_back(float(std::exp(lo * (1 - double(k) / double(z.grid_side)))));
  std::vector<float> out;
  for (float a : alphas)
    for (const cosine_triple& c : t) out.insert(out.end(), {c.NoL, c.NoV, c.LoV, a, 0.0f});
  return out;
}

// Random unit directions (double, rounded to float) and special configurations: the mirror
// direction (R.V = 1), L = V, L = -V, grazing L, unnormalized N or L and V (lengths in
// [0.25, 4]), zero L. Mirror: N, L only.
std::vector<float> vec_inputs(const suite_size& z, bool with_model, bool mirror_only) {
  std::mt19937 gen(kSeed + 6);
  const std::vector<float> nlist = specularity_list(z.grid_side, kGridNeighbours, kSeed + 7);
  auto unit = [&gen]() {
    for (;;) {
      const double x = 2 * unit_random(gen) - 1, y = 2 * unit_random(gen) - 1, z = 2 * unit_random(gen) - 1;
      const double l = std::sqrt(x * x + y * y + z * z);
      if (l > 1e-3 && l <= 1) return glm::dvec3(x / l, y / l, z / l);
    }
  };
  std::vector<float> out;
  for (std::size_t i = 0; i < z.inputs; ++i) {
    glm::dvec3 N = unit(), L = unit(), V = unit();
    switch (i % 10) {
      case 0: L = 2.0 * glm::dot(N, V) * N - V; break;
      case 1: L = V; break;
      case 2: L = -V; break;
      case 3: L = L - glm::dot(L, N) * N; break;
      case 4: N = N * (0.25 + 3.75 * unit_random(gen)); break;
      case 5:
        L = L * (0.25 + 3.75 * unit_random(gen));
        V = V * (0.25 + 3.75 * unit_random(gen));
        break;
      case 6:
        if (i % 100 == 6) L = glm::dvec3(0);
        break;
      default: break;
    }
    for (const glm::dvec3& d : {N, L, V})
      for (int c = 0; c < 3; ++c) out.push_back(float(d[c]));
    if (mirror_only) {
      out.resize(out.size() - 3);
      continue;
    }
    out.push_back(nlist[i % z.grid_side]);
    out.push_back(coefficient_for(i / z.grid_side));
    if (with_model) out.push_back(float(i % model_count));
  }
  return out;
}

// vec_inputs with the model id and then the energy form, as brdf_form_inputs.
std::vector<float> vec_form_inputs(const suite_size& z) {
  const std::vector<float> plain = vec_inputs(z, true, false);
  std::vector<float> out;
  out.reserve(plain.size() / 12 * 13);
  for (std::size_t i = 0; i * 12 < plain.size(); ++i) {
    out.insert(out.end(), plain.data() + i * 12, plain.data() + i * 12 + 12);
    out.push_back(form_of_row(i));
  }
  return out;
}

// (N, L, V, material) rows: vec_inputs' directions with the materials cycling.
std::vector<float> vec_material_inputs(const suite_size& z) {
  const std::vector<gpu_energy_material>& mats = parity_materials();
  const std::vector<float> dirs = vec_inputs(z, false, false);
  std::vector<float> out;
  for (std::size_t i = 0; i < material_rows(z); ++i) {
    out.insert(out.end(), dirs.data() + i * 11, dirs.data() + i * 11 + 9);
    append_material(out, mats[i % mats.size()]);
  }
  return out;
}

std::vector<float> sampling_vec_inputs(const suite_size& z, bool pdf_vec, std::uint32_t seed);  // the sampling group's

// (N, V, xi1, xi2, material) rows: sampling_vec_inputs' directions and numbers (V below the
// horizon, grazing and equal to N among them) with the materials cycling; every eighth row
// draws at xi1 = 0 and at the largest float below 1, the two ends of the branch on xi1 < P.
std::vector<float> sample_material_inputs(const suite_size& z) {
  const std::vector<gpu_energy_material>& mats = parity_materials();
  const std::vector<float> draws = sampling_vec_inputs(z, false, kSeed + 72);
  const std::size_t rows = std::min(material_rows(z), draws.size() / 11);
  std::vector<float> out;
  for (std::size_t i = 0; i < rows; ++i) {
    const float* d = draws.data() + i * 11;
    out.insert(out.end(), d + 1, d + 7);
    const float xi1 = i % 8 == 6 ? 0.0f : i % 8 == 7 ? std::nextafter(1.0f, 0.0f) : d[9];
    out.insert(out.end(), {xi1, d[10]});
    append_material(out, mats[i % mats.size()]);
  }
  return out;
}

// (p[0..D], n, C, k, s0) for rational_moment<D>: the core's two configurations of that degree
// alternating on the 1-D n list (so the switch points are dense), and on 1/8 of the inputs
// random polynomials, C in [0.5, 3], k in {1, 2}, s0 in [0, 0.95] or 1/sqrt2.
std::vector<float> moment_inputs(const suite_size& z, int D) {
  std::mt19937 gen(kSeed + 8 + std::uint32_t(D));
  const std::vector<float> n = specularity_list(z.inputs, z.neighbours, kSeed + 9);
  const float c = 1.25f, s_half = inv_sqrt2_v<float>;
  std::vector<float> out;
  for (std::size_t i = 0; i < z.inputs; ++i) {
    // The core clamps n into [1e-6, 1e10] before the moment; so does this list.
    const float ni = std::min(std::max(n[i], specularity_min<float>), specularity_max<float>);
    std::vector<float> p(std::size_t(D) + 1, 0.0f);
    float C = 1.0f, s0 = 0.0f;
    int k = 1;
    if (i % 8 == 7) {
      for (float& pi : p) pi = float(4 * unit_random(gen) - 2);
      C = float(0.5 + 2.5 * unit_random(gen));
      k = 1 + int(gen() % 2);
      s0 = (gen() % 2) ? s_half : float(0.95 * unit_random(gen));
    } else if (D == 2) {
      if (i % 2 == 0) {  // modified_schlick_moment: P = 2u^2/c, C = c, k = 2
        p[2] = 2.0f / c;
        C = c;
        k = 2;
      } else {  // schlick_moment: P = u^2, C = 1, k = 1
        p[2] = 1.0f;
      }
    } else {
      s0 = s_half;
      if (i % 2 == 0) {  // modified_schlick_half_moment: (4 s^4 - 2 s^2) / c
        p[2] = -2.0f / c;
        p[4] = 4.0f / c;
        C = c;
        k = 2;
      } else {  // schlick_half_moment: 2 s^4 - s^2
        p[2] = -1.0f;
        p[4] = 2.0f;
      }
    }
    out.insert(out.end(), p.begin(), p.end());
    out.insert(out.end(), {ni, C, float(k), s0});
  }
  return out;
}

// (n, ratio numerator) in the series' domain: n >= 16 with 2 (reflect), n >= 64 with 8 (half).
std::vector<float> dawson_inputs(const suite_size& z) {
  std::mt19937 gen(kSeed + 10);
  std::vector<float> n2 = {16.0f, 17.0f, 1e10f, 1e3f}, n8 = {64.0f, 65.0f, 1e10f, 1e3f};
  add_log_strata(n2, 16, 1e10, int(z.inputs / 2 - n2.size()), gen);
  add_log_strata(n8, 64, 1e10, int(z.inputs / 2 - n8.size()), gen);
  std::vector<float> out;
  for (std::size_t i = 0; i < z.inputs / 2; ++i) out.insert(out.end(), {n2[i], 2.0f, n8[i], 8.0f});
  return out;
}

// (n, freq, upper, panels) as gaussian_energy / gaussian_half_energy call it below their
// series thresholds.
std::vector<float> panel_inputs(const suite_size& z) {
  std::mt19937 gen(kSeed + 11);
  std::vector<float> a = {1e-6f, 1e-3f, 1.0f, 1.25f, std::nextafter(16.0f, 0.0f)};
  std::vector<float> b = {1e-6f, 1e-3f, 1.0f, 1.25f, std::nextafter(64.0f, 0.0f)};
  add_log_strata(a, 1e-6, 16, int(z.inputs / 2 - a.size()), gen);
  add_log_strata(b, 1e-6, 64, int(z.inputs / 2 - b.size()), gen);
  const float half_pi = 0.5f * pi_v<float>, quarter_pi = 0.25f * pi_v<float>;
  std::vector<float> out;
  for (std::size_t i = 0; i < z.inputs / 2; ++i)
    out.insert(out.end(), {a[i], 2.0f, half_pi, float(detail::gaussian_panels), b[i], 4.0f, quarter_pi,
                           float(detail::gaussian_half_panels)});
  return out;
}

// n followed by a model id (i mod model_count) or by every (model, method) pair in turn.
std::vector<float> with_ids(const std::vector<float>& n, bool methods) {
  std::vector<float> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(n[i]);
    if (methods) {
      const int combo = int(i % std::size_t(model_count * norm_method_count));
      out.push_back(float(combo / norm_method_count));
      out.push_back(float(combo % norm_method_count));
    } else {
      out.push_back(float(i % std::size_t(model_count)));
    }
  }
  return out;
}

// One job over `count` inputs of `arity` floats: for the constants and probe shaders.
std::vector<float> run_single(backend& device, group g, int fn, const std::vector<float>& in, int arity,
                              std::size_t count) {
  std::vector<float> out(count, std::numeric_limits<float>::quiet_NaN());
  const std::vector<parity_job> jobs = {
      {std::uint32_t(fn), std::uint32_t(arity), 1, std::uint32_t(count), 0, 0, 0, 0}};
  device.run(g, in, out, jobs, count);
  return out;
}

}  // namespace

std::vector<function_case> common_cases(const suite_size& z) {
  const std::vector<float> xs = scalar_list(z.inputs, kSeed);
  std::vector<float> pw;
  for (std::size_t i = 0; i < z.inputs; ++i) pw.insert(pw.end(), {xs[i], float(i % 9)});
  const input_set x = share(xs);
  const input_set n = share(specularity_list(z.inputs, z.neighbours, kSeed + 12));
  const input_set t = share(triples_flat(z.inputs));
  const std::size_t edges = specularity_edge_block(z.neighbours);
  return {
      make_case(SBRDF_PARITY_SATURATE, "saturate", group::common, 1, x),
      make_case(SBRDF_PARITY_NONNEGATIVE, "nonnegative", group::common, 1, x),
      make_case(SBRDF_PARITY_CLAMP_SPECULARITY, "clamp_specularity", group::common, 1, n),
      make_case(SBRDF_PARITY_FLOOR_DENOMINATOR, "floor_denominator", group::common, 1, x),
      make_case(SBRDF_PARITY_ACOS_POLY, "acos_poly", group::common, 1, x),
      make_case(SBRDF_PARITY_LOBE_ACOS, "lobe_acos", group::common, 1, x),
      make_case(SBRDF_PARITY_REFLECT_COSINE, "reflect_cosine", group::common, 3, t),
      make_case(SBRDF_PARITY_HALF_COSINE, "half_cosine", group::common, 3, t),
      make_case(SBRDF_PARITY_ABOVE_HORIZON, "above_horizon", group::common, 3, t),
      make_case(SBRDF_PARITY_INTEGER_POWER, "detail::integer_power", group::common, 2, share(pw)),
      make_case(SBRDF_PARITY_RATIONAL_MOMENT_2, "detail::rational_moment<T,2>", group::common, 7, share(moment_inputs(z, 2)),
                kLog, kMomentStride / 2, edges),
      make_case(SBRDF_PARITY_RATIONAL_MOMENT_4, "detail::rational_moment<T,4>", group::common, 9, share(moment_inputs(z, 4)),
                kLog, kMomentStride / 2, edges),
  };
}

std::vector<function_case> lobe_cases(const suite_size& z) {
  const std::vector<float> g = grid_u_n(z);
  const std::vector<float> tr = triples_flat(z.inputs);
  std::vector<float> lun, lc;
  for (std::size_t i = 0; i < z.inputs; ++i)
    lun.insert(lun.end(), {float(i % std::size_t(lobe_count)), g[2 * i], g[2 * i + 1]});
  for (std::size_t i = 0; i < z.inputs; ++i) lc.insert(lc.end(), {float(i % 2), tr[3 * i], tr[3 * i + 1], tr[3 * i + 2]});
  const input_set un = share(g);
  std::vector<function_case> cases;
  for (int l = 0; l < lobe_count; ++l) {
    const lobe_kind kind = lobe_kind(l);
    cases.push_back(make_case(SBRDF_PARITY_LOBE_OF(l), std::string(lobe_name(kind)) + "_lobe", group::lobes, 2, un,
                              parity_of(kind).lobe));
  }
  cases.push_back(make_case(SBRDF_PARITY_LOBE, "lobe(kind, u, n)", group::lobes, 3, share(lun), kAll));
  cases.push_back(make_case(SBRDF_PARITY_LOBE_COSINE, "lobe_cosine(param, ...)", group::lobes, 4, share(lc)));
  return cases;
}

std::vector<function_case> norm_cases(const suite_size& z) {
  const std::vector<float> nv = specularity_list(z.inputs, z.neighbours, kSeed + 13);
  const input_set n = share(nv);
  const std::size_t e = specularity_edge_block(z.neighbours);
  const std::size_t g = specularity_edges().size();  // the neighbourhoods of 16, 64 are strided too
  // The lobes' own moments and energies, then every model's normalizations.
  std::vector<function_case> cases = {
      make_case(SBRDF_PARITY_MODIFIED_SCHLICK_MOMENT, "modified_schlick_moment", group::norms, 1, n, kLog, kMomentStride, e),
      make_case(SBRDF_PARITY_MODIFIED_SCHLICK_HALF_MOMENT, "modified_schlick_half_moment", group::norms, 1, n, kLog, kMomentStride, e),
      make_case(SBRDF_PARITY_SCHLICK_MOMENT, "schlick_moment", group::norms, 1, n, kLog, kMomentStride, e),
      make_case(SBRDF_PARITY_SCHLICK_HALF_MOMENT, "schlick_half_moment", group::norms, 1, n, kLog, kMomentStride, e),
      make_case(SBRDF_PARITY_GAUSSIAN_ENERGY, "gaussian_energy", group::norms, 1, n, kExpSin, kGaussianStride, g),
      make_case(SBRDF_PARITY_GAUSSIAN_HALF_ENERGY, "gaussian_half_energy", group::norms, 1, n, kExpSin, kGaussianStride, g),
      make_case(SBRDF_PARITY_GAUSSIAN_DAWSON_SERIES, "detail::gaussian_dawson_series", group::norms, 2,
                share(dawson_inputs(z))),
      make_case(SBRDF_PARITY_GAUSSIAN_PANEL_INTEGRAL, "detail::gaussian_panel_integral", group::norms, 4,
                share(panel_inputs(z)), kExpSin, kGaussianStride, 10),
      make_case(SBRDF_PARITY_NORM, "norm(model, n)", group::norms, 2, share(with_ids(nv, false)), kAll, kDispatchStride, e),
      make_case(SBRDF_PARITY_NORM_ANALYTIC, "norm_analytic(model, method, n)", group::norms, 3,
                share(with_ids(nv, true)), kAll, kDispatchStride, e),
  };
  for (const model_info& mi : model_table) {
    const lobe_parity lp = parity_of(mi.id);
    const std::size_t stride = lp.cost == norm_cost::moment ? kMomentStride : lp.cost == norm_cost::panels ? kGaussianStride : 1;
    const std::size_t edges = lp.cost == norm_cost::moment ? e : lp.cost == norm_cost::panels ? g : 0;
    const int m = int(mi.id);
    cases.push_back(make_case(SBRDF_PARITY_NORM_OF(m), std::string(mi.name) + "_norm", group::norms, 1, n,
                              lp.norm[int(mi.param)], stride, edges));
    if (supports(mi.id, norm_method::paper))
      cases.push_back(make_case(SBRDF_PARITY_NORM_PAPER_OF(m), std::string(mi.name) + "_norm_paper", group::norms, 1, n));
    if (supports(mi.id, norm_method::blinn8))
      cases.push_back(make_case(SBRDF_PARITY_NORM_BLINN8_OF(m), std::string(mi.name) + "_norm_blinn8", group::norms, 1, n));
  }
  return cases;
}

std::vector<function_case> brdf_cases(const suite_size& z) {
  const input_set in = share(brdf_inputs(z, false));
  std::vector<function_case> cases;
  for (const model_info& mi : model_table)
    cases.push_back(make_case(SBRDF_PARITY_BRDF_OF(int(mi.id)), std::string(mi.name) + "_brdf", group::brdf, 5, in,
                              parity_of(mi.id).lobe));
  cases.push_back(make_case(SBRDF_PARITY_BRDF, "brdf(model, ...)", group::brdf, 6, share(brdf_inputs(z, true)), kAll));
  // Energy forms: the plain BRDF times 1 / max(N.L, N.V) (a select, a division, a product).
  const input_set f = share(brdf_form_inputs(z, false));
  cases.push_back(make_case(SBRDF_PARITY_FORM_SCALE, "form_scale(form, NoL, NoV)", group::brdf, 6, f, kExact));
  for (const model_info& mi : model_table)
    cases.push_back(make_case(SBRDF_PARITY_BRDF_FORM_OF(int(mi.id)), "brdf<" + std::string(mi.name) + ">(form, ...)",
                              group::brdf, 6, f, parity_of(mi.id).lobe));
  cases.push_back(
      make_case(SBRDF_PARITY_BRDF_FORM, "brdf(model, form, ...)", group::brdf, 7, share(brdf_form_inputs(z, true)), kAll));
  // GGX (ggx.glsl): + - * / sqrt and selects only.
  const input_set g = share(ggx_inputs(z));
  cases.push_back(make_case(SBRDF_PARITY_GGX_DISTRIBUTION, "ggx_distribution", group::brdf, 5, g, kExact));
  cases.push_back(make_case(SBRDF_PARITY_GGX_VISIBILITY, "ggx_visibility", group::brdf, 5, g, kExact));
  cases.push_back(make_case(SBRDF_PARITY_GGX_BRDF, "ggx_brdf", group::brdf, 5, g, kExact));
  return cases;
}

// The fitted albedo's column (log, sqrt, acos_poly) and the compensation on top of every model's
// form, from the cosines and from directions.
std::vector<function_case> material_cases(const suite_size& z) {
  const input_set mats = share(material_inputs(z));
  return {
      make_case(SBRDF_PARITY_COLUMN_ALBEDO, "column_albedo(column, mu)", group::materials, 1 + kColumnArity,
                share(column_inputs(z)), kLog, kMaterialStride, kMaterialEdges),
      make_case(SBRDF_PARITY_COMPENSATION_BRDF, "compensation_brdf(material, NoL, NoV)", group::materials,
                3 + kMaterialArity, mats, kLog, kMaterialStride, kMaterialEdges),
      make_case(SBRDF_PARITY_MATERIAL_BRDF, "brdf(material, NoL, NoV, LoV)", group::materials, 3 + kMaterialArity, mats,
                kAll, kMaterialStride, kMaterialEdges),
      make_case(SBRDF_PARITY_MATERIAL_BRDF_VEC, "brdf(material, N, L, V)", group::materials, 9 + kMaterialArity,
                share(vec_material_inputs(z)), kAll, kMaterialStride, kMaterialEdges),
      make_case(SBRDF_PARITY_MATERIAL_PDF, "pdf(material, N, V, L)", group::materials, 9 + kMaterialArity,
                share(vec_material_inputs(z)), kSampling, kMaterialStride, kMaterialEdges),
      make_case(SBRDF_PARITY_MATERIAL_SAMPLE, "sample(material, N, V, xi1, xi2)", group::materials, 8 + kMaterialArity,
                share(sample_material_inputs(z)), kSampling, kMaterialStride, kMaterialEdges, 6),

  };
}

std::vector<function_case> vec_cases(const suite_size& z) {
  const input_set in = share(vec_inputs(z, false, false));
  std::vector<function_case> cases = {
      make_case(SBRDF_PARITY_BRDF_VEC, "brdf(model, N, L, V, ...)", group::vec, 12, share(vec_inputs(z, true, false)), kAll),
      make_case(SBRDF_PARITY_BRDF_FORM_VEC, "brdf(model, form, N, L, V, ...)", group::vec, 13, share(vec_form_inputs(z)),
                kAll),
      make_case(SBRDF_PARITY_MIRROR, "mirror(N, L)", group::vec, 6, share(vec_inputs(z, false, true)), kExact, 1, 0, 3),
  };
  for (const model_info& mi : model_table)
    cases.push_back(make_case(SBRDF_PARITY_BRDF_VEC_OF(int(mi.id)), "brdf<" + std::string(mi.name) + ">(N, L, V, ...)",
                              group::vec, 11, in, parity_of(mi.id).lobe));
  return cases;
}

namespace {

// (x, model id, kind) for every fit of conversion_fits: kConversionPoints x per fit, log-spaced over
// its fitted range widened by e on each side (the clamp of t at the ends), then the hostile x
// (0, negative, NaN, infinities, FLT_MIN, the clamp ends) and a model and a kind without fits
// (-1 in both twins). 12 models x 4 kinds x 2500 = 120,000 inputs.
constexpr int kConversionPoints = 2500;
std::vector<float> conversion_inputs() {
  const float hostile[] = {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                           -std::numeric_limits<float>::infinity(), FLT_MIN, 1e-6f, 1e10f, 1e30f, 1.0f};
  std::vector<float> out;
  for (const conversion_fit& f : conversion_fits) {
    const float m = float(int(f.m)), k = float(int(f.kind));
    for (float x : hostile) out.insert(out.end(), {x, m, k});
    for (int j = 0; j < kConversionPoints; ++j) {
      const double lx = (f.lo - 1) + (f.hi - f.lo + 2) * j / (kConversionPoints - 1);
      out.insert(out.end(), {float(std::exp(lx)), m, k});
    }
  }
  out.insert(out.end(), {10.0f, float(model_count), 0.0f, 10.0f, 0.0f, 7.0f});  // no such model, no such kind
  return out;
}

}  // namespace

std::vector<function_case> fast_norm_cases(const suite_size& z) {
  const input_set n = share(specularity_list(z.inputs, z.neighbours, kSeed + 14));
  std::vector<function_case> cases;
  for (const model_info& mi : model_table)
    if (supports(mi.id, norm_method::fast))
      cases.push_back(make_case(SBRDF_PARITY_NORM_FAST_OF(int(mi.id)), std::string(mi.name) + "_norm_fast",
                                group::fast_norm, 1, n, parity_of(mi.id).norm_fast));
  // The fitted conversions (conversion.glsl): a log, 15 Clenshaw steps and an exp.
  cases.push_back(make_case(SBRDF_PARITY_CONVERSION_FAST, "conversion_fast(model, kind, x)", group::fast_norm, 3,
                            share(conversion_inputs()), kLogExp));
  return cases;
}


namespace {

// Inputs per sampling function: suite_size::sampling_inputs. Every result that calls cos, sin, exp
// or log mismatches the C++ float value on a share of the inputs, and each mismatch is decided by
// its own lavapipe-model interval (one per output component, through every decision path of the
// sampler): about 25 s for the group at 2^20 inputs on the 2-core CI machine.
// Intervals of check 2 on every kSamplingStride-th input after the edge block: 2^14 per function,
// the dominant cost otherwise.
constexpr std::size_t kSamplingStride = 64;

// (xi, n): xi stratified on [0, 1] with the edges 0, FLT_MIN, 1 - ulp, 1 and out-of-range values
// at the head, n from the specularity list (its special points: 1, 1.25, the clamp ends).
std::vector<float> sampling_xi_n(const suite_size& z, std::uint32_t seed) {
  std::mt19937 gen(seed);
  const std::size_t side = 256;
  std::vector<float> n = specularity_list(side, 1, seed + 1);
  std::vector<float> xi = {0.0f, FLT_MIN, 1e-30f, 0.5f, std::nextafter(1.0f, 0.0f), 1.0f, -0.5f, 2.0f};
  add_linear_strata(xi, 0, 1, int(z.sampling_inputs / side - xi.size()), gen);
  std::vector<float> out;
  for (float ni : n)
    for (float x : xi) out.insert(out.end(), {x, ni});
  return out;
}

std::vector<float> sampling_u_n(const suite_size& z, std::uint32_t seed) {
  const std::size_t side = 256;
  const std::vector<float> u = cosine_list(z.sampling_inputs / side, seed);
  const std::vector<float> n = specularity_list(side, 1, seed + 1);
  std::vector<float> out;
  for (float ni : n)
    for (float ui : u) out.insert(out.end(), {ui, ni});
  return out;
}

glm::dvec3 random_unit(std::mt19937& gen) {
  for (;;) {
    const double x = 2 * unit_random(gen) - 1, y = 2 * unit_random(gen) - 1, z = 2 * unit_random(gen) - 1;
    const double l = std::sqrt(x * x + y * y + z * z);
    if (l > 1e-3 && l <= 1) return glm::dvec3(x / l, y / l, z / l);
  }
}

// (model, N, V, n, coef, xi1, xi2) or, for pdf_vec, (model, N, V, L, n): random unit N, V above
// and below the horizon, grazing V, V = N, and for pdf_vec L at the mirror direction, at -V, at V.
std::vector<float> sampling_vec_inputs(const suite_size& z, bool pdf_vec, std::uint32_t seed) {
  std::mt19937 gen(seed);
  const std::vector<float> nlist = specularity_list(256, 1, seed + 1);
  std::vector<float> out;
  for (std::size_t i = 0; i < z.sampling_inputs; ++i) {
    glm::dvec3 N = random_unit(gen), V = random_unit(gen), L = random_unit(gen);
    switch (i % 8) {
      case 0: V = N; break;
      case 1: V = V - glm::dot(V, N) * N; V = V / std::max(glm::length(V), 1e-30); break;  // grazing
      case 2: L = 2.0 * glm::dot(N, V) * N - V; break;
      case 3: L = -V; break;
      case 4: L = V; break;
      default: break;
    }
    out.push_back(float(i % model_count));
    for (const glm::dvec3& d : {N, V})
      for (int c = 0; c < 3; ++c) out.push_back(float(d[c]));
    if (pdf_vec) {
      for (int c = 0; c < 3; ++c) out.push_back(float(L[c]));
      out.push_back(nlist[i % nlist.size()]);
    } else {
      out.push_back(nlist[i % nlist.size()]);
      out.push_back(coefficient_for(i / nlist.size()));
      out.push_back(float(unit_random(gen)));
      out.push_back(float(unit_random(gen)));
    }
  }
  return out;
}

}  // namespace

std::vector<function_case> sampling_cases(const suite_size& z) {
  const std::size_t count = z.sampling_inputs;
  std::mt19937 gen(kSeed + 40);
  std::vector<float> ex = {0.0f, 0.5f, -0.5f, std::nextafter(0.5f, 0.0f), std::nextafter(-0.5f, 0.0f), 80.0f, -80.0f};
  add_linear_strata(ex, -0.6, 0.6, int(count / 2), gen);
  add_linear_strata(ex, -80, 80, int(count - ex.size()), gen);
  std::vector<float> lr;
  {
    std::vector<float> p;
    add_log_strata(p, 1e-6, 1e10, int(count), gen);
    for (std::size_t i = 0; i < count; ++i) {
      const float q = i % 2 ? float(double(p[i]) * (1 + 2 * (unit_random(gen) - 0.5))) : p[(i * 7919) % p.size()];
      lr.insert(lr.end(), {p[i], q > 0 ? q : p[i]});
    }
  }
  std::vector<float> ob;
  for (const glm::dvec3& d : {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1), glm::dvec3(1e-4, 0, -1), glm::dvec3(0)})
    for (int c = 0; c < 3; ++c) ob.push_back(float(d[c]));
  while (ob.size() < 3 * count) {
    const glm::dvec3 d = random_unit(gen);
    for (int c = 0; c < 3; ++c) ob.push_back(float(d[c]));
  }
  std::vector<float> lw;
  for (std::size_t i = 0; i < count; ++i) {
    const float x = i < 4 ? float(i % 2) : float(unit_random(gen));
    const float l = i % 16 == 0 ? 0.0f : i % 16 == 1 ? 1.0f : float(unit_random(gen));
    lw.insert(lw.end(), {x, l});
  }
  std::vector<float> tri;
  const std::vector<float> nlist = specularity_list(256, 1, kSeed + 41);
  std::size_t k = 0;
  for (const cosine_triple& t : cosine_triples(count, kSeed + 42)) {
    tri.insert(tri.end(), {float(k % model_count), t.NoL, t.NoV, t.LoV, nlist[k % nlist.size()]});
    ++k;
  }
  const input_set xin = share(sampling_xi_n(z, kSeed + 43));
  const input_set svec = share(sampling_vec_inputs(z, false, kSeed + 47));
  const input_set tris = share(tri);
  std::vector<float> mxi, mu;
  {
    const std::vector<float> a = sampling_xi_n(z, kSeed + 51), b = sampling_u_n(z, kSeed + 53);
    for (std::size_t i = 0; i < a.size() / 2; ++i) mxi.insert(mxi.end(), {float(i % model_count), a[2 * i], a[2 * i + 1]});
    for (std::size_t i = 0; i < b.size() / 2; ++i) mu.insert(mu.end(), {float(i % model_count), b[2 * i], b[2 * i + 1]});
  }
  const input_set uin = share(sampling_u_n(z, kSeed + 45));
  const std::size_t S = kSamplingStride, E = 64;
  std::vector<function_case> cases = {
      make_case(SBRDF_PARITY_EXPREL, "detail::exprel", group::sampling, 1, share(ex), kExp, S, E),
      make_case(SBRDF_PARITY_LOG_RATIO, "detail::log_ratio", group::sampling, 2, share(lr), kLog, S, E),
      make_case(SBRDF_PARITY_ORTHONORMAL_BASIS, "orthonormal_basis", group::sampling, 3, share(ob), kExact, S, E, 6),
      make_case(SBRDF_PARITY_LINEAR_WARP, "detail::linear_warp", group::sampling, 2, share(lw), kExact, S, E, 2),
      make_case(SBRDF_PARITY_SAMPLE, "sample(model, N, V, n, coef, xi1, xi2)", group::sampling, 11, svec, kSampling,
                S, E, 6),
      make_case(SBRDF_PARITY_PDF, "pdf(model, NoL, NoV, LoV, n)", group::sampling, 5, tris, kSampling, S, E),
      make_case(SBRDF_PARITY_SAMPLE_LOBE, "sample_lobe<M>(xi, n)", group::sampling, 3, share(mxi), kSampling, S, E, 4),
      make_case(SBRDF_PARITY_LOBE_PDF, "lobe_pdf<M>(u, n)", group::sampling, 3, share(mu), kSampling, S, E),
      make_case(SBRDF_PARITY_PDF_VEC, "pdf(model, N, V, L, n)", group::sampling, 11,
                share(sampling_vec_inputs(z, true, kSeed + 49)), kSampling, S, E),
  };
  for (int l = 0; l < lobe_count; ++l) {
    const lobe_parity lp = parity_of(lobe_kind(l));
    const std::string name = lobe_name(lobe_kind(l));
    cases.push_back(make_case(SBRDF_PARITY_SAMPLE_LOBE_OF(l), name + "_sample_lobe", group::sampling, 2, xin,
                              lp.sample_lobe, S, E, 4));
    cases.push_back(make_case(SBRDF_PARITY_LOBE_PDF_OF(l), name + "_lobe_pdf", group::sampling, 2, uin, lp.lobe_pdf, S, E));
  }
  for (const model_info& mi : model_table) {
    const int m = int(mi.id);
    cases.push_back(make_case(SBRDF_PARITY_SAMPLE_OF(m), std::string(mi.name) + "_sample", group::sampling, 11, svec,
                              kSampling, S, E, 6));
    cases.push_back(make_case(SBRDF_PARITY_PDF_OF(m), std::string(mi.name) + "_pdf", group::sampling, 5, tris,
                              kSampling, S, E));
  }
  return cases;
}

void check_constants(backend& device) {
  constexpr detail::gk15_table<float> table{};
  // In the order of tests/parity/shaders/parity_constants.comp.
  std::vector<std::pair<const char*, float>> expected = {
      {"pi_v", pi_v<float>},
      {"numeric_limits<float>::min", std::numeric_limits<float>::min()},
      {"numeric_limits<float>::epsilon", std::numeric_limits<float>::epsilon()},
      {"specularity_min", specularity_min<float>},
      {"specularity_max", specularity_max<float>},
      {"inv_sqrt2_v", inv_sqrt2_v<float>},
      {"modified_schlick_c", modified_schlick_c<float>},
      {"detail::rational_moment_series_limit", detail::rational_moment_series_limit<float>},
      {"detail::rational_moment_max_terms", float(detail::rational_moment_max_terms)},
      {"detail::gaussian_series_min_n", detail::gaussian_series_min_n<float>},
      {"detail::gaussian_half_series_min_n", detail::gaussian_half_series_min_n<float>},
      {"detail::gaussian_panels", float(detail::gaussian_panels)},
      {"detail::gaussian_half_panels", float(detail::gaussian_half_panels)},
      {"detail::gaussian_series_max_terms", float(detail::gaussian_series_max_terms)},
  };
  for (int i = 0; i < 8; ++i) expected.push_back({"gk15_table::xgk", table.xgk[i]});
  for (int i = 0; i < 8; ++i) expected.push_back({"gk15_table::wgk", table.wgk[i]});
  expected.push_back({"neumann_min_cosine", neumann_min_cosine<float>});
  expected.push_back({"energy_form::neumann", float(int(energy_form::neumann))});
  expected.push_back({"albedo_column_capacity", float(albedo_column_capacity)});
  // The sizes of the lists, then per model id (one past the end: the last model, as visit_model)
  // the lobe and parametrization, the supports table and the method bits: the GLSL expansion of
  // model_list.inc (cmake/SchlickbrdfGlslTemplates.cmake) against the C++ one (models.hpp).
  for (int count : {model_count, lobe_count, parametrization_count, norm_method_count, energy_form_count})
    expected.push_back({"list size", float(count)});
  auto row = [](int m) { return info(model(m < model_count ? m : model_count - 1)); };
  for (int m = 0; m <= model_count; ++m) expected.push_back({"model lobe", float(int(row(m).lobe))});
  for (int m = 0; m <= model_count; ++m) expected.push_back({"model parametrization", float(int(row(m).param))});
  for (int m = 0; m < model_count; ++m)
    for (int k = 0; k < norm_method_count; ++k)
      expected.push_back({"supports(model, method)", supports(model(m), norm_method(k)) ? 1.0f : 0.0f});
  for (int k = 0; k < norm_method_count; ++k) expected.push_back({"method_bit", float(method_bit(norm_method(k)))});

  const std::vector<float> dummy(1, 0.0f);  // parity_io.glsl's input binding
  const std::vector<float> gpu =
      run_single(device, group::constants, 0, dummy, 0, expected.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    INFO("entry " << i << " (" << expected[i].first << "): GLSL " << gpu[i] << ", C++ " << expected[i].second);
    CHECK(ulp_distance(gpu[i], expected[i].second) == 0);
    mismatches += ulp_distance(gpu[i], expected[i].second) != 0;
  }
  std::printf("parity: constants and model-list expansion: %zu entries, %zu mismatches\n", expected.size(), mismatches);
  check_no_device_messages(device);
}

// The driver model behind check 1 (parity_interval.hpp, lavapipe_model): the built-ins alone,
// on their ranges in the core, against double. Fails when the device is not lavapipe 22.3.6 as
// measured; then the check-1 results of the transcendental functions do not apply either.
void check_driver_model(backend& device, const suite_size& z) {
  struct probe {
    int id;
    const char* name;
    bool core_uses;  // acos: measured and counted only, the twins take acos_poly instead
  };
  // lavapipe 22.3.6's acos is a short polynomial, 1.56e-4 absolute off near 1, outside the Vulkan
  // rule (atan2 at 4096 ulp) on 0.45% of these inputs: the reason the float twins use acos_poly.
  const probe probes[] = {{SBRDF_PARITY_PROBE_EXP, "exp", true},   {SBRDF_PARITY_PROBE_EXP2, "exp2", true},
                          {SBRDF_PARITY_PROBE_LOG, "log", true},   {SBRDF_PARITY_PROBE_LOG2, "log2", true},
                          {SBRDF_PARITY_PROBE_POW, "pow", true},   {SBRDF_PARITY_PROBE_SIN, "sin", true},
                          {SBRDF_PARITY_PROBE_COS, "cos", true},   {SBRDF_PARITY_PROBE_ACOS, "acos", false}};
  const std::size_t count = z.probe_inputs;
  for (const probe& p : probes) {
    std::mt19937 gen(kSeed + std::uint32_t(p.id));
    std::vector<float> in;
    in.reserve(2 * count);
    for (std::size_t i = 0; i < count; ++i) {
      const double r = unit_random(gen), r2 = unit_random(gen);
      double x = 0, y = 0;
      switch (p.id) {
        case SBRDF_PARITY_PROBE_EXP: x = -87 + 175 * r; break;    // normal results
        case SBRDF_PARITY_PROBE_EXP2: x = -126 + 253 * r; break;  // normal results
        case SBRDF_PARITY_PROBE_LOG:
        case SBRDF_PARITY_PROBE_LOG2:  // all normal floats, [0.25, 4], and 1 +- 1e-3
          x = i % 3 == 0 ? std::pow(2.0, -126 + 254 * r) : i % 3 == 1 ? 0.25 + 3.75 * r : 1 + (r - 0.5) * 2e-3;
          break;
        case SBRDF_PARITY_PROBE_POW:  // the cosine-power lobe's domain: u in (0, 1], n in [1e-6, 1e10]
          x = i % 2 ? 1 - std::pow(10.0, -8 * r) : std::pow(10.0, -12 * r);
          y = std::pow(10.0, -6 + 16 * r2);
          break;
        case SBRDF_PARITY_PROBE_ACOS: x = i % 2 ? 1 - std::pow(10.0, -8 * r) : -1 + 2 * r; break;  // [-1, 1], dense at 1
        default: x = -3.14159265 + 6.2831853 * r; break;  // [-pi, pi]
      }
      in.push_back(float(x));
      in.push_back(float(y));
    }
    const std::vector<float> gpu = run_single(device, group::probe, p.id, in, 2, count);
    std::size_t outside = 0, worst_at = 0;
    double max_ulp_exact = 0, max_abs_inside = 0;  // log, log2: absolute error on [0.5, 2]
    double max_abs_acos = 0;  // why lobe_acos is acos_poly in the float twins (docs/gpu-precision.md)
    for (std::size_t i = 0; i < count; ++i) {
      const float xf = in[2 * i], yf = in[2 * i + 1];
      const lvp_float x = lvp_float::input(xf), y = lvp_float::input(yf);
      double exact = 0;
      lvp_float m;
      switch (p.id) {
        case SBRDF_PARITY_PROBE_EXP: exact = std::exp(double(xf)); m = parity::exp(x); break;
        case SBRDF_PARITY_PROBE_EXP2: exact = std::exp2(double(xf)); m = parity::exp2(x); break;
        case SBRDF_PARITY_PROBE_LOG: exact = std::log(double(xf)); m = parity::log(x); break;
        case SBRDF_PARITY_PROBE_LOG2: exact = std::log2(double(xf)); m = parity::log2(x); break;
        case SBRDF_PARITY_PROBE_POW: exact = std::pow(double(xf), double(yf)); m = parity::pow(x, y); break;
        case SBRDF_PARITY_PROBE_SIN: exact = std::sin(double(xf)); m = parity::sin(x); break;
        case SBRDF_PARITY_PROBE_COS: exact = std::cos(double(xf)); m = parity::cos(x); break;
        default: exact = std::acos(double(xf)); m = parity::acos(x); break;
      }
      const bool is_log = p.id == SBRDF_PARITY_PROBE_LOG || p.id == SBRDF_PARITY_PROBE_LOG2;
      if (p.id == SBRDF_PARITY_PROBE_ACOS) max_abs_acos = std::max(max_abs_acos, std::fabs(double(gpu[i]) - exact));
      if (is_log && xf >= 0.5f && xf <= 2.0f)
        max_abs_inside = std::max(max_abs_inside, std::fabs(double(gpu[i]) - exact));
      else if (exact >= FLT_MIN || exact <= -FLT_MIN)
        max_ulp_exact = std::max(max_ulp_exact, std::fabs(double(gpu[i]) - exact) / interval_detail::ulpf(exact));
      if (!m.contains(double(gpu[i]))) {
        if (outside == 0) worst_at = i;
        ++outside;
      }
    }
    std::printf("parity: probe %s: %zu inputs, max %.3g ulp from the exact value (normal results%s), ", p.name, count,
                max_ulp_exact, max_abs_inside > 0 ? ", x outside [0.5, 2]" : "");
    if (max_abs_inside > 0) std::printf("max absolute error %.3g on [0.5, 2], ", max_abs_inside);
    if (max_abs_acos > 0) std::printf("max absolute error %.3g, ", max_abs_acos);
    std::printf("%zu outside the %s\n", outside, p.core_uses ? "lavapipe model" : "Vulkan rule (counted: the core does not call it)");
    if (!p.core_uses) continue;
    INFO(p.name << "(" << in[2 * worst_at] << ", " << in[2 * worst_at + 1] << ") = " << gpu[worst_at]
                << " is outside the lavapipe model (parity_interval.hpp lavapipe_model); device: "
                << device.describe());
    CHECK(outside == 0);
  }
  check_no_device_messages(device);
}

}  // namespace schlickbrdf::parity
