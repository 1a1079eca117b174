// Catch2's main for the cross-built ARM test programs (Debian's libCatch2WithMain is x86).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
