// Catch2 v2 main for the schlickbrdf CPU test suite.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
