#version 450
// Compile test: the GLSL twins in a Vulkan fragment shader (tests/glsl/CMakeLists.txt).
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "call_all.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec3 v_view;
layout(location = 0) out vec4 frag_color;

layout(set = 0, binding = 0) uniform Material {
  vec3 light_dir;
  float n;
} material;

void main() {
  vec3 N = normalize(v_normal);
  vec3 V = normalize(v_view);
  frag_color = vec4(vec3(sbrdf_test_call_all(N, material.light_dir, V, material.n)), 1.0);
}
