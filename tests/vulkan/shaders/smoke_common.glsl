// Helper of the harness smoke shader, kept in its own file so that the build proves the depfile
// path: touching this file rebuilds smoke.comp (and any other shader including it) only.
// C++ twin: smoke_mad() in tests/vulkan/test_vulkan_smoke.cpp.

// a*b + c with two roundings. `precise` (SPIR-V NoContraction) forbids the driver to fuse the
// multiply-add or re-associate, so the result equals the C++ built with -ffp-contract=off.
float smoke_mad(float a, float b, float c) {
  precise float r = a * b + c;
  return r;
}
