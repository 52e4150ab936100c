#include "registry.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace schlickbrdf::bench {
namespace {

config& config_storage() {
  static config c;
  return c;
}

std::vector<case_info>& case_storage() {
  static std::vector<case_info> cases;
  return cases;
}

// Registered name -> index into case_storage().
std::map<std::string, std::size_t>& case_index() {
  static std::map<std::string, std::size_t> index;
  return index;
}

}  // namespace

std::string case_info::name() const {
  std::string s = section + "/" + column + "/" + type + "/" + model;
  if (!param.empty()) s += "/" + param;
  return s;
}

double case_result::min_ns_per_eval() const {
  if (ns_per_iter.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::min_element(ns_per_iter.begin(), ns_per_iter.end()) / info.evals_per_iter;
}

double case_result::median_ns_per_eval() const {
  if (ns_per_iter.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v = ns_per_iter;
  std::sort(v.begin(), v.end());
  std::size_t m = v.size() / 2;
  double med = v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  return med / info.evals_per_iter;
}

const config& current_config() { return config_storage(); }
void set_config(const config& c) { config_storage() = c; }

benchmark::internal::Benchmark* add_case(const case_info& info, std::function<void(benchmark::State&)> fn) {
  const config& cfg = current_config();
  const std::string name = info.name();
  case_index()[name] = case_storage().size();
  case_storage().push_back(info);
  auto* b = benchmark::RegisterBenchmark(name.c_str(), [f = std::move(fn)](benchmark::State& st) { f(st); });
  b->Unit(benchmark::kNanosecond);
  if (info.clock != clock_kind::manual) {
    b->MinTime(cfg.min_time_s);
    b->Repetitions(cfg.repetitions);
  }
  return b;
}

const std::vector<case_info>& registered_cases() { return case_storage(); }

// The machine is described from benchmark::CPUInfo when the report is printed (report.cpp).
bool collector::ReportContext(const Context&) { return true; }

void collector::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& r : runs) {
    if (r.run_type != Run::RT_Iteration) continue;  // aggregates are recomputed from the repetitions
    const std::string& name = r.run_name.function_name;
    auto it = case_index().find(name);
    if (it == case_index().end()) continue;
    case_result& res = results_[name];
    res.info = case_storage()[it->second];
    if (r.error_occurred) {
      res.error = r.error_message;
      continue;
    }
    // Time per iteration in ns (the Unit set in add_case); manual and wall time arrive as real time.
    const double to_ns = 1e9 / benchmark::GetTimeUnitMultiplier(r.time_unit);
    const double t = res.info.clock == clock_kind::cpu ? r.GetAdjustedCPUTime() : r.GetAdjustedRealTime();
    res.ns_per_iter.push_back(t * to_ns);
    for (const auto& kv : r.counters) res.counters[kv.first] = kv.second.value;
  }
}

}  // namespace schlickbrdf::bench
