# A user's project, built by the consumer_* ctests (run_consumer.cmake) in each way schlickbrdf can
# be added to a build. The blocks between "[readme:NAME]" and "[/readme]" are quoted verbatim in
# README.md, "Add it to your project" (ctest readme_snippets checks that they still match).
#   SCHLICKBRDF_CONSUMER_MODE   find_package | subdirectory | fetchcontent | fetchcontent_system |
#                               vendored_glm | export
cmake_minimum_required(VERSION 3.20)
project(schlickbrdf_consumer VERSION 1.0 LANGUAGES CXX)
set(SCHLICKBRDF_CONSUMER_MODE "find_package" CACHE STRING "how schlickbrdf is added")
set(SCHLICKBRDF_SOURCE_DIR "" CACHE PATH "schlickbrdf source tree (subdirectory, vendored_glm)")
set(SCHLICKBRDF_GIT_URL "" CACHE STRING "git URL of schlickbrdf (fetchcontent modes, export)")
set(SCHLICKBRDF_GIT_TAG "" CACHE STRING "commit of SCHLICKBRDF_GIT_URL")
set(mode "${SCHLICKBRDF_CONSUMER_MODE}")

if(mode STREQUAL "find_package")
  # [readme:find_package]
  find_package(schlickbrdf 0.1 REQUIRED)
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE schlickbrdf::schlickbrdf)
  # [/readme]
elseif(mode STREQUAL "subdirectory")
  add_subdirectory("${SCHLICKBRDF_SOURCE_DIR}" schlickbrdf)
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE schlickbrdf::schlickbrdf)
elseif(mode STREQUAL "fetchcontent")
  include(FetchContent)
  # [readme:fetchcontent]
  FetchContent_Declare(schlickbrdf GIT_REPOSITORY "${SCHLICKBRDF_GIT_URL}" GIT_TAG "${SCHLICKBRDF_GIT_TAG}")
  FetchContent_MakeAvailable(schlickbrdf)
  # [/readme]
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE schlickbrdf::schlickbrdf)
elseif(mode STREQUAL "fetchcontent_system")
  include(FetchContent)
  # SYSTEM (CMake >= 3.25): schlickbrdf's include folder becomes -isystem in this project. It
  # comes right after the name: CMake 3.25.1 reads a trailing SYSTEM as part of GIT_TAG's value
  # (the git update step then fails).
  # [readme:fetchcontent_system]
  FetchContent_Declare(schlickbrdf SYSTEM GIT_REPOSITORY "${SCHLICKBRDF_GIT_URL}" GIT_TAG "${SCHLICKBRDF_GIT_TAG}")
  # [/readme]
  FetchContent_MakeAvailable(schlickbrdf)
  get_target_property(is_system schlickbrdf SYSTEM)
  if(NOT is_system)
    message(FATAL_ERROR "FetchContent SYSTEM did not make schlickbrdf a SYSTEM target")
  endif()
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE schlickbrdf::schlickbrdf)
elseif(mode STREQUAL "vendored_glm")
  # The project's own copy of GLM (run_consumer.cmake copies the system headers to vendor/): its
  # glm::glm target is used, and finding the system package would be an error.
  set(CMAKE_DISABLE_FIND_PACKAGE_glm TRUE)
  # [readme:vendored_glm]
  add_library(my_glm INTERFACE)
  target_include_directories(my_glm INTERFACE "${CMAKE_CURRENT_BINARY_DIR}/vendor")
  add_library(glm::glm ALIAS my_glm)              # before schlickbrdf: it then uses this one
  add_subdirectory("${SCHLICKBRDF_SOURCE_DIR}" schlickbrdf)
  # [/readme]
  target_compile_definitions(my_glm INTERFACE CONSUMER_VENDORED_GLM=1)
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE schlickbrdf::schlickbrdf)
elseif(mode STREQUAL "export")
  # A library of the user's that links schlickbrdf publicly and installs a CMake package of its
  # own; run_consumer.cmake installs it and builds tests/consumer/downstream against it.
  include(FetchContent)
  FetchContent_Declare(schlickbrdf GIT_REPOSITORY "${SCHLICKBRDF_GIT_URL}" GIT_TAG "${SCHLICKBRDF_GIT_TAG}")
  FetchContent_MakeAvailable(schlickbrdf)
  add_library(shading STATIC shading.cpp)
  target_include_directories(shading PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include>)
  target_link_libraries(shading PUBLIC schlickbrdf::schlickbrdf)
  install(TARGETS shading EXPORT shadingTargets)
  install(FILES shading.hpp DESTINATION include)
  install(EXPORT shadingTargets NAMESPACE shading:: DESTINATION share/cmake/shading)
  install(FILES shadingConfig.cmake DESTINATION share/cmake/shading)
  add_executable(app main.cpp)
  target_link_libraries(app PRIVATE shading)
  target_compile_definitions(app PRIVATE CONSUMER_SHADING=1)
else()
  message(FATAL_ERROR "unknown SCHLICKBRDF_CONSUMER_MODE '${mode}'")
endif()

# The GLSL include folder, in every mode: the variable and the target property name the same
# complete folder.
get_target_property(shader_dir_property schlickbrdf::schlickbrdf SCHLICKBRDF_SHADER_DIR)
if(NOT SCHLICKBRDF_SHADER_DIR STREQUAL shader_dir_property)
  message(FATAL_ERROR "SCHLICKBRDF_SHADER_DIR '${SCHLICKBRDF_SHADER_DIR}' != property '${shader_dir_property}'")
endif()
foreach(file schlickbrdf.glsl schlickbrdf/common.glsl schlickbrdf/version.glsl schlickbrdf_all.glsl schlickbrdf.hlsl
             schlickbrdf_all.hlsl)
  if(NOT EXISTS "${SCHLICKBRDF_SHADER_DIR}/${file}")
    message(FATAL_ERROR "SCHLICKBRDF_SHADER_DIR (${SCHLICKBRDF_SHADER_DIR}) has no ${file}")
  endif()
endforeach()

# The user's shaders: Vulkan GLSL with #include, OpenGL 3.30 and WebGL2 / ES 3.00 pasted with the
# amalgamation, HLSL with #include.
find_program(CONSUMER_GLSLANG NAMES glslangValidator)
if(CONSUMER_GLSLANG)
  set(gl_frag "${CMAKE_CURRENT_BINARY_DIR}/user_gl330.frag")
  file(READ "${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl" library)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/user_body.frag" body)
  file(WRITE "${gl_frag}" "#version 330 core\n${library}${body}")
  # [readme:glsl]
  add_custom_command(OUTPUT user.frag.spv
    COMMAND glslangValidator -V --target-env vulkan1.1 "-I${SCHLICKBRDF_SHADER_DIR}"
            -o user.frag.spv "${CMAKE_CURRENT_SOURCE_DIR}/user.frag"
    DEPENDS user.frag VERBATIM)
  # [/readme]
  # An energy-correct material from a storage buffer (README "Energy-correct materials in a shader").
  add_custom_command(OUTPUT user_material.frag.spv
    COMMAND "${CONSUMER_GLSLANG}" -V --target-env vulkan1.1 "-I${SCHLICKBRDF_SHADER_DIR}"
            -o user_material.frag.spv "${CMAKE_CURRENT_SOURCE_DIR}/user_material.frag"
    DEPENDS user_material.frag VERBATIM)
  # WebGL2 / OpenGL ES 3.00: the amalgamation after the usual mediump default.
  set(es_frag "${CMAKE_CURRENT_BINARY_DIR}/user_es300.frag")
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/user_es300_body.frag" es_body)
  file(WRITE "${es_frag}" "#version 300 es\nprecision mediump float;\n${library}${es_body}")
  # HLSL (glslang's HLSL front end): a pixel shader with the documented include line.
  add_custom_command(OUTPUT user_ps.spv
    COMMAND "${CONSUMER_GLSLANG}" -D -V -e main -S frag "-I${SCHLICKBRDF_SHADER_DIR}"
            -o user_ps.spv "${CMAKE_CURRENT_SOURCE_DIR}/user_ps.hlsl"
    DEPENDS user_ps.hlsl VERBATIM)
  add_custom_target(user_shaders ALL DEPENDS user.frag.spv user_material.frag.spv user_ps.spv
    COMMAND "${CONSUMER_GLSLANG}" "${gl_frag}"
    COMMAND "${CONSUMER_GLSLANG}" "${es_frag}" VERBATIM)
else()
  message(STATUS "glslangValidator not found: the user's shaders are not compiled")
endif()
