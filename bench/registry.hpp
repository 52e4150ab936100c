#pragma once
// Every benchmark case is registered through add_case(), which names it
// "<section>/<column>/<type>/<model>[/<param>]", applies the run settings of the mode (quick or
// full) and records what one iteration evaluates, so the reporter can turn Google Benchmark's
// time per iteration into time per evaluation and the tables can find each figure again.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace schlickbrdf::bench {

struct config {
  bool quick = false;
  bool json = false;
  bool vulkan = true;          // --no-vulkan turns the Vulkan section off
  bool modes = true;           // --no-modes: do not run the other build modes (modes.hpp)
  double n = 50;               // specularity of every evaluation benchmark
  double min_time_s = 0.1;     // Google Benchmark's minimum time per repetition
  int repetitions = 3;         // the tables show the fastest repetition
  std::string vk_device;       // --vk-device: substring of the device name
  std::string json_out;        // --json-out: also write the JSON document to this file
};

// A value the compiler cannot see through, for floating-point parameters (n, coef) that must not
// be constant-folded into the loops. Not benchmark::DoNotOptimize: with Google Benchmark 1.7.1
// and GCC 12.2, DoNotOptimize(double&) (asm "+m,r") turned n = 10 into 0 at -O2 and above
// (reproduced in isolation; compare google/benchmark#903, GCC PR 92597), which silently
// benchmarked n = 0. A volatile round trip is plain C++ and costs one store and one load.
template <class T>
T opaque(T v) {
  volatile T copy = v;
  return copy;
}

// Which clock a case is judged by.
enum class clock_kind {
  cpu,     // the benchmark thread's CPU time (robust to other processes on a shared machine)
  manual,  // SetIterationTime (Vulkan: host time around the fence of one dispatch)
  wall,    // real time of the whole iteration (UseRealTime: the threads section, where the CPU
           // time of one thread would not show what two threads together deliver)
};

struct case_info {
  std::string section;  // cpu, abstraction, norm, energy, compensation, competitors, threads, vulkan
  std::string column;   // what is measured, e.g. lobe_batch
  std::string type;     // float, double
  std::string model;    // bench model name (library model or ggx)
  std::string param;    // extra key (energy: n; norm: method), may be empty
  double evals_per_iter = 1;  // evaluations (or calls) per benchmark iteration
  clock_kind clock = clock_kind::cpu;
  std::string name() const;
};

struct case_result {
  case_info info;
  std::vector<double> ns_per_iter;  // one entry per repetition
  std::map<std::string, double> counters;  // user counters of the last repetition
  std::string error;                // non-empty when the case reported an error
  double min_ns_per_eval() const;
  double median_ns_per_eval() const;
};

const config& current_config();
void set_config(const config& c);

// Registers fn as one case; returns the Benchmark so a caller can add settings.
benchmark::internal::Benchmark* add_case(const case_info& info, std::function<void(benchmark::State&)> fn);

// All registered cases in registration order.
const std::vector<case_info>& registered_cases();

// Collects every run; prints nothing (the tables are printed after the run, from results()).
class collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;

  const std::map<std::string, case_result>& results() const { return results_; }

 private:
  std::map<std::string, case_result> results_;
};

}  // namespace schlickbrdf::bench
