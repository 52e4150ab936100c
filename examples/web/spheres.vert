// Vertex shader of the WebGL2 page (GLSL ES 3.00 body: spheres.js puts `#version 300 es`, the
// precision defaults and schlickbrdf_all.glsl in front). The twin of
// examples/common_vk/shaders/spheres.vert: one instanced quad per sphere, just covering its disc;
// coef = coef_scale * sbrdf_norm(model, n) is evaluated here, once per vertex, never per pixel.
in vec2 a_center;  // per instance: pixel coordinates, y down (as render_spheres)
in float a_radius;
in float a_model;  // SBRDF_MODEL_* as an exact float
in float a_n;
in float a_form;        // SBRDF_ENERGY_FORM_* as an exact float
in float a_coef_scale;  // 1, or the conserving scale the host computed
in float a_compensated; // 1: shade with the cell's material (spheres.frag's texture row)
uniform vec2 u_viewport;  // canvas size in pixels

flat out vec2 v_center;
flat out float v_radius;
flat out int v_model;
flat out float v_n;
flat out float v_coef;
flat out int v_form;
flat out int v_cell;
flat out int v_compensated;

void main() {
  // The quad's corners from gl_VertexID (two triangles), one pixel more than the radius so that
  // every pixel whose centre is inside the disc is covered.
  int k = gl_VertexID;
  vec2 corner = vec2(k == 1 || k == 2 || k == 4 ? 1.0 : -1.0, k == 2 || k == 4 || k == 5 ? 1.0 : -1.0);
  vec2 p = a_center + corner * (a_radius + 1.0);
  // y down -> clip space y up.
  gl_Position = vec4(p.x / u_viewport.x * 2.0 - 1.0, 1.0 - p.y / u_viewport.y * 2.0, 0.0, 1.0);
  v_center = a_center;
  v_radius = a_radius;
  v_model = int(a_model);
  v_n = a_n;
  v_coef = a_coef_scale * sbrdf_norm(v_model, a_n);
  v_form = int(a_form);
  v_cell = gl_InstanceID;
  v_compensated = int(a_compensated);
}
