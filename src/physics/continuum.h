// The SPH continuum equations: continuity, momentum, energy and the velocity gradient, in one
// fused pair loop, with the Monaghan–Gingold artificial viscosity.
//
// Axisymmetric: the Petschek–Libersky ring-kernel form (paper Eqs. 3–6, rebuilt in docs/method.md,
// "Ring kernel" to "Velocity gradient and its correction"), including each ring's self term (the
// other points of its own ring). Plane strain: the same loop with the cubic B-spline and every hoop
// average set to 1 (I1/I0 = I2/I0 = 1), which turns each ring term into its Cartesian counterpart
// and drops the hoop terms.
//
// With a compact kernel (kernel.type "cubic_spline" | "wendland_c2") the axisymmetric case
// uses instead the area-weighted formulation of continuum_area.cpp (2D kernel in (r, z),
// explicit hoop terms; docs/method.md, "Area-weighted formulation"): see that file's header.
//
// Stress is compression-positive inside these sums (σ = P I − S, the paper's convention).
// Inputs per particle: x, v, m, ρ, P, c, S; outputs: dv/dt, dρ/dt, de/dt, D, Ω_rz, max |μ_ij|.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/particles.h"
#include "core/geometry.h"
#include "neighbor/cell_list.h"
#include "physics/pair_kernels.h"

namespace csph {

// The smoothing kernel (scene key kernel.type). gaussian_ring: axisymmetric only.
enum class KernelType { gaussian_ring, cubic_spline, wendland_c2 };
KernelType kernel_type_from_name(const std::string& name);  // throws std::invalid_argument
const char* to_string(KernelType k);

struct ContinuumParams {
  Geometry geometry = Geometry::axisymmetric;
  KernelType kernel = KernelType::gaussian_ring;  // plane strain: a compact one
  double h = 0.0;
  double cutoff = 2.0;          // Gaussian cut-off in units of h (the compact kernels' is 2)
  double alpha = 1.0, beta = 1.0;  // artificial viscosity
  bool energy = true;           // integrate the energy equation
  // Velocity-gradient correction (kernel.gradient_correction): false = the paper's plain sums;
  // true = each particle's in-plane gradient is multiplied by the inverse of its kernel moment
  // matrix M_cb = Σ_j V_j g (x_c)_ij (a_ij, z_ij)_b (Randles & Libersky 1996), so linear
  // velocity fields give exact strain rates at free surfaces and with a truncated kernel. The
  // momentum and energy equations keep their conservative form.
  bool correct_gradient = false;
  // Ring kernel only (kernel.axis_correction "uniform_stress"): near the axis the ring-lattice
  // sums of the radial momentum do not balance a uniform stress (3 % of P/(ρ d0) on the first
  // rows). The radial acceleration a uniform stress equal to particle i's own would give is
  // subtracted, with weight 1 within cutoff·h of the axis falling linearly to 0 at 2·cutoff·h
  // (zeroth-order consistency there; radial momentum has no conservation law in axisymmetry, the
  // axial equation is untouched), and its power is returned to e, so energy stays exact.
  bool axis_correction = false;
  // Viscosity shear correction (viscosity.shear_correction "balsara"; Balsara 1995, J. Comput.
  // Phys. 121, 357): the linear term of Π_ij, −α c̄ μ/ρ̄, takes c̄ = (c_i f_i + c_j f_j)/2 with
  // f = |∇·v| / (|∇·v| + |∇×v| + 1e-4 c/h) from each particle's velocity gradient of the last
  // evaluation (D, spin). The pair loops read c nowhere else, so they are fed c·f for c and the
  // switch costs nothing when off. f → 1 in compression and shocks, → 0 in shear, rotation and
  // isochoric (plastic) flow, where the linear term acts as a spurious shear viscosity
  // ν ≈ α c h/8 (docs/perforation.md). The quadratic term β μ²/ρ̄ is kept whole: it acts where
  // pairs close at a fair fraction of c and keeps particles from interpenetrating there. The
  // linear term also damps the particles' noise in plastic flow: without it a bent plate's
  // particles paired up into voids (docs/perforation.md, "Balsara's switch"), so no scene uses
  // it yet. false = the paper's (f = 1).
  bool balsara = false;
  // The same factor on failed particles only (viscosity.failed_shear_correction "balsara", the
  // default): failed material has no strength, and the linear term would give a failed plug band
  // the viscous shear stress ρ α c h γ̇/8 of an intact one (tests/cases/modules_test.cpp,
  // "failed particles sheared"). Debris in compression keeps its viscosity (f → 1).
  bool balsara_failed = false;
  // Artificial stress (artificial_stress.epsilon, .exponent; Monaghan 2000, J. Comput. Phys. 159,
  // 290; Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Eng. 190, 6641): against the
  // tensile instability, each pair's stress term σ_i/ρ_i² + σ_j/ρ_j² gains (R_i + R_j) f_ij^n,
  // R a particle's principal tensile stresses over ρ², times −ε (a repulsion between particles
  // in tension; nothing in compression: see artificial_stress below), f_ij = W(d_ij)/W(Δp) of
  // the plane kernel (the ring kernel: its Gaussian, exp(−(d² − Δp²)/h²)), Δp the lattice
  // spacing h/nph. The same pair factor enters the energy equation, so energy stays exact.
  // 0 = off (the paper). The ring kernel and plane strain only (the scene refuses the
  // area-weighted formulation).
  double art_epsilon = 0.0;
  double art_exponent = 4.0;
  double art_spacing = 0.0;  // Δp, m
};

// Particle i's artificial stress, compression-positive over ρ² like the pair loops' stress `s`
// (s = (P I − S)/ρ²): in the principal frame of s's in-plane part, R_a = ε·max(−s_a, 0) (so a
// tensile principal stress σ_a > 0 gives R_a = ε σ_a/ρ², which is Monaghan's −ε σ_a/ρ² in the
// tension-positive convention), rotated back; the hoop stress is principal: R_tt likewise.
inline Sym4 artificial_stress(const Sym4& s, double eps) {
  const double mean = 0.5 * (s.rr + s.zz), half = 0.5 * (s.rr - s.zz);
  const double rad = std::sqrt(half * half + s.rz * s.rz);
  auto tension = [eps](double v) { return v < 0.0 ? -eps * v : 0.0; };
  const double r1 = tension(mean + rad), r2 = tension(mean - rad);
  const double c2 = rad > 0.0 ? half / rad : 1.0, s2 = rad > 0.0 ? s.rz / rad : 0.0;  // cos 2θ, sin 2θ
  const double rm = 0.5 * (r1 + r2), rd = 0.5 * (r1 - r2);
  return {rm + rd * c2, rm - rd * c2, rd * s2, tension(s.tt)};
}

// The ring kernel's weight on a particle's artificial stress at radius r: 0 within cutoff·h of
// the axis, rising linearly to 1 at 2·cutoff·h (1 in plane strain), the complement of the axis
// correction's ramp (pairs::axis_ramp). Near the axis the ring sums
// of a uniform R, weighted by f^n (which weights each particle's own ring most), do not balance:
// unweighted, a Weldox projectile split open along its axis (docs/perforation.md). A weight per
// particle keeps momentum and energy exact (any per-particle R does).
inline double artificial_stress_axis_weight(const ContinuumParams& prm, double r) {
  return prm.geometry == Geometry::axisymmetric ? 1.0 - pairs::axis_ramp(r, prm.cutoff * prm.h) : 1.0;
}

// Particle i's sound speed as the viscosity sees it: c, or c·f with Balsara's factor f from its
// last velocity gradient (see ContinuumParams::balsara): ∇·v = tr D (with the hoop rate),
// |∇×v| = 2|Ω_rz|.
inline double viscosity_sound_speed(const ParticleSet& ps, const ContinuumParams& prm, int i) {
  const bool failed = prm.balsara_failed && !ps.failed.empty() && ps.failed[i];
  if (!prm.balsara && !failed) return ps.cs[i];
  const Sym4& D = ps.D[i];
  const double div = std::abs(D.rr + D.zz + D.tt), curl = 2.0 * std::abs(ps.spin[i]);
  return ps.cs[i] * div / (div + curl + 1e-4 * ps.cs[i] / prm.h);
}
// Every particle's, in `c` (the scalar reference loops).
void viscosity_sound_speeds(const ParticleSet& ps, const ContinuumParams& prm, std::vector<double>& c);

// Evaluates the rates of every particle from the neighbour list (which holds, for the ring
// kernel, each particle itself). Overwrites dv, drho, de, D, spin, mu_max.
// The rates (dv/dt, dρ/dt, de/dt, D, spin, μ_max) of every particle. Axisymmetric scenes run the
// vectorised loops of pair_kernels.h on the active instruction set; plane strain the generic
// loop below.
void continuum_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm);
// The same rates from the plain scalar loops (rates_loop here, area_weighted_rates in
// continuum_area.cpp): the readable statement of the equations, and the reference the
// vectorised loops are tested against (tests/unit/pair_kernels_test.cpp).
void continuum_rates_reference(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm);

// Summation density ρ_i = Σ_j m_j W_ij (the kernel's consistency check, and Eq. 13's masses).
void summation_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                       std::vector<double>& rho_out);

// The search radius of the kernel the parameters select.
double kernel_support(const ContinuumParams& prm);

// True for the area-weighted axisymmetric formulation (axisymmetric with a compact kernel).
bool area_weighted(const ContinuumParams& prm);

// The area-weighted formulation's loops (continuum_area.cpp); called through the two above.
void area_weighted_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm);
void area_weighted_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                           std::vector<double>& rho_out);

}  // namespace csph
