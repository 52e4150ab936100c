// Catch2 v2 main for the cpu_render tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
