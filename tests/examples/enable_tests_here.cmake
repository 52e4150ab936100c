# Included by examples/render_spheres and examples/viewer before their add_test() calls.
# The top-level CMakeLists.txt calls enable_testing() after add_subdirectory(examples), so the
# examples folder writes no CTestTestfile and ctest would never see tests added below it. Until
# testing is enabled before the examples, enable it in the calling folder and have the top-level
# CTestTestfile include this folder's one (TEST_INCLUDE_FILES). Once CMAKE_TESTING_ENABLED is
# inherited from above, this does nothing, so the tests are never listed twice.
if(NOT CMAKE_TESTING_ENABLED)
  enable_testing()
  set_property(DIRECTORY "${PROJECT_SOURCE_DIR}" APPEND PROPERTY TEST_INCLUDE_FILES
               "${CMAKE_CURRENT_BINARY_DIR}/CTestTestfile.cmake")
endif()
