// The scaled Bessel functions of the ring kernel against GSL's gsl_sf_bessel_In_scaled.
#include <gsl/gsl_sf_bessel.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "kernel/bessel.h"

using namespace csph;

TEST_CASE("scaled Bessel functions match GSL over the whole range", "[unit][kernel]") {
  // Tolerance 1e-9 relative: the table's 4-point interpolation error at a 1/128 grid is
  // about 1e-10, the asymptotic series' truncation at x ≥ 32 below 1e-13 (bessel.cpp).
  double worst_i0 = 0, worst_q1 = 0, worst_q2 = 0;
  for (double x = 0.0; x < 1e5; x = x < 1.0 ? x + 0.0137 : x * 1.013) {
    const double g0 = gsl_sf_bessel_I0_scaled(x);
    const double g1 = gsl_sf_bessel_I1_scaled(x);
    const double g2 = gsl_sf_bessel_In_scaled(2, x);
    for (const bessel::Scaled s : {bessel::scaled(x), bessel::reference(x)}) {
      worst_i0 = std::max(worst_i0, std::abs(s.i0 / g0 - 1.0));
      worst_q1 = std::max(worst_q1, std::abs(s.q1 - g1 / g0));
      worst_q2 = std::max(worst_q2, std::abs(s.q2 - g2 / g0));
    }
  }
  INFO("worst relative error of I0~: " << worst_i0 << ", of I1/I0: " << worst_q1 << ", of I2/I0: " << worst_q2);
  CHECK(worst_i0 < 1e-9);
  CHECK(worst_q1 < 1e-9);
  CHECK(worst_q2 < 1e-9);
}

TEST_CASE("scaled Bessel functions at the axis and far from it", "[unit][kernel]") {
  // x → 0: I0 → 1, I1/I0 → x/2, I2/I0 → x²/8 (series); x → ∞: e^{-x} I0 → 1/sqrt(2πx).
  const auto s0 = bessel::scaled(0.0);
  CHECK(s0.i0 == Approx(1.0).epsilon(1e-14));
  CHECK(s0.q1 == Approx(0.0).margin(1e-14));
  CHECK(s0.q2 == Approx(0.0).margin(1e-14));
  const double x = 1e-3;
  CHECK(bessel::scaled(x).q1 == Approx(x / 2).epsilon(1e-5));
  const double big = 1e6;
  CHECK(bessel::scaled(big).i0 * std::sqrt(2 * M_PI * big) == Approx(1.0).epsilon(1e-6));
  CHECK(std::isfinite(bessel::scaled(1e12).i0));
}
