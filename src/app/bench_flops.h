// Floating-point operations of the continuum pair loops, counted by hand from the code, for
// `csph bench --roofline` (flops a pair, GFLOP/s, share of the measured peak). THE ONE PLACE
// to update when a loop changes: recount the lines that changed by the rules below and change
// the number here (and, if a branch condition changed, perf::count_pairs).
//
// How the operations were counted (loops as of the commit that added this file):
//  - +, −, ×, ÷ and sqrt count 1 each; a·b + c counts 2 whether or not the compiler fuses it
//    (the portable build has no FMA instructions; the peak's FMA counts 2 as well);
//  - exp counts kExp = 20: glibc's exp (sysdeps/ieee754/dbl-64/e_exp.c: range reduction with
//    a table of 2^(k/128), a degree-5 polynomial, the scaling) does 10 multiplies and 10 adds;
//  - not counted: negation, comparisons, min/max, int↔double conversions, loads and stores;
//  - an expression of loop invariants only (h, π, α, β, the kernel's norm, 2·r_i) counts 0
//    (computed once, outside the pair); the same subexpression written twice counts once (the
//    compiler merges identical operations: ri·q1 in b_ij and in B_rr, uz_ij·dz in v·d and B_zz);
//  - in plane strain q1 = q2 = 1 are constants: x·1 is dropped (exact, GCC folds it), so
//    a_ij = b_ij = dr and the terms built of them merge; x·0 (the hoop terms) is kept (not exact
//    for NaN/∞, GCC keeps it);
//  - the kernel value W is not used by the rates loops: dead, not counted (only g is);
//  - cubic spline g: the q ≥ 1 branch (three quarters of the support's area), 6; q < 1 costs 5;
//  - Wendland C2 g: sqrt, q = d/h, u = 1 − q/2, σ5u³/h²: 8.
// Per loop, in `entry` the distance test every list entry pays (the skin's too), in `pair`
// a pair within reach with its kernel evaluation (the ring kernel's Bessel functions apart,
// below), in `viscous` what an approaching pair adds when the viscosity is on, in `correction`
// what kernel.gradient_correction "normalized" adds a pair, in `axis` the ring kernel's
// axis_correction, `image*` the area-weighted loop's axis images, `particle` the loop's
// per-particle pre-pass and epilogue (default path; the correction's 2×2 solves, about 30,
// not counted). The Jaumann rate, in the continuum phase's time but no pair loop, is not
// counted: the GFLOP/s are those of the pair loop.
//
// Ring kernel (continuum.cpp rates_loop with GaussianRing), per pair 105 (85 + kExp):
//   kernel 27 (x = 2r_i·r_j/h² 2; W = exp(−d²/h²)·Ĩ0/norm 1+20+1+1; g = 2W/h² 2),
//   q± 4, a b 4, uz_ij 1, g·m 1, v·d 4, a_r 17, a_z 9, B_rr 5, B_rz 3, B_zr 1, B_tt 2, g·m/ρ 1,
//   L 10, G 10, e_vis 6; entry 5 (dr, dz, d²); viscous 13 (μ 3, c̄ 2, ρ̄ 2, Π 6);
//   correction 24; axis 11; particle 26 (σ/ρ² 9; dρ 3, de 10, D 2, spin 2).
//   Bessel (kernel/bessel.cpp scaled): table 38 (u, t 2; weights 15; 3×4-point sums 21);
//   asymptotic series of T terms: 6T + 6 (t = 1/(8x) 1, three Horner sums 6T, √(2πx) 2, ratios 3).
// Area-weighted (continuum_area.cpp area_rates_loop), Wendland C2, per pair 47:
//   g 8, g·m g·A 2, u_ij 2, v·d 3, τ_rz 1, a_r 7, a_z 7, L 10, G 2, S_r 2, e_vis 3;
//   entry 14 (dz 1, s/η six products 6, dr d² 4, r_i + r_j and d'² 3);
//   viscous 16 (as the ring kernel's 13, and ÷ π(r̃_i + r̃_j) 3); correction 7 (M 8, less the
//   g·A·dr it shares with S_r); image 42 (g 8, g·m g·A 2, a_r 7, u' 2, v·d' 3, the viscous
//   force and heating 6, L 10, G S_r 4), image viscous 16, image correction 7;
//   particle 35 (r̃, 1/η, s, A 13; κ 2, L_θθ 1, a_r 2, dρ 3, de 10, D 2, spin 2).
//   Cubic spline: g 6, so pair 45, image 40.
// Plane strain (continuum.cpp rates_loop with PlaneKernel), Wendland C2 per pair 69:
//   g 8, uz_ij 1, g·m 1, v·d 4, a_r 14, a_z 9, B_rr 3, B_rz 1, B_zr 1, B_tt 2, g·m/ρ 1, L 10,
//   G 10, e_vis 4; entry 5; viscous 13; correction 24 (the ring kernel's, an upper bound);
//   particle 26. Cubic spline: 67.
#pragma once

#include "perf/roofline.h"
#include "physics/continuum.h"

namespace csph::bench_flops {

inline constexpr double kExp = 20.0;             // one exp, see above
inline constexpr double kBesselTable = 38.0;     // bessel::scaled on the table
inline constexpr double kBesselPerTerm = 6.0;    // its asymptotic series: 6 a term ...
inline constexpr double kBesselAsymptotic = 6.0; // ... and 6 more

struct LoopFlops {
  const char* loop;
  double entry, pair, viscous, correction, axis, image, image_viscous, image_correction, particle;
};

// clang-format off
//                                 loop                           entry pair visc corr axis image ivisc icorr particle
inline constexpr LoopFlops kRing        {"ring kernel",                     5, 85 + kExp, 13,  24,  11,    0,    0,    0,  26};
inline constexpr LoopFlops kAreaWendland{"area-weighted wendland_c2",      14,  47,  16,   7,   0,   42,   16,    7,  35};
inline constexpr LoopFlops kAreaCubic   {"area-weighted cubic_spline",     14,  45,  16,   7,   0,   40,   16,    7,  35};
inline constexpr LoopFlops kPlaneWendland{"plane strain wendland_c2",       5,  69,  13,  24,   0,    0,    0,    0,  26};
inline constexpr LoopFlops kPlaneCubic  {"plane strain cubic_spline",       5,  67,  13,  24,   0,    0,    0,    0,  26};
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
  return f.entry * double(c.entries) + (f.pair + corr * f.correction + axis * f.axis) * double(c.pairs) +
         f.viscous * double(c.approaching) + (f.image + corr * f.image_correction) * double(c.images) +
         f.image_viscous * double(c.images_approaching) + f.particle * double(c.particles) +
         (&f == &kRing ? kBesselTable * double(c.pairs - c.bessel_asymptotic) +
                             kBesselPerTerm * double(c.bessel_terms) + kBesselAsymptotic * double(c.bessel_asymptotic)
                       : 0.0);
}

}  // namespace csph::bench_flops
