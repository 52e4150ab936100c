// ctest gles_compute_device: the GLSL twins on an OpenGL ES 3.x driver through EGL surfaceless
// (tests/gles/CMakeLists.txt says why and how). Two shaders, the same code:
//  - GLSL ES 3.20, where SBRDF_PRECISE is `precise`: every result bit-identical to the C++ float
//    twin (both functions use only + - * / sqrt and selects);
//  - GLSL ES 3.10, which has no `precise`: the driver may fuse a*b+c (llvmpipe does: 28,415 of the
//    131,072 GGX results differ by an ulp), so there the results are held to kEs310RelTol only.
// Exit 0: both hold; 1: a mismatch, or no device where GLES is required
// (SCHLICKBRDF_REQUIRE_GLES=1); 77: no EGL/GLES device (skipped).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/ggx.hpp>
#include <schlickbrdf/models.hpp>

#include "gles_context.hpp"

namespace sb = schlickbrdf;
using schlickbrdf::gles_test::build_program;
using schlickbrdf::gles_test::make_context;

namespace {

constexpr int kSkip = 77;
// Inputs: 2^17 (NoL, NoV, LoV, n, coef, alpha) rows; one workgroup row of 64 invocations each.
constexpr int kInputs = 1 << 17;
constexpr int kLocalSize = 64;
constexpr int kArgs = 6;
// ES 3.10 (no precise): 2^-20 relative, 8 ulp at float's 2^-23, room for the few roundings a
// contraction of GGX's or the lobe's multiply-adds changes; a wrong transcription or a mediump
// evaluation (10-bit mantissa, 2^-11) would be far outside it.
constexpr double kEs310RelTol = 9.5367431640625e-07;

bool gles_required() {
  const char* v = std::getenv("SCHLICKBRDF_REQUIRE_GLES");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

int no_device(const std::string& why) {
  std::fprintf(stderr, "gles_compute_device: no OpenGL ES 3.1 device: %s\n", why.c_str());
  return gles_required() ? 1 : kSkip;
}

// The compute shader: the amalgamation after the user's usual mediump defaults, two outputs per row.
std::string shader_source(const std::string& version, const std::string& library) {
  return "#version " + version + " es\nprecision mediump float;\nprecision mediump int;\n" + library +
         "layout(local_size_x = " + std::to_string(kLocalSize) + ") in;\n"
         "layout(std430, binding = 0) readonly buffer In { highp float a[]; };\n"
         "layout(std430, binding = 1) writeonly buffer Out { highp float r[]; };\n"
         "void main() {\n"
         "  highp uint i = gl_GlobalInvocationID.x;\n"
         "  highp uint k = " + std::to_string(kArgs) + "u * i;\n"
         "  r[2u * i] = sbrdf_modified_schlick_brdf(a[k], a[k + 1u], a[k + 2u], a[k + 3u], a[k + 4u]);\n"
         "  r[2u * i + 1u] = sbrdf_ggx_brdf(a[k], a[k + 1u], a[k + 2u], a[k + 5u]);\n"
         "}\n";
}

// Seeded rows: cosines over [-0.2, 1] (some below the horizon), n log-uniform on [1e-3, 1e4] with
// the C++ float coefficient, alpha log-uniform on [ggx_alpha_min, 1].
std::vector<float> make_inputs() {
  std::mt19937 gen(20261217u);
  std::uniform_real_distribution<double> cosine(-0.2, 1.0), unit(0.0, 1.0);
  std::vector<float> in(std::size_t(kInputs) * kArgs);
  for (int i = 0; i < kInputs; ++i) {
    float* row = &in[std::size_t(i) * kArgs];
    const float NoL = float(cosine(gen)), NoV = float(cosine(gen));
    const float n = float(std::pow(10.0, -3 + 7 * unit(gen)));
    row[0] = NoL;
    row[1] = NoV;
    row[2] = float(2 * unit(gen) - 1);
    row[3] = n;
    row[4] = sb::modified_schlick_norm(n);
    row[5] = float(std::exp(std::log(sb::ggx_alpha_min<double>) * unit(gen)));
  }
  return in;
}

std::vector<float> run_on_device(GLuint program, const std::vector<float>& in) {
  GLuint buffers[2];
  glGenBuffers(2, buffers);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(in.size() * sizeof(float)), in.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(2 * kInputs * sizeof(float)), nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
  glUseProgram(program);
  glDispatchCompute(GLuint(kInputs / kLocalSize), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<float> out(std::size_t(2) * kInputs);
  const void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(out.size() * sizeof(float)), GL_MAP_READ_BIT);
  if (mapped != nullptr) std::memcpy(out.data(), mapped, out.size() * sizeof(float));
  glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  return mapped != nullptr ? out : std::vector<float>();
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Results of the two functions that differ from the C++ float twin by more than rel_tol (0: not
// bit-identical); prints the first of each.
int count_mismatches(const char* version, double rel_tol, const std::vector<float>& in, const std::vector<float>& out) {
  int bad[2] = {0, 0};
  for (int i = 0; i < kInputs; ++i) {
    const float* a = &in[std::size_t(i) * kArgs];
    const float cpu[2] = {sb::modified_schlick_brdf(a[0], a[1], a[2], a[3], a[4]), sb::ggx_brdf(a[0], a[1], a[2], a[5])};
    for (int f = 0; f < 2; ++f) {
      const float gpu = out[std::size_t(2) * i + std::size_t(f)];
      if (same_bits(gpu, cpu[f])) continue;
      const double rel = std::fabs(double(gpu) - double(cpu[f])) / std::fmax(std::fabs(double(cpu[f])), 1e-30);
      if (rel_tol > 0 && rel <= rel_tol) continue;
      if (bad[f]++ == 0)
        std::fprintf(stderr, "gles_compute_device: ES %s %s(%.9g, %.9g, %.9g, %.9g, %.9g): gpu %.9g, cpu %.9g\n",
                     version, f == 0 ? "sbrdf_modified_schlick_brdf" : "sbrdf_ggx_brdf", a[0], a[1], a[2], f == 0 ? a[3] : a[5],
                     f == 0 ? a[4] : 0.0f, gpu, cpu[f]);
    }
  }
  std::printf("gles_compute_device: GLSL ES %s, %d inputs; %s the C++ float twin: modified_schlick_brdf %d, "
              "ggx_brdf %d (%s)\n",
              version, kInputs, rel_tol > 0 ? "beyond 2^-20 relative of" : "not bit-identical to", bad[0], bad[1],
              schlickbrdf::gles_test::describe_context().c_str());
  return bad[0] + bad[1];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: schlickbrdf_gles_device <schlickbrdf_all.glsl>\n");
    return 2;
  }
  std::ifstream file(argv[1]);
  std::stringstream library;
  library << file.rdbuf();
  if (!file) {
    std::fprintf(stderr, "gles_compute_device: cannot read %s\n", argv[1]);
    return 1;
  }
  const std::string context = make_context(3, 1);
  if (!context.empty()) return no_device(context);
  const std::vector<float> in = make_inputs();
  int failures = 0;
  for (const char* version : {"320", "310"}) {
    GLuint program = 0;
    const std::string built = build_program(shader_source(version, library.str()), program);
    if (!built.empty()) {
      std::fprintf(stderr, "gles_compute_device: the ES %s shader was rejected: %s\n", version, built.c_str());
      return 1;
    }
    const std::vector<float> out = run_on_device(program, in);
    if (out.empty() || glGetError() != GL_NO_ERROR) {
      std::fprintf(stderr, "gles_compute_device: ES %s: the dispatch or the read-back failed (GL error)\n", version);
      return 1;
    }
    failures += count_mismatches(version, std::strcmp(version, "310") == 0 ? kEs310RelTol : 0.0, in, out);
  }
  return failures == 0 ? 0 : 1;
}
