// Version of the schlickbrdf GLSL twins. GLSL twin of include/schlickbrdf/version.hpp
// (SCHLICKBRDF_VERSION_* there, SBRDF_VERSION_* here: GLSL names carry the sbrdf prefix).
// CMakeLists.txt checks at configure time, and ctest version_glsl by compiling, that both agree.

#ifndef SBRDF_VERSION_GLSL
#define SBRDF_VERSION_GLSL

#define SBRDF_VERSION_MAJOR 0
#define SBRDF_VERSION_MINOR 1
#define SBRDF_VERSION_PATCH 0

// One number for #if tests: major * 10000 + minor * 100 + patch (0.1.0 is 100).
#define SBRDF_VERSION (SBRDF_VERSION_MAJOR * 10000 + SBRDF_VERSION_MINOR * 100 + SBRDF_VERSION_PATCH)

#endif  // SBRDF_VERSION_GLSL
