# The example programs, each in its own folder; each leaves itself out with a warning when a
# package it needs is missing (CI=true: an error). Their ctests are added from the tests' side
# (tests/examples, tests/examples_cpu) when these targets exist.
find_package(CLI11 REQUIRED)

# The sphere grid the picture programs share (no GPU dependency), then the programs.
add_subdirectory(scene)
add_subdirectory(render_spheres)
add_subdirectory(viewer)
add_subdirectory(cpu_render)
add_subdirectory(web)
