// Failed material carries no viscous shear (viscosity.failed_shear_correction "balsara", the
// default; ContinuumParams::balsara_failed): a block of failed particles in simple shear
// v = (γ̇ y, 0) at γ̇ = 10⁵ 1/s, no stress of its own (a failed particle's S and, here, P are 0).
// The only stress it carries is the artificial viscosity's, measured by the heat it makes: in
// steady shear the viscous work per unit volume is τ γ̇, so τ = ρ de/dt / γ̇ on the interior.
#include <catch2/catch.hpp>
#include <cmath>

#include "physics/continuum.h"
#include "support.h"

using namespace csph;

namespace {

double viscous_shear_stress(bool balsara_failed) {
  ContinuumParams prm;
  prm.geometry = Geometry::plane_strain;
  prm.kernel = KernelType::cubic_spline;
  test::LatticeBlock b = test::lattice_block(prm, 40, 40, 1.5);
  b.prm.alpha = b.prm.beta = 1.0;  // the paper's viscosity
  b.prm.balsara_failed = balsara_failed;
  const double rate = 1e5;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    b.ps.v[i] = Vec2(rate * b.ps.x[i][1], 0.0);
    b.ps.failed[i] = 1;
  }
  // Twice: Balsara's factor reads the velocity gradient of the last evaluation.
  continuum_rates(b.ps, b.nl, b.prm);
  continuum_rates(b.ps, b.nl, b.prm);
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if (test::lattice_interior(b, i)) {
      sum += b.ps.rho[i] * b.ps.de[i] / rate;
      ++n;
    }
  REQUIRE(n > 100);
  return sum / n;
}

}  // namespace

TEST_CASE("failed particles sheared at 1e5 1/s carry under 1 % of the viscous shear stress they did",
          "[unit][viscosity]") {
  // Without the switch (the paper's viscosity, as between intact particles) the linear term
  // acts as a shear viscosity ν ≈ α c h/8 (docs/perforation.md): τ ≈ ρ α c h γ̇/8 = 49 MPa here
  // (ρ 7850, c 5000 m/s, h 0.1 mm) were every pair to act; only approaching pairs do (Π_ij = 0
  // for v_ij·r_ij ≥ 0), half of them in simple shear, so ≈ 25 MPa. Checked to a factor of 2 of
  // that (the 1/8 is the continuum estimate's angular average, not the lattice's): measured
  // 23.0 MPa, so the test measures the stress the issue describes. With the switch, Balsara's f = |∇·v|/(|∇·v| +
  // |∇×v| + 1e-4 c/h) is 0 to round-off in simple shear (the lattice's ∇·v of a linear field
  // is exact), so only the quadratic term β μ²/ρ̄ is left: of order β μ/(α c) ≈ h γ̇/c = 0.2 %
  // of the linear term. The bound: under 1 %. Measured: 0.021 MPa, 0.09 %.
  const double before = viscous_shear_stress(false);
  const double after = viscous_shear_stress(true);
  const double estimate = 7850.0 * 1.0 * 5000.0 * 1e-4 * 1e5 / 8.0;
  INFO("viscous shear stress: " << before / 1e6 << " MPa without the switch (estimate " << estimate / 1e6
                                << " MPa), " << after / 1e6 << " MPa with it");
  CHECK(before > 0.25 * estimate);
  CHECK(before < 1.0 * estimate);
  CHECK(std::abs(after) < 0.01 * before);
}
