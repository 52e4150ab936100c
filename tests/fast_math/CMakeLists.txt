# The edge contract under -ffast-math (docs/edges.md, "Builds with -ffast-math"): the edge tests
# and the contract fuzzer compiled with it, by whichever compiler builds the tree (GCC 12 in
# scripts/test.sh stage 1, Clang 14 in stage 2). Their checks read NaN and infinity through bit
# tests (tests/float_checks.hpp), because -ffast-math folds std::isnan and friends.

set(_sbrdf_fast_math "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffast-math>")

add_executable(schlickbrdf_edges_fast_math
  "${PROJECT_SOURCE_DIR}/tests/test_edges.cpp" expect_bit_guards.cpp)
target_link_libraries(schlickbrdf_edges_fast_math PRIVATE
  schlickbrdf_catch_main schlickbrdf::schlickbrdf schlickbrdf_warnings)
target_include_directories(schlickbrdf_edges_fast_math PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_options(schlickbrdf_edges_fast_math PRIVATE ${_sbrdf_fast_math})
target_link_options(schlickbrdf_edges_fast_math PRIVATE ${_sbrdf_fast_math})
add_test(NAME edges_fast_math COMMAND schlickbrdf_edges_fast_math)

add_executable(schlickbrdf_fuzz_fast_math "${PROJECT_SOURCE_DIR}/fuzz/fuzz_contract.cpp" expect_bit_guards.cpp)
target_link_libraries(schlickbrdf_fuzz_fast_math PRIVATE schlickbrdf::schlickbrdf schlickbrdf_warnings)
target_include_directories(schlickbrdf_fuzz_fast_math PRIVATE "${PROJECT_SOURCE_DIR}/tests")
target_compile_options(schlickbrdf_fuzz_fast_math PRIVATE ${_sbrdf_fast_math})
target_link_options(schlickbrdf_fuzz_fast_math PRIVATE ${_sbrdf_fast_math})
add_test(NAME fuzz_contract_fast_math_short COMMAND schlickbrdf_fuzz_fast_math --seconds 5 --seed 20261217)
set_tests_properties(edges_fast_math fuzz_contract_fast_math_short PROPERTIES LABELS "fast_math;fuzz")
