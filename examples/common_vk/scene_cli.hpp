#pragma once
// The command-line options both programs share (CLI11), so "the same settings" is literally the
// same flags:  --size WxH  --models a,b  --n 2,10  --light x,y,z  --exposure E  --form F
// --norm conserving  --compensated
// Bad input prints "<program>: <one line>" on stderr and exits with exit_usage (2), like the
// schlickbrdf CLI.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scene.hpp"

namespace sbrdf_example {

struct scene_cli {
  std::string size;
  std::vector<std::string> models;
  std::vector<std::string> ns;
  std::string light;
  std::string exposure;
  std::string form;
  std::string norm;
  bool compensated = false;
};

// Adds --size, --models, --n, --light, --exposure, --form, --norm, --compensated; the help shows
// the defaults of `defaults`.
void add_scene_options(CLI::App& app, scene_cli& raw, const scene_settings& defaults);
// Validates the raw strings into settings (unset options keep the defaults; models default to all
// in table order). Throws std::invalid_argument with a one-line message.
scene_settings finish_scene(const scene_cli& raw, scene_settings defaults);

// Parses argv; returns an exit status when the program should stop now (--help: 0 after printing
// it; a parse error: exit_usage after one line on stderr), std::nullopt to go on.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

// Strict number parsing for options: the whole text must be a finite number.
double parse_number(const std::string& what, const std::string& text);

}  // namespace sbrdf_example
