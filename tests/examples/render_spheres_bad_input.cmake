# ctest examples.render_spheres_bad_input: every bad command line gives exit status 2, one line
# on stderr and nothing on stdout (no Vulkan needed: options are checked first).
#   cmake -DRENDER=... -DWORK_DIR=... -P render_spheres_bad_input.cmake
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
  "--no-such-option"
  "--size|200x200|--models|all,all,all,all|--n|1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20")
foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _args "${_case}")
  execute_process(COMMAND "${RENDER}" ${_args} --out "${WORK_DIR}/never.png"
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
