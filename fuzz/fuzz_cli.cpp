// libFuzzer target on the `schlickbrdf` command line (issue: hardening). The input is split on
// newlines into arguments and handed to schlickbrdf_cli::run. Checked: no crash, no sanitizer
// report, an exit status of 0 or 2 (1 only for `report`, which is skipped: it writes files and
// takes seconds; so is `threshold`, a search of about a second; their parsing is covered by
// tests/test_bad_input.cpp), and on status 2 nothing on
// stdout and exactly one line on stderr.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"schlickbrdf"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    char ch = static_cast<char>(data[i]);
    if (ch == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += ch;
    }
  }
  if (!current.empty()) args.push_back(current);
  if (args.size() > 1 && (args[1] == "report" || args[1] == "threshold")) return 0;
  if (args.size() > 16) return 0;  // long argument lists add nothing but time
  std::ostringstream out, err;
  int rc = schlickbrdf_cli::run(args, out, err);
  if (rc != 0 && rc != schlickbrdf_cli::exit_bad_input) std::abort();
  if (rc == schlickbrdf_cli::exit_bad_input) {
    const std::string e = err.str();
    if (!out.str().empty() || e.empty() || e.find('\n') != e.size() - 1) std::abort();
  }
  return 0;
}
