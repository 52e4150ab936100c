# The GLSL parity suite's device-free core (parity_suite.hpp): one static library, compiled once
# and linked by the Vulkan runner (tests/vulkan) and the OpenGL ES runner (tests/gles).
# Its shaders (shaders/parity_*.comp) are Vulkan GLSL 4.50; tests/vulkan compiles them to SPIR-V,
# and to SPIR-V again from HLSL (sbrdf_parity_hlsl_sources() below: the same bodies on the HLSL
# twins), and sbrdf_parity_es_sources() preprocesses them into GLSL ES 3.20 for tests/gles.

# Workgroup size of every parity shader, defined once for glslang (-D) and the runners.
set(SBRDF_PARITY_LOCAL_SIZE 64 CACHE INTERNAL "workgroup size of the parity shaders")
set(SBRDF_PARITY_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders" CACHE INTERNAL "the parity shaders")
file(GLOB SBRDF_PARITY_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
set(SBRDF_PARITY_SHADERS "${SBRDF_PARITY_SHADERS}" CACHE INTERNAL "the parity shaders")

find_package(glm REQUIRED)
add_library(schlickbrdf_parity_core STATIC parity_suite.cpp parity_suite.hpp parity_functions.hpp parity_inputs.hpp
                                           parity_interval.hpp)
target_include_directories(schlickbrdf_parity_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(schlickbrdf_parity_core PUBLIC schlickbrdf::schlickbrdf Catch2::Catch2
                      PRIVATE schlickbrdf_warnings)
# The C++ twins must round like the GLSL `precise` code: no a*b+c -> fma contraction (GCC's
# default for GNU C++ is -ffp-contract=fast, which with FMA hardware breaks bit-exactness).
target_compile_options(schlickbrdf_parity_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
find_package(Threads REQUIRED)
target_link_libraries(schlickbrdf_parity_core PRIVATE Threads::Threads)

# sbrdf_parity_es_sources(<target> <output dir>): every parity shader as GLSL ES 3.20 source
# (<output dir>/parity_<name>.es.comp), through es_shader.cmake: glslang's preprocessor resolves
# the #includes and the model-list X-macros (GLSL ES has no ## pasting), then the version line
# becomes `#version 320 es` with highp defaults, and glslang validates the result as ES.
function(sbrdf_parity_es_sources target out_dir)
  find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator REQUIRED)
  file(GLOB library_shaders CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/schlickbrdf/*")
  file(GLOB parity_includes CONFIGURE_DEPENDS "${SBRDF_PARITY_SHADER_DIR}/*.glsl" "${SBRDF_PARITY_SHADER_DIR}/*.h")
  set(outputs "")
  foreach(src IN LISTS SBRDF_PARITY_SHADERS)
    get_filename_component(name "${src}" NAME_WE)
    set(out "${out_dir}/${name}.es.comp")
    add_custom_command(
      OUTPUT "${out}"
      COMMAND "${CMAKE_COMMAND}" "-DGLSLANG=${SBRDF_GLSLANG_VALIDATOR}" "-DSOURCE=${src}" "-DOUTPUT=${out}"
              "-DINCLUDE_DIRS=${SBRDF_PARITY_SHADER_DIR};${SCHLICKBRDF_SHADER_DIR}"
              "-DLOCAL_SIZE=${SBRDF_PARITY_LOCAL_SIZE}" -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/es_shader.cmake"
      DEPENDS "${src}" ${parity_includes} ${library_shaders} "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/es_shader.cmake"
      COMMENT "parity shader ${name} -> GLSL ES 3.20"
      VERBATIM)
    list(APPEND outputs "${out}")
  endforeach()
  add_custom_target(${target} DEPENDS ${outputs})
endfunction()

# sbrdf_parity_hlsl_sources(<output list variable> <output dir>): every parity shader as HLSL
# (<output dir>/parity_<name>.comp.hlsl, hlsl_shader.cmake), made at build time in the calling
# directory, whose sbrdf_add_spirv_header(... HLSL_ENTRY parity_hlsl_entry) compiles them.
function(sbrdf_parity_hlsl_sources out_var out_dir)
  set(outputs "")
  foreach(src IN LISTS SBRDF_PARITY_SHADERS)
    get_filename_component(name "${src}" NAME)
    set(out "${out_dir}/${name}.hlsl")
    add_custom_command(
      OUTPUT "${out}"
      COMMAND "${CMAKE_COMMAND}" "-DSOURCE=${src}" "-DOUTPUT=${out}" -P "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/hlsl_shader.cmake"
      DEPENDS "${src}" "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/hlsl_shader.cmake"
      COMMENT "parity shader ${name} -> HLSL"
      VERBATIM)
    list(APPEND outputs "${out}")
  endforeach()
  set(${out_var} "${outputs}" PARENT_SCOPE)
endfunction()
