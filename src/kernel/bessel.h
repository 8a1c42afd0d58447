// Exponentially scaled modified Bessel functions Ĩn(x) = e^{-x} In(x), n = 0, 1, 2, x ≥ 0.
//
// The ring kernel (method.md §1) needs Ĩ0 and the ratios I1/I0, I2/I0 at x = 2 r_i r_j / h²
// for every pair of every step, so they are evaluated from a table built once at start-up:
// x ∈ [0, kTableMax] by 4-point Lagrange interpolation on a uniform grid (built from the power
// series, accurate to round-off), and the Hankel asymptotic series beyond it. Both branches are
// tested against GSL's gsl_sf_bessel_In_scaled (tests/kernel/bessel_test.cpp): relative error
// below 1e-9 everywhere. Never form e^{+x} and In(x) separately: they overflow near x = 700.
#pragma once

namespace csph::bessel {

struct Scaled {
  double i0;  // e^{-x} I0(x)
  double q1;  // I1(x)/I0(x)
  double q2;  // I2(x)/I0(x)
};

// Reference evaluation (series or asymptotic), slow; used to build the table and in tests.
Scaled reference(double x);

// Fast evaluation for the pair loops.
Scaled scaled(double x);

// The branch scaled(x) takes: 0 for the table, else the number of terms of the asymptotic
// series it sums (benchmarks count the pair loops' operations with it).
int asymptotic_terms(double x);

}  // namespace csph::bessel
