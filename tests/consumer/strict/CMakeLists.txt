# consumer_strict: schlickbrdf added with add_subdirectory into a project that builds with the
# strictest warnings a renderer team sets, -Werror included. The library's include folder is a
# plain -I here (not -isystem), so every warning the headers cause is seen. Built:
#   header_<name>_cxx{17,20}  one translation unit per public header, including it alone;
#   instantiate_cxx{17,20}    every public function template for float, double and long double;
#   override_macros           SBRDF_FUNC and SBRDF_BIT_GUARDS defined by the user first;
#   instantiate_{avx2,avx512} instantiate.cpp optimized for AVX2 and for AVX-512 (compiled, not
#                             run): the batch API's packed square roots use those instructions,
#                             and GCC 12 warns inside some AVX-512 intrinsics only when optimizing.
cmake_minimum_required(VERSION 3.20)
project(schlickbrdf_strict_consumer LANGUAGES CXX)
set(SCHLICKBRDF_SOURCE_DIR "" CACHE PATH "schlickbrdf source tree")
add_subdirectory("${SCHLICKBRDF_SOURCE_DIR}" schlickbrdf)

# [readme:strict_flags]
set(strict_flags -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
    -Wold-style-cast -Wfloat-equal -Wcast-qual -Wundef -Werror)
# [/readme]
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND strict_flags -Wuseless-cast -Wduplicated-cond -Wlogical-op -Wnull-dereference)
elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  list(APPEND strict_flags -Wextra-semi -Wimplicit-fallthrough -Wunreachable-code -Wcomma)
endif()

file(GLOB_RECURSE headers RELATIVE "${SCHLICKBRDF_SOURCE_DIR}/include" "${SCHLICKBRDF_SOURCE_DIR}/include/schlickbrdf/*.hpp")
list(FILTER headers EXCLUDE REGEX "detail/fp_(push|pop)[.]hpp$")  # fragments, not headers (see them)
foreach(std 17 20)
  set(sources instantiate.cpp)
  foreach(h IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${h}" id)
    set(tu "${CMAKE_CURRENT_BINARY_DIR}/headers/${id}.cpp")
    file(WRITE "${tu}.new" "#include <${h}>  // alone: it must bring everything it needs\n")
    configure_file("${tu}.new" "${tu}" COPYONLY)
    list(APPEND sources "${tu}")
  endforeach()
  add_executable(instantiate_cxx${std} ${sources})
  target_link_libraries(instantiate_cxx${std} PRIVATE schlickbrdf::schlickbrdf)
  target_compile_options(instantiate_cxx${std} PRIVATE ${strict_flags})
  set_target_properties(instantiate_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF)
endforeach()

add_library(override_macros OBJECT override_macros.cpp)
target_link_libraries(override_macros PRIVATE schlickbrdf::schlickbrdf)
target_compile_options(override_macros PRIVATE ${strict_flags})

foreach(isa avx2 avx512)
  set(isa_flags_avx2 -mavx2 -mfma)
  set(isa_flags_avx512 -mavx512f -mavx2 -mfma)
  add_library(instantiate_${isa} OBJECT instantiate.cpp)
  target_link_libraries(instantiate_${isa} PRIVATE schlickbrdf::schlickbrdf)
  target_compile_options(instantiate_${isa} PRIVATE ${strict_flags} -O2 ${isa_flags_${isa}})
endforeach()
