#version 450
// Check of the specialization: modified Schlick called by name, same generator as
// bench_generated.comp. Equal throughput means the specialized switch costs nothing.
#extension GL_GOOGLE_include_directive : require

#include "bench_common.glsl"

layout(local_size_x = SBRDF_LOCAL_SIZE) in;

float direct_brdf(float NoL, float NoV, float LoV) {
  return sbrdf_modified_schlick_brdf(NoL, NoV, LoV, pc.n, pc.coef);
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  float acc = 0.0;
  SBRDF_BENCH_GENERATED_SUM(direct_brdf, i, acc)
  result[i] = acc;
}
