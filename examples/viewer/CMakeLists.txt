# viewer: the interactive sphere (build/bin/viewer, GLFW + Vulkan swapchain); its ctests are in
# tests/examples.
# Needs what render_spheres needs (common_vk) plus GLFW 3 (libglfw3-dev).
if(NOT TARGET sbrdf_example_vk)
  message(WARNING "viewer skipped: render_spheres' dependencies are missing (see its warning)")
  return()
endif()
find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "viewer needs GLFW 3.3 (libglfw3-dev)")
  endif()
  message(WARNING "viewer skipped: GLFW 3.3 not found (libglfw3-dev)")
  return()
endif()

add_executable(viewer main.cpp)
target_link_libraries(viewer PRIVATE sbrdf_example_vk glfw schlickbrdf_warnings)
