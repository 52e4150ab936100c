// Body of the user's WebGL2 / OpenGL ES 3.00 fragment shader: CMakeLists.txt writes the three
// lines the snippet starts with in front of it (the version, the usual mediump default, and the
// installed schlickbrdf_all.glsl) and glslang validates it as GLSL ES 3.00.
// [readme:webgl]
// #version 300 es
// precision mediump float;  // fine: every value of the library is highp (SBRDF_HIGHP)
// <the text of schlickbrdf_all.glsl>  (in JavaScript: prepend it to this source string)
in vec3 v_normal;
in vec3 v_view;
uniform vec3 u_light_dir;
uniform float u_n;
uniform float u_coef;  // sbrdf_modified_schlick_norm(u_n), once per material
out vec4 frag_color;

void main() {
  vec3 N = normalize(v_normal), V = normalize(v_view);
  highp float f = sbrdf_brdf_vec(SBRDF_MODEL_MODIFIED_SCHLICK, N, u_light_dir, V, u_n, u_coef);
  frag_color = vec4(vec3(f * max(dot(N, u_light_dir), 0.0)), 1.0);
}
// [/readme]
