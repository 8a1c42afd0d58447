// The grid convergence index of three runs (convergence.h).
#include "run/convergence.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace csph {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The fixed-point iteration stops when p moves by at most this (relative to max(1, p)), or
// after kMaxIterations; an order past kOverflowOrder is out of range anyway (and r^p would
// overflow for p in the hundreds).
constexpr double kIterationTolerance = 1e-14;
constexpr int kMaxIterations = 1000;
constexpr double kOverflowOrder = 100.0;

}  // namespace

GridConvergence grid_convergence(std::array<GridValue, 3> runs) {
  for (const auto& g : runs) {
    if (!(std::isfinite(g.h) && g.h > 0.0))
      throw std::invalid_argument("grid convergence: the spacing h must be a finite number > 0, got " + num(g.h));
    if (!std::isfinite(g.value))
      throw std::invalid_argument("grid convergence: the value at h = " + num(g.h) + " is not finite");
  }
  std::sort(runs.begin(), runs.end(), [](const GridValue& a, const GridValue& b) { return a.h < b.h; });
  if (runs[0].h == runs[1].h || runs[1].h == runs[2].h)
    throw std::invalid_argument("grid convergence: three different spacings are needed, got h = " + num(runs[0].h) +
                                ", " + num(runs[1].h) + ", " + num(runs[2].h));

  GridConvergence c;
  c.h1 = runs[0].h, c.h2 = runs[1].h, c.h3 = runs[2].h;
  c.f1 = runs[0].value, c.f2 = runs[1].value, c.f3 = runs[2].value;
  c.r21 = c.h2 / c.h1;
  c.r32 = c.h3 / c.h2;
  const double e21 = c.f2 - c.f1, e32 = c.f3 - c.f2;
  const double scale = std::max({std::abs(c.f1), std::abs(c.f2), std::abs(c.f3)});
  const bool zero21 = std::abs(e21) <= kRoundOffRelative * scale, zero32 = std::abs(e32) <= kRoundOffRelative * scale;
  if (zero21 && zero32) {
    c.verdict = "not converged: no difference between the three runs (at round-off), the order cannot be measured";
    return c;
  }
  if (zero21 || zero32) {
    c.verdict = std::string("not converged: the ") + (zero21 ? "finer" : "coarser") +
                " pair of runs differ only at round-off, the order cannot be measured";
    return c;
  }
  if ((e21 > 0) != (e32 > 0)) {
    c.verdict = "not converged: oscillatory (the differences f2 - f1 and f3 - f2 differ in sign)";
    return c;
  }

  // s = +1 from here on (monotone). q(p) = ln((r21^p − 1)/(r32^p − 1)), 0 for r21 = r32.
  const double lr21 = std::log(c.r21), ln_ratio = std::log(std::abs(e32 / e21));
  const auto next = [&](double p) {
    const double q = std::log((std::pow(c.r21, p) - 1.0) / (std::pow(c.r32, p) - 1.0));
    return std::abs(ln_ratio + q) / lr21;
  };
  double p = std::abs(ln_ratio) / lr21;  // the constant-ratio order: the first iterate
  if (!(p > 0.0) && c.r21 != c.r32) p = 1.0;  // q(0) is 0/0: start the iteration at 1 instead
  bool settled = c.r21 == c.r32;  // constant ratio: q = 0, p is exact already
  for (int it = 0; !settled && it < kMaxIterations; ++it) {
    const double pn = next(p);
    c.iterations = it + 1;
    if (!std::isfinite(pn) || pn <= 0.0 || pn > kOverflowOrder) {
      p = pn;
      settled = true;
      break;
    }
    settled = std::abs(pn - p) <= kIterationTolerance * std::max(1.0, pn);
    p = pn;
  }
  if (!settled) {
    c.observed_order = p;
    c.verdict = "not converged: the iteration for the observed order did not settle in " +
                std::to_string(kMaxIterations) + " steps (last p = " + num(p) + ")";
    return c;
  }
  if (!std::isfinite(p)) {
    c.verdict = "not converged: the observed order is not finite";
    return c;
  }
  c.observed_order = p;
  if (p < kMinObservedOrder || p > kMaxObservedOrder) {
    c.verdict = "not converged: observed order " + num(p) + " outside [" + num(kMinObservedOrder) + ", " +
                num(kMaxObservedOrder) + "]";
    return c;
  }
  const double rp = std::pow(c.r21, p);
  c.extrapolated = (rp * c.f1 - c.f2) / (rp - 1.0);
  c.converged = true;
  if (c.f1 == 0.0) {
    c.verdict = "converged (f1 = 0: no relative GCI)";
  } else {
    c.gci_fine = 1.25 * std::abs((c.f1 - c.f2) / c.f1) / (rp - 1.0);
    c.verdict = "converged";
  }
  return c;
}

}  // namespace csph
