#version 450
// Compile test: the GLSL twins in a Vulkan vertex shader (tests/glsl/CMakeLists.txt).
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "call_all.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 0) out float v_brdf;

layout(push_constant) uniform Push {
  vec3 light_dir;
  float n;
  vec3 view_dir;
} pc;

void main() {
  v_brdf = sbrdf_test_call_all(normalize(a_normal), pc.light_dir, pc.view_dir, pc.n);
  gl_Position = vec4(a_position, 1.0);
}
