// Deviatoric stress update: Hooke's law with the Jaumann rate, and the von Mises radial return
// with power-law hardening σ_y = Y0 + A·ε̄pⁿ (docs/method.md, "Deviatoric stress"; paper §2.2) or
// the Johnson–Cook law (docs/method.md, "Johnson–Cook")
// σ_y = (A + B ε̄pⁿ)(1 + C ln ε̇*)(1 − T*ᵐ) (Johnson & Cook 1983, 7th Int. Symp. Ballistics,
// The Hague, pp. 541–547). One radial return serves both: it takes any hardening curve
// σ_y(ε̄p) with its slope; Johnson–Cook's rate and temperature factors are held at their
// values at the start of the step (explicit in ε̇* and T, implicit in ε̄p).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/types.h"

namespace csph {

// dS/dt = 2G (D − tr(D)/3 I) + Ω S − S Ω, with Ω_rz = w the only spin of a swirl-free state.
inline Sym4 jaumann_rate(const Sym4& S, const Sym4& D, double w, double G) {
  const double third = D.trace() / 3.0;
  Sym4 r;
  r.rr = 2.0 * G * (D.rr - third) + 2.0 * w * S.rz;
  r.zz = 2.0 * G * (D.zz - third) - 2.0 * w * S.rz;
  r.rz = 2.0 * G * D.rz + w * (S.zz - S.rr);
  r.tt = 2.0 * G * (D.tt - third);
  return r;
}

// Von Mises equivalent stress sqrt(3/2 S:S).
inline double von_mises(const Sym4& S) { return std::sqrt(1.5 * S.ddot(S)); }

struct PowerLawHardening {
  double Y0, A, n;
  double yield(double ep) const { return Y0 + (A > 0.0 && ep > 0.0 ? A * std::pow(ep, n) : 0.0); }
  // dσ_y/dε̄p; infinite at ε̄p = 0 for n < 1 (returned as +inf: the return then bisects).
  double slope(double ep) const {
    if (!(A > 0.0)) return 0.0;
    if (ep > 0.0) return A * n * std::pow(ep, n - 1.0);
    return n < 1.0 ? INFINITY : (n == 1.0 ? A : 0.0);
  }
  // Both at once, with one power: ε̄pⁿ = ε̄p · ε̄pⁿ⁻¹ (the radial return's Newton step needs both).
  void yield_and_slope(double ep, double& y, double& dy) const {
    if (!(A > 0.0) || !(ep > 0.0)) {
      y = Y0;
      dy = slope(ep);
      return;
    }
    const double t = std::pow(ep, n - 1.0);
    y = Y0 + A * t * ep;
    dy = A * n * t;
  }
};

// Johnson–Cook strength: σ_y = (A + B ε̄pⁿ)(1 + C ln ε̇*)(1 − T*ᵐ), with
// ε̇* = max(ε̇/ε̇0, 1) (no softening below the reference rate, as LS-DYNA's *MAT_015 and most
// hydrocodes floor it) and the homologous temperature T* = (T − T_room)/(T_melt − T_room)
// clamped to [0, 1] (melt: no strength left). Inputs: ε̄p, ε̇ (1/s), T (K). Pa.
// `power_rate`: the rate factor (1 + ε̇*)^C of the modified law Børvik et al. fitted to
// Weldox 460 E (Int. J. Solids Struct. 38 (2001) 6241), whose C is for that form.
struct JohnsonCook {
  double A = 0.0, B = 0.0, n = 1.0, C = 0.0, m = 1.0;
  double ref_rate = 1.0;                  // ε̇0, 1/s
  double T_room = 293.0, T_melt = 1e300;  // K
  bool power_rate = false;
  double rate_factor(double rate) const {
    const double r = rate / ref_rate;
    if (power_rate) return std::pow(1.0 + std::max(r, 0.0), C);  // 1 at rest: no floor needed
    return r > 1.0 ? 1.0 + C * std::log(r) : 1.0;
  }
  // T* clamped to [0, 1].
  double homologous(double T) const { return std::clamp((T - T_room) / (T_melt - T_room), 0.0, 1.0); }
  double thermal_factor(double T) const {
    const double ts = homologous(T);
    if (ts <= 0.0) return 1.0;
    if (ts >= 1.0) return 0.0;
    return 1.0 - std::pow(ts, m);
  }
  double yield(double ep, double rate, double T) const {
    return (A + (B > 0.0 && ep > 0.0 ? B * std::pow(ep, n) : 0.0)) * rate_factor(rate) * thermal_factor(T);
  }
  // The hardening curve at fixed rate and temperature, for the radial return.
  PowerLawHardening at(double rate, double T) const {
    const double f = rate_factor(rate) * thermal_factor(T);
    return {A * f, B * f, n};
  }
};

struct ReturnResult {
  double dep;          // plastic strain increment Δε ≥ 0
  bool yielded;
  int evaluations = 0;  // of the hardening curve in the iteration (its cost: a power each)
};

// Radial return: if σ_eq* > σ_y(ε̄p), solve f(Δε) = σ_eq* − 3GΔε − σ_y(ε̄p + Δε) = 0 for Δε ≥ 0
// by bisection safeguarded Newton (the slope A n ε̄p^{n−1} is infinite at ε̄p = 0 for n < 1),
// then scale S by σ_y/σ_eq*. f is strictly decreasing, f(0) > 0 and f(σ_eq*/3G) ≤ 0, so the
// bracket always holds a single root. A yield stress of zero (a melted Johnson–Cook particle)
// leaves S = 0 and Δε = σ_eq*/3G. Newton starts from the linearised return
// (σ_eq* − σ_y)/(3G + H) with H the slope at ε̄p (the step's overshoot is small, so it is close:
// a mean of 2.0 evaluations of the curve, one power each, where the bracket's midpoint took 4.1
// of two powers; tests/unit/material_test.cpp).
inline ReturnResult radial_return(Sym4& S, double& ep, double G, const PowerLawHardening& hl) {
  const double seq = von_mises(S);
  double sy0, h0;
  hl.yield_and_slope(ep, sy0, h0);
  if (seq <= sy0) return {0.0, false};
  double lo = 0.0, hi = seq / (3.0 * G);
  double d = std::isfinite(h0) ? (seq - sy0) / (3.0 * G + h0) : 0.5 * (lo + hi);
  if (!(d > lo && d < hi)) d = 0.5 * (lo + hi);
  int evaluations = 0;
  for (int it = 0; it < 200; ++it) {
    double y, dy;
    hl.yield_and_slope(ep + d, y, dy);
    ++evaluations;
    const double fd = seq - 3.0 * G * d - y;
    if (std::abs(fd) <= 1e-13 * seq || hi - lo <= 1e-15 * hi) break;
    if (fd > 0.0) lo = d; else hi = d;
    // Newton step where the derivative is finite; bisection otherwise or if it leaves the bracket.
    const double slope = -3.0 * G - dy;
    double next = std::isfinite(slope) ? d - fd / slope : lo - 1.0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    d = next;
  }
  const double dep = d;
  const double scale = hl.yield(ep + dep) / seq;
  S = scale * S;
  ep += dep;
  return {dep, true, evaluations};
}

// The equivalent (von Mises) strain rate of the deviatoric part of D: sqrt(2/3 D':D'), 1/s.
inline double equivalent_strain_rate(const Sym4& D) {
  const double third = D.trace() / 3.0;
  const double rr = D.rr - third, zz = D.zz - third, tt = D.tt - third;
  return std::sqrt(2.0 / 3.0 * (rr * rr + zz * zz + tt * tt + 2.0 * D.rz * D.rz));
}

}  // namespace csph
