// Test support: regular lattices of particles and their neighbour lists.
#pragma once

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "physics/continuum.h"

namespace csph::test {

// A block of nr × nz particles at spacing d0: r (or x) = (i + ½) d0, z = (k − nz/2 + ½) d0,
// density rho0, masses ρ0·V (ring volumes 2π r d0² in axisymmetry).
inline ParticleSet lattice(Geometry g, int nr, int nz, double d0, double rho0 = 7850.0) {
  ParticleSet ps;
  ps.resize(std::size_t(nr) * nz);
  std::size_t n = 0;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nr; ++i, ++n) {
      ps.x[n] = Vec2((i + 0.5) * d0, (k - 0.5 * nz + 0.5) * d0);
      ps.rho[n] = rho0;
      ps.spacing[n] = d0;
      ps.m[n] = rho0 * d0 * d0 * (g == Geometry::axisymmetric ? 2.0 * M_PI * ps.x[n][0] : 1.0);
      ps.cs[n] = 5000.0;
    }
  return ps;
}

inline NeighborList neighbors(const ParticleSet& ps, const ContinuumParams& prm) {
  CellList cl;
  cl.build(ps.x, kernel_support(prm));
  NeighborList nl;
  cl.neighbors(ps.x, ps.body, {false, prm.geometry == Geometry::axisymmetric}, nl);
  return nl;
}

}  // namespace csph::test
