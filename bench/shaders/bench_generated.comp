#version 450
// Throughput of the specialized model (SBRDF_BENCH_MODEL) with inputs generated in the shader.
#extension GL_GOOGLE_include_directive : require

#include "bench_common.glsl"

layout(local_size_x = SBRDF_LOCAL_SIZE) in;

void main() {
  uint i = gl_GlobalInvocationID.x;
  float acc = 0.0;
  SBRDF_BENCH_GENERATED_SUM(bench_brdf, i, acc)
  result[i] = acc;
}
