// Cubic B-spline kernel in 2D (Monaghan & Lattanzio 1985), support 2h.
//
// W(q) = σ/h² · {1 − 1.5q² + 0.75q³ (q < 1); 0.25(2 − q)³ (1 ≤ q < 2); 0}, σ = 10/(7π),
// q = |d|/h. Used for the plane-strain continuum and, in both geometries, for the colour
// function that finds boundary particles (paper Eqs. 17–20).
#pragma once

#include <cmath>

namespace csph {

struct CubicSpline2D {
  double h;
  double support() const { return 2.0 * h; }
  double norm() const { return 10.0 / (7.0 * M_PI * h * h); }

  double value(double dist) const {
    const double q = dist / h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return norm() * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double u = 2.0 - q;
    return norm() * 0.25 * u * u * u;
  }
  // g(dist) = −W'(dist)/dist ≥ 0, so that ∇_i W = −g · (x_i − x_j). Finite at dist = 0.
  double grad_factor(double dist) const {
    const double q = dist / h;
    if (q >= 2.0) return 0.0;
    const double s = norm() / (h * h);
    if (q < 1.0) return s * (3.0 - 2.25 * q);
    const double u = 2.0 - q;
    return q > 0.0 ? s * 0.75 * u * u / q : 0.0;
  }
};

}  // namespace csph
