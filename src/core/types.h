// Basic value types of the solver: 2D vectors of the meridian plane and the symmetric stress.
#pragma once

#include <Eigen/Core>

namespace csph {

using Vec2 = Eigen::Vector2d;  // (r, z) axisymmetric, (x, y) plane strain

// Symmetric tensor with the components an axisymmetric (no swirl) or plane-strain state has:
// the in-plane rr, zz, rz and the third diagonal tt (hoop θθ, or out-of-plane for plane strain).
struct Sym4 {
  double rr = 0.0, zz = 0.0, rz = 0.0, tt = 0.0;

  Sym4& operator+=(const Sym4& o) { rr += o.rr; zz += o.zz; rz += o.rz; tt += o.tt; return *this; }
  friend Sym4 operator+(Sym4 a, const Sym4& b) { return a += b; }
  friend Sym4 operator*(double s, const Sym4& a) { return {s * a.rr, s * a.zz, s * a.rz, s * a.tt}; }
  double trace() const { return rr + zz + tt; }
  // Double contraction a:b (the off-diagonal rz counts twice).
  double ddot(const Sym4& o) const { return rr * o.rr + zz * o.zz + tt * o.tt + 2.0 * rz * o.rz; }
};

}  // namespace csph
