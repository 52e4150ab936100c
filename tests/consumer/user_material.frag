#version 450
// A user's Vulkan fragment shader with an energy-correct material (README "Energy-correct
// materials in a shader"): the material the host packed with gpu_material(), from a storage buffer.
#extension GL_GOOGLE_include_directive : require
#include "schlickbrdf.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 1) in vec3 v_view;
layout(location = 0) out vec4 frag_color;

// [readme:glsl_material]
layout(std430, set = 0, binding = 1) readonly buffer Materials {
  sbrdf_energy_material materials[];  // sb::gpu_material(mat) on the host, 680 bytes each
};
layout(push_constant) uniform Draw { vec3 light_dir; int material; } draw;

void main() {
  vec3 N = normalize(v_normal), V = normalize(v_view), L = draw.light_dir;
  float f = sbrdf_brdf_vec(materials[draw.material], N, L, V);  // the form's lobe + compensation
  frag_color = vec4(vec3(f * max(dot(N, L), 0.0)), 1.0);
}
// [/readme]
