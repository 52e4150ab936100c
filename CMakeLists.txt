cmake_minimum_required(VERSION 3.20)

# The version comes from include/schlickbrdf/version.hpp, the one source of truth; the GLSL twin
# shaders/schlickbrdf/version.glsl must say the same (checked here and by ctest version_*).
include("${CMAKE_CURRENT_LIST_DIR}/cmake/SchlickbrdfVersion.cmake")
schlickbrdf_read_version("${CMAKE_CURRENT_LIST_DIR}/include/schlickbrdf/version.hpp" SCHLICKBRDF _sbrdf_version)
schlickbrdf_read_version("${CMAKE_CURRENT_LIST_DIR}/shaders/schlickbrdf/version.glsl" SBRDF _sbrdf_glsl_version)
if(NOT _sbrdf_glsl_version STREQUAL _sbrdf_version)
  message(FATAL_ERROR "schlickbrdf: version.hpp says ${_sbrdf_version}, version.glsl says ${_sbrdf_glsl_version}")
endif()

project(schlickbrdf VERSION ${_sbrdf_version} LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SCHLICKBRDF_TOPLEVEL ON)
else()
  set(SCHLICKBRDF_TOPLEVEL OFF)
endif()

option(SCHLICKBRDF_BUILD_TESTS "Build the schlickbrdf tests" ${SCHLICKBRDF_TOPLEVEL})
option(SCHLICKBRDF_BUILD_EXAMPLES "Build the schlickbrdf programs" ${SCHLICKBRDF_TOPLEVEL})
option(SCHLICKBRDF_BUILD_BENCH "Build the schlickbrdf benchmark" ${SCHLICKBRDF_TOPLEVEL})
# ON in every mode, also as a subproject: a consumer that installs and exports its own target
# linking schlickbrdf::schlickbrdf needs schlickbrdf in an installed export set (CMake refuses the
# export otherwise). An application that only installs its binaries can turn it off.
option(SCHLICKBRDF_INSTALL "Generate the install rules (headers, shaders, CMake and pkg-config files)" ON)

include(GNUInstallDirs)

# GLM: a consumer that already has a glm::glm target (its own copy of GLM) keeps it.
if(NOT TARGET glm::glm)
  find_package(glm REQUIRED)
endif()

add_library(schlickbrdf INTERFACE)
add_library(schlickbrdf::schlickbrdf ALIAS schlickbrdf)
target_include_directories(schlickbrdf INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(schlickbrdf INTERFACE cxx_std_17)
# GLM only in the build tree: the installed config adds glm::glm after find_dependency(glm), so an
# export of schlickbrdf never names the consumer's own GLM target (cmake/schlickbrdfConfig.cmake.in).
target_link_libraries(schlickbrdf INTERFACE $<BUILD_INTERFACE:glm::glm>)

if(SCHLICKBRDF_TOPLEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# Strict warnings for our own targets (never on the INTERFACE target users consume); the check
# at the end fails the configure step if one of our targets does not link them.
include(cmake/SchlickbrdfWarnings.cmake)

# Before every folder, though only tests/ and fuzz/ register ctests: each folder then writes its
# CTestTestfile.cmake, so a build folder configured when others had tests loses them.
if(SCHLICKBRDF_BUILD_TESTS)
  enable_testing()
endif()

# GLSL twins, first: the staging folder SCHLICKBRDF_SHADER_DIR (the shaders and the amalgamation
# schlickbrdf_all.glsl, made at configure time) that the programs, tests and install rules use
# (shaders/CMakeLists.txt).
add_subdirectory(shaders)

# The project's Vulkan runner (vk/: instance, device, compute dispatch), a static library that the
# examples, the tests and the bench link; never installed.
if(SCHLICKBRDF_BUILD_TESTS OR SCHLICKBRDF_BUILD_EXAMPLES OR SCHLICKBRDF_BUILD_BENCH)
  add_subdirectory(vk)
endif()

# The command line (cli/: build/bin/schlickbrdf and the library schlickbrdf_cli): under test, and
# the first of the programs.
if(SCHLICKBRDF_BUILD_TESTS OR SCHLICKBRDF_BUILD_EXAMPLES)
  add_subdirectory(cli)
endif()

# The programs before the tests: tests/ adds the tests of whichever programs exist.
if(SCHLICKBRDF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(SCHLICKBRDF_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SCHLICKBRDF_BUILD_TESTS)
  add_subdirectory(tools)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()

if(SCHLICKBRDF_TOPLEVEL)
  schlickbrdf_check_warnings()
endif()

if(SCHLICKBRDF_INSTALL)
  include(cmake/SchlickbrdfInstall.cmake)
endif()
