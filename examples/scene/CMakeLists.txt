# The sphere grid shared by render_spheres and the viewer (through common_vk) and cpu_render:
# colours, layout, labels (stb_easy_font) and the display encoding. Plain C++, no GPU, so
# cpu_render builds without Vulkan. Without stb the programs that need it say so and skip.
find_path(SBRDF_STB_INCLUDE_DIR stb/stb_easy_font.h DOC "folder holding stb/ (Debian libstb-dev)")
if(NOT SBRDF_STB_INCLUDE_DIR)
  return()
endif()

add_library(sbrdf_sphere_grid STATIC sphere_grid.cpp sphere_grid.hpp text.cpp text.hpp)
target_include_directories(sbrdf_sphere_grid PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# stb lives in a system folder, so its header's warnings stay out of -Werror.
target_include_directories(sbrdf_sphere_grid SYSTEM PRIVATE "${SBRDF_STB_INCLUDE_DIR}")
target_link_libraries(sbrdf_sphere_grid PUBLIC schlickbrdf::schlickbrdf PRIVATE schlickbrdf_warnings)
# srgb_encode<float> must round like the GLSL `precise` code: no a*b+c -> fma contraction.
target_compile_options(sbrdf_sphere_grid PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
