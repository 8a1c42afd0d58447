// Benchmark support (csph bench --roofline, --scaling): the machine's floating-point peak
// measured by FMA loops, the continuum pair loop's pairs counted at a state, and the
// least-squares power-law fit of the scaling benchmark. The operations a pair costs are in
// src/app/bench_flops.h.
#pragma once

#include <string>
#include <vector>

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "physics/continuum.h"

namespace csph::perf {

// Peak double-precision rate, GFLOP/s, of `threads` threads each running its own loop of
// independent multiply-add chains (throughput-bound, not latency-bound): the portable build's
// scalar code (separate multiply and add, as the solver is compiled) and, where the CPU has
// them, AVX2+FMA and AVX-512F fused multiply-adds (an FMA counted as 2 operations). 0 where
// the CPU lacks the instructions. Best of `repeats` runs of about `seconds` each.
struct Peak {
  int threads = 1;
  double scalar = 0.0, avx2 = 0.0, avx512 = 0.0;
  double widest() const { return avx512 > 0.0 ? avx512 : avx2 > 0.0 ? avx2 : scalar; }
  const char* widest_name() const { return avx512 > 0.0 ? "avx512f" : avx2 > 0.0 ? "avx2+fma" : "scalar"; }
};
Peak measure_peak(int threads, double seconds = 0.05, int repeats = 3);

// The continuum pair loop's work at a state, as the loop of the parameters' formulation
// (continuum.cpp, continuum_area.cpp) would do it over this list and these particles. The
// branch conditions copy the loops': keep them in step when the loops change. After a step the
// positions are those its rates were evaluated at; the velocities are the end-of-step ones (the
// loop saw the predicted ones), which only the approaching count reads.
struct PairCounts {
  long particles = 0;
  long entries = 0;      // list entries the loop visits (the Verlet skin's included)
  long pairs = 0;        // entries within the kernel's reach: the pair work (ring kernel: i's own
                         // ring included; area-weighted: j ≠ i, the axis images apart)
  long approaching = 0;  // of `pairs`, those the viscosity is evaluated for (v_ij·x_ij < 0; 0
                         // when the viscosity is off)
  long images = 0, images_approaching = 0;  // area-weighted: axis images within reach
  long bessel_far = 0;                      // ring kernel: pairs with 2 r_i r_j/h² ≥ 32 (the far series)
  PairCounts& operator+=(const PairCounts& o);
};
PairCounts count_pairs(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm);

// y = a·x^b by least squares of log y against log x (points with x, y > 0).
struct PowerFit {
  double exponent = 0.0, prefactor = 0.0;
  int points = 0;
};
PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

// Resident set size now, bytes (from /proc/self/statm; 0 where unknown).
double resident_bytes();

}  // namespace csph::perf
