// Grid convergence of one result over three resolutions: Roache's grid convergence index (GCI)
// by the procedure of Celik, Ghia, Roache, Freitas, Coleman and Raad, "Procedure for estimation
// and reporting of uncertainty due to discretization in CFD applications", J. Fluids Eng. 130
// (2008) 078001. With h1 < h2 < h3 (1 the finest), r21 = h2/h1, r32 = h3/h2, e21 = f2 − f1,
// e32 = f3 − f2 and s = sign(e32/e21), the observed order p solves
//
//   p = |ln|e32/e21| + q(p)| / ln r21,   q(p) = ln((r21^p − s)/(r32^p − s))
//
// by fixed-point iteration (q = 0 for a constant ratio r21 = r32); then the Richardson-
// extrapolated value f_ext = (r21^p f1 − f2)/(r21^p − 1) and the fine-grid index
// GCI_fine = 1.25 |(f1 − f2)/f1| / (r21^p − 1), relative to f1 (Celik et al., Eqs. 4–6 and 9).
// No I/O: `csph study` (src/app/study.cpp) writes DIR/convergence.csv from it.
#pragma once

#include <array>
#include <cmath>
#include <string>

namespace csph {

// The observed order outside [kMinObservedOrder, kMaxObservedOrder] is not taken as measured:
// below 0.5 the values are barely moving with h (or the finest runs are outside the asymptotic
// range), above 8 the three values agree to a degree no SPH discretisation of order ≤ 2 would
// give (the differences are then noise, or a cancellation). Either way the extrapolation and
// the GCI would be meaningless numbers, so the verdict is "not converged".
inline constexpr double kMinObservedOrder = 0.5;
inline constexpr double kMaxObservedOrder = 8.0;
// A difference of at most kRoundOffRelative × max(|f1|, |f2|, |f3|) counts as zero (round-off:
// study.csv carries 17 significant digits, the solver's sums are accurate to ~1e-15).
inline constexpr double kRoundOffRelative = 1e-12;

// One run: its spacing h (> 0) and the value of the result.
struct GridValue {
  double h = 0.0;
  double value = 0.0;
};

struct GridConvergence {
  // The three runs sorted by h: 1 the finest (smallest h), 3 the coarsest.
  double h1 = NAN, h2 = NAN, h3 = NAN;
  double f1 = NAN, f2 = NAN, f3 = NAN;
  double r21 = NAN, r32 = NAN;
  // The observed order: NaN when it cannot be computed (oscillatory, differences at round-off);
  // set, but with converged false, when it lies outside [kMinObservedOrder, kMaxObservedOrder].
  double observed_order = NAN;
  double extrapolated = NAN;  // f_ext; NaN unless converged
  double gci_fine = NAN;      // relative (0.02 = 2 %); NaN unless converged, and when f1 = 0
  int iterations = 0;         // of the fixed-point iteration
  bool converged = false;
  // "converged", or "not converged: <why>" — oscillatory (the differences change sign), no
  // difference (both differences at round-off: the order cannot be measured, so three equal
  // values are reported "not converged", not "converged with zero error"), one difference at
  // round-off, the order outside its bounds, or the iteration not settling. A converged result
  // with f1 = 0 says "converged (f1 = 0: no relative GCI)".
  std::string verdict;
};

// The grid convergence of the three runs (any order; sorted here by h). Throws
// std::invalid_argument for an h that is not finite and > 0, two equal h, or a value that is
// not finite.
GridConvergence grid_convergence(std::array<GridValue, 3> runs);

}  // namespace csph
