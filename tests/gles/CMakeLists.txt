# The GLSL twins on a real OpenGL ES driver: Mesa's GLES 3.x through EGL surfaceless (llvmpipe in
# CI: no display, no GPU).
#  - ctest gles_compute_device compiles ES 3.20 and ES 3.10 compute shaders with the amalgamation
#    pasted after `precision mediump float;` (as a user's shader would) and checks two functions
#    made only of + - * / sqrt and selects against the C++ float twin: bit for bit under 3.20
#    (precise), within 2^-20 under 3.10 (no precise: the driver may fuse);
#  - ctest gles.* (schlickbrdf_gles_tests) runs the whole parity suite (tests/parity) on the
#    parity shaders preprocessed into GLSL ES 3.20.
# Without EGL/GLES they are skipped (exit 77), or fail where SCHLICKBRDF_REQUIRE_GLES=1 (set by
# scripts/test.sh in CI).

find_path(SBRDF_EGL_INCLUDE_DIR EGL/egl.h)
find_path(SBRDF_GLES3_INCLUDE_DIR GLES3/gl32.h)
find_library(SBRDF_EGL_LIBRARY EGL)
find_library(SBRDF_GLES_LIBRARY GLESv2)
if(SBRDF_EGL_INCLUDE_DIR AND SBRDF_GLES3_INCLUDE_DIR AND SBRDF_EGL_LIBRARY AND SBRDF_GLES_LIBRARY)
  add_library(sbrdf_gles_context INTERFACE)
  target_include_directories(sbrdf_gles_context INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}" "${SBRDF_EGL_INCLUDE_DIR}"
                                                          "${SBRDF_GLES3_INCLUDE_DIR}")
  target_link_libraries(sbrdf_gles_context INTERFACE "${SBRDF_EGL_LIBRARY}" "${SBRDF_GLES_LIBRARY}")

  add_executable(schlickbrdf_gles_device gles_device.cpp)
  target_link_libraries(schlickbrdf_gles_device PRIVATE schlickbrdf::schlickbrdf schlickbrdf_warnings sbrdf_gles_context)
  # The C++ float twin rounds like the shader: no a*b+c -> fma contraction.
  target_compile_options(schlickbrdf_gles_device PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
  add_test(NAME gles_compute_device
           COMMAND schlickbrdf_gles_device "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl")

  set(es_dir "${CMAKE_CURRENT_BINARY_DIR}/parity_es")
  sbrdf_parity_es_sources(sbrdf_parity_es_shaders "${es_dir}")
  add_executable(schlickbrdf_gles_tests gles_parity_main.cpp test_gles_parity.cpp gles_parity_support.hpp gles_context.hpp)
  add_dependencies(schlickbrdf_gles_tests sbrdf_parity_es_shaders)
  # The Catch2 runner needs no optimization (build time; see tests/CMakeLists.txt).
  set_source_files_properties(gles_parity_main.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>")
  target_link_libraries(schlickbrdf_gles_tests PRIVATE schlickbrdf_parity_core sbrdf_gles_context schlickbrdf_warnings
                        Catch2::Catch2)
  target_compile_definitions(schlickbrdf_gles_tests PRIVATE "SBRDF_PARITY_ES_DIR=\"${es_dir}\""
                                                            "SBRDF_LOCAL_SIZE=${SBRDF_PARITY_LOCAL_SIZE}")
  # Mesa's own allocations outlive the context: leak checking is for the project's code, which the
  # other tests cover.
  catch_discover_tests(schlickbrdf_gles_tests TEST_PREFIX "gles."
                       PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
else()
  # No EGL/GLES headers or libraries: the tests say so, and fail where GLES is required.
  foreach(name gles_compute_device gles.parity)
    add_test(NAME ${name}
             COMMAND "${CMAKE_COMMAND}" -E env sh -c
                     "echo '${name}: built without EGL/GLES (libegl-dev, libgles-dev)' >&2; [ \"$SCHLICKBRDF_REQUIRE_GLES\" = 1 ] && exit 1; exit 77")
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
set_tests_properties(gles_compute_device PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
