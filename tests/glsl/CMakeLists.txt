# Compile tests of the GLSL twins (ctest -R glsl) on the staging folder that shaders/CMakeLists.txt
# makes (SCHLICKBRDF_SHADER_DIR, with the amalgamation; the staged files in the global property
# SCHLICKBRDF_GLSL_STAGED):
#   glsl_compile_vulkan450_{vert,frag,comp}  Vulkan GLSL 450 with #include, SPIR-V validated
#   glsl_compile_gl330_{vert,frag}           OpenGL GLSL 3.30 core against the amalgamation
#   glsl_compile_gl430_comp                  OpenGL GLSL 4.30 core (compute needs 4.30)
#   glsl_compile_es300_{vert,frag}           OpenGL ES 3.00 / WebGL2 against the amalgamation
#   glsl_compile_es310_comp                  OpenGL ES 3.10 compute, no mediump value from the library
#   hlsl_compile_{ps,ps_all,cs}              HLSL pixel (with #include and amalgamated) and compute
#   glsl_library_rules                       no #version / #extension, include guards
# Each test shader calls every public function through call_all.glsl, expanded here from
# call_all.glsl.in with the rows of model_list.inc (the same expander as the library's templates).

find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator
  DOC "glslangValidator used to compile the schlickbrdf GLSL shaders to SPIR-V")
if(NOT SBRDF_GLSLANG_VALIDATOR)
  message(STATUS "schlickbrdf: glslangValidator not found, GLSL compile tests skipped")
  return()
endif()

get_property(_staged GLOBAL PROPERTY SCHLICKBRDF_GLSL_STAGED)
set(_amalgamation "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl")

set(_call_all "${CMAKE_CURRENT_BINARY_DIR}/call_all.glsl")
# The expander's state and the model list's variables are directory-scoped: load both here too
# (shaders/ already made the configure step depend on them).
include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfGlslTemplates.cmake")
schlickbrdf_read_model_list("${PROJECT_SOURCE_DIR}/include/schlickbrdf/model_list.inc")
schlickbrdf_expand_glsl_template("${CMAKE_CURRENT_SOURCE_DIR}/call_all.glsl.in" "${_call_all}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             "${CMAKE_CURRENT_SOURCE_DIR}/call_all.glsl.in")

foreach(stage vert frag comp)
  add_test(NAME glsl_compile_vulkan450_${stage}
           COMMAND "${SBRDF_GLSLANG_VALIDATOR}" -V --target-env vulkan1.1 --spirv-val
                   "-I${SCHLICKBRDF_SHADER_DIR}" "-I${CMAKE_CURRENT_BINARY_DIR}"
                   -o "${CMAKE_CURRENT_BINARY_DIR}/vulkan450_${stage}.spv"
                   "${CMAKE_CURRENT_SOURCE_DIR}/vulkan450.${stage}")
endforeach()

# OpenGL: no #include, so compile_amalgamated.cmake pastes the amalgamation and call_all.glsl in
# place of the marker line of each shader, and glslangValidator (no -V) validates the result as
# OpenGL GLSL of the shader's #version.
# OpenGL ES 3.00 (WebGL2) vertex and fragment (the fragment shader declares no default float
# precision, the vertex shader mediump) and ES 3.10 compute (mediump float and int, with the
# SPIR-V precision count of compile_amalgamated.cmake).
foreach(shader gl330.vert gl330.frag gl430.comp es300.vert es300.frag es310.comp)
  string(REPLACE "." "_" name "${shader}")
  set(_check_precision OFF)
  if(shader STREQUAL "es310.comp")
    set(_check_precision ON)
  endif()
  add_test(NAME glsl_compile_${name}
           COMMAND "${CMAKE_COMMAND}" "-DGLSLANG=${SBRDF_GLSLANG_VALIDATOR}"
                   "-DSHADER=${CMAKE_CURRENT_SOURCE_DIR}/${shader}"
                   "-DPARTS=${_amalgamation}|${_call_all}"
                   "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${shader}"
                   "-DCHECK_PRECISION=${_check_precision}"
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/compile_amalgamated.cmake")
endforeach()

# HLSL (glslang's HLSL front end, SPIR-V validated): a pixel shader through schlickbrdf.hlsl and
# through the amalgamation schlickbrdf_all.hlsl, and a compute shader.
foreach(variant "ps|frag|hlsl_ps.hlsl|" "ps_all|frag|hlsl_ps.hlsl|-DSBRDF_TEST_AMALGAMATION" "cs|comp|hlsl_cs.hlsl|")
  string(REPLACE "|" ";" variant "${variant}")
  list(GET variant 0 name)
  list(GET variant 1 stage)
  list(GET variant 2 file)
  list(GET variant 3 define)
  add_test(NAME hlsl_compile_${name}
           COMMAND "${SBRDF_GLSLANG_VALIDATOR}" -D -V --target-env vulkan1.1 --spirv-val -e main -S ${stage} ${define}
                   "-I${SCHLICKBRDF_SHADER_DIR}" "-I${CMAKE_CURRENT_BINARY_DIR}"
                   -o "${CMAKE_CURRENT_BINARY_DIR}/hlsl_${name}.spv" "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endforeach()

add_test(NAME glsl_library_rules
         COMMAND "${CMAKE_COMMAND}" "-DFILES=${_staged}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_library_rules.cmake")

math(EXPR _sbrdf_expected_version
     "${PROJECT_VERSION_MAJOR} * 10000 + ${PROJECT_VERSION_MINOR} * 100 + ${PROJECT_VERSION_PATCH}")
add_test(NAME version_glsl
         COMMAND "${SBRDF_GLSLANG_VALIDATOR}" -V --target-env vulkan1.1 "-I${SCHLICKBRDF_SHADER_DIR}"
                 "-DSBRDF_EXPECTED_VERSION=${_sbrdf_expected_version}"
                 -o "${CMAKE_CURRENT_BINARY_DIR}/version.spv" "${CMAKE_CURRENT_SOURCE_DIR}/version.comp")

# Every test here runs only glslangValidator (or a CMake script) on the staged shaders, which are
# the same files in every build: label glslang, which the asan-ubsan test preset leaves out (its
# stage would repeat the Release stage's runs of the same tool on the same files; the HLSL
# compiles alone took 20 s there).
get_property(_sbrdf_glsl_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_sbrdf_glsl_tests} PROPERTIES LABELS glslang)
