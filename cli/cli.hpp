#pragma once
// The `schlickbrdf` command line, as a function so tests and fuzzers can drive it in-process.

#include <ostream>
#include <string>
#include <vector>

namespace schlickbrdf_cli {

// Exit status for bad input (unknown command, model or method, a value out of range, a
// missing value): one line on `err`, nothing on `out`.
constexpr int exit_bad_input = 2;
// Exit status when the work itself failed (a file could not be written, gnuplot failed).
constexpr int exit_failure = 1;

// Runs the program with args (args[0] is the program name). Returns the exit status.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// "schlickbrdf <major>.<minor>.<patch>" from version.hpp: what `schlickbrdf --version` prints.
std::string version_text();

// Parses a double the way the CLI does: the whole string must be a number ("1e3", "0.5");
// returns an empty string on success, else why not.
std::string parse_number(const std::string& text, const std::string& what, double& value);

}  // namespace schlickbrdf_cli
