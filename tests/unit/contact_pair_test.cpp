// Two small bodies pressed into each other, for each contact formulation (physics/contact.h:
// "paper", "signed_gap", "colour_potential"), in plane strain and axisymmetry (issue 34, item 6):
// the force on each body points away from the other while they overlap, is exactly zero once
// they are farther apart than the formulation's reach, and the two bodies' forces are equal and
// opposite (Σ m a over all particles zero to round-off). Where the formulation states what a flat
// face pressed by p carries, the total is checked against it.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "kernel/cubic_spline.h"
#include "material/body_model.h"
#include "neighbor/cell_list.h"
#include "physics/contact.h"
#include "scene/laws.h"
#include "scene/scene.h"

using namespace csph;

namespace {

constexpr double kH = 2e-4, kD = kH / 1.5;   // h and the spacing d = h/nph
constexpr double kRho = 7850.0, kC = 4600.0;  // density, sound speed (ρc² the p_wave modulus)
constexpr double kE = 200e9;                  // Young's modulus (the paper's E* = E/2)
constexpr int kCols = 6, kRows = 3;           // each body: 6 columns × 3 rows

// The contact options as a scene sets them: parse_scene fills the formulation's own defaults
// (scene.cpp: "paper" threshold 0.88, Young's E*, dr·dz colour volumes; the others 0.99, ρc², the
// smaller of the two sums).
SceneDesc scene_for(const std::string& formulation, Geometry g) {
  const bool axi = g == Geometry::axisymmetric;
  const nlohmann::json mat = {{"density", kRho}, {"shear_modulus", 80e9}, {"youngs_modulus", kE},
                              {"eos", {{"type", "mie_gruneisen"}, {"c0", kC}, {"s", 1.5}, {"gamma0", 2.0}}}};
  auto box = [&](double z0, double z1) {
    return nlohmann::json{{"type", "box"}, {"min", {axi ? 0.0 : -3 * kD, z0}}, {"max", {axi ? 6 * kD : 3 * kD, z1}}};
  };
  const nlohmann::json j = {
      {"geometry", axi ? "axisymmetric" : "plane_strain"},
      {"resolution", {{"h", kH}, {"nph", 1.5}}},
      {"time", {{"end_s", 1e-6}, {"dt_s", 1e-9}}},
      {"contact", {{"method", "csph"}, {"formulation", formulation}}},
      {"materials", {{"steel", mat}}},
      {"bodies", {{{"name", "a"}, {"material", "steel"}, {"shape", box(-3 * kD, 0.0)}},
                  {{"name", "b"}, {"material", "steel"}, {"shape", box(kD, 4 * kD)}}}},
      {"output", nlohmann::json::object()}};
  return parse_scene(j, "contact-pair.json");
}

struct Bodies {
  SceneDesc scene;
  std::vector<BodyModel> models;
  ParticleSet ps;
};

// Body A below z = 0 (rows at z = −(k + ½)d), body B its mirror image about z = gap/2 (its face
// at z = gap: gap < 0 overlaps by −gap). Plane strain centred on x = 0, axisymmetric from the axis
// out. `jitter` (spacings) and `speed` (m/s, random, plus A moving up and B down at speed)
// break the symmetry when non-zero.
Bodies make(const std::string& formulation, Geometry g, double gap, double jitter = 0.0, double speed = 0.0,
            unsigned seed = 1) {
  const bool axi = g == Geometry::axisymmetric;
  Bodies b{scene_for(formulation, g), {}, {}};
  for (int k = 0; k < 2; ++k) {
    BodyModel m;
    m.E = kE;
    m.rho0 = kRho;
    b.models.push_back(m);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int body = 0; body < 2; ++body)
    for (int k = 0; k < kRows; ++k)
      for (int i = 0; i < kCols; ++i) {
        const std::size_t n = b.ps.size();
        b.ps.resize(n + 1);
        const double x = (axi ? 0.0 : -3 * kD) + (i + 0.5) * kD + jitter * kD * u(rng);
        const double za = -(k + 0.5) * kD;
        const double z = (body == 0 ? za : gap - za) + jitter * kD * u(rng);
        b.ps.x[n] = Vec2(axi ? std::max(x, 0.1 * kD) : x, z);
        b.ps.v[n] = Vec2(speed * u(rng), (body == 0 ? 1.0 : -1.0) * speed + speed * u(rng));
        b.ps.rho[n] = kRho;
        b.ps.cs[n] = kC;
        b.ps.spacing[n] = kD;
        b.ps.m[n] = kRho * kD * kD * (axi ? 2.0 * M_PI * b.ps.x[n][0] : 1.0);
        b.ps.body[n] = body;
      }
  return b;
}

struct Result {
  Vec2 force[2];       // Σ m a over each body's particles, N (per unit depth in plane strain)
  Vec2 net;            // Σ m a over all particles
  double abs_sum = 0;  // Σ |m a| componentwise, the scale of the round-off
  double worst_wrong_sign = 0;  // largest per-particle F_z pointing towards the other body, N
  int pairs = 0;
  double energy = 0;
};

// One contact evaluation (Contact::compute, as Simulation drives it: candidates from the cell
// list with a skin, the same-body list for the colour sums), from ps.dv zeroed.
Result evaluate(Bodies& b) {
  Contact c(contact_setup(b.scene), b.models);
  const double skin = 0.25 * kH;
  CellList cells;
  cells.build(b.ps.x, 2.0 * kH + skin);
  NeighborList same;
  cells.neighbors(b.ps.x, b.ps.body, NeighborFilter{true, false}, same);
  c.set_candidates(b.ps, cells, b.ps.x, skin);
  std::fill(b.ps.dv.begin(), b.ps.dv.end(), Vec2(0, 0));
  c.compute(b.ps, same);
  Result r;
  r.force[0] = r.force[1] = r.net = Vec2(0, 0);
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    const Vec2 f = b.ps.m[i] * b.ps.dv[i];
    r.force[b.ps.body[i]] += f;
    r.net += f;
    r.abs_sum += std::abs(f[0]) + std::abs(f[1]);
    const double towards = b.ps.body[i] == 0 ? f[1] : -f[1];  // A is below B
    r.worst_wrong_sign = std::max(r.worst_wrong_sign, towards);
  }
  r.pairs = c.active_pairs();
  r.energy = c.spring_energy();
  // The reach the candidates were built for: used by the "apart" case below.
  return r;
}

double reach_of(Bodies& b) { return Contact(contact_setup(b.scene), b.models).reach(b.ps); }

const char* name(Geometry g) { return g == Geometry::axisymmetric ? "axisymmetric" : "plane strain"; }

}  // namespace

TEST_CASE("contact pair: each formulation pushes two overlapping bodies apart, equally and oppositely, "
          "and not at all beyond its reach", "[unit][contact]") {
  for (const std::string f : {"paper", "signed_gap", "colour_potential"})
    for (Geometry g : {Geometry::plane_strain, Geometry::axisymmetric}) {
      const bool axi = g == Geometry::axisymmetric;
      // Overlapping by 0.2 d, on the lattice (B the mirror image of A) and then jittered by
      // ±0.1 d with random velocities of ±5 m/s plus a closing speed of 2 × 5 m/s.
      for (int variant = 0; variant < 2; ++variant) {
        Bodies b = variant == 0 ? make(f, g, -0.2 * kD) : make(f, g, -0.2 * kD, 0.1, 5.0, 7u);
        const Result r = evaluate(b);
        INFO(f << ", " << name(g) << (variant ? ", jittered, moving" : ", lattice, at rest") << ": " << r.pairs
                << " acting pairs; force on A (" << r.force[0][0] << ", " << r.force[0][1] << ") N, on B ("
                << r.force[1][0] << ", " << r.force[1][1] << ") N; Σ m a (" << r.net[0] << ", " << r.net[1]
                << ") N of Σ|m a| " << r.abs_sum << " N; largest per-particle pull towards the other body "
                << r.worst_wrong_sign << " N");
        REQUIRE(r.pairs > 0);
        // Repulsive (contact.h: "never attractive"): A, below, is pushed down, B up; and no
        // particle is pulled towards the other body (the pair forces act along n_av with a
        // non-negative magnitude, Eq. 16; the colour potential's along ∇c of a depth δ > 0).
        CHECK(r.force[0][1] < 0.0);
        CHECK(r.force[1][1] > 0.0);
        CHECK(r.worst_wrong_sign <= 1e-12 * r.abs_sum);
        // Equal and opposite (contact.h: "All apply F_j = −F_i (momentum to round-off)"; the pair
        // is evaluated once in (low, high) order, so the two sides are bit-identical): along the
        // axis in every formulation and geometry; across it in plane strain, and in axisymmetry for
        // the paper's and the signed gap's pair forces, which act along the pair normal n_av. The
        // colour potential's axisymmetric pair forces are −∇_i W and −∇_j W of the ring kernel,
        // whose radial parts differ (kernel/gaussian_ring.h): no radial momentum is conserved in
        // axisymmetry, so none is asked for there.
        CHECK(std::abs(r.net[1]) <= 1e-12 * r.abs_sum);
        if (!(axi && f == "colour_potential")) CHECK(std::abs(r.net[0]) <= 1e-12 * r.abs_sum);
        CHECK(r.energy > 0.0);
      }
      // Apart: B's face farther from A's than the contact's reach (Contact::reach, the largest
      // centre distance at which a pair can act: 2h, 3h for the axisymmetric colour potential,
      // at least Eq. 21's 1.118 d): no force on any particle, no pair, no spring energy.
      {
        Bodies probe = make(f, g, 0.0);
        const double reach = reach_of(probe);
        Bodies b = make(f, g, reach * 1.01 - kD);  // nearest centres across: 1.01 × reach
        const Result r = evaluate(b);
        INFO(f << ", " << name(g) << ", apart beyond the reach " << reach / kH << " h: " << r.pairs << " pairs, Σ|m a| "
                << r.abs_sum << " N");
        CHECK(r.pairs == 0);
        CHECK(r.abs_sum == 0.0);
        CHECK(r.energy == 0.0);
      }
    }
}

TEST_CASE("contact pair: a flat face pressed by p carries what the formulation says", "[unit][contact]") {
  // The lattice pair above (B the mirror image of A, overlap o = 0.2 d, at rest: no rate term).
  // Only the face rows' particles directly across act: Eq. 21 admits centre distances up to
  // sqrt((d/2)² + d²) = 1.118 d, and the diagonal neighbours across are sqrt(d² + 0.8² d²) =
  // 1.28 d apart. With B mirroring A every pair normal is the average ±(n_a − n_b)/|·| = ẑ
  // (Eqs. 22–23), so each of the 6 pairs has p = d0 − r·n = o (Eq. 24; the signed gap's the same
  // here).
  const double o = 0.2 * kD;
  SECTION("signed gap: the total is the contact stress K o/d0 times the face's area, exactly") {
    // contact.h: F_ij = σ_ij ½(A_i w_ij/S_i + A_j w_ij/S_j) n_av, A = V/d, Σ_j w_ij/S_i = 1: "A flat
    // face pressed by p then carries exactly σ whatever the kernel or h". K = 2K_aK_b/(K_a + K_b)
    // = ρc² (p_wave). Face area: 6 d per unit depth; axisymmetric Σ 2π r_k d over r_k = (k + ½) d,
    // k < 6, = π (6 d)², the disc's.
    for (Geometry g : {Geometry::plane_strain, Geometry::axisymmetric}) {
      Bodies b = make("signed_gap", g, -o);
      const Result r = evaluate(b);
      const double area = g == Geometry::axisymmetric ? M_PI * std::pow(kCols * kD, 2) : kCols * kD;
      const double expected = kRho * kC * kC * (o / kD) * area;
      INFO(name(g) << ": force on B " << r.force[1][1] << " N, expected σ·area = " << expected << " N");
      CHECK(r.pairs == kCols);
      CHECK(r.force[1][1] == Approx(expected).epsilon(1e-12));
      CHECK(r.force[0][1] == Approx(-expected).epsilon(1e-12));
    }
  }
  SECTION("paper, plane strain: Eq. 16's spring term summed over the 6 pairs") {
    // Eq. 16 at rest: F_i = −E* p/d0 n_av W_c A_i V_j, E* = E_iE_j/(E_i + E_j) = E/2 (Young's, the
    // paper formulation's default), A_i = h in plane strain, V_j = m/ρ = d², W_c the 2D cubic
    // spline at the pair's distance d − o.
    Bodies b = make("paper", Geometry::plane_strain, -o);
    const Result r = evaluate(b);
    const double w = CubicSpline2D{kH}.value(kD - o);
    const double expected = kCols * (0.5 * kE) * (o / kD) * w * kH * kD * kD;
    INFO("force on B " << r.force[1][1] << " N, expected " << expected << " N");
    CHECK(r.pairs == kCols);
    CHECK(r.force[1][1] == Approx(expected).epsilon(1e-12));
  }
}
