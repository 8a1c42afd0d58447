// Catch2 main for the renderer's tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
