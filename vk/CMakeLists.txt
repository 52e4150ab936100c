# schlickbrdf_vk: the project's one Vulkan bootstrap and compute runner, a static library of this
# repository (never installed; the installed library stays header-only):
#   vulkan_context.hpp  instance (validation layer when installed), device, queue, command pool
#   vk_compute.hpp      compute_runner: upload buffers, dispatch a SPIR-V compute shader, read back
# Used by the parity tests (tests/vulkan), the bench's Vulkan section (bench/vulkan.cpp) and the
# examples' renderer (examples/common_vk). Added by the top-level CMakeLists.txt when any of them
# is built; without Vulkan it is left out, and each user says what that costs it.
find_package(Vulkan QUIET)
if(NOT Vulkan_FOUND)
  message(STATUS "schlickbrdf_vk: Vulkan not found (libvulkan-dev): no Vulkan runner")
  return()
endif()

add_library(schlickbrdf_vk STATIC vulkan_error.hpp vulkan_context.hpp vulkan_context.cpp vk_compute.hpp vk_compute.cpp)
target_include_directories(schlickbrdf_vk PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(schlickbrdf_vk PUBLIC cxx_std_17)
# PUBLIC: vulkan_context.hpp hands out Vulkan handles.
target_link_libraries(schlickbrdf_vk PUBLIC Vulkan::Vulkan PRIVATE schlickbrdf_warnings)

# The driver every Vulkan ctest pins (tests/vulkan, tests/examples, tests/examples_cpu): lavapipe,
# found here once, unless the user chose a device or a driver at ctest time.
set(_sbrdf_lvp "")
foreach(_dir /usr/share/vulkan/icd.d /usr/local/share/vulkan/icd.d)
  if(EXISTS "${_dir}/lvp_icd.${CMAKE_SYSTEM_PROCESSOR}.json")
    set(_sbrdf_lvp "${_dir}/lvp_icd.${CMAKE_SYSTEM_PROCESSOR}.json")
    break()
  endif()
endforeach()
set(SCHLICKBRDF_VK_ICD "${_sbrdf_lvp}" CACHE FILEPATH
  "Vulkan ICD json the Vulkan ctests pin through VK_DRIVER_FILES/VK_ICD_FILENAMES when SCHLICKBRDF_VK_DEVICE, VK_DRIVER_FILES and VK_ICD_FILENAMES are unset at ctest time (empty: loader default)")
