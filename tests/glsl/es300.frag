#version 300 es
// Compile test: the GLSL twins in an OpenGL ES 3.00 (WebGL2) fragment shader, from the
// amalgamation. No default precision is declared: an ES fragment shader has none for float, so
// every float the library declares must carry its own (SBRDF_HIGHP, common.glsl) or this fails
// with "type requires declaration of default precision qualifier". No precise in ES 3.00.
// compile_amalgamated.cmake replaces the next line by schlickbrdf_all.glsl and call_all.glsl.
// SBRDF_PASTE_LIBRARY_HERE

in highp vec3 v_normal;
in highp vec3 v_view;
uniform highp vec3 u_light_dir;
uniform highp float u_n;
layout(location = 0) out highp vec4 frag_color;

void main() {
  highp vec3 N = normalize(v_normal);
  highp vec3 V = normalize(v_view);
  frag_color = vec4(vec3(sbrdf_test_call_all(N, u_light_dir, V, u_n)), 1.0);
}
