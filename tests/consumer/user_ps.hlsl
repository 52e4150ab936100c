// A user's HLSL pixel shader on the HLSL twins: the documented include line, nothing else from
// the build tree (tests/consumer compiles it with glslang's HLSL front end).
// [readme:hlsl]
#include "schlickbrdf.hlsl"  // -I <prefix>/share/schlickbrdf/shaders, or paste schlickbrdf_all.hlsl

cbuffer Material : register(b0) {
  float3 light_dir;  // unit, towards the light
  float n;           // specularity
  float3 albedo;
  float coef;        // modified_schlick_norm(n), computed once per material on the CPU
};

float4 main(float3 normal : NORMAL, float3 view : TEXCOORD0) : SV_Target {
  float3 N = normalize(normal), V = normalize(view), L = light_dir;
  float f = sbrdf_modified_schlick_brdf_vec(N, L, V, n, coef);
  return float4(albedo * f * max(dot(N, L), 0.0), 1.0);
}
// [/readme]
