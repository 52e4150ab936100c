# schlickbrdf_bench: throughput of every model on the CPU (Google Benchmark) and, when Vulkan and
# glslangValidator are found, on a Vulkan device. See docs/performance.md. Its smoke test,
# bench_quick, is added from tests/CMakeLists.txt.

find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The bench alone is built for the host it runs on; the library target stays flag-free.
option(SCHLICKBRDF_BENCH_NATIVE "Compile schlickbrdf_bench with -O3 -march=native" ON)

# One bench executable per build mode (bench/modes.hpp): the default flags, + -fno-math-errno,
# + -ffast-math. Separate executables, so that no inline library function is shared between
# builds with different flags; schlickbrdf_bench runs the other two and reports the three.
set(SBRDF_BENCH_SOURCES
  main.cpp registry.cpp report.cpp modes.cpp inputs.cpp cpu_vector.cpp cpu_scalar.cpp cpu_energy.cpp
  cpu_compensation.cpp cpu_competitors.cpp cpu_limits.cpp vulkan.cpp)

# The competitors' vector pow (cpu_competitors.cpp): SLEEF from Debian's libsleef-dev, through its
# pkg-config file. Without it the bench builds and says so in the competitors table.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(SBRDF_SLEEF QUIET IMPORTED_TARGET sleef)
endif()
if(NOT SBRDF_SLEEF_FOUND)
  message(STATUS "schlickbrdf_bench: no SLEEF (libsleef-dev): the competitors table has no SIMD-pow rows")
endif()

# Vulkan part: the project's compute runner (vk/, schlickbrdf_vk) and the bench shaders
# (bench/shaders/*.comp), compiled once for all modes.
find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator)
file(GLOB SBRDF_BENCH_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
set(SBRDF_BENCH_HAS_VULKAN OFF)
if(TARGET schlickbrdf_vk AND SBRDF_GLSLANG_VALIDATOR AND SBRDF_BENCH_SHADERS)
  include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfShaders.cmake")
  set(SBRDF_BENCH_LOCAL_SIZE 64)
  sbrdf_add_spirv_header(sbrdf_bench_shaders
    OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
    INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/shaders" "${SCHLICKBRDF_SHADER_DIR}"
    SHADERS ${SBRDF_BENCH_SHADERS}
    DEFINES "SBRDF_LOCAL_SIZE=${SBRDF_BENCH_LOCAL_SIZE}")
  set(SBRDF_BENCH_HAS_VULKAN ON)
else()
  message(STATUS "schlickbrdf_bench: no Vulkan section (needs the Vulkan SDK and glslangValidator)")
endif()

# sbrdf_add_bench(<target> [<flag>...]): the bench with the default flags plus <flag>s.
function(sbrdf_add_bench target)
  add_executable(${target} ${SBRDF_BENCH_SOURCES})
  target_link_libraries(${target} PRIVATE
    schlickbrdf::schlickbrdf benchmark::benchmark nlohmann_json::nlohmann_json schlickbrdf_warnings)
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  if(SCHLICKBRDF_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # No -ffast-math in the default mode: the batch loops must vectorize without it (docs/performance.md).
    target_compile_options(${target} PRIVATE -O3 -march=native)
  endif()
  target_compile_options(${target} PRIVATE ${ARGN})
  target_link_options(${target} PRIVATE ${ARGN})
  if(SBRDF_SLEEF_FOUND)
    target_link_libraries(${target} PRIVATE PkgConfig::SBRDF_SLEEF)
    target_compile_definitions(${target} PRIVATE SBRDF_BENCH_SLEEF=1)
  endif()
  if(SBRDF_BENCH_HAS_VULKAN)
    target_link_libraries(${target} PRIVATE schlickbrdf_vk sbrdf_bench_shaders)
    target_compile_definitions(${target} PRIVATE SBRDF_BENCH_VULKAN=1 "SBRDF_LOCAL_SIZE=${SBRDF_BENCH_LOCAL_SIZE}")
  endif()
  # Recorded in the output, so a table says how it was built.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" bt)
  get_target_property(opts ${target} COMPILE_OPTIONS)
  if(NOT opts)
    set(opts "")
  endif()
  string(REPLACE ";" " " opts "${opts}")
  target_compile_definitions(${target} PRIVATE
    "SBRDF_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\""
    "SBRDF_BENCH_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bt}} ${opts}\"")
endfunction()

sbrdf_add_bench(schlickbrdf_bench)
sbrdf_add_bench(schlickbrdf_bench_no_math_errno -fno-math-errno)
sbrdf_add_bench(schlickbrdf_bench_fast_math -ffast-math)

# cpu_scalar.cpp measures one call at a time: the same kind of loops, with the auto-vectorizer off.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(cpu_scalar.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(cpu_scalar.cpp PROPERTIES COMPILE_OPTIONS "-fno-vectorize;-fno-slp-vectorize")
endif()
# cpu_limits.cpp times the divide / square-root unit alone: without -fno-math-errno GCC would call
# sqrt per element (for errno) and time the call instead.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(cpu_limits.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
endif()
