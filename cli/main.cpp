// build/bin/schlickbrdf: the command-line front end (see cli.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  return schlickbrdf_cli::run(args, std::cout, std::cerr);
}
