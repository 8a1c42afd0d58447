// Contact between bodies: bodies see each other only through this force (the continuum's kernel
// sums run within a body). Three formulations, one per `contact.formulation`, each derived in
// docs/method.md:
//   "paper"            Seo, Min & Lee (2008) Eqs. 16–25: boundary particles by their colour sums,
//                      normals, the pair's penetration p = R_i + R_j − |r_ij·n_av| and the
//                      penalty F = −[Z* ṗ + E* p/d0] n_av W_c A_i V_j ("Contact: the paper's
//                      penalty (CSPH)");
//   "signed_gap"       the same pairs with a signed p that keeps growing past crossed centres
//                      and a face stress σ = Z* ṗ + K p/d0 shared by the pair weights, so a
//                      flat face pressed by p carries exactly σ ("Contact: signed gap");
//   "colour_potential" no flags or pair normals: each particle's depth past the other body's
//                      surface, read from that body's colour, stores U = ½ (K/2) δ² A/d0, and the
//                      force is −∂U/∂x, so a slide cannot create energy ("Contact: colour
//                      potential"; docs/stability.md, "A pressed slide creates energy").
// Every evaluation: boundaries and normals (find_boundaries), the overlap of every particle
// near another body (measure_overlap: run health, the same for every formulation), the
// formulation's forces, and the stiffness the time step must respect (stable_dt,
// engagement_limit). Pair forces are equal and opposite (axial momentum to round-off; the
// colour potential's are central in plane strain only), scaled by `penalty_scale`, never
// attractive; `contact.friction` μ > 0 adds a Coulomb force (physics/friction.h) to the paper's
// and the signed gap's pairs. Options: physics/contact_options.h (typed, decided once).
#pragma once

#include <limits>
#include <vector>

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "physics/contact_options.h"

namespace csph {

struct BodyModel;

class Contact {
 public:

  Contact(const ContactSetup& setup, const std::vector<BodyModel>& models);

  // Largest centre distance at which a pair can act, m (≤ this plus the skin: the candidates).
  double reach(const ParticleSet& ps) const;
  // The candidate pairs, rebuilt with the neighbour list: every pair of particles of different
  // bodies within reach(ps) + skin at the positions of the build.
  void set_candidates(const ParticleSet& ps, const CellList& cells, const std::vector<Vec2>& x, double skin);

  // Finds boundaries, normals and contact pairs at the current state and adds the contact
  // accelerations to ps.dv. `same_body` is the continuum's (same-body) neighbour list.
  void compute(ParticleSet& ps, const NeighborList& same_body);

  // Per-particle results of the last evaluation.
  const std::vector<unsigned char>& boundary() const { return boundary_; }
  const std::vector<double>& colour() const { return colour_; }
  const std::vector<Vec2>& normal() const { return normal_; }
  const std::vector<Vec2>& force() const { return force_; }
  std::vector<Vec2>& force() { return force_; }  // restored from a checkpoint
  const std::vector<double>& penetration() const { return penetration_; }  // the formulation's p
  const std::vector<double>& overlap() const { return overlap_; }          // δ_i above, m
  const std::vector<int>& near() const { return near_; }  // particles within reach of another body

  int active_pairs() const { return active_pairs_; }
  // Axial (z/y) force that the other bodies exert on body b, N (per unit depth in plane strain).
  double axial_force_on(int b) const;
  double damping_power() const { return damping_power_; }  // W, ≥ 0: the rate term's and friction's
  // The energy the penalty springs hold at the last evaluation, J (per unit depth in plane
  // strain): Σ ½ k p² over the acting pairs (the paper's and the signed gap's spring k p along
  // the pair normal), Σ U_iB for the colour potential. Measured from the springs themselves, so
  // that the energy a contact creates (its work on the bodies beyond what its springs hold and
  // its dashpot took) shows in the balance (Simulation::energies, `contact_created`).
  double spring_energy() const { return spring_energy_; }
  void restore_spring_energy(double e) { spring_energy_ = e; }  // from a checkpoint
  // True when spring_energy() is the energy the forces derive from (the colour potential); the
  // paper's and the signed gap's ½ k p² is the current pair geometry's, an estimate mid-contact.
  bool spring_energy_exact() const { return options_.formulation == ContactFormulation::colour_potential; }
  // colour_potential: the rate at which Σ U changes through the particles' volumes V = m/ρ alone
  // (their ρ̇ at the evaluation), W: energy the springs gain or lose with no force doing work —
  // the forces are the gradient of Σ U in the positions only (docs/stability.md). 0 otherwise.
  double volume_power() const { return volume_power_; }
  // Deepest overlap of the last evaluation: metres, and in spacings ((d_i + d_j)/2).
  double max_overlap_m() const { return max_overlap_m_; }
  double max_overlap_spacings() const { return max_overlap_sp_; }
  int max_overlap_particle() const { return max_overlap_particle_; }
  // Stability limit of the penalty (before the CFL factor), s: per acting particle the spring
  // k and dashpot c of its pairs, ω² = 2k/m, ζ = c/(m ω), dt = 2(√(1+ζ²) − ζ)/ω (the leapfrog's
  // bound for a damped oscillator; 2k/m for two particles of equal mass). ∞ without a pair.
  double stable_dt() const { return stable_dt_; }
  int stable_dt_particle() const { return stable_dt_particle_; }
  void restore_stable_dt(double dt, int particle) { stable_dt_ = dt; stable_dt_particle_ = particle; }
  // Memory the contact holds between evaluations (candidate list, per-particle arrays), bytes.
  std::size_t capacity_bytes() const {
    return cand_.capacity_bytes() + csph::capacity_bytes(near_) + csph::capacity_bytes(boundary_) +
           csph::capacity_bytes(colour_) + csph::capacity_bytes(normal_) + csph::capacity_bytes(force_) +
           csph::capacity_bytes(penetration_) + csph::capacity_bytes(overlap_) + csph::capacity_bytes(stiff_) +
           csph::capacity_bytes(dashpot_) + csph::capacity_bytes(wsum_) + csph::capacity_bytes(body_force_z_) +
           csph::capacity_bytes(E_) + csph::capacity_bytes(phi_) + csph::capacity_bytes(phis_) +
           csph::capacity_bytes(psi_) + csph::capacity_bytes(vpow_) +
           csph::capacity_bytes(chi_) + csph::capacity_bytes(kbar_) + csph::capacity_bytes(dbar_) +
           csph::capacity_bytes(own_spring_k_) +
           csph::capacity_bytes(own_dashpot_c_) + csph::capacity_bytes(grad_weight_sum_);
  }

 private:
  void find_boundaries(const ParticleSet& ps, const NeighborList& nl);
  void measure_overlap(const ParticleSet& ps);
  void paper_forces(const ParticleSet& ps);
  void signed_gap_forces(const ParticleSet& ps);
  void potential_forces(const ParticleSet& ps);
  void engagement_limit(const ParticleSet& ps);  // the step for a pair about to act

  Geometry geometry_;
  double h_;
  double gauss_cutoff_;
  ContactOptions options_;
  std::vector<double> E_;    // per body: Young's modulus

  NeighborList cand_;        // cross-body candidates (all particles), from set_candidates
  std::vector<int> near_;    // particles with a candidate
  std::vector<unsigned char> boundary_;
  std::vector<double> colour_;
  std::vector<Vec2> normal_, force_;
  std::vector<double> penetration_, overlap_;
  std::vector<double> stiff_, dashpot_;  // per particle: Σ k, Σ c of its acting pairs
  std::vector<double> wsum_;             // signed_gap: S_i
  // colour_potential, per particle and other body (index i·bodies + b): φ = ∂U/∂c, ψ and χ (the
  // energy's derivatives by B's mean modulus and spacing, over c), those means, the spring's and
  // the dashpot's stiffness of the particle's own energy, Σ_j V_j |∇_i W_ij|.
  std::vector<double> phi_, phis_, psi_, chi_, kbar_, dbar_, own_spring_k_, own_dashpot_c_, grad_weight_sum_;
  std::vector<double> vpow_;  // per particle: its energies' ∂U/∂V_j V̇_j
  std::vector<double> body_force_z_;
  int active_pairs_ = 0;
  double damping_power_ = 0.0;
  double spring_energy_ = 0.0;
  double volume_power_ = 0.0;
  double max_overlap_m_ = 0.0, max_overlap_sp_ = 0.0;
  int max_overlap_particle_ = -1;
  double stable_dt_ = std::numeric_limits<double>::infinity();
  int stable_dt_particle_ = -1;
};

}  // namespace csph
