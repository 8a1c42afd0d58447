// Exponentially scaled modified Bessel functions Ĩn(x) = e^{-x} In(x), n = 0, 1, 2, x ≥ 0.
//
// The ring kernel (docs/method.md, "Ring kernel") needs Ĩ0 and I1/I0, I2/I0 at x = 2 r_i r_j / h²
// for every pair of every step, so they are evaluated from tables built once at start-up, inline
// in the pair loops: x ∈ [0, kNearMax] on a uniform grid in x, x > kNearMax on a uniform grid in
// t = kNearMax/x ∈ (0, 1] (Ĩ0·sqrt(2πx), I1/I0 and I2/I0 are smooth in t and tend to 1 at
// t = 0). Each interval stores the monomial coefficients of the 4-point Lagrange cubic through
// its neighbouring nodes (nodes k−1..k+2; 0..3 on the first interval) of two functions, Ĩ0 and
// I1/I0 (near: (I1/I0)/x, which tends to 1/2 at the axis), so an evaluation is one index and two
// 3-FMA Horner polynomials; I2/I0 = 1 − (2/x)·I1/I0 follows from the recurrence
// I2 = I0 − (2/x) I1 with no cancellation in what the kernel uses (1 ± I2/I0). The nodes come from the power series (near) and the
// Hankel asymptotic series (far), both accurate to round-off. Tested against GSL's
// gsl_sf_bessel_In_scaled (tests/unit/bessel_test.cpp): relative error below 1e-9 everywhere.
// Never form e^{+x} and In(x) separately: they overflow near x = 700.
#pragma once

#include <cmath>

namespace csph::bessel {

struct Scaled {
  double i0;  // e^{-x} I0(x)
  double q1;  // I1(x)/I0(x)
  double q2;  // I2(x)/I0(x)
};

// Reference evaluation (series or asymptotic), slow; used to build the tables and in tests.
Scaled reference(double x);

constexpr double kNearMax = 32.0;  // the near table covers [0, kNearMax)
constexpr int kNearPerUnit = 128;  // near intervals per unit of x
constexpr int kFarIntervals = 1024;  // far intervals over t ∈ (0, 1]

// Per interval: {i0, q1} × {c0, c1, c2, c3} of p(s) = c0 + s(c1 + s(c2 + s c3)), s ∈ [0, 1)
// the position in the interval (8 doubles: one cache line). Near table: q1 holds (I1/I0)/x;
// far table: i0 holds Ĩ0·sqrt(2πx).
struct Tables {
  const double* near;  // kNearMax·kNearPerUnit intervals
  const double* far;   // kFarIntervals + 1 intervals, right after the near ones
};
const Tables& tables();  // built once, thread-safe

constexpr int kCoefficients = 8;  // doubles an interval

namespace detail {
inline double horner(const double* c, double s) { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); }
}  // namespace detail

// Fast evaluation for the pair loops (pass the tables from a loop-invariant copy of tables()).
inline Scaled scaled(double x, const Tables& tb) {
  if (x < kNearMax) {
    const double u = x * kNearPerUnit;
    const int k = u > 0.0 ? int(u) : 0;  // x < 0 (a ring a round-off across the axis): extrapolated
    const double* c = tb.near + kCoefficients * k;
    const double q1x = detail::horner(c + 4, u - k);  // (I1/I0)/x
    return {detail::horner(c, u - k), q1x * x, 1.0 - 2.0 * q1x};
  }
  const double t = kNearMax / x;
  const double u = t * kFarIntervals;
  const int k = int(u);
  const double* c = tb.far + kCoefficients * k;
  const double q1 = detail::horner(c + 4, u - k);
  return {detail::horner(c, u - k) * std::sqrt(t * (1.0 / (2.0 * M_PI * kNearMax))), q1,
          1.0 - 2.0 * q1 * t * (1.0 / kNearMax)};
}
inline Scaled scaled(double x) { return scaled(x, tables()); }

}  // namespace csph::bessel
