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

TEST_CASE("rod1d along the rod and the mean velocity", "[render][theory]") {
  const double rho = 7850.0, E = 189.6e9, L = 20e-3, v = 10.0;
  const double c = bar_speed(E, rho);
  const RodImpact lower{L, c, rho, v, 1.0};
  const double T = contact_time(lower);
  // At the impact face the velocity drops to 0 at once and reverses at 2L/c.
  CHECK(velocity_at(lower, 0.0, 0.1e-6) == Approx(0.0));
  CHECK(velocity_at(lower, 0.0, T + 1e-9) == Approx(-v));
  // At the free end: +v until L/c, then −v; never under stress.
  CHECK(velocity_at(lower, L, 0.99 * L / c) == Approx(v));
  CHECK(velocity_at(lower, L, 1.01 * L / c) == Approx(-v));
  CHECK(axial_stress_at(lower, L, L / c) == Approx(0.0));
  // A quarter of the way: front at L/4c, unloading at 7L/4c.
  CHECK(axial_stress_at(lower, 0.25 * L, 0.2 * L / c) == Approx(0.0));
  CHECK(axial_stress_at(lower, 0.25 * L, 0.3 * L / c) == Approx(-rho * c * v));
  CHECK(axial_stress_at(lower, 0.25 * L, 1.7 * L / c) == Approx(-rho * c * v));
  CHECK(axial_stress_at(lower, 0.25 * L, 1.8 * L / c) == Approx(0.0));
  // Mean velocity: linear from +v to −v over the contact, then −v.
  CHECK(mean_velocity(lower, -1e-6) == Approx(v));
  CHECK(mean_velocity(lower, 0.25 * T) == Approx(0.5 * v));
  CHECK(mean_velocity(lower, 0.5 * T) == Approx(0.0).margin(1e-12));
  CHECK(mean_velocity(lower, T) == Approx(-v));
  CHECK(mean_velocity(lower, 3 * T) == Approx(-v));
  const RodImpact upper{L, c, rho, v, -1.0};
  CHECK(mean_velocity(upper, 0.75 * T) == Approx(0.5 * v));
  // The mean of velocity_at over the rod equals mean_velocity at any time.
  for (double t : {0.3 * T, 0.6 * T, 0.9 * T}) {
    double sum = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) sum += velocity_at(lower, (k + 0.5) * L / n, t);
    CHECK(sum / n == Approx(mean_velocity(lower, t)).margin(2e-3 * v));
  }
}
