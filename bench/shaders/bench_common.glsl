// Shared part of the benchmark shaders: the model chosen by a specialization constant, the
// push constants, and the in-shader input generator.
//
// Model selection: SBRDF_BENCH_MODEL is specialization constant 0. The driver sees its value
// when it builds the pipeline, so the switch in sbrdf_brdf() folds to one model's function before
// any code is generated: no per-evaluation dispatch (bench_direct.comp, which calls
// sbrdf_modified_schlick_brdf by name, measures the same throughput).

#ifndef SBRDF_BENCH_COMMON_GLSL
#define SBRDF_BENCH_COMMON_GLSL

#include "schlickbrdf.glsl"
#include "ggx.glsl"

// Bench-only ids after the library's (C++: bench_models.hpp ggx_id = model_count and
// vulkan.cpp inputs_only_id).
#define SBRDF_BENCH_GGX SBRDF_MODEL_COUNT
#define SBRDF_BENCH_INPUTS_ONLY 100

layout(constant_id = 0) const int SBRDF_BENCH_MODEL = 0;

layout(push_constant) uniform Push {
  float n;            // specularity (GGX: alpha)
  float coef;         // normalization coefficient (GGX: unused)
  uint evals;         // evaluations per invocation
  uint invocations;   // invocations in the dispatch
  uint input_mask;    // buffer variant: inputs - 1 (a power of two)
  float cos_step;     // generated variant: rotation of L per evaluation
  float sin_step;
  uint pad;
} pc;

layout(std430, set = 0, binding = 0) writeonly buffer Out { float result[]; };

// BRDF of the specialized model; SBRDF_BENCH_INPUTS_ONLY measures the rest of the loop.
float bench_brdf(float NoL, float NoV, float LoV) {
  if (SBRDF_BENCH_MODEL == SBRDF_BENCH_INPUTS_ONLY) return NoL * NoV + LoV;
  if (SBRDF_BENCH_MODEL == SBRDF_BENCH_GGX) return sbrdf_ggx_brdf(NoL, NoV, LoV, pc.n);
  return sbrdf_brdf(SBRDF_BENCH_MODEL, NoL, NoV, LoV, pc.n, pc.coef);
}

// PCG hash (Jarzynski, Olano 2020, "Hash Functions for GPU Rendering").
uint bench_hash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Top 24 bits as a float in [0, 1).
float bench_unorm(uint h) {
  return float(h >> 8u) * (1.0 / 16777216.0);
}

// Sum of BRDF_FN over pc.evals light directions at one shading point per invocation: N = z,
// V = (sqrt(1 - NoV^2), 0, NoV) with NoV in [0.05, 1) from a hash of the invocation index, L
// starting uniform on the upper hemisphere and rotating about the x axis by a fixed step per
// evaluation, so N.L and L.V both change every time (and L spends part of the turn below the
// horizon, as lights do). Per evaluation the generator costs 7 multiply-adds (the rotation
// recurrence and the two cosines); SBRDF_BENCH_INPUTS_ONLY measures it.
#define SBRDF_BENCH_GENERATED_SUM(BRDF_FN, i, acc)                   \
  {                                                                  \
    uint h = bench_hash(i);                                          \
    float NoV = 0.05 + 0.95 * bench_unorm(h);                        \
    float Vx = sqrt(1.0 - NoV * NoV);                                \
    h = bench_hash(h);                                               \
    float z = bench_unorm(h);                                        \
    h = bench_hash(h);                                               \
    float phi = 6.28318530718 * bench_unorm(h);                      \
    float r = sqrt(1.0 - z * z);                                     \
    float Lx = r * cos(phi);                                         \
    float Ly = r * sin(phi);                                         \
    float Lz = z;                                                    \
    float c = 1.0;                                                   \
    float s = 0.0;                                                   \
    for (uint j = 0u; j < pc.evals; j += 4u) {                       \
      SBRDF_BENCH_STEP(BRDF_FN, acc)                                 \
      SBRDF_BENCH_STEP(BRDF_FN, acc)                                 \
      SBRDF_BENCH_STEP(BRDF_FN, acc)                                 \
      SBRDF_BENCH_STEP(BRDF_FN, acc)                                 \
    }                                                                \
  }

// One evaluation and one rotation step of L (used 4 times per loop iteration, so the loop's own
// bookkeeping is shared by 4 evaluations; pc.evals is a multiple of 4).
#define SBRDF_BENCH_STEP(BRDF_FN, acc)                               \
  {                                                                  \
    float NoL = Ly * s + Lz * c;                                     \
    float LoV = Vx * Lx + NoV * NoL;                                 \
    acc += BRDF_FN(NoL, NoV, LoV);                                   \
    float c2 = c * pc.cos_step - s * pc.sin_step;                    \
    s = s * pc.cos_step + c * pc.sin_step;                           \
    c = c2;                                                          \
  }

#endif  // SBRDF_BENCH_COMMON_GLSL
