// Body of the user's OpenGL 3.30 fragment shader; CMakeLists.txt writes #version 330 core and the
// installed schlickbrdf_all.glsl in front of it.
in vec3 v_normal;
in vec3 v_view;
uniform vec3 u_light_dir;
uniform float u_n;
uniform float u_coef;  // sbrdf_modified_schlick_norm(u_n), once per material
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 N = normalize(v_normal);
  vec3 V = normalize(v_view);
  float f = sbrdf_brdf_vec(SBRDF_MODEL_MODIFIED_SCHLICK, N, u_light_dir, V, u_n, u_coef);
  frag_color = vec4(vec3(f * max(dot(N, u_light_dir), 0.0)), 1.0);
}
