# Contract fuzzer (every compiler) and the libFuzzer target on the CLI (Clang only).

add_executable(schlickbrdf_fuzz fuzz_contract.cpp)
target_link_libraries(schlickbrdf_fuzz PRIVATE schlickbrdf::schlickbrdf schlickbrdf_warnings)
target_include_directories(schlickbrdf_fuzz PRIVATE "${PROJECT_SOURCE_DIR}/tests")
# Short run for the test suite; the long run for the record: schlickbrdf_fuzz --count 100000000.
add_test(NAME fuzz_contract_short COMMAND schlickbrdf_fuzz --seconds 5 --seed 20261213)
set_tests_properties(fuzz_contract_short PROPERTIES LABELS fuzz)

# The same fuzzer built for this machine's widest vectors, as renderers build (-O3 -march=native:
# AVX2 or AVX-512, FMA), with -ffp-contract=off: the bit-for-bit checks (reciprocity, the vector
# form against the cosine form) hold only where a * b + c is not fused, which GCC and Clang do by
# default on FMA targets (docs/edges.md, "FMA contraction"); with contraction on, this fuzzer found
# Schlick's float sampler leaving its ranges at n ~ 1e10 (sampling_math.hpp, inverse_linear_draw;
# tests/test_sampling.cpp now checks the cancellation behind it in every build).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SCHLICKBRDF_HAS_MARCH_NATIVE)
if(SCHLICKBRDF_HAS_MARCH_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_executable(schlickbrdf_fuzz_native fuzz_contract.cpp)
  target_link_libraries(schlickbrdf_fuzz_native PRIVATE schlickbrdf::schlickbrdf schlickbrdf_warnings)
  target_include_directories(schlickbrdf_fuzz_native PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_options(schlickbrdf_fuzz_native PRIVATE -O3 -march=native -ffp-contract=off)
  add_test(NAME fuzz_contract_native COMMAND schlickbrdf_fuzz_native --seconds 5 --seed 20261224)
  set_tests_properties(fuzz_contract_native PROPERTIES LABELS fuzz)
endif()

option(SCHLICKBRDF_LIBFUZZER "Build the libFuzzer target on the CLI (Clang)" ON)
if(SCHLICKBRDF_LIBFUZZER AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  # The CLI's sources (cli/, built with the tests) are compiled into the fuzzer itself so they
  # carry its coverage instrumentation.
  get_target_property(_cli_dir schlickbrdf_cli SOURCE_DIR)
  get_target_property(_cli_sources schlickbrdf_cli SOURCES)
  list(TRANSFORM _cli_sources PREPEND "${_cli_dir}/")
  add_executable(schlickbrdf_cli_fuzz fuzz_cli.cpp ${_cli_sources})
  target_include_directories(schlickbrdf_cli_fuzz PRIVATE "${_cli_dir}")
  target_link_libraries(schlickbrdf_cli_fuzz PRIVATE schlickbrdf::schlickbrdf CLI11::CLI11
                        nlohmann_json::nlohmann_json schlickbrdf_warnings)
  target_compile_options(schlickbrdf_cli_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(schlickbrdf_cli_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
  # 30 s run from the seed corpus; new inputs go to a scratch copy, never into the source tree.
  set(_corpus "${CMAKE_CURRENT_BINARY_DIR}/cli_corpus")
  add_test(NAME fuzz_cli_30s
           COMMAND "${CMAKE_COMMAND}" -E env ASAN_OPTIONS=detect_leaks=1
                   $<TARGET_FILE:schlickbrdf_cli_fuzz> -max_total_time=30 -timeout=10 -max_len=256
                   -print_final_stats=1 "${_corpus}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/cli")
  add_test(NAME fuzz_cli_corpus_setup COMMAND "${CMAKE_COMMAND}" -E make_directory "${_corpus}")
  set_tests_properties(fuzz_cli_corpus_setup PROPERTIES FIXTURES_SETUP cli_corpus)
  set_tests_properties(fuzz_cli_30s PROPERTIES FIXTURES_REQUIRED cli_corpus LABELS fuzz TIMEOUT 120)
endif()
