// The GLSL parity suite (tests/parity/parity_suite.hpp) on OpenGL ES: the parity shaders
// preprocessed into GLSL ES 3.20 (tests/parity/es_shader.cmake), compiled by the driver and run as
// compute shaders in an ES 3.2 context through EGL surfaceless: Mesa's llvmpipe in CI, no display
// and no GPU. The same two checks as on Vulkan; inputs per function: suite_size reduced (10^5)
// unless SCHLICKBRDF_PARITY_SIZE says otherwise. Without a context the test cases are skipped,
// or fail where SCHLICKBRDF_REQUIRE_GLES=1 (scripts/test.sh sets it in CI).

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "gles_context.hpp"
#include "gles_parity_support.hpp"
#include "parity_test_cases.hpp"

#ifndef SBRDF_PARITY_ES_DIR
#error "SBRDF_PARITY_ES_DIR (the GLSL ES parity shaders) must come from tests/gles/CMakeLists.txt"
#endif
#ifndef SBRDF_LOCAL_SIZE
#error "SBRDF_LOCAL_SIZE must come from tests/gles/CMakeLists.txt"
#endif

namespace schlickbrdf::gles_test {
namespace {

namespace parity = schlickbrdf::parity;
using parity::group;
using clock_type = std::chrono::steady_clock;

bool g_skipped = false;

bool gles_required() {
  const char* v = std::getenv("SCHLICKBRDF_REQUIRE_GLES");
  return v != nullptr && std::strcmp(v, "1") == 0;
}

double ms_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t0).count();
}

std::string read_file(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return file ? text.str() : std::string();
}

// Buffer bindings 0 (inputs), 1 (results), 2 (jobs) of parity_io.glsl, one SSBO each.
class gles_backend final : public parity::backend {
 public:
  gles_backend() {
    glGenBuffers(3, buffers_);
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_block_bytes_);
  }
  ~gles_backend() override {
    glDeleteBuffers(3, buffers_);
    for (const auto& p : programs_) glDeleteProgram(p.second);
  }
  gles_backend(const gles_backend&) = delete;
  gles_backend& operator=(const gles_backend&) = delete;

  parity::run_timing run(group g, const std::vector<float>& args, std::vector<float>& results,
                         const std::vector<parity::parity_job>& jobs, std::size_t max_count) override {
    parity::run_timing t;
    auto t0 = clock_type::now();
    const GLuint program = program_of(g);
    t.pipeline_ms = ms_since(t0);
    REQUIRE(program != 0);
    check_block_size(args.size() * sizeof(float));
    check_block_size(results.size() * sizeof(float));
    t0 = clock_type::now();
    upload(0, args.data(), args.size() * sizeof(float));
    upload(1, results.data(), results.size() * sizeof(float));
    upload(2, jobs.data(), jobs.size() * sizeof(parity::parity_job));
    t.upload_ms = ms_since(t0);
    t0 = clock_type::now();
    glUseProgram(program);
    glDispatchCompute(GLuint((max_count + SBRDF_LOCAL_SIZE - 1) / SBRDF_LOCAL_SIZE), GLuint(jobs.size()), 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glFinish();
    t.dispatch_ms = ms_since(t0);
    t0 = clock_type::now();
    download(1, results);
    t.download_ms = ms_since(t0);
    t.total_ms = t.pipeline_ms + t.upload_ms + t.dispatch_ms + t.download_ms;
    note_gl_errors(parity::shader_name(g));
    return t;
  }
  std::string describe() const override { return describe_context(); }
  std::vector<std::string> messages() const override { return messages_; }

 private:
  // The program of group g, compiled on first use; 0 (and a message) when the driver rejects it.
  GLuint program_of(group g) {
    const auto found = programs_.find(g);
    if (found != programs_.end()) return found->second;
    const std::string path = std::string(SBRDF_PARITY_ES_DIR) + "/parity_" + parity::shader_name(g) + ".es.comp";
    const std::string source = read_file(path);
    GLuint program = 0;
    const std::string log = source.empty() ? "cannot read " + path : build_program(source, program);
    if (!log.empty()) {
      messages_.push_back(path + ": " + log);
      program = 0;
    }
    programs_[g] = program;
    return program;
  }
  void check_block_size(std::size_t bytes) const {
    INFO("a parity buffer of " << bytes << " bytes; GL_MAX_SHADER_STORAGE_BLOCK_SIZE " << max_block_bytes_);
    REQUIRE(GLint64(bytes) <= max_block_bytes_);
  }
  void upload(GLuint binding, const void* data, std::size_t bytes) {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers_[binding]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), data, GL_DYNAMIC_COPY);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffers_[binding]);
  }
  void download(GLuint binding, std::vector<float>& out) {
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers_[binding]);
    const GLsizeiptr bytes = GLsizeiptr(out.size() * sizeof(float));
    const void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, bytes, GL_MAP_READ_BIT);
    if (mapped == nullptr) {
      messages_.push_back("glMapBufferRange of the results failed");
      return;
    }
    std::memcpy(out.data(), mapped, std::size_t(bytes));
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
  }
  void note_gl_errors(const char* what) {
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
      std::ostringstream m;
      m << "GL error 0x" << std::hex << e << " in the " << what << " run";
      messages_.push_back(m.str());
    }
  }

  GLuint buffers_[3] = {0, 0, 0};
  GLint64 max_block_bytes_ = 0;
  std::map<group, GLuint> programs_;
  std::vector<std::string> messages_;
};

// The process-wide device: an ES 3.2 context (3.2: `precise`, so the twins round as the C++ does)
// made current on the test thread on first use; nullptr when there is none.
gles_backend* shared_device(std::string& why_not) {
  static std::string reason;
  static gles_backend* device = [] {
    reason = make_context(3, 2);
    return reason.empty() ? new gles_backend() : nullptr;  // lives until exit, with the context
  }();
  why_not = reason;
  return device;
}

parity::suite_size gles_size() { return parity::size_from_environment("GLES", parity::reduced_size()); }

}  // namespace

bool skipped() { return g_skipped; }

}  // namespace schlickbrdf::gles_test

// Declares `gles_backend& name`, or fails (GLES required) / skips the test case.
#define SBRDF_GLES_PARITY_DEVICE(name)                                                                       \
  std::string name##_why_not;                                                                               \
  ::schlickbrdf::gles_test::gles_backend* name##_ptr = ::schlickbrdf::gles_test::shared_device(name##_why_not); \
  if (name##_ptr == nullptr) {                                                                              \
    if (::schlickbrdf::gles_test::gles_required())                                                          \
      FAIL("OpenGL ES 3.2 is required (SCHLICKBRDF_REQUIRE_GLES=1) but unavailable: " << name##_why_not);  \
    WARN("skipped, no OpenGL ES 3.2 device: " << name##_why_not);                                          \
    ::schlickbrdf::gles_test::g_skipped = true;                                                             \
    return;                                                                                                 \
  }                                                                                                         \
  ::schlickbrdf::gles_test::gles_backend& name = *name##_ptr

SBRDF_PARITY_TEST_CASES("GLES", "[parity][gles]", SBRDF_GLES_PARITY_DEVICE, SBRDF_PARITY_NO_TWIN,
                        ::schlickbrdf::gles_test::gles_size)
