# A user project that compiles its own shaders against the installed GLSL twins: a Vulkan
# fragment shader with #include "schlickbrdf.glsl" (glslangValidator -I${SCHLICKBRDF_SHADER_DIR})
# and an OpenGL 3.30 one pasted together with the installed amalgamation schlickbrdf_all.glsl.
cmake_minimum_required(VERSION 3.20)
project(schlickbrdf_glsl_consumer LANGUAGES NONE)
find_package(schlickbrdf REQUIRED)
find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator REQUIRED)
if(NOT EXISTS "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf.glsl")
  message(FATAL_ERROR "SCHLICKBRDF_SHADER_DIR does not hold schlickbrdf.glsl: ${SCHLICKBRDF_SHADER_DIR}")
endif()
set(amalgamation "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl")
if(NOT EXISTS "${amalgamation}")
  message(FATAL_ERROR "the amalgamation was not installed: ${amalgamation}")
endif()

# OpenGL: the user's #version line, then the amalgamation, then the shader body (pasted at
# configure time: the installed amalgamation does not change while this project builds).
set(gl_frag "${CMAKE_CURRENT_BINARY_DIR}/user_gl330.frag")
file(READ "${amalgamation}" library)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/user_body.frag" body)
file(WRITE "${gl_frag}" "#version 330 core\n${library}${body}")

add_custom_target(user_shaders ALL
  COMMAND "${SBRDF_GLSLANG_VALIDATOR}" -V --target-env vulkan1.1 --spirv-val
          "-I${SCHLICKBRDF_SHADER_DIR}" -o "${CMAKE_CURRENT_BINARY_DIR}/user.frag.spv"
          "${CMAKE_CURRENT_SOURCE_DIR}/user.frag"
  COMMAND "${SBRDF_GLSLANG_VALIDATOR}" "${gl_frag}"
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/user.frag"
  VERBATIM)
