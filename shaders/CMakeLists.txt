# The GLSL twins: the generated single-file amalgamation (for OpenGL without #include support),
# its install rule, and the GLSL compile tests (tests/glsl). The .glsl sources themselves are
# installed by the top-level install(DIRECTORY shaders/ ...).

file(GLOB_RECURSE SBRDF_GLSL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl")
set(SBRDF_GLSL_AMALGAMATION "${CMAKE_CURRENT_BINARY_DIR}/schlickbrdf_all.glsl")
set(_sbrdf_amalgamate "${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfAmalgamate.cmake")
add_custom_command(
  OUTPUT "${SBRDF_GLSL_AMALGAMATION}"
  COMMAND "${CMAKE_COMMAND}" "-DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/schlickbrdf.glsl"
          "-DOUTPUT=${SBRDF_GLSL_AMALGAMATION}" -P "${_sbrdf_amalgamate}"
  DEPENDS ${SBRDF_GLSL_SOURCES} "${_sbrdf_amalgamate}"
  COMMENT "Amalgamating shaders/schlickbrdf.glsl -> schlickbrdf_all.glsl"
  VERBATIM)
add_custom_target(schlickbrdf_glsl_amalgamation ALL DEPENDS "${SBRDF_GLSL_AMALGAMATION}")

if(SCHLICKBRDF_INSTALL)
  install(FILES "${SBRDF_GLSL_AMALGAMATION}" DESTINATION ${CMAKE_INSTALL_DATADIR}/schlickbrdf/shaders)
endif()

# The GLSL compile tests (they read SBRDF_GLSL_AMALGAMATION and SBRDF_GLSL_SOURCES from here).
if(SCHLICKBRDF_BUILD_TESTS)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/glsl" "${PROJECT_BINARY_DIR}/tests/glsl")
endif()
