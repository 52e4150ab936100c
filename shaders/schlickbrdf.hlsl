// schlickbrdf HLSL twins (Shader Model 5 / 6 style HLSL): every function of the GLSL twins, the
// same names (sbrdf_ prefix) and parameters, HLSL types (float3). The source is the GLSL twins
// themselves: they are written in the common subset of GLSL and HLSL, with the few constructs the
// languages spell differently behind macros (common.glsl: SBRDF_CONST, SBRDF_ARRAY_BEGIN/END,
// SBRDF_PRECISE, SBRDF_HIGHP), which this file defines for HLSL before including them; the GLSL
// vector type names are defined as HLSL's for the inclusion only and undefined again after it.
// So there is no second copy to drift: the parity suite runs this HLSL on Vulkan (glslang's HLSL
// front end, SPIR-V on lavapipe) against the C++ (docs/parity.md, docs/hlsl.md).
//
// Use: #include "schlickbrdf.hlsl" (with this folder, share/schlickbrdf/shaders, on the include
// path), or paste schlickbrdf_all.hlsl (the same, include-free) into your shader.

#ifndef SBRDF_HLSL
#define SBRDF_HLSL 1

// `precise`: HLSL's keyword for "no contraction, no re-association", as GLSL's.
#ifndef SBRDF_PRECISE
#define SBRDF_PRECISE precise
#endif
// No precision qualifiers: HLSL's float is 32-bit.
#define SBRDF_HIGHP
// A global `const` in HLSL is a uniform (its initializer is ignored): constants are static.
#define SBRDF_CONST static const
// Constant arrays: initializer lists.
#define SBRDF_ARRAY_BEGIN(type, size) {
#define SBRDF_ARRAY_END }

#define vec2 float2
#define vec3 float3
#define vec4 float4
#include "schlickbrdf.glsl"
#undef vec2
#undef vec3
#undef vec4

#endif  // SBRDF_HLSL
