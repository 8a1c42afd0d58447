// CSPH contact: Seo, Min & Lee (2008) penalty contact between deformable SPH bodies
// (paper §2.3–2.4, Eqs. 16–25; rebuilt in docs/method.md, "Contact: boundary particles and
// normals" and "Contact: the paper's penalty (CSPH)"), and the signed-gap formulation that
// holds at penetration speeds (docs/stability.md, "contact at penetration speeds"; docs/method.md,
// "Contact: signed gap"; the colour potential: "Contact: colour potential").
//
// Bodies see each other only through this force: the kernel sums of the continuum run within a
// body. Each evaluation:
//  1. boundary particles: colour sum s_i = Σ_j W_ij V_j (2D cubic B-spline in (r, z), same-body
//     neighbours, plus mirror particles at (−r_j, z_j) in axisymmetry) below `boundary_threshold`
//     — for the particles within reach of another body only (`boundary_search` "near"), or for
//     every particle ("all", the paper); with `debris` "boundary" (the default) every failed
//     particle searched is one whatever its sum (packed debris reads a full support; with "all"
//     failed particles far from any body are flagged too, and no pair reaches them);
//  2. outward normals n_i = −∇c/|∇c| from the same sums (Eqs. 18, 20);
//  3. pairs of boundary particles of different bodies from the candidate list (every pair of
//     particles of different bodies within the contact's reach plus the neighbour list's skin,
//     rebuilt with the neighbour list);
//  4. the average normal n_av (Eqs. 22–23) and the pair's penetration and its rate
//     ṗ = (U_i − U_j)·n_av (Eq. 25);
//  5. the force, by `contact.formulation`:
//     "paper": p = R_i + R_j − |r_ij·n_av| (Eq. 24) within Eq. 21's reach, and Eq. 16,
//       F_i = −[Z* ṗ + E* p/d0] n_av W_c A_i V_j with Z* = ρ_iC_iρ_jC_j/(ρ_iC_i + ρ_jC_j),
//       E* = E_iE_j/(E_i + E_j), A_i = 2π r_i h (a length h in plane strain);
//     "signed_gap": p = R_i + R_j − r_ij·n_av, which keeps growing once the centres have
//       crossed (the paper's |·| folds over: p falls back to 0 at one spacing of overlap), within
//       Eq. 21's reach (pairs out to 2h read spurious p from tilted normals and did net work);
//       the pair's contact stress σ_ij = Z* ṗ + K p/d0, K = 2K_iK_j/(K_i + K_j) (ρc² of the
//       current state by default), acts on the particles' faces, A_i = V_i/d_i, shared among a
//       particle's acting pairs by the weights w_ij = W(|r_ij|) / S_i, S_i = Σ_k W(|r_ik|):
//       F_ij = σ_ij ½(A_i w_ij/S_i + A_j w_ij/S_j) n_av. A flat face pressed by p then carries
//       exactly σ whatever the kernel or h. Its defaults (scene.cpp) also flag every particle
//       near another body whose colour sum is short of a full support (threshold 0.99, the
//       smaller of the dr·dz and m/ρ sums): a shocked face's particles lose the paper's flag.
//     "colour_potential": no boundary flags, normals or pair normal enter the force. Each
//       particle i within reach of another body B has a depth δ_i = d_i/2 − s(c_B(x_i)), its
//       surface past B's, with c_B = Σ_{j∈B} W_ij V_j B's colour at x_i (V_j = m/ρ; plane strain
//       the 2D cubic spline, axisymmetric the ring kernel with its Gaussian shifted to vanish with
//       its slope at 3h, kernel/gaussian_ring.h ColourRing, so that a ring's share of a force
//       follows its volume) read as a height s above B's surface on a flat face's curve
//       (past one h of depth δ goes on linearly in c), and an energy U_iB = ½ (K/2) δ_i² A_i/d0
//       (A_i = V_i/d_i its face; K as the signed gap's, B's modulus and d0's spacing B's
//       colour-weighted means). The force is −∂U/∂x of every particle whose position enters U_iB:
//       pair forces w_ij(−∇_i W_ij) with w_ij = ∂U_i/∂W_ij + ∂U_j/∂W_ji (through c, the means),
//       equal and opposite (central in plane strain): with ρ, c, m, d held it is the exact
//       gradient of Σ U (tests/unit/colour_potential_test.cpp), so the springs store energy and
//       give it back, and cannot make it as a slide's switching pair normals do
//       (docs/stability.md, "A pressed slide creates energy"); what Σ U still gains without work
//       comes through the volumes m/ρ and K as the state moves (volume_power()). A flat face
//       pressed by p carries K p/d0, half from each side's energy. The rate term ½ Z* δ̇_i acts
//       along the same gradient (power −½ Z* A_i δ̇_i² ≤ 0); the sum is never attractive.
//       No friction (refused with contact.friction > 0).
//  All apply F_j = −F_i (momentum to round-off), scaled by `penalty_scale`, never attractive.
//  With `contact.friction` μ > 0 a tangential force opposes the pair's slip, bounded by μ times
//  the pair's normal force and below that a dashpot of the pair's normal rate coefficient
//  (physics/friction.h: coulomb_tangential); its dissipation joins the rate term's (damping_power).
//
// Also per evaluation: the overlap (run health, independent of the formulation): for every
// particle i within reach of another body B, how far its surface is past B's. B's colour at x_i,
// c_B = Σ_{j∈B} W_ij A_j (the colour sum above, over B's particles), is read as a height s of x_i
// above B's surface on the curve of a flat face, c(s) = ∫∫ W over a half-plane (the lattice sum's
// continuum limit), and δ_i = max(0, d_i/2 − s). A flat face reads exactly what it is to the
// lattice sum's error; a convex face reads less (its colour at a given depth is lower), depths
// beyond 2h read 2h + d_i/2. No boundary flag or normal enters, so a shocked, disordered face
// reads as well as a lattice one. And the stiffness the time step must respect (stable_dt).
#pragma once

#include <limits>
#include <vector>

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "scene/scene.h"

namespace csph {

struct BodyModel;

class Contact {
 public:

  Contact(const SceneDesc& scene, const std::vector<BodyModel>& models);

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
  bool spring_energy_exact() const { return potential_; }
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
           csph::capacity_bytes(kown_) +
           csph::capacity_bytes(cown_) + csph::capacity_bytes(gabs_);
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
  ContactDesc opt_;
  bool signed_ = false;
  bool potential_ = false;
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
  std::vector<double> phi_, phis_, psi_, chi_, kbar_, dbar_, kown_, cown_, gabs_;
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
