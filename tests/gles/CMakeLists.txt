# The GLSL twins on a real OpenGL ES driver: Mesa's GLES 3.x through EGL surfaceless (llvmpipe in
# CI: no display, no GPU). ctest gles_compute_device compiles ES 3.20 and ES 3.10 compute shaders
# with the amalgamation pasted after `precision mediump float;` and checks two functions made only
# of + - * / sqrt and selects against the C++ float twin: bit for bit under 3.20 (precise), within
# 2^-20 under 3.10 (no precise: the driver may fuse). Not yet the whole parity suite on GLES.
# Without EGL/GLES it is skipped (exit 77), or fails where SCHLICKBRDF_REQUIRE_GLES=1 (set by
# scripts/test.sh in CI).

find_path(SBRDF_EGL_INCLUDE_DIR EGL/egl.h)
find_path(SBRDF_GLES3_INCLUDE_DIR GLES3/gl31.h)
find_library(SBRDF_EGL_LIBRARY EGL)
find_library(SBRDF_GLES_LIBRARY GLESv2)
if(SBRDF_EGL_INCLUDE_DIR AND SBRDF_GLES3_INCLUDE_DIR AND SBRDF_EGL_LIBRARY AND SBRDF_GLES_LIBRARY)
  add_executable(schlickbrdf_gles_device gles_device.cpp)
  target_include_directories(schlickbrdf_gles_device PRIVATE "${SBRDF_EGL_INCLUDE_DIR}" "${SBRDF_GLES3_INCLUDE_DIR}")
  target_link_libraries(schlickbrdf_gles_device PRIVATE schlickbrdf::schlickbrdf schlickbrdf_warnings
                        "${SBRDF_EGL_LIBRARY}" "${SBRDF_GLES_LIBRARY}")
  # The C++ float twin rounds like the shader: no a*b+c -> fma contraction.
  target_compile_options(schlickbrdf_gles_device PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
  add_test(NAME gles_compute_device
           COMMAND schlickbrdf_gles_device "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl")
else()
  # No EGL/GLES headers or libraries: the test says so, and fails where GLES is required.
  add_test(NAME gles_compute_device
           COMMAND "${CMAKE_COMMAND}" -E env sh -c
                   "echo 'gles_compute_device: built without EGL/GLES (libegl-dev, libgles-dev)' >&2; [ \"$SCHLICKBRDF_REQUIRE_GLES\" = 1 ] && exit 1; exit 77")
endif()
# Mesa's own allocations outlive the context: leak checking is for the project's code, which the
# other tests cover.
set_tests_properties(gles_compute_device PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
