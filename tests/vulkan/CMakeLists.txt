# GPU-vs-CPU parity harness: the test shaders compiled to SPIR-V headers (sbrdf_vk_test_shaders)
# and the Catch2 executable schlickbrdf_vulkan_tests, on the project's compute runner
# (vk/, schlickbrdf_vk). Adding a test is a file tests/vulkan/test_*.cpp; adding a shader is
# a file tests/vulkan/shaders/*.comp (then #include "<name>_comp_spv.h"). No edit here.

find_package(Vulkan REQUIRED)
include("${PROJECT_SOURCE_DIR}/cmake/SchlickbrdfShaders.cmake")

# Workgroup size of every test shader, defined once for glslang (-D) and the C++ (-D).
set(SBRDF_VK_LOCAL_SIZE 64)

file(GLOB SBRDF_VK_TEST_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
sbrdf_add_spirv_header(sbrdf_vk_test_shaders
  OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/spirv"
  INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/shaders" "${SCHLICKBRDF_SHADER_DIR}"
  SHADERS ${SBRDF_VK_TEST_SHADERS}
  DEFINES "SBRDF_LOCAL_SIZE=${SBRDF_VK_LOCAL_SIZE}")

file(GLOB SBRDF_VK_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(schlickbrdf_vulkan_tests vk_test_main.cpp vk_test_support.hpp ${SBRDF_VK_TEST_SOURCES})
# vk_test_main.cpp holds Catch2's implementation: no optimization needed (build time; see
# tests/CMakeLists.txt).
set_source_files_properties(vk_test_main.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>")
target_link_libraries(schlickbrdf_vulkan_tests PRIVATE
  schlickbrdf_vk sbrdf_vk_test_shaders schlickbrdf::schlickbrdf schlickbrdf_warnings Catch2::Catch2)
target_compile_definitions(schlickbrdf_vulkan_tests PRIVATE "SBRDF_LOCAL_SIZE=${SBRDF_VK_LOCAL_SIZE}")
# The C++ twins must round like the GLSL `precise` code: no a*b+c -> fma contraction (GCC's
# default for GNU C++ is -ffp-contract=fast, which with FMA hardware breaks bit-exactness).
target_compile_options(schlickbrdf_vulkan_tests PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)

catch_discover_tests(schlickbrdf_vulkan_tests TEST_PREFIX "vulkan.")
# The driver: SCHLICKBRDF_VK_ICD (vk/CMakeLists.txt, lavapipe) unless the user chose a device or a
# driver when running ctest. Properties go through a ctest-time include file: catch_discover_tests' PROPERTIES cannot carry
# a list-valued ENVIRONMENT, and only at ctest time can the user's own choice be seen.
configure_file(ctest_vulkan_env.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/ctest_vulkan_env.cmake" @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/ctest_vulkan_env.cmake")
