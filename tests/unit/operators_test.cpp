// SPH operators on regular lattices: velocity gradients of linear fields, the hoop terms, the
// energy equation's sign and the summation density (method.md §1 checks).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "support.h"

using namespace csph;

namespace {

struct Block {
  ParticleSet ps;
  ContinuumParams prm;
  NeighborList nl;
  double d0;
};

Block make_block(Geometry g, double cutoff, int nr = 40, int nz = 40, double nph = 1.65) {
  Block b;
  b.d0 = 1e-4 / nph;
  b.ps = test::lattice(g, nr, nz, b.d0);
  b.prm.geometry = g;
  b.prm.h = 1e-4;
  b.prm.cutoff = cutoff;
  b.prm.alpha = b.prm.beta = 0.0;
  b.nl = test::neighbors(b.ps, b.prm);
  return b;
}

// Interior: farther than the kernel support from the outer radius and the z ends.
bool interior(const Block& b, std::size_t i, bool include_axis = true) {
  const double reach = kernel_support(b.prm) + b.d0;
  double rmax = 0, zmax = 0;
  for (const auto& x : b.ps.x) { rmax = std::max(rmax, x[0]); zmax = std::max(zmax, std::abs(x[1])); }
  const Vec2 x = b.ps.x[i];
  const bool axis_ok = include_axis || x[0] > reach;
  return axis_ok && x[0] < rmax - reach && std::abs(x[1]) < zmax - reach;
}

}  // namespace

TEST_CASE("velocity gradient of a uniform radial expansion U^r = λr", "[unit][operators]") {
  // method.md §1: L_rr ≈ L_θθ ≈ λ on every row, axis included (4 digits at NPH 1.65 with the
  // sums converged, i.e. a 3h cut-off). The paper's 2h cut-off leaves e^{-4}-level tails out.
  const double lambda = 100.0;
  for (double cutoff : {3.0, 2.0}) {
    Block b = make_block(Geometry::axisymmetric, cutoff);
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.0);
    continuum_rates(b.ps, b.nl, b.prm);
    double worst_rr = 0, worst_tt = 0, worst_zz = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      worst_rr = std::max(worst_rr, std::abs(b.ps.D[i].rr / lambda - 1.0));
      worst_tt = std::max(worst_tt, std::abs(b.ps.D[i].tt / lambda - 1.0));
      worst_zz = std::max(worst_zz, std::abs(b.ps.D[i].zz / lambda));
    }
    INFO("cut-off " << cutoff << "h: worst relative error of L_rr " << worst_rr << ", L_tt " << worst_tt
                    << ", |L_zz|/λ " << worst_zz);
    const double tol = cutoff >= 3.0 ? 1e-3 : 5e-2;
    CHECK(worst_rr < tol);
    CHECK(worst_tt < tol);
    CHECK(worst_zz < 1e-6);
  }
}

TEST_CASE("velocity gradient of a uniform axial translation and of U^z = λz", "[unit][operators]") {
  const double lambda = 100.0;
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    Block b = make_block(g, 3.0);
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, 7.0);
    continuum_rates(b.ps, b.nl, b.prm);
    double worst = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      worst = std::max({worst, std::abs(b.ps.D[i].rr), std::abs(b.ps.D[i].zz), std::abs(b.ps.D[i].rz),
                        std::abs(b.ps.D[i].tt), std::abs(b.ps.drho[i])});
    CHECK(worst < 1e-9);  // a rigid translation strains nothing, exactly (every bracket vanishes)

    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, lambda * b.ps.x[i][1]);
    continuum_rates(b.ps, b.nl, b.prm);
    double worst_zz = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      if (interior(b, i)) worst_zz = std::max(worst_zz, std::abs(b.ps.D[i].zz / lambda - 1.0));
    INFO(to_string(g) << ": worst relative error of L_zz for U^z = λz: " << worst_zz);
    CHECK(worst_zz < 1e-3);
  }
}

TEST_CASE("hoop strain rate of a uniform radial velocity U^r = const", "[unit][operators]") {
  // method.md §1: L_θθ ≈ U^r/r_i and L_rr ≈ 0 from about ten rows off the axis.
  Block b = make_block(Geometry::axisymmetric, 3.0, 60, 30);
  const double u = 3.0;
  for (auto& v : b.ps.v) v = Vec2(u, 0.0);
  continuum_rates(b.ps, b.nl, b.prm);
  double worst_tt = 0, worst_rr = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i) || b.ps.x[i][0] < 10.0 * b.d0) continue;
    const double ltt = u / b.ps.x[i][0];
    worst_tt = std::max(worst_tt, std::abs(b.ps.D[i].tt / ltt - 1.0));
    worst_rr = std::max(worst_rr, std::abs(b.ps.D[i].rr / ltt));
  }
  INFO("worst relative error of L_tt " << worst_tt << ", |L_rr| relative to U/r " << worst_rr);
  CHECK(worst_tt < 1e-2);
  CHECK(worst_rr < 1e-2);
}

TEST_CASE("energy equation: uniform radial expansion under pressure heats by −2λP/ρ", "[unit][operators]") {
  // method.md §1 sign test: div U = 2λ, so de/dt = −P div U / ρ = −2λP/ρ away from the axis.
  // The derivation rule puts the hoop term with a plus inside the braces; a minus would give −λP/ρ·(1 ± …).
  Block b = make_block(Geometry::axisymmetric, 3.0);
  const double lambda = 50.0, P = 1e8;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.0);
    b.ps.p[i] = P;
  }
  continuum_rates(b.ps, b.nl, b.prm);
  double worst = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i, false)) continue;
    const double expect = -2.0 * lambda * P / b.ps.rho[i];
    worst = std::max(worst, std::abs(b.ps.de[i] / expect - 1.0));
  }
  INFO("worst relative error of de/dt: " << worst);
  CHECK(worst < 2e-3);
}

TEST_CASE("summation density of a uniform lattice", "[unit][operators]") {
  // method.md §1: exact to 4 digits except the first row off the axis (≈ +3 %), 3h cut-off.
  Block b = make_block(Geometry::axisymmetric, 3.0);
  std::vector<double> rho;
  summation_density(b.ps, b.nl, b.prm, rho);
  double worst = 0, first_row = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i)) continue;
    const double err = rho[i] / 7850.0 - 1.0;
    if (b.ps.x[i][0] < b.d0) first_row = std::max(first_row, std::abs(err));
    else worst = std::max(worst, std::abs(err));
  }
  INFO("worst relative density error off the first row: " << worst << "; first row: " << first_row);
  CHECK(worst < 1e-3);
  CHECK(first_row < 0.05);

  Block p = make_block(Geometry::plane_strain, 2.0);
  summation_density(p.ps, p.nl, p.prm, rho);
  double worst_p = 0;
  for (std::size_t i = 0; i < p.ps.size(); ++i)
    if (interior(p, i)) worst_p = std::max(worst_p, std::abs(rho[i] / 7850.0 - 1.0));
  INFO("plane strain, cubic spline: worst relative density error " << worst_p);
  CHECK(worst_p < 5e-3);
}

TEST_CASE("pressure gradient: a uniform pressure exerts no force in the interior", "[unit][operators]") {
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    Block b = make_block(g, 3.0);
    const double P = 1e8;
    for (auto& p : b.ps.p) p = P;
    continuum_rates(b.ps, b.nl, b.prm);
    // Scale: P/(ρ d0) is the acceleration one unbalanced neighbour would give.
    const double scale = P / (7850.0 * b.d0);
    double worst = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      if (interior(b, i)) worst = std::max(worst, b.ps.dv[i].norm() / scale);
    INFO(to_string(g) << ": worst |a| / (P/ρd0) = " << worst);
    CHECK(worst < 1e-3);
  }
}
