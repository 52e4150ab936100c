# render_spheres: the offscreen grid of spheres (build/bin/render_spheres), and its ctests.
find_package(CLI11 QUIET)
find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator)
find_path(SBRDF_STB_INCLUDE_DIR stb/stb_image_write.h DOC "folder holding stb/ (Debian libstb-dev)")
set(_missing "")
if(NOT TARGET schlickbrdf_vk)  # vk/: the project's Vulkan context
  list(APPEND _missing "Vulkan (libvulkan-dev)")
endif()
if(NOT SBRDF_GLSLANG_VALIDATOR)
  list(APPEND _missing "glslangValidator (glslang-tools)")
endif()
if(NOT SBRDF_STB_INCLUDE_DIR)
  list(APPEND _missing "stb (libstb-dev)")
endif()
if(_missing)
  # CI must build every example; elsewhere a missing package only leaves this one out.
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "render_spheres needs: ${_missing}")
  endif()
  message(WARNING "render_spheres (and the viewer) skipped, missing: ${_missing}")
  return()
endif()

if(NOT TARGET sbrdf_example_vk)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../common_vk" "${CMAKE_CURRENT_BINARY_DIR}/../common_vk")
endif()

add_executable(render_spheres main.cpp)
target_link_libraries(render_spheres PRIVATE sbrdf_example_vk schlickbrdf_warnings)

if(SCHLICKBRDF_BUILD_TESTS)
  set(_tests "${PROJECT_SOURCE_DIR}/tests/examples")
  set(_work "${CMAKE_CURRENT_BINARY_DIR}/test_out")
  # The picture is right: a small grid of every model, every pixel checked against the C++ twin.
  add_test(NAME examples.render_spheres_pixels
           COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:render_spheres>"
                   "-DCHECK=$<TARGET_FILE:sbrdf_example_check>" "-DWORK_DIR=${_work}"
                   "-DICD=${SCHLICKBRDF_VK_ICD}" -P "${_tests}/render_spheres_pixels.cmake"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  # Bad input: one line on stderr, nothing on stdout, exit status 2.
  add_test(NAME examples.render_spheres_bad_input
           COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:render_spheres>" "-DWORK_DIR=${_work}"
                   -P "${_tests}/bad_input.cmake"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(examples.render_spheres_pixels PROPERTIES
    LABELS "examples;vulkan" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 120)
  set_tests_properties(examples.render_spheres_bad_input PROPERTIES LABELS examples TIMEOUT 60)
endif()
