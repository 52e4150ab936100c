#pragma once
// Version of schlickbrdf; CMakeLists.txt parses these three lines.
#define SCHLICKBRDF_VERSION_MAJOR 0
#define SCHLICKBRDF_VERSION_MINOR 1
#define SCHLICKBRDF_VERSION_PATCH 0
