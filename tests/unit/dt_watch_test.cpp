// The time step's collapse (run/dt_watch.h): a step more than 10x below the running median of
// the 64 before it is reported, once a window's half is seen; the worst is kept.
#include <catch2/catch.hpp>

#include "run/dt_watch.h"

using namespace csph;

TEST_CASE("time step collapse: 10x below the running median is reported, the worst kept", "[unit][health]") {
  DtWatch w;
  for (int k = 0; k < 31; ++k) CHECK_FALSE(w.add(k == 5 ? 1e-12 : 1e-8));  // under half a window: no median
  for (int k = 0; k < 40; ++k) CHECK_FALSE(w.add(1e-8 * (1.0 + 0.01 * (k % 7))));  // noise: no collapse
  CHECK_FALSE(w.add(1.1e-9));  // 9.1x: not past 10x
  CHECK(w.add(5e-10));         // 20x
  CHECK(w.worst_ratio == Approx(20.0 * 1.0e-8 * (1.0 + 0.01 * 3) / 1e-8).epsilon(0.05));
  CHECK_FALSE(w.add(8e-10));   // 12.5x: a collapse, but not the worst
  CHECK(w.add(1e-10));         // 100x: the new worst
  CHECK(w.worst_ratio > 90.0);
  CHECK(w.worst_median > 0.99e-8);
}
