# The WebGL2 page (examples/web): sbrdf_web_scene writes the scene, and the page itself is staged
# with the GLSL ES amalgamation into build/web/ (serve.sh serves it; tests/examples_web checks a
# headless Chromium screenshot of it against the C++). Needs the scene library of the Vulkan
# examples (sbrdf_example_scene, no Vulkan itself) and nlohmann-json.
find_package(nlohmann_json 3 QUIET)
if(NOT TARGET sbrdf_example_scene OR NOT nlohmann_json_FOUND)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "examples/web needs the examples' scene library (render_spheres) and nlohmann-json")
  endif()
  message(WARNING "examples/web skipped (needs render_spheres' scene library and nlohmann-json)")
  return()
endif()

add_executable(sbrdf_web_scene web_scene.cpp)
target_link_libraries(sbrdf_web_scene PRIVATE sbrdf_example_scene nlohmann_json::nlohmann_json schlickbrdf_warnings)

# The site, staged at configure time (configure_file re-runs when a source changes).
set(SBRDF_WEB_SITE "${PROJECT_BINARY_DIR}/web" CACHE INTERNAL "the staged WebGL2 page")
foreach(file index.html spheres.js spheres.vert spheres.frag)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${file}" "${SBRDF_WEB_SITE}/${file}" COPYONLY)
endforeach()
configure_file("${SCHLICKBRDF_SHADER_DIR}/schlickbrdf_all.glsl" "${SBRDF_WEB_SITE}/shaders/schlickbrdf_all.glsl" COPYONLY)
