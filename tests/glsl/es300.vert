#version 300 es
// Compile test: the GLSL twins in an OpenGL ES 3.00 (WebGL2) vertex shader that declares
// mediump as its default float precision, as many WebGL shaders do; the library's own
// declarations stay highp (SBRDF_HIGHP). compile_amalgamated.cmake replaces the marker line.
precision mediump float;
// SBRDF_PASTE_LIBRARY_HERE

in highp vec3 a_position;
in highp vec3 a_normal;
uniform highp mat4 u_mvp;
uniform highp vec3 u_eye;
uniform highp vec3 u_light_dir;
uniform highp float u_n;
out highp float v_brdf;

void main() {
  highp vec3 V = normalize(u_eye - a_position);
  v_brdf = sbrdf_test_call_all(normalize(a_normal), u_light_dir, V, u_n);
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
