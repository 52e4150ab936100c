#pragma once
// `schlickbrdf report`: reproduces the paper's table and error curve next to the exact
// normalization, then measures every model's energy, albedo, maximum albedo and reciprocity.

#include <ostream>
#include <string>

namespace schlickbrdf_cli {

struct report_options {
  std::string out_dir = "out";
  bool plots = true;  // run gnuplot for the PNG plots
};

// Writes out_dir/report.md and the plots; progress goes to `progress`, the summary to `out`.
// Returns 0 on success, else prints one line on `err` and returns exit_failure.
int write_report(const report_options& options, std::ostream& out, std::ostream& progress,
                 std::ostream& err);

}  // namespace schlickbrdf_cli
