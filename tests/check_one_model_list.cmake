# ctest one_model_list: the models are listed once, in include/schlickbrdf/model_list.inc, and
# everything else expands that list (C++ X-macros, the GLSL templates, for_each_model loops). A
# file of the project's code that names nearly every model (more than three quarters of them) is
# a hand-written copy of the list: the next model added to model_list.inc would silently miss it.
# Per-model data is the exception: the generated reference values of each model (ALLOWED below). Run: cmake -DSOURCE_DIR=<repository> -P check_one_model_list.cmake

cmake_minimum_required(VERSION 3.20)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<repository root> -P check_one_model_list.cmake")
endif()
include("${SOURCE_DIR}/cmake/SchlickbrdfGlslTemplates.cmake")
schlickbrdf_read_model_list("${SOURCE_DIR}/include/schlickbrdf/model_list.inc")

# The list itself, and per-model data: the reference values tools/make_references.py generates for
# every row of the list, the conversion fits tools/fit_conversions.py and the albedo fit
# tools/make_albedo_fit.cpp generate for every model
# (docs/adding-a-model.md; their GLSL copy names the models by their SBRDF_MODEL_ ids, which this
# scan does not read).
set(ALLOWED
  include/schlickbrdf/model_list.inc
  include/schlickbrdf/conversion_fits.inc
  include/schlickbrdf/albedo_fit_data.inc
  tests/reference_values.hpp)
set(FOLDERS include shaders cli vk examples bench fuzz tests cmake scripts tools)
set(PATTERNS *.hpp *.cpp *.h *.inc *.glsl *.in *.comp *.vert *.frag *.cmake CMakeLists.txt *.sh *.py)

list(LENGTH SBRDF_LIST_MODELS model_count)
math(EXPR threshold "${model_count} * 3 / 4")  # more than this many names is a list

# The models that <file> names as whole identifiers (schlick in modified_schlick does not count).
function(models_named file out)
  file(READ "${file}" text)
  set(named "")
  foreach(model IN LISTS SBRDF_LIST_MODELS)
    if(text MATCHES "(^|[^A-Za-z0-9_])${model}([^A-Za-z0-9_]|$)")
      list(APPEND named "${model}")
    endif()
  endforeach()
  set(${out} "${named}" PARENT_SCOPE)
endfunction()

set(globs "")
foreach(folder IN LISTS FOLDERS)
  foreach(pattern IN LISTS PATTERNS)
    list(APPEND globs "${SOURCE_DIR}/${folder}/${pattern}")
  endforeach()
endforeach()
file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}" ${globs})
list(REMOVE_DUPLICATES files)

set(copies "")
set(allowed_found 0)
foreach(file IN LISTS files)
  models_named("${SOURCE_DIR}/${file}" named)
  list(LENGTH named count)
  if(count GREATER threshold)
    if(file IN_LIST ALLOWED)
      math(EXPR allowed_found "${allowed_found} + 1")
    else()
      list(JOIN named " " names)
      list(APPEND copies "${file} (${count} of ${model_count}: ${names})")
    endif()
  endif()
endforeach()

# The scan must see the list where it is; if it does not, the check itself is broken.
list(LENGTH ALLOWED allowed_count)
if(NOT allowed_found EQUAL allowed_count)
  message(FATAL_ERROR "one_model_list: found ${allowed_found} of the ${allowed_count} files that "
                      "must name every model (${ALLOWED}); the scan is broken")
endif()
list(LENGTH files scanned)
if(copies)
  list(JOIN copies "\n  " report)
  message(FATAL_ERROR "one_model_list: these files name more than ${threshold} of the ${model_count} "
                      "models; expand model_list.inc (for_each_model, SBRDF_MODEL_LIST, a GLSL "
                      "@models block) instead of listing them:\n  ${report}")
endif()
message(STATUS "one_model_list: ${scanned} files scanned, no copy of the model list")
