// Wendland C2 kernel in 2D (Wendland 1995; Dehnen & Aly 2012), support 2h.
//
// W(q) = σ/h² · (1 − q/2)⁴ (1 + 2q) for q = |d|/h < 2, else 0, σ = 7/(4π) (the usual
// 7/(π H²) (1 − s)⁴(1 + 4s) with support H = 2h, s = q/2). It has no pairing instability and a
// positive Fourier transform, so it tolerates more neighbours than the cubic spline. Same
// interface as CubicSpline2D: value(dist) and grad_factor(dist) = −W'(dist)/dist.
#pragma once

#include <cmath>

namespace csph {

struct WendlandC2_2D {
  double h;
  double support() const { return 2.0 * h; }
  double norm() const { return 7.0 / (4.0 * M_PI * h * h); }

  double value(double dist) const {
    const double q = dist / h;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q;
    return norm() * u * u * u * u * (1.0 + 2.0 * q);
  }
  // dW/dq = −5q(1 − q/2)³·σ/h², so g = −W'/dist = 5σ(1 − q/2)³/h⁴, finite at dist = 0.
  double grad_factor(double dist) const {
    const double q = dist / h;
    if (q >= 2.0) return 0.0;
    const double u = 1.0 - 0.5 * q;
    return norm() * 5.0 * u * u * u / (h * h);
  }
};

}  // namespace csph
