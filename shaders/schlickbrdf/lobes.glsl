// Every lobe of model_list.inc's SBRDF_LOBE_LIST, one file each: the lobe, its normalizations and
// the draw of its lobe cosine with that draw's density. GLSL twin of include/schlickbrdf/lobes.hpp;
// a new lobe adds its #include here (docs/adding-a-model.md).

#ifndef SBRDF_LOBES_GLSL
#define SBRDF_LOBES_GLSL

#include "cosine_power.glsl"
#include "gaussian.glsl"
#include "kuijk_blake.glsl"
#include "lyon.glsl"
#include "modified_schlick.glsl"
#include "schlick.glsl"

#endif  // SBRDF_LOBES_GLSL
