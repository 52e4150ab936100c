#version 330 core
// Compile test: the GLSL twins in an OpenGL 3.30 core vertex shader, from the amalgamation
// (no #include, no precise: SBRDF_PRECISE expands to nothing). compile_amalgamated.cmake
// replaces the next line by build/share/schlickbrdf/shaders/schlickbrdf_all.glsl and call_all.glsl.
// SBRDF_PASTE_LIBRARY_HERE

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform vec3 u_light_dir;
uniform vec3 u_view_dir;
uniform float u_n;
out float v_brdf;

void main() {
  v_brdf = sbrdf_test_call_all(normalize(a_normal), u_light_dir, u_view_dir, u_n);
  gl_Position = vec4(a_position, 1.0);
}
