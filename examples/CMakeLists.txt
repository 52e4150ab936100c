find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The command line as a library, so tests and fuzzers drive it in-process.
add_library(schlickbrdf_cli STATIC cli.cpp report.cpp)
target_link_libraries(schlickbrdf_cli PUBLIC schlickbrdf::schlickbrdf PRIVATE CLI11::CLI11
                      nlohmann_json::nlohmann_json schlickbrdf_warnings)
target_include_directories(schlickbrdf_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(schlickbrdf_app main.cpp)
set_target_properties(schlickbrdf_app PROPERTIES OUTPUT_NAME schlickbrdf)
target_link_libraries(schlickbrdf_app PRIVATE schlickbrdf_cli schlickbrdf_warnings)

# The sphere grid the picture programs share (no GPU dependency), then the example programs,
# each in its own folder (added as they exist).
add_subdirectory(scene)
foreach(example render_spheres viewer cpu_render)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${example}/CMakeLists.txt")
    add_subdirectory(${example})
  endif()
endforeach()
