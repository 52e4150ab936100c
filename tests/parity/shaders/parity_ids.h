// Function ids of the GLSL parity suite: the one place they are defined. Included by the parity
// shaders (tests/parity/shaders/parity_*.comp, glslang) and by the C++ side
// (tests/parity/parity_functions.hpp), so both switch on the same numbers. Plain #defines: the
// only syntax GLSL and C++ share. Ids are unique across all groups (a shader given an id of
// another group writes NaN, which the suite reports).
// The job table that selects them per workgroup row: parity_io.glsl (ParityJob) and parity_job
// in parity_suite.hpp.

#ifndef SBRDF_PARITY_IDS_H
#define SBRDF_PARITY_IDS_H

// common.glsl (common.hpp, detail/rational_moment.hpp): parity_common.comp
#define SBRDF_PARITY_SATURATE 0
#define SBRDF_PARITY_NONNEGATIVE 1
#define SBRDF_PARITY_CLAMP_SPECULARITY 2
#define SBRDF_PARITY_FLOOR_DENOMINATOR 3
#define SBRDF_PARITY_ACOS_POLY 4
#define SBRDF_PARITY_LOBE_ACOS 5
#define SBRDF_PARITY_REFLECT_COSINE 6
#define SBRDF_PARITY_HALF_COSINE 7
#define SBRDF_PARITY_ABOVE_HORIZON 8
#define SBRDF_PARITY_INTEGER_POWER 9
#define SBRDF_PARITY_RATIONAL_MOMENT_2 10
#define SBRDF_PARITY_RATIONAL_MOMENT_4 11

// Lobes and the lobe dispatch (models.glsl): parity_lobes.comp
#define SBRDF_PARITY_LOBE 24
#define SBRDF_PARITY_LOBE_COSINE 25

// Normalizations, moments, energies: parity_norms.comp
#define SBRDF_PARITY_MODIFIED_SCHLICK_MOMENT 40
#define SBRDF_PARITY_MODIFIED_SCHLICK_HALF_MOMENT 43
#define SBRDF_PARITY_SCHLICK_MOMENT 45
#define SBRDF_PARITY_SCHLICK_HALF_MOMENT 47
#define SBRDF_PARITY_GAUSSIAN_ENERGY 52
#define SBRDF_PARITY_GAUSSIAN_HALF_ENERGY 53
#define SBRDF_PARITY_GAUSSIAN_DAWSON_SERIES 56
#define SBRDF_PARITY_GAUSSIAN_PANEL_INTEGRAL 57
#define SBRDF_PARITY_NORM 58
#define SBRDF_PARITY_NORM_ANALYTIC 59

// BRDFs from the three cosines: parity_brdf.comp (GGX: inputs NoL, NoV, LoV, alpha)
#define SBRDF_PARITY_BRDF 78
#define SBRDF_PARITY_GGX_DISTRIBUTION 80
#define SBRDF_PARITY_GGX_VISIBILITY 81
#define SBRDF_PARITY_GGX_BRDF 82
// Energy forms (energy_form.hpp / energy_form.glsl): inputs NoL, NoV, LoV, n, coef, form (then the
// model id for SBRDF_PARITY_BRDF_FORM); form_scale reads form, NoL and NoV of the same rows.
#define SBRDF_PARITY_FORM_SCALE 83
#define SBRDF_PARITY_BRDF_FORM 84
// Materials (albedo_fit.hpp's column, compensation.hpp / albedo_fit.glsl, compensation.glsl):
// parity_materials.comp. A row
// is the cosine (mu) and an albedo column (count, width, y_scale, y[80], e[80]), or the three
// cosines and a gpu_energy_material (model, form, compensated, n, coef, albedo_scale,
// compensation_scale, then the column), every field as a float.
#define SBRDF_PARITY_COLUMN_ALBEDO 85
#define SBRDF_PARITY_COMPENSATION_BRDF 86
#define SBRDF_PARITY_MATERIAL_BRDF 87
#define SBRDF_PARITY_MATERIAL_BRDF_VEC 88  // brdf(material, N, L, V): N, L, V, then the material
#define SBRDF_PARITY_MATERIAL_PDF 93       // pdf(material, N, V, L): N, V, L, then the material
#define SBRDF_PARITY_MATERIAL_SAMPLE 94    // sample(material, N, V, xi1, xi2): N, V, xi1, xi2, then the material

// Vector wrappers (vector.hpp / models.glsl): parity_vec.comp
#define SBRDF_PARITY_BRDF_VEC 90
#define SBRDF_PARITY_BRDF_FORM_VEC 91  // brdf(model, form, N, L, V, n, coef)
#define SBRDF_PARITY_MIRROR 99

// Fast normalizations (fast_norm.hpp / fast_norm.glsl) and the fitted conversions
// (conversion.hpp / conversion.glsl; inputs x, model id, conversion kind): parity_fast_norm.comp
#define SBRDF_PARITY_CONVERSION_FAST 120

// Importance sampling (sampling.hpp / sampling.glsl): parity_sampling.comp. Multi-output ids
// write their struct members in declaration order (sample_result: L.x, L.y, L.z, pdf, weight,
// valid as 0/1; lobe_sample: cos_theta, sin_theta, density, ratio; orthonormal_basis: b1, b2).
#define SBRDF_PARITY_EXPREL 130
#define SBRDF_PARITY_LOG_RATIO 131
#define SBRDF_PARITY_ORTHONORMAL_BASIS 132
#define SBRDF_PARITY_LINEAR_WARP 133
#define SBRDF_PARITY_SAMPLE 142
#define SBRDF_PARITY_PDF 143
#define SBRDF_PARITY_PDF_VEC 144
#define SBRDF_PARITY_SAMPLE_LOBE 161
#define SBRDF_PARITY_LOBE_PDF 162

// Per-model and per-lobe functions, one id each: the group's base plus the row number of the model
// or lobe in include/schlickbrdf/model_list.inc (the C++ side and the parity shaders expand the
// list's X-macros into their switch cases; room for 40 rows a list). Inputs as the group's
// dispatcher's (the model id there is ignored).
#define SBRDF_PARITY_LOBE_OF(l) (300 + (l))         // <lobe>_lobe: parity_lobes.comp
#define SBRDF_PARITY_SAMPLE_LOBE_OF(l) (340 + (l))  // <lobe>_sample_lobe: parity_sampling.comp
#define SBRDF_PARITY_LOBE_PDF_OF(l) (380 + (l))     // <lobe>_lobe_pdf: parity_sampling.comp
#define SBRDF_PARITY_NORM_OF(m) (420 + (m))         // <model>_norm: parity_norms.comp
#define SBRDF_PARITY_NORM_PAPER_OF(m) (460 + (m))   // <model>_norm_paper: parity_norms.comp
#define SBRDF_PARITY_NORM_BLINN8_OF(m) (500 + (m))  // <model>_norm_blinn8: parity_norms.comp
#define SBRDF_PARITY_NORM_FAST_OF(m) (540 + (m))    // <model>_norm_fast: parity_fast_norm.comp
#define SBRDF_PARITY_BRDF_OF(m) (580 + (m))         // <model>_brdf: parity_brdf.comp
#define SBRDF_PARITY_BRDF_VEC_OF(m) (620 + (m))     // <model>_brdf_vec: parity_vec.comp
#define SBRDF_PARITY_SAMPLE_OF(m) (660 + (m))       // <model>_sample: parity_sampling.comp
#define SBRDF_PARITY_PDF_OF(m) (700 + (m))          // <model>_pdf: parity_sampling.comp
#define SBRDF_PARITY_BRDF_FORM_OF(m) (740 + (m))    // <model>_brdf(form, ...): parity_brdf.comp

// The driver's built-in transcendental functions alone (parity_probe.comp): measured against
// double to check the driver model that check 1 uses (parity_interval.hpp, lavapipe_rules).
#define SBRDF_PARITY_PROBE_EXP 200
#define SBRDF_PARITY_PROBE_EXP2 201
#define SBRDF_PARITY_PROBE_LOG 202
#define SBRDF_PARITY_PROBE_LOG2 203
#define SBRDF_PARITY_PROBE_POW 204
#define SBRDF_PARITY_PROBE_SIN 205
#define SBRDF_PARITY_PROBE_COS 206
#define SBRDF_PARITY_PROBE_ACOS 207

#endif  // SBRDF_PARITY_IDS_H
