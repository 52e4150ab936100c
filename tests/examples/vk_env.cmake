# Included by the example ctest scripts (cmake -P, so $ENV{} is the user's ctest environment).
#  - pins lavapipe (ICD, from the configure step) unless SCHLICKBRDF_VK_DEVICE, VK_DRIVER_FILES or
#    VK_ICD_FILENAMES chose a device or driver;
#  - sbrdf_run(NAME <var> COMMAND ...): runs a command, prints its output, stores its exit status
#    in <var>; exit status 3 (no Vulkan device / no display) skips the test unless CI=true.
if(ICD AND "$ENV{SCHLICKBRDF_VK_DEVICE}" STREQUAL "" AND "$ENV{VK_DRIVER_FILES}" STREQUAL ""
   AND "$ENV{VK_ICD_FILENAMES}" STREQUAL "")
  set(ENV{VK_DRIVER_FILES} "${ICD}")
  set(ENV{VK_ICD_FILENAMES} "${ICD}")
endif()

# A macro, so that return() ends the calling script; SKIP_REGULAR_EXPRESSION "SKIPPED:" then
# marks the test skipped.
macro(sbrdf_skip why)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "${why} (CI=true: not skipping)")
  endif()
  message("SKIPPED: ${why}")
  return()
endmacro()

macro(sbrdf_run name result_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE ${result_var} OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  string(REPLACE ";" " " _cmdline "${ARGN}")
  message("$ ${_cmdline}\n${_out}${_err}exit status ${${result_var}}")
  if("${${result_var}}" STREQUAL "3")
    if("$ENV{CI}" STREQUAL "true")
      message(FATAL_ERROR "${name}: no Vulkan device or display (CI=true: not skipping)")
    endif()
    message("SKIPPED: ${name}: no Vulkan device or display")
    return()
  endif()
endmacro()
