// Fragment shader of the WebGL2 page (GLSL ES 3.00 body, after schlickbrdf_all.glsl). The twin of
// examples/common_vk/shaders/spheres.frag, whose C++ twin sbrdf_example::shade() the page's ctest
// compares with: the analytic sphere's normal under an orthographic camera (V = (0, 0, 1)), one
// directional light plus ambient, Reinhard tone map and sRGB encoding.
flat in vec2 v_center;
flat in float v_radius;
flat in int v_model;
flat in float v_n;
flat in float v_coef;
flat in int v_form;
flat in int v_cell;
flat in int v_compensated;

uniform vec3 u_light_dir;    // unit, towards the light
uniform vec4 u_light_color;  // rgb: irradiance scale; w: exposure
uniform vec3 u_ambient;      // ambient radiance
uniform float u_height;      // canvas height: gl_FragCoord's y points up, the cells' down
uniform highp sampler2D u_materials;  // compensated cells' materials, one row each (spheres.js)

out vec4 out_color;

// sRGB OETF (IEC 61966-2-1); 0.41666666666666667 = 1/2.4.
float srgb_encode(float linear) {
  float c = clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 0.41666666666666667) - 0.055;
}

// Float k of the cell's material row (gpu_energy_material's members in order).
float material_value(int row, int k) {
  vec4 t = texelFetch(u_materials, ivec2(k / 4, row), 0);
  int c = k - 4 * (k / 4);
  return c == 0 ? t.x : (c == 1 ? t.y : (c == 2 ? t.z : t.w));
}

sbrdf_energy_material cell_material(int row) {
  sbrdf_energy_material m;
  m.model = int(material_value(row, 0));
  m.form = int(material_value(row, 1));
  m.compensated = int(material_value(row, 2));
  m.n = material_value(row, 3);
  m.coef = material_value(row, 4);
  m.albedo_scale = material_value(row, 5);
  m.compensation_scale = material_value(row, 6);
  m.column.count = int(material_value(row, 7));
  m.column.width = material_value(row, 8);
  m.column.y_scale = material_value(row, 9);
  for (int j = 0; j < SBRDF_ALBEDO_COLUMN_CAPACITY; ++j) {
    m.column.y[j] = material_value(row, 10 + j);
    m.column.e[j] = material_value(row, 10 + SBRDF_ALBEDO_COLUMN_CAPACITY + j);
  }
  return m;
}

void main() {
  vec2 frag = vec2(gl_FragCoord.x, u_height - gl_FragCoord.y);  // pixel centre, y down
  vec2 d = (frag - v_center) / v_radius;
  float x = d.x;
  float y = -d.y;  // the sphere's y points up
  float rr = x * x + y * y;
  if (!(rr < 1.0)) discard;
  vec3 N = vec3(x, y, sqrt(1.0 - rr));
  vec3 V = vec3(0.0, 0.0, 1.0);
  float f = v_compensated != 0 ? sbrdf_brdf_vec(cell_material(v_cell), N, u_light_dir, V)
                               : sbrdf_brdf_vec(v_model, v_form, N, u_light_dir, V, v_n, v_coef);
  float NoL = max(sbrdf_dot3(N, u_light_dir), 0.0);
  vec3 radiance = u_light_color.rgb * (f * NoL) + u_ambient;
  vec3 e = u_light_color.w * radiance;
  vec3 t = e / (1.0 + e);  // Reinhard
  out_color = vec4(srgb_encode(t.r), srgb_encode(t.g), srgb_encode(t.b), 1.0);
}
