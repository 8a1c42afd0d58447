// Contracts without ceremony: CSPH_REQUIRE(cond) checks in debug builds, nothing in release.
#pragma once

#include <cstdio>
#include <cstdlib>

#ifdef NDEBUG
#define CSPH_REQUIRE(cond) ((void)0)
#else
#define CSPH_REQUIRE(cond)                                                          \
  ((cond) ? (void)0                                                                 \
          : (std::fprintf(stderr, "%s:%d: contract failed: %s\n", __FILE__, __LINE__, \
                          #cond),                                                   \
             std::abort()))
#endif
