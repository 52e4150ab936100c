# ctest build_graph: SCHLICKBRDF_BUILD_TESTS, SCHLICKBRDF_BUILD_EXAMPLES and SCHLICKBRDF_BUILD_BENCH
# are independent. Each of the 8 combinations is configured in a scratch build folder, its whole
# build is dry-run (every input exists or has a rule), and it holds the programs and the ctests
# its options ask for and no others: tests without the examples build no example and register
# none of their tests, the bench needs neither, and so on. Configure only (about a second each);
# compiling is the rest of the suite's job, whose build has every option on.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DCXX=... -DCTEST=... -DEXAMPLES=render_spheres|viewer|cpu_render
#         -P build_graph.cmake
# EXAMPLES: the example programs this build has (one may be left out for a missing package), the
# ones checked here; empty when this build has no examples.
cmake_minimum_required(VERSION 3.20)
string(REPLACE "|" ";" EXAMPLES "${EXAMPLES}")
# Ninja for its dry run and target list, whatever generator the calling build uses.
find_program(NINJA NAMES ninja ninja-build)
if(NOT NINJA)
  message("SKIPPED: ninja not found (Debian ninja-build)")
  return()
endif()

# Fails unless `program` is among `programs` exactly when `wanted` is true.
function(expect_program programs program wanted combination)
  if(program IN_LIST programs)
    set(present TRUE)
  else()
    set(present FALSE)
  endif()
  if(wanted AND NOT present)
    message(FATAL_ERROR "${combination}: bin/${program} is missing")
  elseif(NOT wanted AND present)
    message(FATAL_ERROR "${combination}: bin/${program} is built, but its option is off")
  endif()
endfunction()

# Same for ctests whose name matches `regex`.
function(expect_tests test_list regex wanted combination)
  string(REGEX MATCH "${regex}" found "${test_list}")
  if(wanted AND NOT found)
    message(FATAL_ERROR "${combination}: no ctest matches '${regex}'")
  elseif(NOT wanted AND found)
    message(FATAL_ERROR "${combination}: ctest '${found}' is registered, but its option is off")
  endif()
endfunction()

function(check_combination tests examples bench)
  set(combination "TESTS=${tests} EXAMPLES=${examples} BENCH=${bench}")
  set(dir "${WORK_DIR}/t${tests}_e${examples}_b${bench}")
  file(REMOVE_RECURSE "${dir}")
  # No regeneration rule: a dry run stops at the (pretended) re-run of CMake otherwise.
  execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${dir}" -G Ninja "-DCMAKE_MAKE_PROGRAM=${NINJA}"
            "-DCMAKE_CXX_COMPILER=${CXX}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_SUPPRESS_REGENERATION=ON
            -DSCHLICKBRDF_BUILD_TESTS=${tests} -DSCHLICKBRDF_BUILD_EXAMPLES=${examples}
            -DSCHLICKBRDF_BUILD_BENCH=${bench}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${combination}: configure failed:\n${out}${err}")
  endif()
  execute_process(COMMAND "${NINJA}" -C "${dir}" -n RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${combination}: the build graph is incomplete (ninja -n):\n${out}${err}")
  endif()

  execute_process(COMMAND "${NINJA}" -C "${dir}" -t targets all OUTPUT_VARIABLE targets)
  string(REGEX MATCHALL "(^|\n)bin/[A-Za-z0-9_]+:" lines "${targets}")
  set(programs "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^\n?bin/([A-Za-z0-9_]+):$" "\\1" p "${line}")
    list(APPEND programs "${p}")
  endforeach()
  expect_program("${programs}" schlickbrdf_tests ${tests} "${combination}")
  set(with_cli FALSE)
  if(tests OR examples)
    set(with_cli TRUE)
  endif()
  expect_program("${programs}" schlickbrdf "${with_cli}" "${combination}")
  expect_program("${programs}" schlickbrdf_bench ${bench} "${combination}")
  foreach(example IN LISTS EXAMPLES)
    expect_program("${programs}" ${example} ${examples} "${combination}")
  endforeach()

  execute_process(COMMAND "${CTEST}" --test-dir "${dir}" -N OUTPUT_VARIABLE test_list ERROR_QUIET)
  expect_tests("${test_list}" "consumer_find_package" ${tests} "${combination}")
  # The examples' tests exist with both options on, when this build knows of an example program.
  set(example_tests "(examples|cpu_render)[.][A-Za-z_]+")
  if(NOT (tests AND examples))
    expect_tests("${test_list}" "${example_tests}" FALSE "${combination}")
  elseif(EXAMPLES)
    expect_tests("${test_list}" "${example_tests}" TRUE "${combination}")
  endif()
  set(bench_test FALSE)
  if(tests AND bench)
    set(bench_test TRUE)
  endif()
  expect_tests("${test_list}" "bench_quick" ${bench_test} "${combination}")
  list(LENGTH programs count)
  message("${combination}: configured, graph complete, ${count} programs: ${programs}")
  file(REMOVE_RECURSE "${dir}")
endfunction()

foreach(tests ON OFF)
  foreach(examples ON OFF)
    foreach(bench ON OFF)
      check_combination(${tests} ${examples} ${bench})
    endforeach()
  endforeach()
endforeach()
