# The GLSL twins as a user's shader compiler sees them, in the installed layout: a staging folder
# with a copy of every .glsl (and the HLSL prelude schlickbrdf.hlsl) under shaders/ and the
# generated single-file amalgamations schlickbrdf_all.glsl (for OpenGL without #include support)
# and schlickbrdf_all.hlsl. Both are made at configure time, so
# `cmake --install` works right after configure and SCHLICKBRDF_SHADER_DIR names a complete
# folder in every way the library is consumed (installed, add_subdirectory, FetchContent).
# The GLSL compile tests (tests/glsl, added from tests/CMakeLists.txt) read the staged list from
# the global property SCHLICKBRDF_GLSL_STAGED.

file(GLOB_RECURSE SBRDF_GLSL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.hlsl")
file(GLOB_RECURSE SBRDF_GLSL_TEMPLATES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl.in")
set(_stage "${PROJECT_BINARY_DIR}/share/schlickbrdf/shaders")
set(_model_list "${PROJECT_SOURCE_DIR}/include/schlickbrdf/model_list.inc")

# Copies (configure_file re-runs the configure step when a source changes), the templates
# expanded from the model list (model_list.inc is staged beside them: the GLSL files do not
# include it, but a user's shader may), and a staged file whose source is gone is removed.
include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfGlslTemplates.cmake")
schlickbrdf_read_model_list("${_model_list}")
set(_staged "")
foreach(_src IN LISTS SBRDF_GLSL_SOURCES)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_src}")
  configure_file("${_src}" "${_stage}/${_rel}" COPYONLY)
  list(APPEND _staged "${_stage}/${_rel}")
endforeach()
foreach(_src IN LISTS SBRDF_GLSL_TEMPLATES)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_src}")
  string(REGEX REPLACE "[.]in$" "" _rel "${_rel}")
  schlickbrdf_expand_glsl_template("${_src}" "${_stage}/${_rel}")
  list(APPEND _staged "${_stage}/${_rel}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_src}")
endforeach()
configure_file("${_model_list}" "${_stage}/schlickbrdf/model_list.inc" COPYONLY)
list(APPEND _staged "${_stage}/schlickbrdf/model_list.inc")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${_model_list}" "${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfGlslTemplates.cmake")
# The GLSL files as a shader compiler sees them (the expanded templates included).
set(SBRDF_GLSL_STAGED "${_staged}")
list(FILTER SBRDF_GLSL_STAGED INCLUDE REGEX "[.]glsl$")
set_property(GLOBAL PROPERTY SCHLICKBRDF_GLSL_STAGED "${SBRDF_GLSL_STAGED}")
set(SBRDF_GLSL_AMALGAMATION "${_stage}/schlickbrdf_all.glsl")
file(GLOB_RECURSE _old "${_stage}/*.glsl" "${_stage}/*.hlsl" "${_stage}/*.inc")
foreach(_f IN LISTS _old)
  if(NOT _f IN_LIST _staged AND NOT _f STREQUAL SBRDF_GLSL_AMALGAMATION AND NOT _f STREQUAL SBRDF_HLSL_AMALGAMATION)
    file(REMOVE "${_f}")
  endif()
endforeach()

set(_amalgamate "${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfAmalgamate.cmake")
# The same for HLSL: schlickbrdf_all.hlsl, the HLSL prelude with the GLSL twins inlined.
set(SBRDF_HLSL_AMALGAMATION "${_stage}/schlickbrdf_all.hlsl")
foreach(_pair "schlickbrdf.glsl|${SBRDF_GLSL_AMALGAMATION}" "schlickbrdf.hlsl|${SBRDF_HLSL_AMALGAMATION}")
  string(REPLACE "|" ";" _pair "${_pair}")
  list(GET _pair 0 _in)
  list(GET _pair 1 _out)
  execute_process(
    COMMAND "${CMAKE_COMMAND}" "-DINPUT=${_stage}/${_in}" "-DOUTPUT=${_out}" -P "${_amalgamate}"
    RESULT_VARIABLE _rc)
  if(_rc)
    message(FATAL_ERROR "schlickbrdf: amalgamating ${_in} failed (${_rc})")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_amalgamate}")

# The folder for glslangValidator -I, for users of the build tree: a cache entry so that it is
# seen from any directory of a consumer (add_subdirectory and FetchContent_MakeAvailable), and a
# property of the target. The installed package sets both to share/schlickbrdf/shaders.
set(SCHLICKBRDF_SHADER_DIR "${_stage}" CACHE INTERNAL
    "schlickbrdf GLSL include folder (schlickbrdf.glsl, schlickbrdf/*.glsl, schlickbrdf_all.glsl)")
set_target_properties(schlickbrdf PROPERTIES SCHLICKBRDF_SHADER_DIR "${_stage}")
