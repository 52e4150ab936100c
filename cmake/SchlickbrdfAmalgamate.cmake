# Writes the single-file amalgamation of the GLSL twins, for OpenGL and other users without
# #include support (and of their HLSL form, from schlickbrdf.hlsl):
#
#   cmake -DINPUT=<shaders/schlickbrdf.glsl> -DOUTPUT=<schlickbrdf_all.glsl> -P SchlickbrdfAmalgamate.cmake
#
# Every line `#include "file"` is replaced by that file's text, resolved relative to the
# including file (as GL_GOOGLE_include_directive does), recursively and once per file (the first
# occurrence wins, so files come out in dependency order). The include guards stay, harmlessly.
# The output has no #version line: paste it after your own. The file is rewritten only when its
# content changes.

cmake_minimum_required(VERSION 3.20)
if(NOT INPUT OR NOT OUTPUT)
  message(FATAL_ERROR "usage: cmake -DINPUT=<schlickbrdf.glsl> -DOUTPUT=<out.glsl> -P SchlickbrdfAmalgamate.cmake")
endif()
get_filename_component(_sbrdf_input "${INPUT}" ABSOLUTE)
get_filename_component(_sbrdf_root "${_sbrdf_input}" DIRECTORY)
set(_sbrdf_seen "")
set(_sbrdf_text "")

# Appends the text of `file` (absolute) to _sbrdf_text with its #include lines inlined.
# CMake functions have no return value, so the result and the seen list go up by PARENT_SCOPE.
function(_sbrdf_inline file)
  if(file IN_LIST _sbrdf_seen)
    return()
  endif()
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "SchlickbrdfAmalgamate: included file not found: ${file}")
  endif()
  list(APPEND _sbrdf_seen "${file}")
  file(RELATIVE_PATH rel "${_sbrdf_root}" "${file}")
  get_filename_component(dir "${file}" DIRECTORY)
  file(READ "${file}" rest)
  set(text "${_sbrdf_text}// ---- begin ${rel} ----\n")
  # An include line: optional blanks, #, optional blanks, include "name", rest of the line.
  set(include_re "(^|\n)[ \t]*#[ \t]*include[ \t]*\"([^\"\n]+)\"[^\n]*")
  while(TRUE)
    string(REGEX MATCH "${include_re}" line "${rest}")
    if(line STREQUAL "")
      break()
    endif()
    set(name "${CMAKE_MATCH_2}")
    string(FIND "${rest}" "${line}" pos)
    string(LENGTH "${line}" len)
    string(SUBSTRING "${rest}" 0 ${pos} before)
    math(EXPR after_pos "${pos} + ${len}")
    string(SUBSTRING "${rest}" ${after_pos} -1 rest)
    if(line MATCHES "^\n")
      string(APPEND before "\n")
    endif()
    set(_sbrdf_text "${text}${before}")
    get_filename_component(inc "${name}" ABSOLUTE BASE_DIR "${dir}")
    if(inc IN_LIST _sbrdf_seen)
      set(text "${_sbrdf_text}// (#include \"${name}\": already inlined above)")
    else()
      _sbrdf_inline("${inc}")
      set(text "${_sbrdf_text}")
    endif()
  endwhile()
  set(_sbrdf_text "${text}${rest}// ---- end ${rel} ----\n" PARENT_SCOPE)
  set(_sbrdf_seen "${_sbrdf_seen}" PARENT_SCOPE)
endfunction()

get_filename_component(_sbrdf_name "${INPUT}" NAME)
_sbrdf_inline("${_sbrdf_input}")
set(_sbrdf_header "// Generated from ${_sbrdf_name} by cmake/SchlickbrdfAmalgamate.cmake. Do not edit.\n")
if(_sbrdf_name MATCHES "[.]hlsl$")
  string(APPEND _sbrdf_header "// The schlickbrdf HLSL twins in one file, #includes inlined once each in dependency order.\n")
  string(APPEND _sbrdf_header "// Paste or #include it into your HLSL (Shader Model 5 / 6 style).\n\n")
else()
  string(APPEND _sbrdf_header "// The schlickbrdf GLSL twins in one file, #includes inlined once each in dependency order.\n")
  string(APPEND _sbrdf_header "// No #version line: paste this after your own (OpenGL GLSL >= 3.30 core, or Vulkan GLSL).\n\n")
endif()
# Written through a temporary so that an unchanged amalgamation keeps its time stamp.
file(WRITE "${OUTPUT}.tmp" "${_sbrdf_header}${_sbrdf_text}")
configure_file("${OUTPUT}.tmp" "${OUTPUT}" COPYONLY)
file(REMOVE "${OUTPUT}.tmp")
