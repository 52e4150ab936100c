cmake_minimum_required(VERSION 3.20)

# Version comes from the header so there is one source of truth.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/schlickbrdf/version.hpp" _sbrdf_version_hpp)
string(REGEX MATCH "VERSION_MAJOR ([0-9]+)" _ "${_sbrdf_version_hpp}")
set(_major "${CMAKE_MATCH_1}")
string(REGEX MATCH "VERSION_MINOR ([0-9]+)" _ "${_sbrdf_version_hpp}")
set(_minor "${CMAKE_MATCH_1}")
string(REGEX MATCH "VERSION_PATCH ([0-9]+)" _ "${_sbrdf_version_hpp}")
set(_patch "${CMAKE_MATCH_1}")

project(schlickbrdf VERSION ${_major}.${_minor}.${_patch} LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SCHLICKBRDF_TOPLEVEL ON)
else()
  set(SCHLICKBRDF_TOPLEVEL OFF)
endif()

option(SCHLICKBRDF_BUILD_TESTS "Build the schlickbrdf tests" ${SCHLICKBRDF_TOPLEVEL})
option(SCHLICKBRDF_BUILD_EXAMPLES "Build the schlickbrdf programs" ${SCHLICKBRDF_TOPLEVEL})
option(SCHLICKBRDF_BUILD_BENCH "Build the schlickbrdf benchmark" ${SCHLICKBRDF_TOPLEVEL})
option(SCHLICKBRDF_INSTALL "Generate the install target" ${SCHLICKBRDF_TOPLEVEL})

include(GNUInstallDirs)

find_package(glm REQUIRED)

add_library(schlickbrdf INTERFACE)
add_library(schlickbrdf::schlickbrdf ALIAS schlickbrdf)
target_include_directories(schlickbrdf INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(schlickbrdf INTERFACE cxx_std_17)
target_link_libraries(schlickbrdf INTERFACE glm::glm)

if(SCHLICKBRDF_TOPLEVEL)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# Strict warnings for our own targets (never on the INTERFACE target users consume); the check
# at the end fails the configure step if one of our targets does not link them.
include(cmake/SchlickbrdfWarnings.cmake)

# Before the examples: their folders register ctests too.
if(SCHLICKBRDF_BUILD_TESTS)
  enable_testing()
endif()

if(SCHLICKBRDF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(SCHLICKBRDF_BUILD_TESTS)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()

if(SCHLICKBRDF_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

# GLSL twins: the amalgamation schlickbrdf_all.glsl (installed with the shaders) and, with the
# tests, their compile tests (shaders/CMakeLists.txt).
add_subdirectory(shaders)

if(SCHLICKBRDF_TOPLEVEL)
  schlickbrdf_check_warnings()
endif()

if(SCHLICKBRDF_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS schlickbrdf EXPORT schlickbrdfTargets)
  install(DIRECTORY include/schlickbrdf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/schlickbrdf/shaders
          FILES_MATCHING PATTERN "*.glsl")
  install(EXPORT schlickbrdfTargets NAMESPACE schlickbrdf::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/schlickbrdf)
  configure_package_config_file(cmake/schlickbrdfConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/schlickbrdfConfig.cmake"
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/schlickbrdf
    PATH_VARS CMAKE_INSTALL_DATADIR)
  # Header-only: any architecture may consume it.
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/schlickbrdfConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/schlickbrdfConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/schlickbrdfConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/schlickbrdf)
endif()
