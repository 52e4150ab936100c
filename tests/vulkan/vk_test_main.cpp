// Catch2 main of schlickbrdf_vulkan_tests: owns the shared compute runner, destroys it before
// exit (Mesa tears its threads down in atexit handlers), fails the run on any validation
// message, and returns 77 when a test was skipped for lack of a Vulkan device.
#define CATCH_CONFIG_RUNNER
#include "device_test_session.hpp"
#include "vk_test_support.hpp"

#include <cstdio>
#include <memory>

namespace schlickbrdf::gpu::test {
namespace {

struct shared_state {
  bool tried = false;
  bool skipped = false;
  std::string why_not;
  std::unique_ptr<compute_runner> runner;
};

shared_state& state() {
  static shared_state s;
  return s;
}

}  // namespace

compute_runner* shared_runner() {
  shared_state& s = state();
  if (!s.tried) {
    s.tried = true;
    s.runner = compute_runner::create(s.why_not);
  }
  return s.runner.get();
}

const std::string& shared_runner_unavailable_reason() { return state().why_not; }

void note_skipped() { state().skipped = true; }

}  // namespace schlickbrdf::gpu::test

int main(int argc, char* argv[]) {
  namespace t = schlickbrdf::gpu::test;
  bool listed = false;
  int rc = schlickbrdf::parity::run_device_session(argc, argv, listed);
  if (listed) return rc;

  t::shared_state& s = t::state();
  if (s.runner) {
    const std::vector<std::string> messages = s.runner->validation_messages();
    if (!messages.empty()) {
      std::fprintf(stderr, "schlickbrdf_vulkan_tests: FAILED: %zu Vulkan validation message(s):\n", messages.size());
      for (const std::string& m : messages) std::fprintf(stderr, "  %s\n", m.c_str());
      if (rc == 0) rc = 1;
    }
    s.runner.reset();
  }
  if (rc == 0 && s.skipped) return schlickbrdf::parity::kSkipReturnCode;
  return rc;
}
