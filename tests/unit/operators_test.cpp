// SPH operators on regular lattices: velocity gradients of linear fields, the hoop terms, the
// energy equation's sign and the summation density (docs/method.md: the checks of "Ring kernel",
// "Energy" and "Velocity gradient and its correction").
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "support.h"

using namespace csph;

namespace {

using Block = test::LatticeBlock;

Block make_block(Geometry g, double cutoff, int nr = 40, int nz = 40, double nph = 1.65,
                 bool correct = false) {
  ContinuumParams prm;
  prm.geometry = g;
  prm.cutoff = cutoff;
  prm.correct_gradient = correct;
  return test::lattice_block(prm, nr, nz, nph);
}

bool interior(const Block& b, std::size_t i, bool include_axis = true) {
  return test::lattice_interior(b, i, include_axis);
}


// Worst relative errors of L_rr and L_θθ for U^r = λr over interior particles, split into
// the first five rows off the axis and the rest.
struct ExpansionErrors {
  double near_rr = 0, near_tt = 0, far_rr = 0, far_tt = 0, zz = 0;
};
ExpansionErrors radial_expansion(double cutoff, bool correct) {
  const double lambda = 100.0;
  Block b = make_block(Geometry::axisymmetric, cutoff, 40, 40, 1.65, correct);
  for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(lambda * b.ps.x[i][0], 0.0);
  continuum_rates(b.ps, b.nl, b.prm);
  ExpansionErrors e;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i)) continue;
    const double err_rr = std::abs(b.ps.D[i].rr / lambda - 1.0);
    const double err_tt = std::abs(b.ps.D[i].tt / lambda - 1.0);
    const bool near = b.ps.x[i][0] < 5.0 * b.d0;  // the first five rows
    (near ? e.near_rr : e.far_rr) = std::max(near ? e.near_rr : e.far_rr, err_rr);
    (near ? e.near_tt : e.far_tt) = std::max(near ? e.near_tt : e.far_tt, err_tt);
    e.zz = std::max(e.zz, std::abs(b.ps.D[i].zz / lambda));
  }
  return e;
}
#define REPORT(e) \
  INFO("L_rr: near axis " << e.near_rr << ", beyond " << e.far_rr << "; L_tt: near " << e.near_tt << ", beyond " << e.far_tt)

}  // namespace

TEST_CASE("velocity gradient of U^r = λr, the paper's sums, converged kernel", "[unit][operators]") {
  // Cut-off 4h: the Gaussian's tail beyond is e^{-16}, so these are the converged ring sums. Beyond
  // the fifth row the lattice sums are exact to 1e-4 (measured 2e-5). The first five rows carry the
  // ring lattice's own error (measured 2.5 % on L_rr at r = 1.5 d0, the same origin as the +3 %
  // summation density of the first row that docs/method.md, "Ring kernel", reports).
  const ExpansionErrors e = radial_expansion(4.0, false);
  REPORT(e);
  CHECK(e.far_rr < 1e-4);
  CHECK(e.far_tt < 1e-4);
  CHECK(e.near_rr < 0.03);
  CHECK(e.near_tt < 0.03);
  CHECK(e.zz < 1e-9);
}

TEST_CASE("velocity gradient of U^r = λr on every row to 1e-3, paper's sums",
          "[long][known_gap][operators][!mayfail]") {
  // Known gap: the rebuilt equations expected 4 digits on every row, axis included (docs/method.md,
  // "Velocity gradient and its correction"); the plain ring sums give 2.5 % at r = 1.5 d0
  // (NPH 1.65). kernel.gradient_correction = "normalized" closes it (below).
  const ExpansionErrors e = radial_expansion(4.0, false);
  REPORT(e);
  CHECK(e.near_rr < 1e-3);
  CHECK(e.near_tt < 1e-3);
}

TEST_CASE("velocity gradient of U^r = λr with the normalized gradient, 2h cut-off", "[unit][operators]") {
  // The correction multiplies by the inverse moment of exactly this kind of field, so linear
  // fields come out exact on every row (round-off), even with the paper's 2h cut-off.
  const ExpansionErrors e = radial_expansion(2.0, true);
  REPORT(e);
  CHECK(std::max({e.near_rr, e.near_tt, e.far_rr, e.far_tt}) < 1e-9);
}

TEST_CASE("the paper's 2h cut-off underestimates gradients", "[unit][operators]") {
  // Measured, reported in docs/accuracy.md: with the 2h cut-off the ring sums of L for a linear
  // field fall short by about 6.7 % in the interior (the Gaussian's tail beyond 2h in the
  // (r, z) plane carries Γ(2, 4) = 5e^{-4} = 9.2 % of the continuous moment; the lattice sum
  // keeps part of it). A wave speed then drops by the same fraction; this test pins the figure.
  const ExpansionErrors e = radial_expansion(2.0, false);
  REPORT(e);
  CHECK(e.far_rr > 0.03);
  CHECK(e.far_rr < 0.092);
}

TEST_CASE("velocity gradient of a uniform axial translation and of U^z = λz", "[unit][operators]") {
  const double lambda = 100.0;
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    Block b = make_block(g, 4.0);
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, 7.0);
    continuum_rates(b.ps, b.nl, b.prm);
    double worst = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i)
      worst = std::max({worst, std::abs(b.ps.D[i].rr), std::abs(b.ps.D[i].zz), std::abs(b.ps.D[i].rz),
                        std::abs(b.ps.D[i].tt), std::abs(b.ps.drho[i])});
    CHECK(worst < 1e-9);  // a rigid translation strains nothing (every bracket vanishes)

    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, lambda * b.ps.x[i][1]);
    continuum_rates(b.ps, b.nl, b.prm);
    double near = 0, far = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      const double err = std::abs(b.ps.D[i].zz / lambda - 1.0);
      if (b.ps.x[i][0] < 5.0 * b.d0) near = std::max(near, err);
      else far = std::max(far, err);
    }
    INFO(to_string(g) << ": L_zz for U^z = λz, worst relative error near the axis " << near << ", beyond " << far);
    if (g == Geometry::axisymmetric) {
      CHECK(far < 1e-4);    // converged ring sums on a lattice (measured 3e-5)
      CHECK(near < 0.035);  // first row: the ring lattice's +3 % moment, as its density (docs/method.md, "Ring kernel")
    } else {
      CHECK(far < 1e-2);    // cubic spline at NPH 1.65: the lattice's second-moment sum (measured)
    }
  }
}

TEST_CASE("hoop strain rate of a uniform radial velocity U^r = const", "[unit][operators]") {
  // docs/method.md, "Velocity gradient and its correction": L_θθ ≈ U^r/r_i and L_rr ≈ 0 from
  // about ten rows off the axis.
  Block b = make_block(Geometry::axisymmetric, 4.0, 60, 30);
  const test::HoopRateErrors e = test::uniform_radial_velocity(b, 3.0);
  INFO("worst relative error of L_tt " << e.tt << ", |L_rr| relative to U/r " << e.rr);
  CHECK(e.tt < 1e-2);
  CHECK(e.rr < 2e-2);  // measured 1.3 % at the tenth row, decaying like (d0/r)²
}

TEST_CASE("energy equation: uniform radial expansion under pressure heats by −2λP/ρ", "[unit][operators]") {
  // docs/method.md, "Energy", sign test: div U = 2λ, so de/dt = −P div U / ρ = −2λP/ρ away from the
  // axis. The derivation rule puts the hoop term with a plus inside the braces; a minus would give
  // −λP/ρ·(1 ± …).
  Block b = make_block(Geometry::axisymmetric, 4.0);
  const double worst = test::expansion_heating_error(b, 50.0, 1e8, false);
  INFO("worst relative error of de/dt: " << worst);
  CHECK(worst < 2e-3);
}

TEST_CASE("summation density of a uniform lattice", "[unit][operators]") {
  // docs/method.md, "Ring kernel": exact to 4 digits except the first row off the axis (≈ +3 %);
  // converged sums (4h cut-off). Rows 2–3 carry +1.4 % and +0.3 % (measured).
  Block b = make_block(Geometry::axisymmetric, 4.0);
  std::vector<double> rho;
  summation_density(b.ps, b.nl, b.prm, rho);
  double worst = 0, first_row = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!interior(b, i)) continue;
    const double err = rho[i] / 7850.0 - 1.0;
    if (b.ps.x[i][0] < b.d0) first_row = std::max(first_row, std::abs(err));
    else if (b.ps.x[i][0] > 3.0 * b.d0) worst = std::max(worst, std::abs(err));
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
    Block b = make_block(g, 4.0);
    const double P = 1e8;
    for (auto& p : b.ps.p) p = P;
    continuum_rates(b.ps, b.nl, b.prm);
    // Scale: P/(ρ d0) is the acceleration one unbalanced neighbour would give.
    const double scale = P / (7850.0 * b.d0);
    double worst = 0, near = 0;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i)) continue;
      const double a = b.ps.dv[i].norm() / scale;
      if (b.ps.x[i][0] < 5.0 * b.d0 && g == Geometry::axisymmetric) near = std::max(near, a);
      else worst = std::max(worst, a);
    }
    INFO(to_string(g) << ": worst |a| / (P/ρd0) = " << worst << " (first five rows off the axis: " << near << ")");
    CHECK(worst < 1e-3);
    CHECK(near < 0.05);  // measured 3.2 %: the ring lattice's near-axis inconsistency
  }
}

TEST_CASE("ring kernel: the axis correction balances a uniform stress on the first rows", "[unit][operators]") {
  // kernel.axis_correction = "uniform_stress" (continuum.h): the radial acceleration of the
  // stress the particle itself carries, taken uniform, is subtracted within cutoff·h of the
  // axis (ramped to 0 at 2·cutoff·h). A uniform 3D stress (P plus an axial deviator s) must
  // then give no radial force within cutoff·h, and less than without it on the ramp's rows.
  // Without the correction the first rows feel 8 % of P/(ρ d0) under this stress (3.2 % under
  // a pure pressure, above). The axial equation is untouched (momentum along the axis stays
  // exact).
  for (double cutoff : {2.0, 3.0}) {
    std::vector<double> row_plain, row_fixed;
    for (bool fix : {false, true}) {
      Block b = make_block(Geometry::axisymmetric, cutoff);
      b.prm.axis_correction = fix;
      const double P = 1e8, s = 3e7;
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        b.ps.p[i] = P;
        b.ps.S[i] = Sym4{-s, 2 * s, 0.0, -s};
      }
      continuum_rates(b.ps, b.nl, b.prm);
      const double scale = P / (7850.0 * b.d0);
      std::vector<double>& row = fix ? row_fixed : row_plain;
      row.assign(12, 0.0);
      for (std::size_t i = 0; i < b.ps.size(); ++i) {
        const int k = int(b.ps.x[i][0] / b.d0);
        if (interior(b, i) && k < 12) row[k] = std::max(row[k], std::abs(b.ps.dv[i][0]) / scale);
      }
    }
    const double d0 = 1e-4 / 1.65, h = 1e-4;
    for (int k = 0; k < 12; ++k) {
      const double r = (k + 0.5) * d0;
      INFO("cut-off " << cutoff << "h, row " << k << " (r = " << r / h << " h): |a_r|/(P/ρd0) plain " << row_plain[k]
                      << ", corrected " << row_fixed[k]);
      if (r < cutoff * h) CHECK(row_fixed[k] < 1e-12);
      else CHECK(row_fixed[k] <= row_plain[k] + 1e-12);
    }
    CHECK(row_plain[0] > 0.01);  // the gap the correction closes
  }
}

TEST_CASE("Balsara's switch: the viscosity's heating vanishes in simple shear and stays in compression",
          "[unit][operators]") {
  // viscosity.shear_correction "balsara" (ContinuumParams::balsara): the linear term of Π_ij ×
  // (f_i + f_j)/2 with f = |∇·v| / (|∇·v| + |∇×v| + 1e-4 c/h) from the last evaluation's D and
  // spin. Without it the Monaghan–Gingold viscosity heats a simple shear v = (0, γ r), which has
  // no compression (∇·v = 0): the spurious shear viscosity the switch removes. de/dt here is the
  // viscous heating alone (no stress), so its ratio with and without the switch is the pair-mean
  // factor for the linear term (α = 1, β = 0) and exactly 1 for the quadratic one (α = 0, β = 1).
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    Block b = make_block(g, 3.0);
    const double c_h = 1e-4 * b.ps.cs[0] / b.prm.h;  // Balsara's floor, 1e-4 c/h = 5,000 1/s
    auto heating = [&](bool balsara, double alpha, double beta) {
      ContinuumParams prm = b.prm;
      prm.alpha = alpha;
      prm.beta = beta;
      prm.balsara = false;
      continuum_rates(b.ps, b.nl, prm);  // D and spin of this field (what the switch reads)
      prm.balsara = balsara;
      continuum_rates(b.ps, b.nl, prm);
      return b.ps.de;
    };
    // Simple shear, γ = 1e5 1/s: ∇·v = 0, |∇×v| = γ, so f = 0 to the gradient's round-off.
    const double gamma = 1e5;
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, gamma * b.ps.x[i][0]);
    const std::vector<double> shear_plain = heating(false, 1, 0), shear_bal = heating(true, 1, 0);
    const std::vector<double> quad_plain = heating(false, 0, 1), quad_bal = heating(true, 0, 1);
    // Uniaxial compression v = (0, −ε̇ z), ε̇ = 1e6 1/s: ∇×v = 0, f = ε̇/(ε̇ + 1e-4 c/h) = 0.995.
    const double rate = 1e6, f_exact = rate / (rate + c_h);
    for (std::size_t i = 0; i < b.ps.size(); ++i) b.ps.v[i] = Vec2(0.0, -rate * b.ps.x[i][1]);
    const std::vector<double> comp_plain = heating(false, 1, 0), comp_bal = heating(true, 1, 0);
    double shear_ratio = 0.0, comp_err = 0.0, quad_err = 0.0, shear_min = 1e300, quad_min = 1e300;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      if (!interior(b, i, false)) continue;
      shear_min = std::min(shear_min, shear_plain[i]);
      quad_min = std::min(quad_min, quad_plain[i]);
      shear_ratio = std::max(shear_ratio, std::abs(shear_bal[i] / shear_plain[i]));
      quad_err = std::max(quad_err, std::abs(quad_bal[i] / quad_plain[i] - 1.0));
      comp_err = std::max(comp_err, std::abs(comp_bal[i] / comp_plain[i] / f_exact - 1.0));
    }
    INFO(to_string(g) << ": shear heating of the linear term without the switch ≥ " << shear_min
                      << " W/kg, with it at most " << shear_ratio << " of that; quadratic term: ≥ " << quad_min
                      << " W/kg, changed by " << quad_err << "; compression: worst |ratio/f − 1| " << comp_err);
    CHECK(shear_min > 0.0);     // the plain viscosity does heat a shear (the defect)
    CHECK(shear_ratio < 1e-3);  // the switch: ∇·v/|∇×v| is the lattice's round-off there
    CHECK(quad_min > 0.0);
    CHECK(quad_err < 1e-12);    // the quadratic term is not switched
    CHECK(comp_err < 2e-3);     // ε̇ from the sums to 1e-4 (above); f_j of a neighbour by the edge within 1e-3
  }
}
