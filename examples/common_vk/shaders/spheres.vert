#version 450
#extension GL_GOOGLE_include_directive : require
// Vertex shader of render_spheres and viewer: one instanced quad (6 vertices) per sphere, just
// covering its disc; the fragment shader ray-casts the sphere inside it. The normalization
// coef = coef_scale * sbrdf_norm(model, n) is evaluated here, per vertex: it loops over series
// terms or quadrature panels, so it belongs once per material, never per pixel.
#include "schlickbrdf.glsl"
#include "spheres_interface.glsl"

layout(location = 0) flat out vec2 v_center;
layout(location = 1) flat out float v_radius;
layout(location = 2) flat out int v_model;
layout(location = 3) flat out float v_n;
layout(location = 4) flat out float v_coef;
layout(location = 5) flat out int v_form;
layout(location = 6) flat out int v_cell;         // the cell's index: its material in spheres.frag
layout(location = 7) flat out int v_compensated;

const vec2 corners[6] = vec2[](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(1.0, 1.0),
                               vec2(-1.0, -1.0), vec2(1.0, 1.0), vec2(-1.0, 1.0));

void main() {
  Cell c = cells[gl_InstanceIndex];
  // One pixel more than the radius so that every pixel whose centre is inside the disc is covered.
  vec2 p = c.center + corners[gl_VertexIndex] * (c.radius + 1.0);
  gl_Position = vec4(p / scene.viewport * 2.0 - 1.0, 0.0, 1.0);
  v_center = c.center;
  v_radius = c.radius;
  v_model = c.model;
  v_n = c.n;
  v_coef = c.coef_scale * sbrdf_norm(c.model, c.n);
  v_form = c.form;
  v_cell = gl_InstanceIndex;
  v_compensated = c.compensated;
}
