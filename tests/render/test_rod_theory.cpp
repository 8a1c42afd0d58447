// rod_theory: the 1D elastic-wave solution at a rod's mid-length, checked at sample times
// against validation.md's rod-impact numbers (recomputed from the inputs).
#include <catch2/catch.hpp>

#include "render/rod_theory.h"

using namespace csph::render::rod1d;

TEST_CASE("rod1d mid-length velocity and stress", "[render][theory]") {
  const double rho = 7850.0, E = 189.6e9, L = 20e-3, v = 10.0;
  const double c = bar_speed(E, rho);
  CHECK(c == Approx(4914.6).epsilon(1e-4));
  const RodImpact upper{L, c, rho, v, -1.0};                      // moving down, toward the other rod
  CHECK(arrival_time(upper) == Approx(2.0347e-6).epsilon(1e-3));  // L/2c ≈ 2.03 µs
  CHECK(release_time(upper) == Approx(6.104e-6).epsilon(1e-3));   // 3L/2c ≈ 6.10 µs
  CHECK(contact_time(upper) == Approx(8.14e-6).epsilon(1e-3));

  CHECK(mid_velocity(upper, 0.0) == Approx(-v));
  CHECK(mid_velocity(upper, 1.9e-6) == Approx(-v));
  CHECK(mid_velocity(upper, 2.2e-6) == Approx(0.0));
  CHECK(mid_velocity(upper, 5.9e-6) == Approx(0.0));
  CHECK(mid_velocity(upper, 6.3e-6) == Approx(v));
  CHECK(mid_velocity(upper, 9.0e-6) == Approx(v));

  const RodImpact lower{L, c, rho, v, 1.0};
  CHECK(mid_velocity(lower, 1.0e-6) == Approx(v));
  CHECK(mid_velocity(lower, 7.0e-6) == Approx(-v));

  const double sigma = -rho * c * v;
  CHECK(sigma == Approx(-385.8e6).epsilon(1e-3));
  CHECK(mid_axial_stress(upper, 1.0e-6) == Approx(0.0));
  CHECK(mid_axial_stress(upper, 2.1e-6) == Approx(sigma));
  CHECK(mid_axial_stress(upper, 6.0e-6) == Approx(sigma));
  CHECK(mid_axial_stress(upper, 6.2e-6) == Approx(0.0));
  CHECK(mid_axial_stress(lower, 4.0e-6) == Approx(sigma));  // same for both rods
}
