# The Vulkan runner of the parity suite (tests/parity) and the smoke test: the test shaders
# compiled to SPIR-V headers (sbrdf_vk_test_shaders) and the Catch2 executable
# schlickbrdf_vulkan_tests, on the project's compute runner (vk/, schlickbrdf_vk). Adding a test
# is a file tests/vulkan/test_*.cpp; adding a shader is a file tests/vulkan/shaders/*.comp or
# tests/parity/shaders/*.comp (then #include "<name>_comp_spv.h"). No edit here.

find_package(Vulkan REQUIRED)
include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfShaders.cmake")

# The smoke shaders here and the parity suite's (tests/parity/shaders), one workgroup size.
file(GLOB SBRDF_VK_TEST_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
sbrdf_add_spirv_header(sbrdf_vk_test_shaders
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/shaders" "${SBRDF_PARITY_SHADER_DIR}" "${SCHLICKBRDF_SHADER_DIR}"
  SHADERS ${SBRDF_VK_TEST_SHADERS} ${SBRDF_PARITY_SHADERS}
  DEFINES "SBRDF_LOCAL_SIZE=${SBRDF_PARITY_LOCAL_SIZE}")
# The parity shaders again, on the HLSL twins (shaders/schlickbrdf.hlsl), through glslang's HLSL
# front end.
sbrdf_parity_hlsl_sources(SBRDF_VK_HLSL_SHADERS "${CMAKE_CURRENT_BINARY_DIR}/hlsl")
sbrdf_add_spirv_header(sbrdf_vk_hlsl_shaders
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
  INCLUDE_DIRS "${SBRDF_PARITY_SHADER_DIR}" "${SCHLICKBRDF_SHADER_DIR}"
  SHADERS ${SBRDF_VK_HLSL_SHADERS}
  DEFINES "SBRDF_LOCAL_SIZE=${SBRDF_PARITY_LOCAL_SIZE}"
  HLSL_ENTRY parity_hlsl_entry)

file(GLOB SBRDF_VK_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(schlickbrdf_vulkan_tests vk_test_main.cpp vk_test_support.hpp ${SBRDF_VK_TEST_SOURCES})
# vk_test_main.cpp holds Catch2's implementation: no optimization needed (build time; see
# tests/CMakeLists.txt).
set_source_files_properties(vk_test_main.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>")
target_link_libraries(schlickbrdf_vulkan_tests PRIVATE
  schlickbrdf_vk sbrdf_vk_test_shaders sbrdf_vk_hlsl_shaders schlickbrdf_parity_core schlickbrdf::schlickbrdf schlickbrdf_warnings
  Catch2::Catch2)
target_compile_definitions(schlickbrdf_vulkan_tests PRIVATE "SBRDF_LOCAL_SIZE=${SBRDF_PARITY_LOCAL_SIZE}")
# The smoke test's C++ side rounds like the GLSL `precise` code: no a*b+c -> fma contraction.
target_compile_options(schlickbrdf_vulkan_tests PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

catch_discover_tests(schlickbrdf_vulkan_tests TEST_PREFIX "vulkan.")
# The driver: SCHLICKBRDF_VK_ICD (vk/CMakeLists.txt, lavapipe) unless the user chose a device or a
# driver when running ctest. Properties go through a ctest-time include file: catch_discover_tests' PROPERTIES cannot carry
# a list-valued ENVIRONMENT, and only at ctest time can the user's own choice be seen.
configure_file(ctest_vulkan_env.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/ctest_vulkan_env.cmake" @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/ctest_vulkan_env.cmake")
