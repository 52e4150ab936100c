# ctest examples.render_spheres_pixels: render_spheres draws small grids on the Vulkan device
# (lavapipe by default) with the validation layer on and --strict, and sbrdf_example_check
# compares every sphere pixel with the C++ twin of the fragment shader (tolerance in
# check_image.cpp: 1 level of 8 bits per channel).
#   cmake -DRENDER=... -DCHECK=... -DWORK_DIR=... -DICD=... -P render_spheres_pixels.cmake
cmake_minimum_required(VERSION 3.20)  # script policies (CMP0007: lists keep empty elements)
include("${CMAKE_CURRENT_LIST_DIR}/vk_env.cmake")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1: every model at the default n and light; 2: three models, a grazing light, a bright exposure,
#    odd n (non-integer cells and coef values off the defaults), the Neumann form with the
#    conserving normalization (the form's factor and the host's conserving scale); 3: compensated
#    conserving materials (binding 1: the host's materials, the fragment shader's compensation.glsl).
set(_cases
  "--size|320x200"
  "--size|300x180|--models|modified_schlick,blinn_phong,gaussian_half|--n|1.5,7,33.3,400|--light|1,0.2,0.3|--exposure|4|--form|neumann|--norm|conserving"
  "--size|260x160|--models|phong,lyon_half,kuijk_blake|--n|0.3,5,80|--light|-0.2,0.9,0.4|--form|neumann|--norm|conserving|--compensated")
set(_i 0)
foreach(_case IN LISTS _cases)
  string(REPLACE "|" ";" _args "${_case}")
  math(EXPR _i "${_i} + 1")
  set(_png "${WORK_DIR}/pixels_${_i}.png")
  file(REMOVE "${_png}")
  sbrdf_run("render_spheres" _rc "${RENDER}" ${_args} --out "${_png}" --strict)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "render_spheres failed (exit status ${_rc})")
  endif()
  sbrdf_run("check" _rc "${CHECK}" pixels "${_png}" ${_args})
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "pixel check ${_i} failed")
  endif()
endforeach()

# The check can fail: the same image against a 5% different exposure must be rejected.
sbrdf_run("check (expected to fail)" _rc "${CHECK}" pixels "${WORK_DIR}/pixels_1.png" --size 320x200 --exposure 1.05)
if(NOT _rc EQUAL 1)
  message(FATAL_ERROR "the pixel check accepted an image rendered with another exposure (exit status ${_rc})")
endif()
