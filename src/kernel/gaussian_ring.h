// Ring kernel of axisymmetric SPH (Petschek & Libersky 1993; Seo, Min & Lee 2008, Eqs. 3–6).
//
// A particle is a ring of radius r. The ring kernel is the azimuthal average of the 3D
// Gaussian W(x) = exp(−|x|²/h²)/(π^{3/2} h³) over ring j seen from a point of ring i:
//   W_c(i,j) = exp(−((r_i − r_j)² + z_ij²)/h²) · Ĩ0(2 r_i r_j/h²) / (π^{3/2} h³),
// and every derivative term carries the azimuthal averages ⟨cos φ⟩ = I1/I0 and
// ⟨cos²φ⟩ = (I0 + I2)/(2 I0) (docs/method.md, "Ring kernel"). The Gaussian has no compact
// support: it is cut at `cutoff·h` (paper: 2h; e^{−4} ≈ 1.8 % of the peak left out).
#pragma once

#include <cmath>

#include "kernel/bessel.h"

namespace csph {

// Per-pair kernel data shared by all the pair loops. `g` is the gradient factor: the 3D
// gradient of the point kernel is −g·(x_i − x_j(φ)) with g = 2W/h², averaged over the ring.
struct PairKernel {
  double w;   // W_c (axisymmetric: per unit volume, 1/m³; plane strain: 1/m²)
  double g;   // gradient factor, see above
  double q1;  // ⟨cos φ⟩ = I1/I0 (plane strain: 1)
  double q2;  // I2/I0 (plane strain: 1, so that every hoop term vanishes)
};

struct GaussianRing {
  double h;
  double cutoff = 2.0;  // in units of h
  bessel::Tables tables = bessel::tables();  // copied once per loop: no static guard per pair

  double support() const { return cutoff * h; }

  PairKernel eval(double ri, double rj, double dist2) const {
    const double ih2 = 1.0 / (h * h);
    const bessel::Scaled b = bessel::scaled(2.0 * ri * rj * ih2, tables);
    const double w = std::exp(-dist2 * ih2) * b.i0 / (M_PI * std::sqrt(M_PI) * h * h * h);
    return {w, 2.0 * w * ih2, b.q1, b.q2};
  }
};

// The colour kernel of the axisymmetric colour-potential contact (physics/contact.cpp): the ring
// kernel above with its meridian factor e^{−t}, t = ((r_i − r_j)² + z_ij²)/h², shifted so that
// it and its slope vanish at the cut-off t_c = cutoff²:
//   W_s = N Ĩ0(x) G(t),  G(t) = e^{−t} − e^{−t_c} (1 + t_c − t)  (t < t_c; 0 beyond),
// x = 2 r_i r_j/h². G ≥ 0 (e^{−t} lies above its tangent at t_c), decreasing, and G(t_c) =
// G'(t_c) = 0: a neighbour crossing the cut-off changes neither the colour nor its gradient, so
// an energy of the colour is continuous there and its forces are too. N normalises the sum over a
// full support far from the axis (where W_s is the plane kernel G(ρ²)/(π h²) spread along the ring)
// to 1: N = 1/(π^{3/2} h³ (1 − e^{−t_c}(1 + t_c + t_c²/2))), 1 − 13 e^{−4} = 0.762 at the 2h cut.
// eval returns W_s and its exact partial derivatives (the product rule through Ĩ0, with
// dĨ0/dx = Ĩ0 (I1/I0 − 1)), so that a potential built on it has the exact gradient (to the
// Bessel tables' 1e-9).
struct ColourRing {
  double h;
  double cutoff = 2.0;  // in units of h
  bessel::Tables tables = bessel::tables();

  struct Eval {
    double w = 0.0;    // W_s, 1/m³
    double dri = 0.0;  // ∂W_s/∂r_i
    double drj = 0.0;  // ∂W_s/∂r_j
    double dz = 0.0;   // ∂W_s/∂z_i (= −∂W_s/∂z_j)
  };

  double support() const { return cutoff * h; }
  static double shifted(double t, double tc) { return std::exp(-t) - std::exp(-tc) * (1.0 + tc - t); }
  // ∫ over the plane of G(ρ²) dA/π, in units of h²: the full support's sum far from the axis.
  static double plane_mass(double tc) { return 1.0 - std::exp(-tc) * (1.0 + tc + 0.5 * tc * tc); }

  // z = z_i − z_j.
  Eval eval(double ri, double rj, double z) const {
    Eval e;
    const double ih2 = 1.0 / (h * h), tc = cutoff * cutoff;
    const double dr = ri - rj;
    const double t = (dr * dr + z * z) * ih2;
    if (!(t < tc)) return e;
    const bessel::Scaled b = bessel::scaled(2.0 * (ri * rj) * ih2, tables);  // symmetric in i, j
    const double ec = std::exp(-tc);
    const double g = std::exp(-t) - ec * (1.0 + tc - t);  // G(t)
    const double gp = ec - std::exp(-t);                   // G'(t) ≤ 0
    const double n = 1.0 / (M_PI * std::sqrt(M_PI) * h * h * h * plane_mass(tc));
    const double a = n * b.i0;
    e.w = a * g;
    // ∂/∂r_i: Ĩ0'(x) ∂x/∂r_i G + Ĩ0 G' ∂t/∂r_i, ∂x/∂r_i = 2 r_j/h², ∂t/∂r_i = 2 (r_i − r_j)/h².
    const double a2 = 2.0 * a * ih2, qm = b.q1 - 1.0;
    e.dri = a2 * (rj * qm * g + dr * gp);
    e.drj = a2 * (ri * qm * g - dr * gp);
    e.dz = a2 * z * gp;
    return e;
  }
};

}  // namespace csph
