# Shared by examples/render_spheres and examples/viewer (added from their CMakeLists.txt):
# their side of the sphere grid (examples/scene) and its CPU twin (sbrdf_example_scene, no
# Vulkan: the ctest checker links it too) and the Vulkan helpers with the sphere shaders compiled
# to SPIR-V headers (sbrdf_example_vk, on the project's Vulkan context: vk/, schlickbrdf_vk).
include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfShaders.cmake")

find_path(SBRDF_STB_INCLUDE_DIR stb/stb_image_write.h DOC "folder holding stb/ (Debian libstb-dev)")

add_library(sbrdf_example_scene STATIC scene.cpp scene.hpp scene_cli.cpp scene_cli.hpp
            image_io.cpp image_io.hpp exit_codes.hpp)
target_include_directories(sbrdf_example_scene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# stb lives in a system folder, so its headers' warnings stay out of -Werror.
target_include_directories(sbrdf_example_scene SYSTEM PUBLIC "${SBRDF_STB_INCLUDE_DIR}")
target_link_libraries(sbrdf_example_scene PUBLIC schlickbrdf::schlickbrdf sbrdf_sphere_grid CLI11::CLI11
                      PRIVATE schlickbrdf_warnings)
# shade<float> must round like the GLSL `precise` code: no a*b+c -> fma contraction.
target_compile_options(sbrdf_example_scene PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

sbrdf_add_spirv_header(sbrdf_example_shaders
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
  INCLUDE_DIRS "${SCHLICKBRDF_SHADER_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
  SHADERS shaders/spheres.vert shaders/spheres.frag shaders/text.vert shaders/text.frag)

add_library(sbrdf_example_vk STATIC vk_context.cpp vk_context.hpp sphere_renderer.cpp sphere_renderer.hpp)
target_link_libraries(sbrdf_example_vk PUBLIC sbrdf_example_scene schlickbrdf_vk
                      PRIVATE sbrdf_example_shaders schlickbrdf_warnings)
