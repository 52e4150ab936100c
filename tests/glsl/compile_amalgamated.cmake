# ctest driver of the OpenGL and OpenGL ES compile tests: writes OUTPUT = SHADER with its marker
# line "// SBRDF_PASTE_LIBRARY_HERE" replaced by the files of PARTS ('|'-separated, in order), then
# validates OUTPUT with glslangValidator as OpenGL / OpenGL ES GLSL (no -V: the #version line decides).
#   cmake -DGLSLANG=... -DSHADER=... -DPARTS=a.glsl|b.glsl -DOUTPUT=... -P compile_amalgamated.cmake
# With -DCHECK_PRECISION=ON (ES compute shaders) it also compiles OUTPUT to SPIR-V twice and counts
# the RelaxedPrecision decorations in glslang's listing (-H): as written there must be none (every
# declaration of the library and of the shader is highp), and with SBRDF_HIGHP defined empty there
# must be some (the library then takes the shader's mediump default: proof that the count sees it).
cmake_minimum_required(VERSION 3.20)
file(READ "${SHADER}" text)
set(marker "// SBRDF_PASTE_LIBRARY_HERE\n")
string(FIND "${text}" "${marker}" pos)
if(pos LESS 0)
  message(FATAL_ERROR "${SHADER} has no line '// SBRDF_PASTE_LIBRARY_HERE'")
endif()
set(library "")
string(REPLACE "|" ";" parts "${PARTS}")
foreach(part IN LISTS parts)
  if(NOT EXISTS "${part}")
    message(FATAL_ERROR "${part} does not exist (build the project first: it generates the amalgamation)")
  endif()
  file(READ "${part}" content)
  string(APPEND library "${content}")
endforeach()
string(REPLACE "${marker}" "${library}" text "${text}")
file(WRITE "${OUTPUT}" "${text}")
execute_process(COMMAND "${GLSLANG}" "${OUTPUT}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "glslangValidator rejected ${OUTPUT} (from ${SHADER}): ${rc}")
endif()

# Number of RelaxedPrecision decorations in the SPIR-V of OUTPUT compiled with the extra flags.
function(relaxed_count out_var)
  execute_process(COMMAND "${GLSLANG}" -V --target-env vulkan1.1 -H ${ARGN} -o "${OUTPUT}.spv" "${OUTPUT}"
                  OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "glslangValidator -V ${ARGN} rejected ${OUTPUT}: ${rc}\n${listing}")
  endif()
  string(REGEX MATCHALL "Decorate[^\n]*RelaxedPrecision" hits "${listing}")
  list(LENGTH hits n)
  set(${out_var} ${n} PARENT_SCOPE)
endfunction()

if(CHECK_PRECISION)
  relaxed_count(as_written)
  relaxed_count(control "-DSBRDF_HIGHP=")
  message(STATUS "RelaxedPrecision decorations: ${as_written} as written, ${control} with SBRDF_HIGHP empty")
  if(NOT as_written EQUAL 0)
    message(FATAL_ERROR "${OUTPUT}: ${as_written} mediump values (RelaxedPrecision) in a shader whose every declaration should be highp")
  endif()
  if(control EQUAL 0)
    message(FATAL_ERROR "${OUTPUT}: the control (SBRDF_HIGHP empty) has no RelaxedPrecision either: the check would not see a missing qualifier")
  endif()
endif()
