// rod_theory: 1D elastic-wave theory of two equal rods in symmetric impact, at a rod's
// mid-length (validation.md, "Rod impact"). Solver-free and header-only, for plots and tests.
//
// Two rods of length L and bar speed c = sqrt(E/ρ0) meet at t = 0, each at speed v toward the
// other. The compression wave from the interface reaches the mid-length at L/(2c), the free
// end at L/c, and its reflection (unloading) the mid-length again at 3L/(2c):
//   velocity  +v (the rod's initial direction) until L/(2c), 0 until 3L/(2c), then −v;
//   stress    0 until L/(2c), −ρ0·c·v (compressive) until 3L/(2c), then 0.
// At a distance s from the impact face (0 ≤ s ≤ L) the front arrives at s/c and the unloading
// at (2L − s)/c. The contact ends at 2L/c, when the rods separate with their velocities
// reversed; a rod's mean velocity falls linearly (constant contact force ρ0·c·v·A) from its
// initial +v to −v over [0, 2L/c].
#pragma once

#include <cmath>

namespace csph::render::rod1d {

struct RodImpact {
  double length_m = 0.0;          // L, of each rod
  double bar_speed_mps = 0.0;     // c = sqrt(E/ρ0)
  double density_kgpm3 = 0.0;     // ρ0
  double impact_speed_mps = 0.0;  // v > 0, each rod's speed toward the other
  double direction = 1.0;         // +1 or −1: sign of this rod's initial axial velocity
};

// Bar wave speed sqrt(E/ρ0), m/s.
inline double bar_speed(double youngs_modulus_pa, double density_kgpm3) {
  return std::sqrt(youngs_modulus_pa / density_kgpm3);
}

// Time the compression front reaches the mid-length, L/(2c), s.
inline double arrival_time(const RodImpact& r) { return 0.5 * r.length_m / r.bar_speed_mps; }
// Time the unloading wave reflected from the free end reaches the mid-length, 3L/(2c), s.
inline double release_time(const RodImpact& r) { return 1.5 * r.length_m / r.bar_speed_mps; }
// Contact duration 2L/c, s.
inline double contact_time(const RodImpact& r) { return 2.0 * r.length_m / r.bar_speed_mps; }

// Axial velocity at distance s (m) from the impact face at time t, m/s.
inline double velocity_at(const RodImpact& r, double s, double t) {
  if (t < s / r.bar_speed_mps) return r.direction * r.impact_speed_mps;
  if (t < (2.0 * r.length_m - s) / r.bar_speed_mps) return 0.0;
  return -r.direction * r.impact_speed_mps;
}

// Axial stress at distance s (m) from the impact face at time t, Pa (negative = compression).
inline double axial_stress_at(const RodImpact& r, double s, double t) {
  if (t < s / r.bar_speed_mps || t >= (2.0 * r.length_m - s) / r.bar_speed_mps) return 0.0;
  return -r.density_kgpm3 * r.bar_speed_mps * r.impact_speed_mps;
}

// Axial velocity at the rod's mid-length at time t, m/s.
inline double mid_velocity(const RodImpact& r, double t) { return velocity_at(r, 0.5 * r.length_m, t); }

// Axial stress at the rod's mid-length at time t, Pa (negative = compression).
inline double mid_axial_stress(const RodImpact& r, double t) {
  return axial_stress_at(r, 0.5 * r.length_m, t);
}

// Mean axial velocity of the rod at time t, m/s: +v before the impact, linear to −v at 2L/c
// (the end of contact), then −v.
inline double mean_velocity(const RodImpact& r, double t) {
  const double v = r.direction * r.impact_speed_mps;
  if (t <= 0.0) return v;
  if (t >= contact_time(r)) return -v;
  return v * (1.0 - 2.0 * t / contact_time(r));
}

}  // namespace csph::render::rod1d
