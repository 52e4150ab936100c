#pragma once
// The Catch2 session of the device test programs (schlickbrdf_vulkan_tests,
// schlickbrdf_gles_tests), for their main(): include it in the file that defines
// CATCH_CONFIG_RUNNER.

#include <catch2/catch.hpp>

namespace schlickbrdf::parity {

// ctest's SKIP_RETURN_CODE of the device tests (tests/vulkan, tests/gles); 77 is the automake
// convention. A program returns it when a test case was skipped for lack of a device.
constexpr int kSkipReturnCode = 77;

// Runs the session. `listed` is set for --help and the listings, whose status is Catch2's own
// (catch_discover_tests relies on it); otherwise the status of the run, where 77 failed assertions
// become 1, so that they never read as "skipped".
inline int run_device_session(int argc, char* argv[], bool& listed) {
  Catch::Session session;
  listed = true;
  if (int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  const Catch::ConfigData& cfg = session.configData();
  listed = cfg.showHelp || cfg.listTests || cfg.listTestNamesOnly || cfg.listTags || cfg.listReporters;
  const int rc = session.run();
  return !listed && rc == kSkipReturnCode ? 1 : rc;
}

}  // namespace schlickbrdf::parity
