# ctest examples.viewer_no_display: with DISPLAY and WAYLAND_DISPLAY unset the viewer exits with
# status 3 and one clear line on stderr (GLFW 3.3 has no headless platform).
#   cmake -DVIEWER=... -P viewer_no_display.cmake
cmake_minimum_required(VERSION 3.20)  # script policies (CMP0007: lists keep empty elements)
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                        "${VIEWER}" --frames 1
                RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message("exit status ${_rc}\nstdout: ${_out}\nstderr: ${_err}")
if(NOT _rc EQUAL 3)
  message(FATAL_ERROR "expected exit status 3 without a display, got ${_rc}")
endif()
if(NOT _err MATCHES "cannot open a display" OR NOT _err MATCHES "xvfb-run")
  message(FATAL_ERROR "the message does not say that the display is missing and how to get one")
endif()
