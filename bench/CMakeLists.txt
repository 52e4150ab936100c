# schlickbrdf_bench: throughput of every model on the CPU (Google Benchmark) and, when Vulkan and
# glslangValidator are found, on a Vulkan device. See docs/performance.md. Its smoke test,
# bench_quick, is added from tests/CMakeLists.txt.

find_package(benchmark REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The bench alone is built for the host it runs on; the library target stays flag-free.
option(SCHLICKBRDF_BENCH_NATIVE "Compile schlickbrdf_bench with -O3 -march=native" ON)

add_executable(schlickbrdf_bench
  main.cpp registry.cpp report.cpp inputs.cpp cpu_vector.cpp cpu_scalar.cpp cpu_energy.cpp cpu_compensation.cpp vulkan.cpp)
target_link_libraries(schlickbrdf_bench PRIVATE
  schlickbrdf::schlickbrdf benchmark::benchmark nlohmann_json::nlohmann_json schlickbrdf_warnings)
target_include_directories(schlickbrdf_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
if(SCHLICKBRDF_BENCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # No -ffast-math: the batch loops must vectorize without it (docs/performance.md).
  target_compile_options(schlickbrdf_bench PRIVATE -O3 -march=native)
endif()
# cpu_scalar.cpp measures one call at a time: the same kind of loops, with the auto-vectorizer off.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(cpu_scalar.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set_source_files_properties(cpu_scalar.cpp PROPERTIES COMPILE_OPTIONS "-fno-vectorize;-fno-slp-vectorize")
endif()
# Recorded in the output, so a table says how it was built.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _sbrdf_bench_bt)
get_target_property(_sbrdf_bench_opts schlickbrdf_bench COMPILE_OPTIONS)
if(NOT _sbrdf_bench_opts)
  set(_sbrdf_bench_opts "")
endif()
string(REPLACE ";" " " _sbrdf_bench_opts "${_sbrdf_bench_opts}")
target_compile_definitions(schlickbrdf_bench PRIVATE
  "SBRDF_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\""
  "SBRDF_BENCH_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_sbrdf_bench_bt}} ${_sbrdf_bench_opts}\"")

# Vulkan part: the project's compute runner (vk/, schlickbrdf_vk) and the bench shaders
# (bench/shaders/*.comp).
find_program(SBRDF_GLSLANG_VALIDATOR NAMES glslangValidator)
file(GLOB SBRDF_BENCH_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
if(TARGET schlickbrdf_vk AND SBRDF_GLSLANG_VALIDATOR AND SBRDF_BENCH_SHADERS)
  include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfShaders.cmake")
  set(SBRDF_BENCH_LOCAL_SIZE 64)
  sbrdf_add_spirv_header(sbrdf_bench_shaders
    OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
    INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/shaders" "${SCHLICKBRDF_SHADER_DIR}"
    SHADERS ${SBRDF_BENCH_SHADERS}
    DEFINES "SBRDF_LOCAL_SIZE=${SBRDF_BENCH_LOCAL_SIZE}")
  target_link_libraries(schlickbrdf_bench PRIVATE schlickbrdf_vk sbrdf_bench_shaders)
  target_compile_definitions(schlickbrdf_bench PRIVATE SBRDF_BENCH_VULKAN=1
                             "SBRDF_LOCAL_SIZE=${SBRDF_BENCH_LOCAL_SIZE}")
else()
  message(STATUS "schlickbrdf_bench: no Vulkan section (needs the Vulkan SDK and glslangValidator)")
endif()
