// CSPH contact: Seo, Min & Lee (2008) penalty contact between deformable SPH bodies
// (paper §2.3–2.4, Eqs. 16–25; rebuilt in method.md §4).
//
// Bodies see each other only through this force: the kernel sums of the continuum run within a
// body. Each evaluation:
//  1. boundary particles: colour sum s_i = Σ_j W_ij V_j (2D cubic B-spline in (r, z), same-body
//     neighbours, plus mirror particles at (−r_j, z_j) in axisymmetry) below `boundary_threshold`;
//  2. outward normals n_i = −∇c/|∇c| from the same sums (Eqs. 18, 20);
//  3. candidate pairs of boundary particles of different bodies within
//     sqrt(max(d_i/2, d_j/2)² + ((d_i + d_j)/2)²) (Eq. 21);
//  4. the average normal n_av (Eqs. 22–23), penetration p = R_i + R_j − |r_ij·n_av| and its
//     rate ṗ = (U_i − U_j)·n_av (Eqs. 24–25);
//  5. the penalty force (Eq. 16) F_i = −[Z* ṗ + E* p/d0] n_av W_c A_i V_j with the interface
//     impedance Z* = ρ_iC_iρ_jC_j/(ρ_iC_i + ρ_jC_j), E* = E_iE_j/(E_i + E_j), A_i = 2π r_i h
//     (a length h in plane strain), applied as F_j = −F_i so momentum is conserved to round-off.
#pragma once

#include <vector>

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "scene/scene.h"

namespace csph {

struct BodyModel;

class Contact {
 public:
  Contact(const SceneDesc& scene, const std::vector<BodyModel>& models);

  // Finds boundaries, normals and contact pairs at the current state and adds the contact
  // accelerations to ps.dv. `same_body` is the continuum's (same-body) neighbour list.
  void compute(ParticleSet& ps, const CellList& cells, const NeighborList& same_body);

  // Per-particle results of the last evaluation.
  const std::vector<unsigned char>& boundary() const { return boundary_; }
  const std::vector<double>& colour() const { return colour_; }
  const std::vector<Vec2>& normal() const { return normal_; }
  const std::vector<Vec2>& force() const { return force_; }
  const std::vector<double>& penetration() const { return penetration_; }

  int active_pairs() const { return active_pairs_; }
  // Axial (z/y) force that the other bodies exert on body b, N (per unit depth in plane strain).
  double axial_force_on(int b) const;
  double stored_energy() const { return stored_energy_; }
  double damping_power() const { return damping_power_; }  // W, ≥ 0

 private:
  void find_boundaries(const ParticleSet& ps, const NeighborList& nl);

  Geometry geometry_;
  double h_;
  double gauss_cutoff_;
  ContactDesc opt_;
  std::vector<double> E_;    // per body: Young's modulus

  std::vector<unsigned char> boundary_;
  std::vector<double> colour_;
  std::vector<Vec2> normal_, force_;
  std::vector<double> penetration_;
  std::vector<double> body_force_z_;
  NeighborList cross_;
  int active_pairs_ = 0;
  double stored_energy_ = 0.0, damping_power_ = 0.0;
};

}  // namespace csph
