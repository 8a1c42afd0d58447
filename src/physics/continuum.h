// The SPH continuum equations: continuity, momentum, energy and the velocity gradient, in one
// fused pair loop, with the Monaghan–Gingold artificial viscosity.
//
// Axisymmetric: the Petschek–Libersky ring-kernel form (paper Eqs. 3–6, rebuilt in method.md
// §1), including each ring's self term (the other points of its own ring). Plane strain: the
// same loop with the cubic B-spline and every hoop average set to 1 (I1/I0 = I2/I0 = 1), which
// turns each ring term into its Cartesian counterpart and drops the hoop terms.
//
// Stress is compression-positive inside these sums (σ = P I − S, the paper's convention).
// Inputs per particle: x, v, m, ρ, P, c, S; outputs: dv/dt, dρ/dt, de/dt, D, Ω_rz, max |μ_ij|.
#pragma once

#include "core/particles.h"
#include "io/snapshot.h"
#include "neighbor/cell_list.h"

namespace csph {

struct ContinuumParams {
  Geometry geometry = Geometry::axisymmetric;
  double h = 0.0;
  double cutoff = 2.0;          // Gaussian cut-off in units of h (the spline's is 2)
  double alpha = 1.0, beta = 1.0;  // artificial viscosity
  bool energy = true;           // integrate the energy equation
  // Velocity-gradient correction (kernel.gradient_correction): false = the paper's plain sums;
  // true = each particle's in-plane gradient is multiplied by the inverse of its kernel moment
  // matrix M_cb = Σ_j V_j g (x_c)_ij (a_ij, z_ij)_b (Randles & Libersky 1996), so linear
  // velocity fields give exact strain rates at free surfaces and with a truncated kernel. The
  // momentum and energy equations keep their conservative form.
  bool correct_gradient = false;
};

// Evaluates the rates of every particle from the neighbour list (which holds, for the ring
// kernel, each particle itself). Overwrites dv, drho, de, D, spin, mu_max.
void continuum_rates(ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm);

// Summation density ρ_i = Σ_j m_j W_ij (the kernel's consistency check, and Eq. 13's masses).
void summation_density(const ParticleSet& ps, const NeighborList& nl, const ContinuumParams& prm,
                       std::vector<double>& rho_out);

// The search radius of the kernel the parameters select.
double kernel_support(const ContinuumParams& prm);

}  // namespace csph
