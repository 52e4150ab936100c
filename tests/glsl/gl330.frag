#version 330 core
// Compile test: the GLSL twins in an OpenGL 3.30 core fragment shader, from the amalgamation
// (no #include, no precise: SBRDF_PRECISE expands to nothing). compile_amalgamated.cmake
// replaces the next line by build/share/schlickbrdf/shaders/schlickbrdf_all.glsl and call_all.glsl.
// SBRDF_PASTE_LIBRARY_HERE

in vec3 v_normal;
in vec3 v_view;
uniform vec3 u_light_dir;
uniform float u_n;
layout(location = 0) out vec4 frag_color;

void main() {
  vec3 N = normalize(v_normal);
  vec3 V = normalize(v_view);
  frag_color = vec4(vec3(sbrdf_test_call_all(N, u_light_dir, V, u_n)), 1.0);
}
