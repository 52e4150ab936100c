# One level further down (consumer_export): a project that only knows the consumer's installed
# package "shading" and gets schlickbrdf through it.
cmake_minimum_required(VERSION 3.20)
project(schlickbrdf_downstream LANGUAGES CXX)
find_package(shading REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE shading::shading)
