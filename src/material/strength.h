// Deviatoric stress update: Hooke's law with the Jaumann rate, and the von Mises radial return
// with power-law hardening σ_y = Y0 + A·ε̄pⁿ (method.md §2; paper §2.2).
#pragma once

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
};

struct ReturnResult {
  double dep;       // plastic strain increment Δε ≥ 0
  bool yielded;
};

// Radial return: if σ_eq* > σ_y(ε̄p), solve f(Δε) = σ_eq* − 3GΔε − σ_y(ε̄p + Δε) = 0 for Δε ≥ 0
// by bisection safeguarded Newton (the slope A n ε̄p^{n−1} is infinite at ε̄p = 0 for n < 1),
// then scale S by σ_y/σ_eq*. f is strictly decreasing, f(0) > 0 and f(σ_eq*/3G) ≤ 0, so the
// bracket always holds a single root.
inline ReturnResult radial_return(Sym4& S, double& ep, double G, const PowerLawHardening& hl) {
  const double seq = von_mises(S);
  const double sy0 = hl.yield(ep);
  if (seq <= sy0) return {0.0, false};
  auto f = [&](double d) { return seq - 3.0 * G * d - hl.yield(ep + d); };
  double lo = 0.0, hi = seq / (3.0 * G);
  double d = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double fd = f(d);
    if (std::abs(fd) <= 1e-13 * seq || hi - lo <= 1e-15 * hi) break;
    if (fd > 0.0) lo = d; else hi = d;
    // Newton step where the derivative is finite; bisection otherwise or if it leaves the bracket.
    const double epd = ep + d;
    double slope = -3.0 * G;
    if (hl.A > 0.0 && epd > 0.0) slope -= hl.A * hl.n * std::pow(epd, hl.n - 1.0);
    double next = d - fd / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    d = next;
  }
  const double dep = d;
  const double scale = hl.yield(ep + dep) / seq;
  S = scale * S;
  ep += dep;
  return {dep, true};
}

}  // namespace csph
