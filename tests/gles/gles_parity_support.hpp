#pragma once
// What the GLES parity runner's main (gles_parity_main.cpp) and its tests
// (test_gles_parity.cpp) share.

namespace schlickbrdf::gles_test {

// True once a test case was skipped for lack of a device.
bool skipped();

}  // namespace schlickbrdf::gles_test
