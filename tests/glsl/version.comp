#version 450
// ctest version_glsl: the GLSL twin's version equals version.hpp's (passed in by CMake as
// SBRDF_EXPECTED_VERSION, which CMakeLists.txt read from version.hpp).
#extension GL_GOOGLE_include_directive : require
#include "schlickbrdf.glsl"
#if SBRDF_VERSION != SBRDF_EXPECTED_VERSION
#error "shaders/schlickbrdf/version.glsl disagrees with include/schlickbrdf/version.hpp"
#endif
#if SBRDF_VERSION != SBRDF_VERSION_MAJOR * 10000 + SBRDF_VERSION_MINOR * 100 + SBRDF_VERSION_PATCH
#error "SBRDF_VERSION is not major * 10000 + minor * 100 + patch"
#endif
layout(local_size_x = 1) in;
void main() {}
