#pragma once
// Every lobe of model_list.inc's SBRDF_LOBE_LIST, one header each: the lobe, its normalizations,
// and the draw of its lobe cosine with that draw's density. A new lobe adds its #include here
// (docs/adding-a-model.md). GLSL twin: shaders/schlickbrdf/lobes.glsl.

#include "cosine_power.hpp"
#include "gaussian.hpp"
#include "kuijk_blake.hpp"
#include "lyon.hpp"
#include "modified_schlick.hpp"
#include "schlick.hpp"
