#version 430 core
// Compile test: the GLSL twins in an OpenGL compute shader, from the amalgamation. OpenGL has
// compute shaders from GLSL 4.30 only (there is no 3.30 compute stage); at 4.30 SBRDF_PRECISE is
// `precise`. compile_amalgamated.cmake replaces the next line by build/share/schlickbrdf/shaders/schlickbrdf_all.glsl
// and call_all.glsl.
// SBRDF_PASTE_LIBRARY_HERE

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer In { vec4 dirs[]; };
layout(std430, binding = 1) writeonly buffer Out { float result[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(result.length())) return;
  result[i] = sbrdf_test_call_all(vec3(0.0, 0.0, 1.0), dirs[2u * i].xyz, dirs[2u * i + 1u].xyz, dirs[2u * i].w);
}
