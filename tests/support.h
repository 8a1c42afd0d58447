// Test support: regular lattices of particles and their neighbour lists.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/particles.h"
#include "neighbor/cell_list.h"
#include "physics/continuum.h"

namespace csph::test {

// A fresh, empty directory <temp>/<prefix>_<pid>/<name> with a vtp/ inside, for a test's files.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d / "vtp");
  return d;
}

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

// A lattice block ready for the operator tests: nr × nz particles at spacing d0 = h/nph with
// h = 0.1 mm, no viscosity, the kernel and options of `prm`, optionally shifted to start at
// r = r0 (ring masses follow the radius), with its neighbour list.
struct LatticeBlock {
  ParticleSet ps;
  ContinuumParams prm;
  NeighborList nl;
  double d0;
};

inline LatticeBlock lattice_block(ContinuumParams prm, int nr, int nz, double nph, double r0 = 0.0) {
  LatticeBlock b;
  b.d0 = 1e-4 / nph;
  b.ps = lattice(prm.geometry, nr, nz, b.d0);
  if (r0 > 0.0)
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      b.ps.x[i][0] += r0;
      if (prm.geometry == Geometry::axisymmetric) b.ps.m[i] = b.ps.rho[i] * b.d0 * b.d0 * 2.0 * M_PI * b.ps.x[i][0];
    }
  prm.h = 1e-4;
  prm.alpha = prm.beta = 0.0;
  b.prm = prm;
  b.nl = neighbors(b.ps, b.prm);
  return b;
}

// Interior particle of a block: farther than the kernel support (+ d0) from the outer radius
// and the z ends; the axis side counts as interior in axisymmetry when include_axis (in plane
// strain the x = 0 edge is a free surface).
inline bool lattice_interior(const LatticeBlock& b, std::size_t i, bool include_axis = true) {
  const double reach = kernel_support(b.prm) + b.d0;
  double rmax = 0, zmax = 0;
  for (const auto& x : b.ps.x) {
    rmax = std::max(rmax, x[0]);
    zmax = std::max(zmax, std::abs(x[1]));
  }
  const Vec2 x = b.ps.x[i];
  const bool axis_ok = (include_axis && b.prm.geometry == Geometry::axisymmetric) || x[0] > reach;
  return axis_ok && x[0] < rmax - reach && std::abs(x[1]) < zmax - reach;
}

// U^r = u everywhere: worst relative error of L_θθ against u/r and worst |L_rr|/(u/r), over the
// interior particles from ten rows off the axis outwards.
struct HoopRateErrors {
  double tt = 0, rr = 0;
};
inline HoopRateErrors uniform_radial_velocity(LatticeBlock& b, double u) {
  for (auto& v : b.ps.v) v = Vec2(u, 0.0);
  continuum_rates(b.ps, b.nl, b.prm);
  HoopRateErrors e;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!lattice_interior(b, i) || b.ps.x[i][0] < 10.0 * b.d0) continue;
    const double ltt = u / b.ps.x[i][0];
    e.tt = std::max(e.tt, std::abs(b.ps.D[i].tt / ltt - 1.0));
    e.rr = std::max(e.rr, std::abs(b.ps.D[i].rr / ltt));
  }
  return e;
}

// U^r = λr under a uniform pressure P: worst relative error of de/dt against −2λP/ρ (div U = 2λ)
// over the interior particles (the axis rows included when include_axis).
inline double expansion_heating_error(LatticeBlock& b, double lambda, double P, bool include_axis) {
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.0);
    b.ps.p[i] = P;
  }
  continuum_rates(b.ps, b.nl, b.prm);
  double worst = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if (lattice_interior(b, i, include_axis))
      worst = std::max(worst, std::abs(b.ps.de[i] / (-2.0 * lambda * P / b.ps.rho[i]) - 1.0));
  return worst;
}

}  // namespace csph::test
