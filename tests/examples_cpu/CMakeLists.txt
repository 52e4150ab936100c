# Tests of examples/cpu_render, added from tests/CMakeLists.txt when cpu_render is built.

find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(cpu_render_tests main.cpp test_cpu_render.cpp)
# Catch2's own implementation needs no optimization (build time; see tests/CMakeLists.txt).
set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>")
target_link_libraries(cpu_render_tests PRIVATE cpu_render_core schlickbrdf_warnings Catch2::Catch2)
# Same rounding as the renderer (no fma contraction), so "equals the BRDF times N.L" is exact.
target_compile_options(cpu_render_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
catch_discover_tests(cpu_render_tests TEST_PREFIX "cpu_render.")

add_executable(cpu_render_compare_png compare_png.cpp)
target_include_directories(cpu_render_compare_png SYSTEM PRIVATE "${SCHLICKBRDF_STB_INCLUDE_DIR}")
target_link_libraries(cpu_render_compare_png PRIVATE schlickbrdf_warnings)

set(_work "${CMAKE_CURRENT_BINARY_DIR}/work")
add_test(NAME cpu_render.cli_bad_input
         COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:cpu_render> "-DWORK_DIR=${_work}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.cmake")
add_test(NAME cpu_render.cli_threads_identical
         COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:cpu_render> "-DWORK_DIR=${_work}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_threads.cmake")

# Against the GPU example, when it is in the build: same flags, same picture. Bounds per 8-bit
# channel: at most 2 levels (1 is a rounding tie of the last bit, as in render_spheres' own pixel
# check; 1 more for a driver's pow/exp) except for 1e-4 of the channels (a silhouette pixel may
# change sides on a driver whose division is not correctly rounded, which Vulkan allows); mean
# 0.02 levels. Measured on lavapipe: mean 5e-6, max 1, no outlier.
if(TARGET render_spheres)
  add_test(NAME cpu_render.matches_render_spheres
           COMMAND "${CMAKE_COMMAND}" -DRENDER=$<TARGET_FILE:render_spheres> -DCPU=$<TARGET_FILE:cpu_render>
                   -DCOMPARE=$<TARGET_FILE:cpu_render_compare_png> "-DWORK_DIR=${_work}"
                   "-DICD=${SCHLICKBRDF_VK_ICD}" -DMAX_MEAN=0.02 -DMAX_DIFF=2 -DMAX_OUTLIERS=1e-4
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/match_render_spheres.cmake")
  set_tests_properties(cpu_render.matches_render_spheres PROPERTIES
    LABELS "examples;vulkan" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 120)
endif()
