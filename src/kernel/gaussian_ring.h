// Ring kernel of axisymmetric SPH (Petschek & Libersky 1993; Seo, Min & Lee 2008, Eqs. 3–6).
//
// A particle is a ring of radius r. The ring kernel is the azimuthal average of the 3D
// Gaussian W(x) = exp(−|x|²/h²)/(π^{3/2} h³) over ring j seen from a point of ring i:
//   W_c(i,j) = exp(−((r_i − r_j)² + z_ij²)/h²) · Ĩ0(2 r_i r_j/h²) / (π^{3/2} h³),
// and every derivative term carries the azimuthal averages ⟨cos φ⟩ = I1/I0 and
// ⟨cos²φ⟩ = (I0 + I2)/(2 I0) (method.md §1). The Gaussian has no compact support: it is cut
// at `cutoff·h` (paper: 2h; e^{−4} ≈ 1.8 % of the peak left out).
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

}  // namespace csph
