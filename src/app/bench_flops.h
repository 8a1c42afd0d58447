// Floating-point operations of the continuum pair loops, counted by hand from the code, for
// `csph bench --roofline` (flops a pair, GFLOP/s, share of the measured peak). THE ONE PLACE
// to update when a loop changes: recount the lines that changed by the rules below and change
// the number here (and, if a branch condition changed, perf::count_pairs).
//
// How the operations were counted (the vectorised loops of src/physics/pair_kernels_impl.h,
// which every axisymmetric scene runs; the plane-strain loop of continuum.cpp):
//  - +, −, ×, ÷ and sqrt count 1 each; a·b + c counts 2 whether or not the compiler fuses it
//    (the portable build has no FMA instructions; the peak's FMA counts 2 as well);
//  - not counted: negation, comparisons, selects, min/max, int↔double conversions, the integer
//    work of exp_neg's scaling, loads and stores;
//  - an expression of loop invariants only (h, π, α, β, the kernel's norm, 2·r_i) counts 0
//    (computed once, outside the pair); the same subexpression written twice counts once;
//  - only the pairs within reach count: the padding lanes of a row's last block of 8 (weight 0)
//    are work the loop does and the count leaves out, as the skin's entries beyond the distance
//    test;
//  - the vectorised loops evaluate the viscosity on every pair and select it for the
//    approaching ones (`viscous_every`); the plane-strain loop only on approaching pairs.
// Per loop, in `entry` what every list entry pays (the row's compaction: dr, dz, d²), in `pair`
// a pair within reach with its kernel evaluation (the ring kernel's Bessel functions apart,
// below), `viscous_every` / `viscous` what the viscosity adds (a pair / an approaching pair), in
// `correction` what kernel.gradient_correction "normalized" adds a pair, in `axis` the ring
// kernel's axis_correction, `image*` the area-weighted loop's axis images, `particle` the
// per-particle preparation (the fields as arrays, σ/ρ² or s, 1/η, A) and epilogue (the 2×2 solves
// of the correction, about 30, not counted). The Jaumann rate, in the continuum phase's time but
// no pair loop, is not counted: the GFLOP/s are those of the pair loop.
//
// Ring kernel (pair_kernels_impl.h ring_row), per pair 134:
//   r_j 1, x = 2r_i·r_j/h² 2, e^{-d²/h²} 35 (−d²/h² 1, rounding 2+1, Cody–Waite 4, degree-13
//   Horner 26, scaling 1), W = e·Ĩ0·norm·weight 3, g = 2W/h² 1, q± 4, a b 4, uz_ij 1, g·m 1,
//   v·d 4, a_r 17, a_z 9, B_rr 5, B_rz 3, B_zr 1, B_tt 2, g·m/ρ 1, L 10, G 10, e_vis 6, the
//   rest of the viscosity is below; entry 5; viscous_every 14 (μ 3, c̄ 2, ρ̄ 2, Π 6, μ_max·weight
//   1); correction 24; axis 11; particle 27 (1/ρ, σ/ρ² 10; dρ 3, de 10, D 2, spin 2).
//   Bessel: near (x < 32, the table) 17 (u, s 2; two 3-FMA Horner sums 12; q1 = x·(q1/x) 1;
//   q2 = 1 − 2q1/x 2); far (the series) 57 (1/x, t 2; two 12-FMA Horner sums 48; q1 = s1/s0 1;
//   √ 2; Ĩ0 1; q2 3).
// Area-weighted (pair_kernels_impl.h area_row), Wendland C2, per pair 47:
//   g 8 (√, ·1/h, u 2, σ5u³ 3, ·weight 1), g·m g·A 2, s_i/η_j and s_j/η_i 6, u_ij 2, τ_rz 1,
//   a_r 7, a_z 7, G 2, L 10, S_r 2; entry 5; viscous_every 25 (v·d 3, μ 3, c̄ 2, ρ̄ 2, Π 5,
//   ÷ π(r̃_i + r̃_j) 3, μ_max 1, e_vis 6); correction 7; image 45 (g 8, g·m g·A 2, s/η 6, u' 2,
//   a_r 9, G 2, L 10, S_r 2, and 4 of the viscosity's heating), image viscous 23, image
//   correction 7; particle 35 (r̃, 1/η, s, A 13; κ 2, L_θθ 1, a_r 2, dρ 3, de 10, D 2, spin 2).
//   Cubic spline: g 11 (both branches are computed, then selected), so pair 50, image 48.
// Plane strain (continuum.cpp rates_loop with PlaneKernel), Wendland C2 per pair 69:
//   g 8, uz_ij 1, g·m 1, v·d 4, a_r 14, a_z 9, B_rr 3, B_rz 1, B_zr 1, B_tt 2, g·m/ρ 1, L 10,
//   G 10, e_vis 4; entry 5; viscous 13 (approaching pairs only); correction 24 (the ring
//   kernel's, an upper bound); particle 26. Cubic spline: 67.
#pragma once

#include "perf/roofline.h"
#include "physics/continuum.h"

namespace csph::bench_flops {

inline constexpr double kBesselNear = 17.0;  // the ring kernel's Bessel functions, x < 32: the table
inline constexpr double kBesselFar = 57.0;   // x ≥ 32: the asymptotic series

struct LoopFlops {
  const char* loop;
  double entry, pair, viscous_every, viscous, correction, axis, image, image_viscous, image_correction, particle;
};

// clang-format off
//                                 loop                         entry pair vevery visc corr axis image ivisc icorr particle
inline constexpr LoopFlops kRing        {"ring kernel",                  5, 134,  14,   0,  24,  11,    0,    0,    0,  27};
inline constexpr LoopFlops kAreaWendland{"area-weighted wendland_c2",    5,  47,  25,   0,   7,   0,   45,   23,    7,  35};
inline constexpr LoopFlops kAreaCubic   {"area-weighted cubic_spline",   5,  50,  25,   0,   7,   0,   48,   23,    7,  35};
inline constexpr LoopFlops kPlaneWendland{"plane strain wendland_c2",    5,  69,   0,  13,  24,   0,    0,    0,    0,  26};
inline constexpr LoopFlops kPlaneCubic  {"plane strain cubic_spline",    5,  67,   0,  13,  24,   0,    0,    0,    0,  26};
// clang-format on

inline const LoopFlops& loop_of(const ContinuumParams& prm) {
  if (area_weighted(prm)) return prm.kernel == KernelType::wendland_c2 ? kAreaWendland : kAreaCubic;
  if (prm.geometry == Geometry::axisymmetric) return kRing;
  return prm.kernel == KernelType::wendland_c2 ? kPlaneWendland : kPlaneCubic;
}

// Operations of one evaluation of the loop over the counted work.
inline double loop_flops(const ContinuumParams& prm, const perf::PairCounts& c) {
  const LoopFlops& f = loop_of(prm);
  const double corr = prm.correct_gradient ? 1.0 : 0.0;
  const double axis = prm.axis_correction && &f == &kRing ? 1.0 : 0.0;
  const double visc = prm.alpha > 0.0 || prm.beta > 0.0 ? 1.0 : 0.0;
  return f.entry * double(c.entries) +
         (f.pair + corr * f.correction + axis * f.axis + visc * f.viscous_every) * double(c.pairs) +
         f.viscous * double(c.approaching) +
         (f.image + corr * f.image_correction + visc * f.image_viscous) * double(c.images) +
         f.particle * double(c.particles) +
         (&f == &kRing ? kBesselNear * double(c.pairs - c.bessel_far) + kBesselFar * double(c.bessel_far) : 0.0);
}

}  // namespace csph::bench_flops
