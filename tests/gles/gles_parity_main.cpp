// Catch2 main of schlickbrdf_gles_tests (the parity suite on OpenGL ES): returns 77 (ctest:
// skipped) when a test was skipped for lack of an ES 3.2 device, and keeps 77 failed assertions
// from reading as a skip. The context itself: shared_device() in test_gles_parity.cpp.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "gles_parity_support.hpp"

int main(int argc, char* argv[]) {
  namespace t = schlickbrdf::gles_test;
  Catch::Session session;
  if (int rc = session.applyCommandLine(argc, argv); rc != 0) return rc;
  const Catch::ConfigData& cfg = session.configData();
  if (cfg.showHelp || cfg.listTests || cfg.listTestNamesOnly || cfg.listTags || cfg.listReporters)
    return session.run();  // listings return their count; catch_discover_tests relies on that
  int rc = session.run();
  if (rc == t::kSkipReturnCode) rc = 1;
  if (rc == 0 && t::skipped()) return t::kSkipReturnCode;
  return rc;
}
