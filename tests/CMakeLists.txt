find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 executable for the CPU properties; files are named by property (test_energy.cpp,
# test_quadrature.cpp, ...), so adding a property file needs no edit here.
file(GLOB SCHLICKBRDF_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(schlickbrdf_tests main.cpp ${SCHLICKBRDF_TEST_SOURCES})
target_link_libraries(schlickbrdf_tests PRIVATE schlickbrdf::schlickbrdf schlickbrdf_cli schlickbrdf_warnings)
target_include_directories(schlickbrdf_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Boost 1.74 QUIET)
if(Boost_FOUND)
  # Boost.Math's gauss_kronrod is an independent oracle for the quadrature tests only.
  target_link_libraries(schlickbrdf_tests PRIVATE Boost::headers)
  target_compile_definitions(schlickbrdf_tests PRIVATE SCHLICKBRDF_HAVE_BOOST_MATH=1)
endif()
catch_discover_tests(schlickbrdf_tests)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/vulkan/CMakeLists.txt")
  add_subdirectory(vulkan)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/consumer/CMakeLists.txt")
  add_subdirectory(consumer_tests)
endif()
