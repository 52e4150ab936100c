# cpu_render: the sphere grid and its white furnace on the CPU (docs/cpu_render.md); its tests
# are in tests/examples_cpu.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# stb_image_write from Debian's libstb-dev (/usr/include/stb), header only: the implementation is
# compiled in png_write.cpp. The grid, its labels (stb_easy_font) and colours: examples/scene.
find_path(SCHLICKBRDF_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb
          DOC "folder holding stb_image_write.h (Debian libstb-dev)")
if(NOT SCHLICKBRDF_STB_INCLUDE_DIR OR NOT TARGET sbrdf_sphere_grid)
  # CI must build every example; elsewhere a missing package only leaves this one out.
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "cpu_render needs stb (libstb-dev)")
  endif()
  message(WARNING "cpu_render skipped, missing: stb (libstb-dev)")
  return()
endif()

# The renderer as a library, so the tests call it in-process.
add_library(cpu_render_core STATIC cpu_render.cpp png_write.cpp)
target_link_libraries(cpu_render_core PUBLIC schlickbrdf::schlickbrdf sbrdf_sphere_grid Threads::Threads
                      PRIVATE schlickbrdf_warnings)
target_include_directories(cpu_render_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(cpu_render_core SYSTEM PRIVATE "${SCHLICKBRDF_STB_INCLUDE_DIR}")
# Round like the GLSL `precise` code of render_spheres: no a*b+c -> fma contraction (GCC's
# default for GNU C++ is -ffp-contract=fast, which matters on FMA hardware, e.g. -march=native).
target_compile_options(cpu_render_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

add_executable(cpu_render main.cpp)
target_link_libraries(cpu_render PRIVATE cpu_render_core CLI11::CLI11 schlickbrdf_warnings)
