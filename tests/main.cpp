// Catch2 main for the csph test executables.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
