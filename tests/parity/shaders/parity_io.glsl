// Buffers shared by the parity shaders (parity_*.comp). One dispatch evaluates every function of
// a group: workgroup row y (gl_WorkGroupID.y) runs job y of the job table. C++ side: parity_job
// (tests/parity/parity_suite.hpp) and run_group() in parity_suite.cpp.
//   binding 0: the inputs of all jobs; job y reads `arity` floats per input from arg_offset
//              (integers such as a model id are stored as exact float values, read with int())
//   binding 1: the results; job y writes `out_arity` floats per input from out_offset
//   binding 2: the job table
// Every parity shader defines `float parity_eval(uint fn, uint i)` (or stores results itself).
// An id the shader does not know yields NaN.
//
// One source, three languages: Vulkan GLSL 4.50 (SPIR-V), and
//   SBRDF_PARITY_GLES: the GLSL ES 3.20 build (tests/parity/es_shader.cmake): OpenGL bindings (no
//     descriptor set), no subgroup extension;
//   SBRDF_PARITY_HLSL: the HLSL build (tests/parity/hlsl_shader.cmake, which includes
//     schlickbrdf.hlsl instead of schlickbrdf.glsl): HLSL buffers and entry point; the bodies
//     keep their GLSL spelling (vec3, main) through the macros below, test code only.

#ifndef SBRDF_PARITY_IO_GLSL
#define SBRDF_PARITY_IO_GLSL

#include "parity_ids.h"

// The one model list (staged with the GLSL twins) and a 0/1-column test for its X-macros: the
// parity shaders use the preprocessor's ## pasting, which GLSL ES lacks (es_shader.cmake expands
// them before the ES driver sees the source). A row has 12 columns and GLSL macros take no `...`,
// so every X(...) below names them all.
#include "schlickbrdf/model_list.inc"
#define SBRDF_PARITY_IF_0(yes)
#define SBRDF_PARITY_IF_1(yes) yes
#define SBRDF_PARITY_IF(flag, yes) SBRDF_PARITY_IF_##flag(yes)

struct ParityJob {
  uint fn;          // SBRDF_PARITY_* id
  uint arity;       // floats per input
  uint out_arity;   // floats per result
  uint count;       // inputs; the last workgroup of the row may run past it
  uint arg_offset;  // first float of the job's inputs in parity_args
  uint out_offset;  // first float of the job's results in parity_results
  uint pad0;
  uint pad1;
};

#ifdef SBRDF_PARITY_HLSL

#define vec2 float2
#define vec3 float3
#define vec4 float4
#define uintBitsToFloat asfloat
#define main parity_main  // the body's main(); the entry point is parity_hlsl_entry below

[[vk::binding(0, 0)]] StructuredBuffer<float> parity_args;
[[vk::binding(1, 0)]] RWStructuredBuffer<float> parity_results;
[[vk::binding(2, 0)]] StructuredBuffer<ParityJob> parity_jobs;

static ParityJob parity_job;  // this invocation's job
static uint3 parity_global_id;
static uint3 parity_group_id;

void parity_main();

// SBRDF_LOCAL_SIZE comes from tests/parity/CMakeLists.txt (glslang -D), as for the runners.
[numthreads(SBRDF_LOCAL_SIZE, 1, 1)]
void parity_hlsl_entry(uint3 global_id : SV_DispatchThreadID, uint3 group_id : SV_GroupID) {
  parity_global_id = global_id;
  parity_group_id = group_id;
  parity_main();
}

#else  // GLSL

#ifdef SBRDF_PARITY_GLES
#define SBRDF_PARITY_SET
#else
#define SBRDF_PARITY_SET set = 0,
#extension GL_KHR_shader_subgroup_ballot : require
#endif

// SBRDF_LOCAL_SIZE comes from tests/parity/CMakeLists.txt (glslang -D), as for the runners.
layout(local_size_x = SBRDF_LOCAL_SIZE) in;

layout(std430, SBRDF_PARITY_SET binding = 0) restrict readonly buffer ParityArgs { float parity_args[]; };
layout(std430, SBRDF_PARITY_SET binding = 1) writeonly buffer ParityResults { float parity_results[]; };
layout(std430, SBRDF_PARITY_SET binding = 2) restrict readonly buffer ParityJobs { ParityJob parity_jobs[]; };

ParityJob parity_job;  // this invocation's job (private)

#endif

float arg(uint i, uint k) { return parity_args[parity_job.arg_offset + i * parity_job.arity + k]; }
int iarg(uint i, uint k) { return int(arg(i, k)); }
vec3 varg(uint i, uint k) { return vec3(arg(i, k), arg(i, k + 1u), arg(i, k + 2u)); }

// An albedo column and a material from the floats of input i from k on (the layouts of C++
// albedo_column<float> and gpu_energy_material, ids and counts as exact floats); for the shaders
// that include compensation.glsl (through schlickbrdf.glsl).
#ifdef SBRDF_COMPENSATION_GLSL
sbrdf_albedo_column parity_column(uint i, uint k) {
  sbrdf_albedo_column c;
  c.count = iarg(i, k);
  c.width = arg(i, k + 1u);
  c.y_scale = arg(i, k + 2u);
  for (uint j = 0u; j < uint(SBRDF_ALBEDO_COLUMN_CAPACITY); ++j) {
    c.y[j] = arg(i, k + 3u + j);
    c.e[j] = arg(i, k + 3u + uint(SBRDF_ALBEDO_COLUMN_CAPACITY) + j);
  }
  return c;
}

sbrdf_energy_material parity_material(uint i, uint k) {
  sbrdf_energy_material m;
  m.model = iarg(i, k);
  m.form = iarg(i, k + 1u);
  m.compensated = iarg(i, k + 2u);
  m.n = arg(i, k + 3u);
  m.coef = arg(i, k + 4u);
  m.albedo_scale = arg(i, k + 5u);
  m.compensation_scale = arg(i, k + 6u);
  m.column = parity_column(i, k + 7u);
  return m;
}
#endif

// Loads the job of this workgroup row; false when this invocation has no input.
// The subgroup broadcast makes the job provably uniform (a subgroup never spans two workgroups
// here), so the driver branches on the function id instead of running every case under a mask:
// on lavapipe that is 14x faster for the norms group. GLSL ES has no subgroup built-ins.
bool parity_begin(out uint i) {
#if defined(SBRDF_PARITY_HLSL)
  uint row = WaveReadLaneFirst(parity_group_id.y);
  i = parity_global_id.x;
#elif defined(SBRDF_PARITY_GLES)
  uint row = gl_WorkGroupID.y;
  i = gl_GlobalInvocationID.x;
#else
  uint row = subgroupBroadcastFirst(gl_WorkGroupID.y);
  i = gl_GlobalInvocationID.x;
#endif
  parity_job = parity_jobs[row];
  return i < parity_job.count;
}

void parity_store(uint i, uint c, float v) { parity_results[parity_job.out_offset + i * parity_job.out_arity + c] = v; }

#ifdef SBRDF_SAMPLING_GLSL
// A sample's members in declaration order (L.x, L.y, L.z, pdf, weight, valid as 0/1), for the
// shaders that include sampling.glsl.
void store_result(uint i, sbrdf_sample_result s) {
  parity_store(i, 0u, s.L.x);
  parity_store(i, 1u, s.L.y);
  parity_store(i, 2u, s.L.z);
  parity_store(i, 3u, s.pdf);
  parity_store(i, 4u, s.weight);
  parity_store(i, 5u, s.valid ? 1.0 : 0.0);
}
#endif

// A quiet NaN for an unknown id: uintBitsToFloat keeps it out of constant folding.
float parity_unknown() { return uintBitsToFloat(0x7fc00000u); }

#endif  // SBRDF_PARITY_IO_GLSL
