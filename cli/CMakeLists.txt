# The command line: build/bin/schlickbrdf (models, coef, albedo, fidelity, convert, report; README "The program") and
# the same as a library, schlickbrdf_cli, that the tests and the fuzzers drive in-process. Added by
# the top-level CMakeLists.txt when the tests or the examples are built: the tests check it, and
# it is the first of the programs.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(schlickbrdf_cli STATIC cli.cpp conversions.cpp energy_forms.cpp fidelity.cpp report.cpp)
target_link_libraries(schlickbrdf_cli PUBLIC schlickbrdf::schlickbrdf PRIVATE CLI11::CLI11
                      nlohmann_json::nlohmann_json schlickbrdf_warnings)
target_include_directories(schlickbrdf_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(schlickbrdf_app main.cpp)
set_target_properties(schlickbrdf_app PROPERTIES OUTPUT_NAME schlickbrdf)
target_link_libraries(schlickbrdf_app PRIVATE schlickbrdf_cli schlickbrdf_warnings)
