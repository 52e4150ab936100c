# ctest examples.viewer_screenshot_xvfb: runs the viewer under
#   xvfb-run -a -s "-screen 0 1024x768x24"
# for a few frames with --screenshot, renders the same settings headless with render_spheres, and
# compares the sphere discs (sbrdf_example_check compare: mean |diff| <= 0.5 levels, max <= 2).
# Case 2 resizes the window after the first frame, so the screenshot proves the swapchain was
# rebuilt at the new size. Skipped (SKIPPED: ...) without xvfb-run unless CI=true.
#   cmake -DVIEWER=... -DRENDER=... -DCHECK=... -DWORK_DIR=... -DICD=... -P viewer_screenshot.cmake
cmake_minimum_required(VERSION 3.20)  # script policies (CMP0007: lists keep empty elements)
include("${CMAKE_CURRENT_LIST_DIR}/vk_env.cmake")
find_program(_xvfb_run xvfb-run)
if(NOT _xvfb_run)
  sbrdf_skip("xvfb-run not found (Debian: xvfb xauth)")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")

# size to start with | size after --resize (-: none) | scene flags shared by both programs
set(_cases
  "320x240|-|--models|blinn_phong|--n|50|--light|-0.5,0.6,1"
  "300x200|420x260|--models|modified_schlick|--n|250|--light|0.3,0.2,1|--exposure|2")
set(_i 0)
foreach(_case IN LISTS _cases)
  math(EXPR _i "${_i} + 1")
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _size)
  list(GET _fields 1 _resize)
  list(SUBLIST _fields 2 -1 _scene)
  set(_shot "${WORK_DIR}/viewer_${_i}.png")
  set(_ref "${WORK_DIR}/headless_${_i}.png")
  file(REMOVE "${_shot}" "${_ref}")
  set(_final "${_size}")
  set(_resize_args "")
  if(NOT _resize STREQUAL "-")
    set(_final "${_resize}")
    set(_resize_args --resize "${_resize}")
  endif()
  sbrdf_run("viewer under xvfb-run" _rc "${_xvfb_run}" -a -s "-screen 0 1024x768x24"
            "${VIEWER}" --size "${_size}" ${_resize_args} ${_scene} --frames 5 --screenshot "${_shot}" --strict)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "viewer failed (exit status ${_rc})")
  endif()
  sbrdf_run("render_spheres" _rc "${RENDER}" --size "${_final}" ${_scene} --out "${_ref}" --strict)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "render_spheres failed (exit status ${_rc})")
  endif()
  sbrdf_run("compare" _rc "${CHECK}" compare "${_shot}" "${_ref}" --size "${_final}" ${_scene})
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "the viewer's screenshot ${_i} differs from the headless render")
  endif()
endforeach()
