# The consumer's own package config (export mode): its target links schlickbrdf::schlickbrdf, so
# finding it finds schlickbrdf, which the consumer installed with it (SCHLICKBRDF_INSTALL is ON).
include(CMakeFindDependencyMacro)
find_dependency(schlickbrdf)
include("${CMAKE_CURRENT_LIST_DIR}/shadingTargets.cmake")
