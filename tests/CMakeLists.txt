find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 executable for the CPU properties; files are named by property (test_energy.cpp,
# test_quadrature.cpp, ...), so adding a property file needs no edit here.
file(GLOB SCHLICKBRDF_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
# Catch2's main, shared by the test programs. Catch2's own implementation needs no optimization:
# -O0 cuts this file's build from 90 s to a fraction under the sanitizer build (Catch2 v2 is one
# large header).
add_library(schlickbrdf_catch_main OBJECT main.cpp)
target_link_libraries(schlickbrdf_catch_main PRIVATE schlickbrdf_warnings)
target_compile_options(schlickbrdf_catch_main PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O0>")
add_executable(schlickbrdf_tests ${SCHLICKBRDF_TEST_SOURCES} other_translation_unit.cpp)
target_link_libraries(schlickbrdf_tests PRIVATE schlickbrdf_catch_main schlickbrdf::schlickbrdf schlickbrdf_cli
                      schlickbrdf_warnings)
target_include_directories(schlickbrdf_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(schlickbrdf_tests PRIVATE "SBRDF_TEST_PROJECT_VERSION=\"${PROJECT_VERSION}\"")
find_package(Boost 1.74 QUIET)
if(Boost_FOUND)
  # Boost.Math's gauss_kronrod is an independent oracle for the quadrature tests only.
  target_link_libraries(schlickbrdf_tests PRIVATE Boost::headers)
  target_compile_definitions(schlickbrdf_tests PRIVATE SCHLICKBRDF_HAVE_BOOST_MATH=1)
endif()
catch_discover_tests(schlickbrdf_tests)

add_subdirectory(glsl)
add_subdirectory(parity)
add_subdirectory(gles)
add_subdirectory(vulkan)
add_subdirectory(fast_math)
add_subdirectory(cuda)
# The programs' tests, when the programs are built (the top-level CMakeLists.txt adds examples/ and
# bench/ first); an example may also have been left out for a missing package.
if(TARGET render_spheres)
  add_subdirectory(examples)
endif()
if(TARGET cpu_render)
  add_subdirectory(examples_cpu)
endif()
# The bench's smoke test, when the bench is built: --quick --json exits 0 and prints one JSON
# document naming every model that `schlickbrdf models` lists. No timing is checked.
if(TARGET schlickbrdf_bench)
  add_test(NAME bench_quick
           COMMAND "${CMAKE_COMMAND}" -DBENCH=$<TARGET_FILE:schlickbrdf_bench>
                   -DCLI=$<TARGET_FILE:schlickbrdf_app>
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/bench_quick.cmake")
  set_tests_properties(bench_quick PROPERTIES LABELS bench TIMEOUT 120)
endif()
# Every way a user adds schlickbrdf to a build, each a project of its own configured, built and
# run by the test (tests/consumer, run_consumer.cmake; README "Add it to your project"), with the
# compiler of this build.
foreach(mode find_package pkg_config subdirectory fetchcontent fetchcontent_system vendored_glm export strict)
  add_test(NAME consumer_${mode}
           COMMAND "${CMAKE_COMMAND}" -DMODE=${mode} "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DWORK_DIR=${PROJECT_BINARY_DIR}/consumer/${mode}" "-DGENERATOR=${CMAKE_GENERATOR}"
                   "-DCXX=${CMAKE_CXX_COMPILER}" -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake")
  set_tests_properties(consumer_${mode} PROPERTIES LABELS consumer TIMEOUT 300)
endforeach()
# SCHLICKBRDF_BUILD_TESTS, _EXAMPLES and _BENCH on or off in all 8 combinations: each configures,
# has a complete build graph and only what its options ask for (build_graph.cmake; configure
# only, about 10 s in all).
set(_sbrdf_examples "")
foreach(_program render_spheres viewer cpu_render)
  if(TARGET ${_program})
    list(APPEND _sbrdf_examples ${_program})
  endif()
endforeach()
string(REPLACE ";" "|" _sbrdf_examples "${_sbrdf_examples}")  # one add_test argument
add_test(NAME build_graph
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DWORK_DIR=${PROJECT_BINARY_DIR}/build_graph"
                 "-DCXX=${CMAKE_CXX_COMPILER}" "-DCTEST=${CMAKE_CTEST_COMMAND}" "-DEXAMPLES=${_sbrdf_examples}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/build_graph.cmake")
set_tests_properties(build_graph PROPERTIES LABELS build_graph SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 300)

# The README's build snippets are the consumer projects' own lines.
add_test(NAME readme_snippets
         COMMAND "${CMAKE_COMMAND}" "-DREADME=${PROJECT_SOURCE_DIR}/README.md" "-DROOT=${PROJECT_SOURCE_DIR}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_readme_snippets.cmake")
set_tests_properties(readme_snippets PROPERTIES LABELS consumer)

# The installed binary's contract, through the real process: exit status 2, nothing on stdout.
add_test(NAME cli_bad_input_exit_status
         COMMAND "${CMAKE_COMMAND}" -DPROGRAM=$<TARGET_FILE:schlickbrdf_app>
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.cmake")
add_test(NAME cli_report COMMAND $<TARGET_FILE:schlickbrdf_app> report --out "${PROJECT_BINARY_DIR}/test_report")
set_tests_properties(cli_report PROPERTIES
  PASS_REGULAR_EXPRESSION "paper table: 11/11 values reproduced[^\n]*\npaper fit: max energy error on .2,1000. 4[.]234e-02 at n = 2;")

# No file but model_list.inc (and per-model reference data) lists the models by hand.
add_test(NAME one_model_list
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_one_model_list.cmake")
