# schlickbrdf_read_version(<file> <prefix> <out>): reads `#define <prefix>_VERSION_MAJOR n` (and
# _MINOR, _PATCH) from a C++ or GLSL header and sets <out> to "major.minor.patch". Fails the
# configure step when a line is missing, so a renamed macro cannot give an empty version.
function(schlickbrdf_read_version file prefix out)
  file(READ "${file}" text)
  set(parts "")
  foreach(part MAJOR MINOR PATCH)
    if(NOT text MATCHES "#define ${prefix}_VERSION_${part} ([0-9]+)")
      message(FATAL_ERROR "schlickbrdf: ${file} has no '#define ${prefix}_VERSION_${part} <number>'")
    endif()
    list(APPEND parts "${CMAKE_MATCH_1}")
  endforeach()
  list(JOIN parts "." version)
  set(${out} "${version}" PARENT_SCOPE)
endfunction()
