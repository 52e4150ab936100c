# viewer: the interactive sphere (build/bin/viewer, GLFW + Vulkan swapchain), and its ctests.
# Needs what render_spheres needs (common_vk) plus GLFW 3 (libglfw3-dev).
if(NOT TARGET sbrdf_example_vk)
  message(WARNING "viewer skipped: render_spheres' dependencies are missing (see its warning)")
  return()
endif()
find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "viewer needs GLFW 3.3 (libglfw3-dev)")
  endif()
  message(WARNING "viewer skipped: GLFW 3.3 not found (libglfw3-dev)")
  return()
endif()

add_executable(viewer main.cpp)
target_link_libraries(viewer PRIVATE sbrdf_example_vk glfw schlickbrdf_warnings)

if(SCHLICKBRDF_BUILD_TESTS)
  set(_tests "${PROJECT_SOURCE_DIR}/tests/examples")
  set(_work "${CMAKE_CURRENT_BINARY_DIR}/test_out")
  # Under xvfb-run: the N-th presented frame against render_spheres with the same flags, once at
  # the start size and once after the window was resized.
  add_test(NAME examples.viewer_screenshot_xvfb
           COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:viewer>" "-DRENDER=$<TARGET_FILE:render_spheres>"
                   "-DCHECK=$<TARGET_FILE:sbrdf_example_check>" "-DWORK_DIR=${_work}"
                   "-DICD=${SCHLICKBRDF_VK_ICD}" -P "${_tests}/viewer_screenshot.cmake"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(examples.viewer_screenshot_xvfb PROPERTIES
    LABELS "examples;vulkan;display" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 180)
  # Without a display: exit status 3 and a message that says what to do.
  add_test(NAME examples.viewer_no_display
           COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:viewer>" -P "${_tests}/viewer_no_display.cmake"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  # Bad input: exit status 2, one line on stderr, nothing on stdout (before any window opens).
  add_test(NAME examples.viewer_bad_input
           COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:viewer>" "-DWORK_DIR=${_work}" -DVIEWER=1
                   -P "${_tests}/bad_input.cmake"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(examples.viewer_no_display examples.viewer_bad_input PROPERTIES LABELS examples TIMEOUT 60)
endif()
