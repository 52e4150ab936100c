# ctests of examples/render_spheres and examples/viewer, added from tests/CMakeLists.txt when
# render_spheres is built: the pixel checker sbrdf_example_check (check_image.cpp, on the
# examples' scene library and its C++ twin of the fragment shader) and the scripts here.

add_executable(sbrdf_example_check check_image.cpp)
target_link_libraries(sbrdf_example_check PRIVATE sbrdf_example_scene schlickbrdf_warnings)
# Rounds like the GLSL `precise` code: no a*b+c -> fma contraction.
target_compile_options(sbrdf_example_check PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

# One scratch folder per program: the tests run in parallel.
set(_work "${CMAKE_CURRENT_BINARY_DIR}/render_spheres")
# The picture is right: a small grid of every model, every pixel checked against the C++ twin.
add_test(NAME examples.render_spheres_pixels
         COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:render_spheres>"
                 "-DCHECK=$<TARGET_FILE:sbrdf_example_check>" "-DWORK_DIR=${_work}"
                 "-DICD=${SCHLICKBRDF_VK_ICD}" -P "${CMAKE_CURRENT_SOURCE_DIR}/render_spheres_pixels.cmake")
# Bad input: one line on stderr, nothing on stdout, exit status 2.
add_test(NAME examples.render_spheres_bad_input
         COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:render_spheres>" "-DWORK_DIR=${_work}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/bad_input.cmake")
set_tests_properties(examples.render_spheres_pixels PROPERTIES
  LABELS "examples;vulkan" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 120)
set_tests_properties(examples.render_spheres_bad_input PROPERTIES LABELS examples TIMEOUT 60)

# The WebGL2 page (examples/web) in headless Chromium: its screenshot against the C++ twin, two
# scenes like render_spheres_pixels'. Chromium is required in CI (SCHLICKBRDF_REQUIRE_WEBGL=1, set
# by scripts/test.sh), skipped (77) elsewhere when missing.
if(TARGET sbrdf_web_scene)
  find_program(SBRDF_CHROMIUM NAMES chromium chromium-browser DOC "headless Chromium for the WebGL2 page test")
  if(NOT SBRDF_CHROMIUM)
    set(SBRDF_CHROMIUM "")
  endif()
  set(_cases "all|--size|320x200" "three|--size|300x180|--models|modified_schlick,blinn_phong,gaussian_half|--n|1.5,7,33.3,400|--light|1,0.2,0.3|--exposure|4|--form|neumann|--norm|conserving|--compensated")
  # Its scene tool's bad input (an image too small for the grid aborted it before).
  add_test(NAME examples.web_scene_bad_input
           COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:sbrdf_web_scene>" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/webgl_bad"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/bad_input.cmake")
  set_tests_properties(examples.web_scene_bad_input PROPERTIES LABELS examples TIMEOUT 60)
  foreach(_case IN LISTS _cases)
    string(REPLACE "|" ";" _args "${_case}")
    list(POP_FRONT _args _name)
    add_test(NAME examples.webgl_page_pixels_${_name}
             COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/webgl_page.sh" "${SBRDF_CHROMIUM}" "$<TARGET_FILE:sbrdf_web_scene>"
                     "$<TARGET_FILE:sbrdf_example_check>" "${SBRDF_WEB_SITE}" "${CMAKE_CURRENT_BINARY_DIR}/webgl_${_name}"
                     ${_args})
    set_tests_properties(examples.webgl_page_pixels_${_name} PROPERTIES LABELS "examples;webgl" SKIP_RETURN_CODE 77
                         TIMEOUT 180 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endforeach()
endif()

# The viewer needs GLFW besides what render_spheres needs: it may be left out alone.
if(NOT TARGET viewer)
  return()
endif()
set(_work "${CMAKE_CURRENT_BINARY_DIR}/viewer")
# Under xvfb-run: the N-th presented frame against render_spheres with the same flags, once at
# the start size and once after the window was resized.
add_test(NAME examples.viewer_screenshot_xvfb
         COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:viewer>" "-DRENDER=$<TARGET_FILE:render_spheres>"
                 "-DCHECK=$<TARGET_FILE:sbrdf_example_check>" "-DWORK_DIR=${_work}"
                 "-DICD=${SCHLICKBRDF_VK_ICD}" -P "${CMAKE_CURRENT_SOURCE_DIR}/viewer_screenshot.cmake")
set_tests_properties(examples.viewer_screenshot_xvfb PROPERTIES
  LABELS "examples;vulkan;display" SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 180)
# Without a display: exit status 3 and a message that says what to do.
add_test(NAME examples.viewer_no_display
         COMMAND "${CMAKE_COMMAND}" "-DVIEWER=$<TARGET_FILE:viewer>"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/viewer_no_display.cmake")
# Bad input: exit status 2, one line on stderr, nothing on stdout (before any window opens).
add_test(NAME examples.viewer_bad_input
         COMMAND "${CMAKE_COMMAND}" "-DRENDER=$<TARGET_FILE:viewer>" "-DWORK_DIR=${_work}" -DVIEWER=1
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/bad_input.cmake")
set_tests_properties(examples.viewer_no_display examples.viewer_bad_input PROPERTIES LABELS examples TIMEOUT 60)
