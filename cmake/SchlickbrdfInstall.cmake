# Install rules of the header-only package (included from CMakeLists.txt when SCHLICKBRDF_INSTALL):
#   include/schlickbrdf/                  the headers
#   share/schlickbrdf/shaders/            the GLSL twins, schlickbrdf_all.glsl, the HLSL prelude
#                                         schlickbrdf.hlsl and schlickbrdf_all.hlsl
#   share/cmake/schlickbrdf/              CMake package (architecture independent: no lib/)
#   share/pkgconfig/schlickbrdf.pc        pkg-config file (Requires: glm)
#   share/doc/schlickbrdf/                LICENSE, README.md, CHANGELOG.md
# Nothing here needs the build step: the shaders are staged at configure time (shaders/).
include(CMakePackageConfigHelpers)

set(SCHLICKBRDF_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/schlickbrdf" CACHE STRING
    "Where the schlickbrdf CMake package files are installed (relative to the prefix)")
set(SCHLICKBRDF_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig" CACHE STRING
    "Where schlickbrdf.pc is installed (relative to the prefix)")
set(_sbrdf_shaderdir "${CMAKE_INSTALL_DATADIR}/schlickbrdf/shaders")
set(_sbrdf_docdir "${CMAKE_INSTALL_DATAROOTDIR}/doc/schlickbrdf")

install(TARGETS schlickbrdf EXPORT schlickbrdfTargets)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/schlickbrdf" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY "${SCHLICKBRDF_SHADER_DIR}/" DESTINATION "${_sbrdf_shaderdir}" FILES_MATCHING PATTERN "*.glsl" PATTERN "*.hlsl"
        PATTERN "*.inc")
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" "${PROJECT_SOURCE_DIR}/README.md" "${PROJECT_SOURCE_DIR}/CHANGELOG.md"
        DESTINATION "${_sbrdf_docdir}")
install(EXPORT schlickbrdfTargets NAMESPACE schlickbrdf:: DESTINATION "${SCHLICKBRDF_INSTALL_CMAKEDIR}")

set(SCHLICKBRDF_PACKAGE_SHADERDIR "${_sbrdf_shaderdir}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/schlickbrdfConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/schlickbrdfConfig.cmake"
  INSTALL_DESTINATION "${SCHLICKBRDF_INSTALL_CMAKEDIR}"
  PATH_VARS SCHLICKBRDF_PACKAGE_SHADERDIR)
# Header-only: a consumer of any architecture (and pointer size) may use it.
write_basic_package_version_file("${PROJECT_BINARY_DIR}/schlickbrdfConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/schlickbrdfConfig.cmake" "${PROJECT_BINARY_DIR}/schlickbrdfConfigVersion.cmake"
        DESTINATION "${SCHLICKBRDF_INSTALL_CMAKEDIR}")

# pkg-config: prefix-relative paths, so the installed tree can be moved (pcfiledir).
file(RELATIVE_PATH _sbrdf_pc_to_prefix "/${SCHLICKBRDF_INSTALL_PKGCONFIGDIR}" "/")
configure_file("${PROJECT_SOURCE_DIR}/cmake/schlickbrdf.pc.in" "${PROJECT_BINARY_DIR}/schlickbrdf.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/schlickbrdf.pc" DESTINATION "${SCHLICKBRDF_INSTALL_PKGCONFIGDIR}")
