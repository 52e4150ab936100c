# ctest cpu_render.matches_render_spheres: render_spheres (Vulkan; lavapipe by default) and
# cpu_render draw the same grids with the same flags (labels off: their text is no BRDF), and
# compare_png bounds the difference per 8-bit channel: mean <= MAX_MEAN, and at most a fraction
# MAX_OUTLIERS of the channels differ by more than MAX_DIFF.
#   cmake -DRENDER=... -DCPU=... -DCOMPARE=... -DWORK_DIR=... -DICD=... -DMAX_MEAN=... -DMAX_DIFF=...
#         -DMAX_OUTLIERS=... -P match_render_spheres.cmake
# The driver: the ICD given (lavapipe) unless the user chose a device or a driver, as for the
# other example ctests.
include("${CMAKE_CURRENT_LIST_DIR}/../examples/vk_env.cmake")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1: every model at the default n and light; 2: render_spheres' own second case (three models,
#    a grazing light, a bright exposure, n off the defaults, the Neumann form with the conserving
#    normalization); 3: compensated conserving materials; 4: the default size.
set(_cases
  "--size|320x400"
  "--size|300x180|--models|modified_schlick,blinn_phong,gaussian_half|--n|1.5,7,33.3,400|--light|1,0.2,0.3|--exposure|4|--form|neumann|--norm|conserving"
  "--size|260x160|--models|phong,lyon_half,kuijk_blake|--n|0.3,5,80|--light|-0.2,0.9,0.4|--form|neumann|--norm|conserving|--compensated"
  "")
set(_i 0)
foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _args "${_case}")
  math(EXPR _i "${_i} + 1")
  set(_gpu "${WORK_DIR}/match_${_i}_gpu.png")
  set(_cpu "${WORK_DIR}/match_${_i}_cpu.png")
  file(REMOVE "${_gpu}" "${_cpu}")
  execute_process(COMMAND "${RENDER}" ${_args} --no-labels --out "${_gpu}" RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(_rc EQUAL 3)
    message("SKIPPED: render_spheres found no Vulkan device: ${_err}")
    return()
  endif()
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "render_spheres ${_args}: exit status ${_rc}: ${_out}${_err}")
  endif()
  message("${_out}${_err}")
  execute_process(COMMAND "${CPU}" ${_args} --no-labels --out "${_cpu}" RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cpu_render ${_args}: exit status ${_rc}: ${_err}")
  endif()
  execute_process(COMMAND "${COMPARE}" "${_gpu}" "${_cpu}" "${MAX_MEAN}" "${MAX_DIFF}" "${MAX_OUTLIERS}" RESULT_VARIABLE _rc
                  OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  message("case ${_i} (${_args}): ${_out}${_err}")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cpu_render differs from render_spheres beyond mean ${MAX_MEAN} levels or more than "
                        "${MAX_OUTLIERS} of the channels by more than ${MAX_DIFF}")
  endif()
endforeach()

# The comparison can fail: cpu_render at a 5% different exposure must be rejected.
execute_process(COMMAND "${CPU}" --size 320x400 --exposure 1.05 --no-labels --out "${WORK_DIR}/match_off.png"
                RESULT_VARIABLE _rc ERROR_VARIABLE _err)
execute_process(COMMAND "${COMPARE}" "${WORK_DIR}/match_1_gpu.png" "${WORK_DIR}/match_off.png" "${MAX_MEAN}" "${MAX_DIFF}"
                        "${MAX_OUTLIERS}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out)
message("exposure 1.05 (expected to fail): ${_out}")
if(NOT _rc EQUAL 1)
  message(FATAL_ERROR "the comparison accepted cpu_render at another exposure (exit status ${_rc})")
endif()
