// The colour-potential contact (contact.formulation "colour_potential", physics/contact.h): with
// the particles' own parameters held still (ρ, c, m, d: K, V, A_i, d0 as functions of them) its
// forces are the exact gradient of its energy Σ U_iB (Contact::spring_energy), in axisymmetry
// and plane strain, and the energy is continuous where a neighbour crosses the colour kernel's
// cut-off (issue 33, item 6). Also the axisymmetric colour kernel itself (ColourRing).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "kernel/gaussian_ring.h"
#include "material/body_model.h"
#include "neighbor/cell_list.h"
#include "physics/contact.h"
#include "scene/laws.h"
#include "scene/scene.h"

using namespace csph;

namespace {

// Two bodies' particles, pressed into each other: A below z = 0, B above z = −0.3 d (B's lattice
// finer and shifted across), both jittered by ±0.15 spacings, with per-particle densities, sound
// speeds and spacings scattered by ±5 % so that B's colour-weighted modulus and spacing vary
// along its face. Axisymmetric: from the axis out; plane strain: centred on x = 0.
struct Pair {
  SceneDesc scene;
  std::vector<BodyModel> models;
  ParticleSet ps;
  CellList cells;
  NeighborList same;
};

void add_block(ParticleSet& ps, bool axi, int body, int nr, int nz, double d, double x0, double z0, std::mt19937& rng) {
  std::uniform_real_distribution<double> jit(-0.15, 0.15), scat(0.95, 1.05);
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nr; ++i) {
      const std::size_t n = ps.size();
      ps.resize(n + 1);
      const double r = x0 + (i + 0.5) * d + jit(rng) * d, z = z0 + (k + 0.5) * d + jit(rng) * d;
      ps.x[n] = Vec2(axi ? std::max(r, 0.1 * d) : r, z);
      ps.v[n] = Vec2(0, 0);
      ps.rho[n] = 7850.0 * scat(rng);
      ps.cs[n] = 5000.0 * scat(rng);
      ps.spacing[n] = d * scat(rng);
      ps.m[n] = ps.rho[n] * d * d * (axi ? 2.0 * M_PI * ps.x[n][0] : 1.0);
      ps.body[n] = body;
    }
}

Pair make_bodies(Geometry g, unsigned seed) {
  const bool axi = g == Geometry::axisymmetric;
  Pair p;
  p.scene.geometry = g;
  p.scene.h = 2e-4;
  p.scene.contact.method = "csph";
  p.scene.contact.formulation = "colour_potential";
  p.scene.contact.stiffness_coefficient = "p_wave";  // K = ρc² of each particle's state
  for (int b = 0; b < 2; ++b) {
    BodyModel m;
    m.E = 200e9;
    p.models.push_back(m);
  }
  const double h = p.scene.h, d = h / 1.5;
  std::mt19937 rng(seed);
  add_block(p.ps, axi, 0, 8, 5, d, axi ? 0.0 : -4 * d, -5 * d, rng);              // A: 40 particles
  add_block(p.ps, axi, 1, 9, 8, 0.8 * d, axi ? 0.0 : -3.3 * d, -0.3 * d, rng);   // B: 72 particles
  p.cells.build(p.ps.x, 3.5 * h);
  p.cells.neighbors(p.ps.x, p.ps.body, NeighborFilter{true, false}, p.same);
  return p;
}

struct State {
  double U;
  std::vector<Vec2> F;
};

// The contact's energy and forces at the particles' current positions (velocities zero: no
// rate term). The candidates are found once, with a skin far wider than any step here.
State evaluate(Pair& p, Contact& c) {
  std::fill(p.ps.dv.begin(), p.ps.dv.end(), Vec2(0, 0));
  c.compute(p.ps, p.same);
  return {c.spring_energy(), c.force()};
}

}  // namespace

TEST_CASE("colour kernel (axisymmetric): its gradient is exact, it and its gradient vanish at the 3h cut-off, a full support sums to 1",
          "[unit][contact][kernel]") {
  const double h = 2e-4, eps = 1e-7 * h;
  const ColourRing k{h, 3.0};  // the contact's cut-off (physics/contact.cpp: kColourCut)
  double worst = 0.0;
  for (double ri : {0.0, 0.3 * h, 1.1 * h, 7.0 * h, 60.0 * h})
    for (double dr : {0.0, 0.45 * h, -0.8 * h, 1.3 * h, 2.2 * h})
      for (double z : {0.0, 0.6 * h, -1.2 * h, 2.1 * h}) {
        const double rj = std::max(0.0, ri + dr);
        if ((ri - rj) * (ri - rj) + z * z >= 8.9 * h * h) continue;
        const ColourRing::Eval e = k.eval(ri, rj, z);
        const double scale = e.w / h;
        auto fd = [&](double a, double b, double c, double a2, double b2, double c2) {
          return (k.eval(a, b, c).w - k.eval(a2, b2, c2).w) / (2 * eps);
        };
        const double dri = ri > eps ? fd(ri + eps, rj, z, ri - eps, rj, z) : e.dri;
        const double drj = rj > eps ? fd(ri, rj + eps, z, ri, rj - eps, z) : e.drj;
        const double dz = fd(ri, rj, z + eps, ri, rj, z - eps);
        worst = std::max({worst, std::abs(dri - e.dri) / scale, std::abs(drj - e.drj) / scale, std::abs(dz - e.dz) / scale});
      }
  INFO("largest error of the analytic gradient against central differences, in units of W/h: " << worst);
  CHECK(worst < 1e-6);
  // At the cut-off: value and gradient zero from inside, as from outside.
  const ColourRing::Eval in = k.eval(5 * h, 5 * h + 1.8 * h, 2.4 * h * (1 - 1e-9));
  const ColourRing::Eval peak = k.eval(5 * h, 5 * h, 0.0);
  INFO("W at 3h(1 − 1e-9): " << in.w / peak.w << " of the peak; |∇W| " << std::hypot(in.dri, in.dz) * h / peak.w);
  CHECK(in.w < 1e-15 * peak.w);
  CHECK(std::hypot(in.dri, in.dz) * h < 1e-7 * peak.w);
  // A full support far from the axis (r = 60 h): Σ V_j W over a fine lattice of rings is 1.
  const double dd = h / 8, r0 = 60 * h;
  double sum = 0.0;
  for (int a = -25; a <= 25; ++a)
    for (int b = -25; b <= 25; ++b) {
      const double rj = r0 + a * dd;
      sum += 2 * M_PI * rj * dd * dd * k.eval(r0, rj, b * dd).w;
    }
  INFO("full support at r = 60 h: " << sum);
  CHECK(sum == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("colour potential: the forces are the exact gradient of the contact's energy", "[unit][contact]") {
  // Each force component against the central difference of Σ U (step 1e-7 h) with every
  // particle's ρ, c, m and d held: the error, in units of the largest force, within 1e-5 (the
  // central difference's own error here is about 1e-9: round-off of U over the step; the
  // depth's table is piecewise linear in c, so a step across one of its nodes could add up to
  // the slope's jump there, ~1e-3 of that particle's term, and none does here). Measured: 6.5e-9
  // axisymmetric, 3.0e-9 plane strain (the forces before, with the Gaussian ring kernel cut at 2h
  // and the colour-weighted K and d0 taken as constants: 1.7e-3 and 2.6e-3).
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    const bool axi = g == Geometry::axisymmetric;
    Pair p = make_bodies(g, axi ? 11u : 12u);
    Contact c(contact_setup(p.scene), p.models);
    const double h = p.scene.h, eps = 1e-7 * h;
    c.set_candidates(p.ps, p.cells, p.ps.x, 0.5 * h);
    const State s0 = evaluate(p, c);
    double fmax = 0.0;
    int loaded = 0;
    for (const Vec2& f : s0.F) {
      fmax = std::max(fmax, f.norm());
      loaded += f.norm() > 0.0;
    }
    REQUIRE(s0.U > 0.0);
    REQUIRE(loaded > 20);
    double worst = 0.0, fz = 0.0;
    int worst_i = -1;
    for (std::size_t i = 0; i < p.ps.size(); ++i) {
      for (int a = 0; a < 2; ++a) {
        if (axi && a == 0 && p.ps.x[i][0] < 2 * eps) continue;
        const double x0 = p.ps.x[i][a];
        p.ps.x[i][a] = x0 + eps;
        const double up = evaluate(p, c).U;
        p.ps.x[i][a] = x0 - eps;
        const double um = evaluate(p, c).U;
        p.ps.x[i][a] = x0;
        const double fd = -(up - um) / (2 * eps);
        const double err = std::abs(fd - s0.F[i][a]) / fmax;
        if (err > worst) { worst = err; worst_i = int(i); }
      }
      fz += s0.F[i][1];
    }
    INFO((axi ? "axisymmetric" : "plane strain") << ": U = " << s0.U << " J, " << loaded << " loaded particles, largest force "
         << fmax << " N; largest error " << worst << " of it (particle " << worst_i << "); net axial force " << fz << " N");
    CHECK(worst < 1e-5);
    CHECK(std::abs(fz) < 1e-12 * fmax * p.ps.size());  // equal and opposite along the axis
  }
}

TEST_CASE("colour potential: the energy is continuous where a neighbour crosses the kernel's cut-off", "[unit][contact]") {
  // A particle j of B set on the colour kernel's cut-off (3h axisymmetric, 2h plane strain) of a
  // loaded particle i of A (i's energy holds j's
  // volume in its colour; j's the other way round), moved across it along r_ij by ±ε: U(x+ε) −
  // U(x−ε) must go to 0 with ε (here linearly, 2ε F·n: the force is continuous too). With the
  // Gaussian ring kernel cut at 2h, as before, it tended to the jump φ_i V_j W(2h) instead
  // (measured: −0.0159 J of U = 3.4 J at every ε).
  for (Geometry g : {Geometry::axisymmetric, Geometry::plane_strain}) {
    const bool axi = g == Geometry::axisymmetric;
    Pair p = make_bodies(g, axi ? 21u : 22u);
    Contact c(contact_setup(p.scene), p.models);
    const double h = p.scene.h, cut = (axi ? 3.0 : 2.0) * h;  // the colour kernel's support
    c.set_candidates(p.ps, p.cells, p.ps.x, 0.5 * h);
    State s0 = evaluate(p, c);
    // The most loaded particle of A, and the particle of B nearest to 2h from it, away from the axis.
    int i = -1;
    for (std::size_t k = 0; k < p.ps.size(); ++k)
      if (p.ps.body[k] == 0 && (i < 0 || s0.F[k].norm() > s0.F[i].norm()) && (!axi || p.ps.x[k][0] > 2 * h)) i = int(k);
    REQUIRE(i >= 0);
    int j = -1;
    double best = 1e300;
    for (std::size_t k = 0; k < p.ps.size(); ++k) {
      if (p.ps.body[k] != 1) continue;
      const Vec2 r = p.ps.x[k] - p.ps.x[i];
      if (r[1] <= 0.5 * h) continue;
      const double off = std::abs(r.norm() - cut);
      if (off < best) { best = off; j = int(k); }
    }
    REQUIRE(j >= 0);
    const Vec2 n = (p.ps.x[j] - p.ps.x[i]) / (p.ps.x[j] - p.ps.x[i]).norm();
    const Vec2 xc = p.ps.x[i] + cut * n;  // on the cut-off
    p.ps.x[j] = xc;
    s0 = evaluate(p, c);
    const double fn = s0.F[j].dot(n);
    double fmax = 0.0;
    for (const Vec2& f : s0.F) fmax = std::max(fmax, f.norm());
    // The energy's scale at i: |F_i| h. The cut Gaussian's jump, φ_i V_j W(2h), was 2.6e-3 of it.
    const double scale = s0.F[i].norm() * h;
    std::vector<double> jump;
    for (double e : {1e-3, 1e-5, 1e-7}) {
      p.ps.x[j] = xc + e * h * n;
      const double up = evaluate(p, c).U;
      p.ps.x[j] = xc - e * h * n;
      const double um = evaluate(p, c).U;
      jump.push_back(up - um);
    }
    p.ps.x[j] = xc;
    INFO((axi ? "axisymmetric" : "plane strain") << ": particle " << j << " of B on the cut-off of " << i << " of A (|F_i| h = "
         << scale << " J, U = " << s0.U << " J); U(x+ε) − U(x−ε) at ε = 1e-3, 1e-5, 1e-7 h: " << jump[0] << ", " << jump[1]
         << ", " << jump[2] << " J; −2ε F_j·n at 1e-7 h: " << -2e-7 * h * fn << " J");
    const double floor = 1e-13 * s0.U;  // round-off of U
    // → 0 with ε: a U continuous at the cut-off has U(x+ε) − U(x−ε) ≈ 2ε ∂U/∂x, linear in ε, so
    // the difference at 1e-5 h is 1e-2 of that at 1e-3 h (measured: 1e-2 to four digits, the
    // smooth part's); a U that jumps at the cut-off keeps the jump (ratio 1). Bound: twice the
    // linear rate.
    CHECK(std::abs(jump[1]) <= 2e-2 * std::abs(jump[0]) + floor);
    CHECK(std::abs(jump[2]) <= 1e-9 * scale + floor);
    // and the force on j there is the energy's gradient too (units of the largest force).
    CHECK(std::abs(jump[2] / (2e-7 * h) + fn) <= 1e-5 * fmax);
  }
}
