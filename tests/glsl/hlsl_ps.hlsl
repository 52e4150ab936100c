// Compile test: the HLSL twins in a pixel shader (tests/glsl/CMakeLists.txt), through
// schlickbrdf.hlsl or, with -DSBRDF_TEST_AMALGAMATION, the include-free schlickbrdf_all.hlsl.
#ifdef SBRDF_TEST_AMALGAMATION
#include "schlickbrdf_all.hlsl"
#else
#include "schlickbrdf.hlsl"
#endif
#define vec3 float3  // call_all.glsl is test code in the GLSL/HLSL common subset
#include "call_all.glsl"
#undef vec3

cbuffer Material : register(b0) {
  float3 light_dir;
  float specularity;
};

float4 main(float3 normal : NORMAL, float3 view : TEXCOORD0) : SV_Target {
  float3 N = normalize(normal), V = normalize(view);
  return float4((float3)sbrdf_test_call_all(N, light_dir, V, specularity), 1.0);
}
