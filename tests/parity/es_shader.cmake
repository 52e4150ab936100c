# One parity shader (Vulkan GLSL 4.50) as GLSL ES 3.20 source, for the OpenGL ES runner.
#   cmake -DGLSLANG=<glslangValidator> -DSOURCE=<parity_x.comp> -DOUTPUT=<parity_x.es.comp>
#         -DINCLUDE_DIRS=<dir;dir> -DLOCAL_SIZE=<n> -P es_shader.cmake
# 1. glslang's preprocessor (-E) resolves the #includes and expands the model list's X-macros,
#    which GLSL ES could not (it has no ## pasting), with SBRDF_HIGHP=highp (the library's
#    declarations as under GL_ES) and SBRDF_PARITY_GLES (parity_io.glsl's ES bindings);
# 2. `#version 450` becomes `#version 320 es` with highp defaults (the harness's own variables),
#    the include extension and the #line directives (which name files) are dropped;
# 3. glslang compiles the result as an ES compute shader, so a shader that is not valid GLSL ES
#    fails the build, not the test.
set(includes "")
foreach(dir IN LISTS INCLUDE_DIRS)
  list(APPEND includes "-I${dir}")
endforeach()
execute_process(
  COMMAND "${GLSLANG}" -E "-DSBRDF_LOCAL_SIZE=${LOCAL_SIZE}" -DSBRDF_HIGHP=highp -DSBRDF_PARITY_GLES=1 ${includes}
          "${SOURCE}"
  OUTPUT_VARIABLE text ERROR_VARIABLE errors RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "glslangValidator -E ${SOURCE} failed:\n${text}${errors}")
endif()
string(REGEX REPLACE "#version 450[^\n]*\n" "#version 320 es\nprecision highp float;\nprecision highp int;\n" text "${text}")
string(REGEX REPLACE "\n#line [^\n]*" "" text "${text}")
string(REGEX REPLACE "\n#extension GL_GOOGLE_include_directive[^\n]*" "" text "${text}")
file(WRITE "${OUTPUT}.tmp" "${text}")
execute_process(COMMAND "${GLSLANG}" -S comp "${OUTPUT}.tmp" OUTPUT_VARIABLE log ERROR_VARIABLE errors RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OUTPUT}: not valid GLSL ES 3.20 compute:\n${log}${errors}")
endif()
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
