#version 450
#extension GL_GOOGLE_include_directive : require
// Fragment shader of render_spheres and viewer: per-pixel normal of an analytic sphere under an
// orthographic camera (V = (0, 0, 1)), one directional light plus ambient, Reinhard tone map and
// sRGB encoding. C++ twin (the ctest's reference): sbrdf_example::shade() in
// examples/common_vk/scene.cpp, same operations in the same order (`precise` here,
// -ffp-contract=off there).
#include "schlickbrdf.glsl"
#include "spheres_interface.glsl"

// true: the target is UNORM and this shader encodes sRGB itself (render_spheres, and the viewer
// on a *_UNORM swapchain); false: the target is an *_SRGB format that encodes on store.
layout(constant_id = 0) const bool ENCODE_SRGB = true;

layout(location = 0) flat in vec2 v_center;
layout(location = 1) flat in float v_radius;
layout(location = 2) flat in int v_model;
layout(location = 3) flat in float v_n;
layout(location = 4) flat in float v_coef;
layout(location = 5) flat in int v_form;
layout(location = 6) flat in int v_cell;
layout(location = 7) flat in int v_compensated;

// The compensated cells' materials, one per cell (C++ gpu_energy_material, made by the host:
// sbrdf_example::make_materials); not read for the other cells.
layout(std430, set = 0, binding = 1) readonly buffer Materials {
  sbrdf_energy_material materials[];
};

layout(location = 0) out vec4 out_color;

// sRGB OETF (IEC 61966-2-1); 0.41666666666666667 = 1/2.4.
float srgb_encode(float linear) {
  float c = clamp(linear, 0.0, 1.0);
  SBRDF_PRECISE float lo = 12.92 * c;
  SBRDF_PRECISE float hi = 1.055 * pow(c, 0.41666666666666667) - 0.055;
  return c <= 0.0031308 ? lo : hi;
}

void main() {
  SBRDF_PRECISE vec2 d = (gl_FragCoord.xy - v_center) / v_radius;
  SBRDF_PRECISE float x = d.x;
  SBRDF_PRECISE float y = -d.y;  // framebuffer y points down, the sphere's y up
  SBRDF_PRECISE float rr = x * x + y * y;
  if (!(rr < 1.0)) discard;
  SBRDF_PRECISE vec3 N = vec3(x, y, sqrt(1.0 - rr));
  const vec3 V = vec3(0.0, 0.0, 1.0);
  vec3 L = scene.light_dir.xyz;

  float f = v_compensated != 0 ? sbrdf_brdf_vec(materials[v_cell], N, L, V)
                               : sbrdf_brdf_vec(v_model, v_form, N, L, V, v_n, v_coef);
  SBRDF_PRECISE float NoL = dot(N, L);
  NoL = NoL > 0.0 ? NoL : 0.0;
  SBRDF_PRECISE vec3 radiance = scene.light_color.rgb * (f * NoL) + scene.ambient.rgb;
  SBRDF_PRECISE vec3 e = scene.light_color.w * radiance;
  SBRDF_PRECISE vec3 t = e / (1.0 + e);  // Reinhard
  out_color = ENCODE_SRGB ? vec4(srgb_encode(t.r), srgb_encode(t.g), srgb_encode(t.b), 1.0) : vec4(t, 1.0);
}
