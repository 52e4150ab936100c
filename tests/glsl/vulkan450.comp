#version 450
// Compile test: the GLSL twins in a Vulkan compute shader (tests/glsl/CMakeLists.txt).
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "call_all.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer In { vec4 dirs[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { float result[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(result.length())) return;
  result[i] = sbrdf_test_call_all(vec3(0.0, 0.0, 1.0), dirs[2u * i].xyz, dirs[2u * i + 1u].xyz, dirs[2u * i].w);
}
