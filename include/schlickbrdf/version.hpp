#pragma once
// Version of schlickbrdf (semantic versioning; CHANGELOG.md lists what each one changed).
// CMakeLists.txt reads these three lines; shaders/schlickbrdf/version.glsl repeats them for GLSL
// (SBRDF_VERSION_*), and the configure step and ctest version_* check that all agree.
#define SCHLICKBRDF_VERSION_MAJOR 0
#define SCHLICKBRDF_VERSION_MINOR 1
#define SCHLICKBRDF_VERSION_PATCH 0

// One number for #if tests: major * 10000 + minor * 100 + patch (0.1.0 is 100), as fmt does.
#define SCHLICKBRDF_VERSION \
  (SCHLICKBRDF_VERSION_MAJOR * 10000 + SCHLICKBRDF_VERSION_MINOR * 100 + SCHLICKBRDF_VERSION_PATCH)
