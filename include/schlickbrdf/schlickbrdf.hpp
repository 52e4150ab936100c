#pragma once
// Umbrella header of schlickbrdf: normalized modified Schlick and reference BRDF lobes,
// exact normalizations, adaptive Gauss-Kronrod energy checks. GLSL twin: shaders/schlickbrdf.glsl

#include "version.hpp"
#include "common.hpp"
#include "quadrature.hpp"
#include "lobes.hpp"
#include "models.hpp"
#include "energy_form.hpp"
#include "energy.hpp"
#include "ggx.hpp"
#include "conversion.hpp"
#include "energy_threshold.hpp"
#include "fast_norm.hpp"
#include "validate.hpp"
#include "vector.hpp"
#include "batch.hpp"
#include "sampling.hpp"
#include "sampling_efficiency.hpp"
#include "albedo_fit.hpp"
#include "compensation.hpp"
