# The example programs, each in its own folder; each leaves itself out with a warning when a
# package it needs is missing (CI=true: an error). Their ctests are added from the tests' side
# (tests/examples, tests/examples_cpu) when these targets exist.
find_package(CLI11 REQUIRED)

add_subdirectory(render_spheres)
add_subdirectory(viewer)
add_subdirectory(cpu_render)
