# ctests examples.render_spheres_bad_input and examples.viewer_bad_input: every bad command line
# gives exit status 2, one line on stderr and nothing on stdout (no Vulkan and no display needed:
# options are checked first). VIEWER=1 adds the viewer's own options; the WebGL2 page's scene
# tool (sbrdf_web_scene) takes the common ones.
#   cmake -DRENDER=<program> -DWORK_DIR=... [-DVIEWER=1] -P bad_input.cmake
cmake_minimum_required(VERSION 3.20)  # script policies (CMP0007: lists keep empty elements)
set(_cases
  "--models|no_such_model"
  "--n|0"
  "--n|abc"
  "--n|2,nan"
  "--light|0,0,0"
  "--light|1,2"
  "--size|100"
  "--size|8x8"
  "--exposure|-1"
  "--form|cook_torrance"
  "--norm|exact"
  "--compensated|--form|nope"
  "--no-such-option")
if(VIEWER)
  list(APPEND _cases "--screenshot|x.png" "--frames|-1" "--frames|2|--screenshot|x.png|--resize|10x10" "--resize|big")
else()
  list(APPEND _cases "--size|200x200|--models|all,all,all,all|--n|1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20")
endif()
foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _args "${_case}")
  set(_out_arg --out "${WORK_DIR}/never.png")
  if(VIEWER)
    set(_out_arg "")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY "${RENDER}" ${_args} ${_out_arg}
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  string(STRIP "${_err}" _err_stripped)
  string(FIND "${_err_stripped}" "\n" _nl)
  message("${_case}: exit ${_rc}: ${_err_stripped}")
  if(NOT _rc EQUAL 2 OR NOT _out STREQUAL "" OR _err_stripped STREQUAL "" OR NOT _nl EQUAL -1)
    message(FATAL_ERROR "'${_case}': expected exit status 2, one line on stderr and no stdout; got ${_rc}, stdout '${_out}'")
  endif()
endforeach()
if(EXISTS "${WORK_DIR}/never.png")
  message(FATAL_ERROR "a rejected command line wrote an image")
endif()
