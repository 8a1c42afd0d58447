// The time step's collapse (run health): a CFL step below a tenth of the median of the steps
// before it. The driver (run/driver.cpp) feeds it every CFL step and, on a new worst collapse,
// records what set the step — the criterion, the particle, its body, where, whether it had
// failed — into summary.json time_step.collapse, with a warning.
#pragma once

#include <algorithm>
#include <array>

namespace csph {

struct DtWatch {
  static constexpr int kWindow = 64;       // steps the running median is over
  static constexpr double kFactor = 10.0;  // a step this many times below the median has collapsed
  std::array<double, kWindow> ring{};
  int count = 0;
  double worst_ratio = 0.0;   // median / dt at the worst collapse so far (0: none)
  double worst_median = 0.0;  // the median then
  // The step just taken; true when it is a new worst collapse. The median needs half a window.
  bool add(double dt) {
    bool collapsed = false;
    if (count >= kWindow / 2) {
      std::array<double, kWindow> w = ring;
      const int n = std::min(count, kWindow);
      std::nth_element(w.begin(), w.begin() + n / 2, w.begin() + n);
      const double median = w[n / 2];
      const double ratio = median / dt;
      if (ratio > kFactor && ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_median = median;
        collapsed = true;
      }
    }
    ring[count % kWindow] = dt;
    ++count;
    return collapsed;
  }
};

}  // namespace csph
