// The ring kernel against direct numerical quadrature of the 3D Gaussian over the ring.
#include <catch2/catch.hpp>
#include <cmath>

#include "kernel/gaussian_ring.h"

using namespace csph;

namespace {
// (1/2π)∫ W(|x_i − x_j(φ)|) f(φ) dφ for the 3D Gaussian, by the trapezoid rule (spectrally
// accurate for periodic integrands).
double ring_quadrature(double ri, double rj, double dz, double h, int moment) {
  const int n = 4096;
  double s = 0;
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    const double d2 = ri * ri + rj * rj - 2 * ri * rj * std::cos(phi) + dz * dz;
    const double w = std::exp(-d2 / (h * h)) / (std::pow(M_PI, 1.5) * h * h * h);
    s += w * (moment == 0 ? 1.0 : moment == 1 ? std::cos(phi) : std::cos(2 * phi));
  }
  return s / n;
}
}  // namespace

TEST_CASE("ring kernel equals the azimuthal average of the 3D Gaussian", "[unit][kernel]") {
  // docs/method.md, "Ring kernel": W_c = exp(−((r_i−r_j)² + z²)/h²) Ĩ0(2 r_i r_j/h²)/(π^{3/2} h³),
  // ⟨cos φ⟩ = I1/I0, ⟨cos 2φ⟩ = I2/I0. Quadrature is exact to ~1e-15; tolerance 1e-9 (table).
  const double h = 1e-4;
  const GaussianRing k{h, 3.0};
  for (double ri : {0.0, 0.3e-4, 1e-4, 5e-4, 3e-3}) {
    for (double dr : {0.0, 0.4e-4, -1.1e-4}) {
      for (double dz : {0.0, 0.7e-4, 1.5e-4}) {
        const double rj = std::max(0.0, ri + dr);
        const PairKernel pk = k.eval(ri, rj, (ri - rj) * (ri - rj) + dz * dz);
        const double w = ring_quadrature(ri, rj, dz, h, 0);
        INFO("ri=" << ri << " rj=" << rj << " dz=" << dz);
        CHECK(pk.w == Approx(w).epsilon(1e-9));
        CHECK(pk.g == Approx(2 * w / (h * h)).epsilon(1e-9));
        CHECK(pk.q1 * w == Approx(ring_quadrature(ri, rj, dz, h, 1)).margin(1e-9 * w));
        CHECK(pk.q2 * w == Approx(ring_quadrature(ri, rj, dz, h, 2)).margin(1e-9 * w));
      }
    }
  }
}
