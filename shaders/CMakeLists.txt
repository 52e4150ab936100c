# The GLSL twins as a user's shader compiler sees them, in the installed layout: a staging folder
# with a copy of every .glsl under shaders/ and the generated single-file amalgamation
# schlickbrdf_all.glsl (for OpenGL without #include support). Both are made at configure time, so
# `cmake --install` works right after configure and SCHLICKBRDF_SHADER_DIR names a complete
# folder in every way the library is consumed (installed, add_subdirectory, FetchContent).
# With the tests, the GLSL compile tests (tests/glsl) are added from here.

file(GLOB_RECURSE SBRDF_GLSL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl")
set(_stage "${PROJECT_BINARY_DIR}/share/schlickbrdf/shaders")

# Copies (configure_file re-runs the configure step when a source changes); a staged file whose
# source is gone is removed.
set(_staged "")
foreach(_src IN LISTS SBRDF_GLSL_SOURCES)
  file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_src}")
  configure_file("${_src}" "${_stage}/${_rel}" COPYONLY)
  list(APPEND _staged "${_stage}/${_rel}")
endforeach()
set(SBRDF_GLSL_AMALGAMATION "${_stage}/schlickbrdf_all.glsl")
file(GLOB_RECURSE _old "${_stage}/*.glsl")
foreach(_f IN LISTS _old)
  if(NOT _f IN_LIST _staged AND NOT _f STREQUAL SBRDF_GLSL_AMALGAMATION)
    file(REMOVE "${_f}")
  endif()
endforeach()

set(_amalgamate "${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfAmalgamate.cmake")
execute_process(
  COMMAND "${CMAKE_COMMAND}" "-DINPUT=${_stage}/schlickbrdf.glsl" "-DOUTPUT=${SBRDF_GLSL_AMALGAMATION}"
          -P "${_amalgamate}"
  RESULT_VARIABLE _rc)
if(_rc)
  message(FATAL_ERROR "schlickbrdf: amalgamating the GLSL twins failed (${_rc})")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_amalgamate}")

# The folder for glslangValidator -I, for users of the build tree: a cache entry so that it is
# seen from any directory of a consumer (add_subdirectory and FetchContent_MakeAvailable), and a
# property of the target. The installed package sets both to share/schlickbrdf/shaders.
set(SCHLICKBRDF_SHADER_DIR "${_stage}" CACHE INTERNAL
    "schlickbrdf GLSL include folder (schlickbrdf.glsl, schlickbrdf/*.glsl, schlickbrdf_all.glsl)")
set_target_properties(schlickbrdf PROPERTIES SCHLICKBRDF_SHADER_DIR "${_stage}")

if(SCHLICKBRDF_BUILD_TESTS)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/glsl" "${PROJECT_BINARY_DIR}/tests/glsl")
endif()
