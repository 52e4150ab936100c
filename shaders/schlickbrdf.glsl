// Umbrella file of the schlickbrdf GLSL twins: normalized modified Schlick and reference BRDF
// lobes, exact normalizations. GLSL twin of include/schlickbrdf/schlickbrdf.hpp
// (the C++-only parts, the adaptive integrator, energy checks and validation, have no twin).
//
// Library file: no #version, no #extension. Vulkan/glslang:
//     #extension GL_GOOGLE_include_directive : require
//     #include "schlickbrdf.glsl"          // glslangValidator -I<prefix>/share/schlickbrdf/shaders
// OpenGL without #include: paste schlickbrdf_all.glsl (the generated amalgamation, installed
// next to this file) after your #version line.

#ifndef SBRDF_SCHLICKBRDF_GLSL
#define SBRDF_SCHLICKBRDF_GLSL

#include "schlickbrdf/version.glsl"
#include "schlickbrdf/common.glsl"
#include "schlickbrdf/sampling_math.glsl"
#include "schlickbrdf/lobes.glsl"
#include "schlickbrdf/fast_norm.glsl"
#include "schlickbrdf/models.glsl"
#include "schlickbrdf/energy_form.glsl"
#include "schlickbrdf/sampling.glsl"
#include "schlickbrdf/albedo_fit.glsl"
#include "schlickbrdf/compensation.glsl"
#include "schlickbrdf/ggx.glsl"
#include "schlickbrdf/conversion.glsl"

#endif  // SBRDF_SCHLICKBRDF_GLSL
