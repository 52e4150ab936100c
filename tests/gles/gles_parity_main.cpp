// Catch2 main of schlickbrdf_gles_tests (the parity suite on OpenGL ES): returns 77 (ctest:
// skipped) when a test was skipped for lack of an ES 3.2 device (device_test_session.hpp). The
// context itself: shared_device() in test_gles_parity.cpp.
#define CATCH_CONFIG_RUNNER
#include "device_test_session.hpp"
#include "gles_parity_support.hpp"

int main(int argc, char* argv[]) {
  bool listed = false;
  const int rc = schlickbrdf::parity::run_device_session(argc, argv, listed);
  if (listed) return rc;
  return rc == 0 && schlickbrdf::gles_test::skipped() ? schlickbrdf::parity::kSkipReturnCode : rc;
}
