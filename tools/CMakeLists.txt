# The generators written in C++ (the Python ones run without a build): make_albedo_fit writes
# include/schlickbrdf/albedo_fit_data.inc and its GLSL twin from the library's quadrature. Built
# with the tests so that it keeps compiling; run by hand (its header comment says when).
find_package(Threads REQUIRED)
add_executable(make_albedo_fit make_albedo_fit.cpp)
target_link_libraries(make_albedo_fit PRIVATE schlickbrdf::schlickbrdf Threads::Threads schlickbrdf_warnings)
