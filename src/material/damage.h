// Johnson–Cook ductile damage (Johnson & Cook 1985, Eng. Fract. Mech. 21, 31–48):
//   D = Σ Δε̄p / ε_f,   ε_f = (D1 + D2 exp(D3 σ*)) (1 + D4 ln ε̇*) (1 + D5 T*),
// with σ* = σ_m/σ_eq the stress triaxiality (mean stress, tension-positive, over the von Mises
// stress), ε̇* = ε̇/ε̇0 and T* the homologous temperature. A particle fails at D ≥ 1 (D is held
// at 1 after). By default the damage does not soften the stress before failure (uncoupled, as in
// the 1985 paper and LS-DYNA's *MAT_015); `fracture.critical_damage` D_c > 0 couples it, the flow
// stress (1 − D_c·D) times the undamaged one, as Børvik et al. (2001) do (BodyModel::jcd_coupling,
// Simulation::hardening_of). Choices the 1985 paper leaves open are named options (docs/scene.md):
//   - ε̇* is floored at 1 in the log form, as the strength law's rate factor is
//     (JohnsonCook::rate_factor); the power form is 1 at rest and needs no floor;
//   - rate_form "log" is the paper's (1 + D4 ln ε̇*); "power" is (1 + ε̇*)^D4, the form Børvik
//     et al. (2001, Int. J. Solids Struct. 38, 6241) fitted to Weldox 460 E, whose constants
//     are for that form;
//   - ε_f is floored at min_failure_strain (LS-DYNA's EFMIN; 0 by default) and at 1e-12 so a
//     negative (D1 + D2 exp(D3 σ*)) at a very high triaxiality fails the particle at once rather
//     than growing D backwards;
//   - σ* may be capped (max_triaxiality): the 1985 fit rests on tests up to σ* ≈ 1.2, and
//     above it the exponential falls to D1, a spall-like failure strain, under the nearly
//     hydrostatic tension of reflected waves.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.h"
#include "material/strength.h"

namespace csph {

struct JohnsonCookDamage {
  double D1 = 0.0, D2 = 0.0, D3 = 0.0, D4 = 0.0, D5 = 0.0;
  double ref_rate = 1.0;      // ε̇0, 1/s
  bool power_rate = false;    // (1 + ε̇*)^D4 instead of 1 + D4 ln ε̇*
  double min_strain = 0.0;    // floor of ε_f
  double max_triaxiality = INFINITY;  // σ* above it is taken as it (the fit's range; default none)

  // T* in [0, 1] is the caller's (JohnsonCook::homologous; 0 without a temperature).
  double failure_strain(double triaxiality, double rate, double t_star) const {
    const double r = std::max(rate / ref_rate, 0.0);
    const double stress = D1 + D2 * std::exp(D3 * std::min(triaxiality, max_triaxiality));
    const double rate_term = power_rate ? std::pow(1.0 + r, D4) : 1.0 + D4 * std::log(std::max(r, 1.0));
    const double ef = stress * rate_term * (1.0 + D5 * t_star);
    return std::max({ef, min_strain, 1e-12});
  }
};

// σ* = σ_m / σ_eq with σ_m = −P (P compression-positive; S is traceless). 0 where σ_eq = 0
// (no plastic flow there, so no damage either).
inline double triaxiality(double pressure, const Sym4& S) {
  const double seq = von_mises(S);
  return seq > 0.0 ? -pressure / seq : 0.0;
}

}  // namespace csph
