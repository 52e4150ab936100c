#pragma once
// The output: one JSON document with every figure and ratio (--json), or the readable tables;
// both printed from the same typed results (report.cpp).

#include <ostream>
#include <string>
#include <vector>

#include "modes.hpp"
#include "registry.hpp"
#include "vulkan.hpp"

namespace schlickbrdf::bench {

// What the machine looked like around the run (load averages from /proc/loadavg).
struct run_context {
  std::vector<double> load_before, load_after;
  std::string started_utc;
  double seconds = 0;
};

run_context begin_run();
void end_run(run_context& run);

// The tables (or, with cfg.json, the JSON document) on os; with cfg.json_out also the JSON
// document into that file. False when the file cannot be written.
// modes: the other build modes' figures (empty when they were not run).
bool print_report(std::ostream& os, const config& cfg, const collector& results, const vulkan_status& vk,
                  const run_context& run, const std::vector<mode_run>& modes);

}  // namespace schlickbrdf::bench
