# Strict warnings on every compiled target of this project (-Wall -Wextra -Werror on our
# own tests, bench, examples, fuzzers and tools; never on the INTERFACE target users consume).
#
#   schlickbrdf_warnings            INTERFACE target: link it PRIVATE into each of our targets.
#   schlickbrdf_check_warnings()    call once at the end of the top-level CMakeLists.txt: fails the
#                                   configure step naming every executable or library of the
#                                   source tree that does not link schlickbrdf_warnings, so a new
#                                   target cannot silently build without -Werror.
# GCC and Clang share the flags; -Wpedantic keeps the code ISO C++17.
add_library(schlickbrdf_warnings INTERFACE)
target_compile_options(schlickbrdf_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

function(_schlickbrdf_collect_targets dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _schlickbrdf_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(schlickbrdf_check_warnings)
  _schlickbrdf_collect_targets("${PROJECT_SOURCE_DIR}" targets)
  set(missing "")
  set(checked 0)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    math(EXPR checked "${checked} + 1")
    get_target_property(libs ${t} LINK_LIBRARIES)
    if(NOT libs OR NOT "schlickbrdf_warnings" IN_LIST libs)
      list(APPEND missing ${t})
    endif()
  endforeach()
  if(missing)
    message(FATAL_ERROR "schlickbrdf: these targets do not link schlickbrdf_warnings "
                        "(-Wall -Wextra -Wpedantic -Werror): ${missing}")
  endif()
  message(STATUS "schlickbrdf: all ${checked} compiled targets build with -Wall -Wextra -Wpedantic -Werror")
endfunction()
