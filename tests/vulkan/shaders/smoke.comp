#version 450
// Smoke shader of the Vulkan parity harness: result[i] = a[i] * b[i] + c[i].
#extension GL_GOOGLE_include_directive : require

#include "smoke_common.glsl"

// SBRDF_LOCAL_SIZE comes from tests/vulkan/CMakeLists.txt (glslang -D), as for the C++ side.
layout(local_size_x = SBRDF_LOCAL_SIZE) in;

layout(std430, set = 0, binding = 0) readonly buffer InA { float a[]; };
layout(std430, set = 0, binding = 1) readonly buffer InB { float b[]; };
layout(std430, set = 0, binding = 2) readonly buffer InC { float c[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Out { float result[]; };

layout(push_constant) uniform Push {
  uint count;  // number of valid elements; the last workgroup may run past it
} pc;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.count) return;
  result[i] = smoke_mad(a[i], b[i], c[i]);
}
