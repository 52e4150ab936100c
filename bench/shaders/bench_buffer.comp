#version 450
// Throughput of the specialized model with inputs read from a buffer: (N.L, N.V, L.V, 0) per
// evaluation; evaluation j of invocation i reads element (j * invocations + i) & input_mask, so
// neighbouring invocations read neighbouring elements.
#extension GL_GOOGLE_include_directive : require

#include "bench_common.glsl"

layout(local_size_x = SBRDF_LOCAL_SIZE) in;

layout(std430, set = 0, binding = 1) readonly buffer In { vec4 inputs[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  float acc = 0.0;
  // 4 evaluations per loop iteration, as in the generated variant (pc.evals is a multiple of 4).
  for (uint j = 0u; j < pc.evals; j += 4u) {
    vec4 x0 = inputs[(j * pc.invocations + i) & pc.input_mask];
    vec4 x1 = inputs[((j + 1u) * pc.invocations + i) & pc.input_mask];
    vec4 x2 = inputs[((j + 2u) * pc.invocations + i) & pc.input_mask];
    vec4 x3 = inputs[((j + 3u) * pc.invocations + i) & pc.input_mask];
    acc += bench_brdf(x0.x, x0.y, x0.z);
    acc += bench_brdf(x1.x, x1.y, x1.z);
    acc += bench_brdf(x2.x, x2.y, x2.z);
    acc += bench_brdf(x3.x, x3.y, x3.z);
  }
  result[i] = acc;
}
