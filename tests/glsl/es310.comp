#version 310 es
// Compile test: the GLSL twins in an OpenGL ES 3.10 compute shader whose default precision is
// mediump for float and int. compile_amalgamated.cmake pastes the library in place of the marker,
// compiles to SPIR-V and counts RelaxedPrecision decorations (glslang's mark of every mediump
// value): none may come from the library, and this file's own declarations are highp, so the
// count must be 0. The same shader with SBRDF_HIGHP defined empty must give some (the check sees
// a missing qualifier).
precision mediump float;
precision mediump int;
// SBRDF_PASTE_LIBRARY_HERE

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer In { highp vec4 dirs[]; };
layout(std430, binding = 1) writeonly buffer Out { highp float result[]; };

void main() {
  highp uint i = gl_GlobalInvocationID.x;
  if (i >= uint(result.length())) return;
  highp vec3 N = vec3(0.0, 0.0, 1.0);
  result[i] = sbrdf_test_call_all(N, dirs[2u * i].xyz, dirs[2u * i + 1u].xyz, dirs[2u * i].w);
}
