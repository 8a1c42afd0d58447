// Mie–Grüneisen equation of state with a linear Us–up Hugoniot reference (docs/method.md,
// "Equation of state").
//
//   μ = ρ/ρ0 − 1
//   μ ≥ 0: P = ρ0 C0² μ (1 + (1 − Γ0/2) μ) / (1 − (S − 1) μ)² + Γ0 ρ0 e
//   μ < 0: P = ρ0 C0² μ + Γ0 ρ0 e
// Inputs: ρ (kg/m³), e (J/kg). Outputs: P (Pa, compression-positive) and the isentropic bulk
// sound speed squared c² = (∂P/∂ρ)_e + (P/ρ²)(∂P/∂e)_ρ (m²/s²).
#pragma once

#include <cmath>

namespace csph {

struct MieGruneisen {
  double rho0, c0, s, gamma0;

  struct Result {
    double p;
    double c2;  // bulk part; the solver adds (4G/3)/ρ for the longitudinal speed
    bool valid; // false past the Hugoniot's singular compression μ = 1/(S − 1)
  };

  Result eval(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    const double k0 = rho0 * c0 * c0;
    const double dpde = gamma0 * rho0;
    double pc, dpdrho;
    bool valid = true;
    if (mu >= 0.0) {
      const double a = 1.0 - 0.5 * gamma0;
      const double den = 1.0 - (s - 1.0) * mu;
      if (den <= 0.05) valid = false;
      const double dd = den > 0.05 ? den : 0.05;
      const double num = mu * (1.0 + a * mu);
      pc = k0 * num / (dd * dd);
      const double dnum = 1.0 + 2.0 * a * mu;
      // d/dμ [num / den²] = (num' den + 2 (S−1) num) / den³
      dpdrho = k0 * (dnum * dd + 2.0 * (s - 1.0) * num) / (dd * dd * dd) / rho0;
    } else {
      pc = k0 * mu;
      dpdrho = c0 * c0;
    }
    const double p = pc + dpde * e;
    double c2 = dpdrho + p / (rho * rho) * dpde;
    if (!(c2 > 0.0)) c2 = 0.01 * c0 * c0;  // deep tension: keep a positive signal speed
    return {p, c2, valid};
  }
};

}  // namespace csph
