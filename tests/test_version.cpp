// Known values: the version. version.hpp is the one source (CMakeLists.txt reads it); the CMake
// project version, the combined macro and `schlickbrdf --version` must say the same. The GLSL twin
// (version.glsl) is checked by the ctest version_glsl, which compiles it against the same number.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include <schlickbrdf/version.hpp>

#include "cli.hpp"

TEST_CASE("known values: version macros, CMake project version and --version agree", "[known_values][version]") {
  const std::string from_macros = std::to_string(SCHLICKBRDF_VERSION_MAJOR) + "." +
                                  std::to_string(SCHLICKBRDF_VERSION_MINOR) + "." +
                                  std::to_string(SCHLICKBRDF_VERSION_PATCH);
  CHECK(from_macros == SBRDF_TEST_PROJECT_VERSION);  // PROJECT_VERSION, from tests/CMakeLists.txt
  CHECK(SCHLICKBRDF_VERSION ==
        SCHLICKBRDF_VERSION_MAJOR * 10000 + SCHLICKBRDF_VERSION_MINOR * 100 + SCHLICKBRDF_VERSION_PATCH);
  std::ostringstream out, err;
  const int status = schlickbrdf_cli::run({"schlickbrdf", "--version"}, out, err);
  CHECK(status == 0);
  CHECK(out.str() == "schlickbrdf " + from_macros + "\n");
  CHECK(err.str().empty());
}
