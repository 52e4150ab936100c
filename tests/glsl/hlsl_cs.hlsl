// Compile test: the HLSL twins in a compute shader (tests/glsl/CMakeLists.txt).
#include "schlickbrdf.hlsl"
#define vec3 float3  // call_all.glsl is test code in the GLSL/HLSL common subset
#include "call_all.glsl"
#undef vec3

StructuredBuffer<float4> dirs : register(t0);
RWStructuredBuffer<float> result : register(u0);

[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID) {
  uint count, stride;
  result.GetDimensions(count, stride);
  if (id.x >= count) return;
  float4 l = dirs[2 * id.x], v = dirs[2 * id.x + 1];
  result[id.x] = sbrdf_test_call_all(float3(0.0, 0.0, 1.0), l.xyz, v.xyz, l.w);
}
