#version 450
// A user's Vulkan fragment shader: the documented include line, nothing else from the build tree.
#extension GL_GOOGLE_include_directive : require
#include "schlickbrdf.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec3 v_view;
layout(location = 0) out vec4 frag_color;

layout(set = 0, binding = 0) uniform Material {
  vec3 light_dir;  // unit, towards the light
  float n;         // specularity
  vec3 albedo;
  float coef;      // sbrdf_modified_schlick_norm(n), computed once per material on the CPU
} material;

void main() {
  vec3 N = normalize(v_normal);
  vec3 V = normalize(v_view);
  vec3 L = material.light_dir;
  float f = sbrdf_modified_schlick_brdf_vec(N, L, V, material.n, material.coef);
  frag_color = vec4(material.albedo * f * max(dot(N, L), 0.0), 1.0);
}
