# render_spheres: the offscreen grid of spheres (build/bin/render_spheres); its ctests are in
# tests/examples.
find_package(CLI11 QUIET)
find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator)
find_path(SBRDF_STB_INCLUDE_DIR stb/stb_image_write.h DOC "folder holding stb/ (Debian libstb-dev)")
set(_missing "")
if(NOT TARGET schlickbrdf_vk)  # vk/: the project's Vulkan context
  list(APPEND _missing "Vulkan (libvulkan-dev)")
endif()
if(NOT SBRDF_GLSLANG_VALIDATOR)
  list(APPEND _missing "glslangValidator (glslang-tools)")
endif()
if(NOT SBRDF_STB_INCLUDE_DIR)
  list(APPEND _missing "stb (libstb-dev)")
endif()
if(_missing)
  # CI must build every example; elsewhere a missing package only leaves this one out.
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "render_spheres needs: ${_missing}")
  endif()
  message(WARNING "render_spheres (and the viewer) skipped, missing: ${_missing}")
  return()
endif()

if(NOT TARGET sbrdf_example_vk)
  add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../common_vk" "${CMAKE_CURRENT_BINARY_DIR}/../common_vk")
endif()

add_executable(render_spheres main.cpp)
target_link_libraries(render_spheres PRIVATE sbrdf_example_vk schlickbrdf_warnings)
