// schlickbrdf_bench: throughput of every model on the CPU and on Vulkan, with every figure also
// shown as a ratio to the pow-based Phong BRDF measured in the same run. docs/performance.md
// explains the cases and records one full run.
//
//   schlickbrdf_bench [--quick] [--json] [--json-out FILE] [--n N] [--no-vulkan] [--no-modes]
//                     [--vk-device NAME] [--benchmark_...]
//
// --quick: a run of a few seconds (short minimum time, one repetition, a smaller dispatch).
// --json: one JSON document on stdout instead of the tables; --json-out FILE: the tables on
// stdout and the same run's JSON document in FILE (docs/bench/). Google Benchmark's own flags
// (--benchmark_filter=REGEX, ...) are passed through; its console output is not printed.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cpu_cases.hpp"
#include "modes.hpp"
#include "registry.hpp"
#include "report.hpp"
#include "vulkan.hpp"

namespace {

constexpr const char* usage =
    "usage: schlickbrdf_bench [--quick] [--json] [--json-out FILE] [--n N] [--no-vulkan] [--no-modes]\n"
    "                         [--vk-device NAME] [--benchmark_...]\n"
    "  --quick            a run of a few seconds (fewer repetitions, shorter minimum time)\n"
    "  --json             print one JSON document instead of the tables\n"
    "  --json-out FILE    also write the run's JSON document to FILE\n"
    "  --n N              specularity of the evaluation benchmarks (default 50)\n"
    "  --no-vulkan        skip the Vulkan section\n"
    "  --no-modes         do not run the -fno-math-errno and -ffast-math builds beside this one\n"
    "  --vk-device NAME   use the first Vulkan device whose name contains NAME (any case)\n"
    "  Google Benchmark flags (e.g. --benchmark_filter=REGEX) are passed through.\n";

// Quick mode: about a millisecond per case, one repetition.
constexpr double quick_min_time_s = 0.002;
constexpr int quick_repetitions = 1;
// Full mode: 5 repetitions of at least 50 ms; the tables show the fastest (the least disturbed
// by other processes), the JSON also the median.
constexpr double full_min_time_s = 0.05;
constexpr int full_repetitions = 5;

}  // namespace

int main(int argc, char** argv) {
  using namespace schlickbrdf::bench;
  config cfg;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "schlickbrdf_bench: " << flag << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") {
      cfg.quick = true;
    } else if (a == "--json") {
      cfg.json = true;
    } else if (a == "--json-out") {
      cfg.json_out = value("--json-out");
    } else if (a == "--no-vulkan") {
      cfg.vulkan = false;
    } else if (a == "--no-modes") {
      cfg.modes = false;
    } else if (a == "--vk-device") {
      cfg.vk_device = value("--vk-device");
    } else if (a == "--n") {
      std::string v = value("--n");
      char* end = nullptr;
      cfg.n = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(cfg.n >= 1e-3 && cfg.n <= 1e8)) {
        std::cerr << "schlickbrdf_bench: --n must be a number in [1e-3, 1e8], got '" << v << "'\n";
        return 2;
      }
    } else if (a == "--help" || a == "-h") {
      std::cout << usage;
      return 0;
    } else {
      rest.push_back(argv[i]);
    }
  }
  cfg.min_time_s = cfg.quick ? quick_min_time_s : full_min_time_s;
  cfg.repetitions = cfg.quick ? quick_repetitions : full_repetitions;
  set_config(cfg);

  int bargc = static_cast<int>(rest.size());
  benchmark::Initialize(&bargc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) {
    std::cerr << usage;
    return 2;
  }

  register_cpu_vector();
  register_cpu_scalar();
  register_energy();
  register_compensation();
  register_competitors();
  register_limits();
  vulkan_status vk = register_vulkan(cfg);
  // No device: one line, and the run goes on without the Vulkan section (the bench is not a
  // test). The tables print it themselves; with --json, stdout is the document, so stderr.
  if (!vk.available && cfg.vulkan && cfg.json)
    std::cerr << "schlickbrdf_bench: Vulkan section skipped: " << vk.reason << "\n";

  run_context run = begin_run();
  collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  end_run(run);
  benchmark::Shutdown();
  // After this run, not during it: the other builds would compete for the cores.
  const std::vector<mode_run> modes = cfg.modes ? run_other_modes(cfg) : std::vector<mode_run>{};

  if (!print_report(std::cout, cfg, reporter, vk, run, modes)) {
    std::cerr << "schlickbrdf_bench: cannot write " << cfg.json_out << "\n";
    return 1;
  }
  return 0;
}
