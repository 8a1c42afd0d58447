// Johnson–Cook damage on a whole scene: a smooth round bar pulled in tension fails where and
// when the law says (material/damage.h; issue 13).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "material/damage.h"
#include "scene_support.h"
#include "sim/fields.h"
#include "sim/simulation.h"

using namespace csph;
using json = nlohmann::json;

namespace {

// Steel with linear hardening σ_y = 400 MPa + 1 GPa·ε̄p (Considère's necking strain, where
// dσ_y/dε = σ_y, is 0.6: the bar stays uniform well past failure) and the damage law
// ε_f = 0.02 + 0.2 exp(−1.5 σ*), which is 0.14131 in uniaxial tension (σ* = 1/3).
json damaging_steel() {
  return {{"density", 7850}, {"shear_modulus", 80e9}, {"youngs_modulus", 200e9},
          {"eos", {{"type", "mie_gruneisen"}, {"c0", 4570}, {"s", 1.49}, {"gamma0", 1.93}}},
          {"strength", {{"type", "von_mises_power_law"}, {"yield_stress", 400e6},
                        {"hardening_modulus", 1e9}, {"hardening_exponent", 1.0}}},
          {"fracture", {{"type", "johnson_cook"}, {"D1", 0.02}, {"D2", 0.2}, {"D3", -1.5}}}};
}

}  // namespace

namespace {

// A smooth round bar pulled in tension until its first particle fails (the two tests below).
struct PulledBar {
  double t_first = -1, t_grips = 0, z_first = 0, ep_mid = 0, ep_min = 1e300, ep_max = 0, triax = NAN;
  double ep_between = 0;  // mean ε̄p of the particles between the markers at the first failure
  double ef = 0;
  double d_mid = NAN;  // mean D of the middle (|z| < 1.5 mm) at the first step past probe_time
  std::vector<std::string> modules, fields;
};

std::string describe(const PulledBar& b) {
  std::ostringstream o;
  o << "first failure at " << b.t_first * 1e6 << " us (grip kinematics: " << b.t_grips * 1e6 << " us), z = "
    << b.z_first * 1e3 << " mm; the middle's plastic strain then " << b.ep_mid << " (law: " << b.ef
    << "), its particles' mean " << b.ep_between << ", the gauge's " << b.ep_min << " to " << b.ep_max
    << "; mean triaxiality of the flowing middle " << b.triax;
  return o.str();
}

PulledBar pull_bar(const std::string& gradient_correction, double nonlocal_radius = 0.0,
                   double probe_time = INFINITY) {
  // A round bar 3 mm across and 12 mm long (axisymmetric, ring kernel); its 1 mm ends are grips
  // moving apart at ±v = 25 m/s (boundary condition prescribed_velocity), and the 10 mm between
  // them starts in the plastic stretch v_z = v·z/5 mm, v_r = −ε̇ r/2, so no wave is launched:
  // the gauge stretches at ε̇ ≈ 2v/L0 = 5000 1/s. The law here is ε_f = D1 + D2 = 0.14 (D3 = 0):
  // a particle fails when its own plastic strain reaches 0.14, whatever its triaxiality. The
  // SPH pressure of a stretched lattice is noisy row by row (±15 % of the mean at h = 0.3 mm;
  // the triaxiality of single particles spreads over 0.25–0.45), so with a triaxiality-
  // dependent ε_f the first particle to fail is the one whose noise is most tensile; the
  // timing test is kept free of that and the triaxiality is checked on its mean.
  PulledBar out;
  const double v = 25.0, L0 = 10e-3, ef = 0.14;
  out.ef = ef;
  const double sy_f = 400e6 + 1e9 * ef;  // flow stress at failure
  const json shape = {{"type", "cylinder"}, {"radius", 1.5e-3}, {"length", 12e-3}, {"center", {0.0, 0.0}}};
  json bar = test::body("bar", shape);
  bar["boundary_conditions"] = json::array(
      {{{"type", "prescribed_velocity"}, {"region", {0.0, 1.0, 5e-3, 1.0}}, {"velocity", {0.0, v}}},
       {{"type", "prescribed_velocity"}, {"region", {0.0, 1.0, -1.0, -5e-3}}, {"velocity", {0.0, -v}}}});
  json mat = damaging_steel();
  mat["fracture"] = {{"type", "johnson_cook"}, {"D1", 0.04}, {"D2", 0.1}, {"D3", 0.0}};
  if (nonlocal_radius > 0.0) mat["fracture"]["nonlocal_radius"] = nonlocal_radius;
  // Grip kinematics (INFO only): the mean true strain ln(1 + 2vt/L0) reaches ε_f + σ_y/E at
  // 31.0 µs; the middle of the gauge strains faster than the mean (the grips hold the bar's
  // ends from contracting), so it fails earlier than that.
  const double t_grips = L0 * (std::exp(ef + sy_f / 200e9) - 1.0) / (2.0 * v);
  out.t_grips = t_grips;
  json sc = test::base_scene("axisymmetric", json::array({bar}), "csph", 1.5 * t_grips);
  sc["resolution"] = {{"h", 3e-4}, {"nph", 1.5}};
  sc["materials"] = {{"steel", mat}};
  sc["time"] = {{"end_s", 1.5 * t_grips}, {"cfl", 0.3}};
  sc["kernel"] = {{"gradient_correction", gradient_correction}};
  Simulation sim(test::scene(sc));
  out.modules = sim.modules();
  for (const auto& f : registered_fields(sim)) out.fields.push_back(f.name);
  auto& ps = sim.particles();
  const double rate = 2.0 * v / L0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.fixed[i]) ps.v[i] = Vec2(-0.5 * rate * ps.x[i][0], v * ps.x[i][1] / (0.5 * L0));

  // Two markers on the axis row at z ≈ ±1.5 mm measure the middle's own true strain.
  int lo = -1, hi = -1;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto better = [&](int k, double z) {
      return k < 0 || std::abs(ps.x[i][1] - z) + ps.x[i][0] < std::abs(ps.x[k][1] - z) + ps.x[k][0];
    };
    if (better(lo, -1.5e-3)) lo = int(i);
    if (better(hi, 1.5e-3)) hi = int(i);
  }
  const double gap0 = ps.x[hi][1] - ps.x[lo][1];
  double strain_at_first = 0, triax_sum = 0;
  long triax_n = 0;
  while (sim.time() < 1.5 * t_grips && (out.t_first < 0 || (probe_time < INFINITY && std::isnan(out.d_mid)))) {
    sim.advance();
    REQUIRE(!sim.check());
    if (std::isnan(out.d_mid) && sim.time() >= probe_time) {
      double sum = 0.0;
      long count = 0;
      for (std::size_t k = 0; k < ps.size(); ++k)
        if (std::abs(ps.x[k][1]) < 1.5e-3) {
          sum += ps.damage[k];
          ++count;
        }
      out.d_mid = sum / double(std::max(count, 1L));
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.failed[i] && out.t_first < 0) {
        out.t_first = sim.time();
        out.z_first = ps.x[i][1];
        strain_at_first = std::log((ps.x[hi][1] - ps.x[lo][1]) / gap0);
        long n_between = 0;
        for (std::size_t k = 0; k < ps.size(); ++k) {
          if (std::abs(ps.x[k][1]) < 4.5e-3 && !ps.fixed[k]) {
            out.ep_min = std::min(out.ep_min, ps.plastic_strain[k]);
            out.ep_max = std::max(out.ep_max, ps.plastic_strain[k]);
          }
          if (ps.x[k][1] > ps.x[lo][1] && ps.x[k][1] < ps.x[hi][1]) {
            out.ep_between += ps.plastic_strain[k];
            ++n_between;
          }
        }
        out.ep_between /= double(std::max(n_between, 1L));
      }
      if (!ps.failed[i] && std::abs(ps.x[i][1]) < 2e-3 && ps.plastic_strain[i] > 0.01) {
        triax_sum += triaxiality(ps.p[i], ps.S[i]);
        ++triax_n;
      }
    }
  }
  out.triax = triax_n ? triax_sum / triax_n : NAN;
  out.ep_mid = strain_at_first - sy_f / 200e9;
  INFO("gradient " << gradient_correction << ": " << describe(out));
  REQUIRE(out.t_first > 0);
  return out;
}

}  // namespace

TEST_CASE("Johnson-Cook damage: a smooth bar in tension fails in its gauge at the law's strain",
          "[case][damage]") {
  const PulledBar b = pull_bar("none");
  const auto& mods = b.modules;
  CHECK(std::find(mods.begin(), mods.end(), "fracture_johnson_cook") != mods.end());
  CHECK(std::find(mods.begin(), mods.end(), "fracture_pmin") == mods.end());
  // The frames carry D and the failure flag (the renderer draws any of them by name).
  CHECK(std::find(b.fields.begin(), b.fields.end(), "damage") != b.fields.end());
  CHECK(std::find(b.fields.begin(), b.fields.end(), "failed") != b.fields.end());
  INFO(describe(b));
  // Uniform uniaxial tension: the middle's mean triaxiality is 1/3; 5 %, the mean's share of
  // the row-by-row pressure noise above (measured 0.345).
  CHECK(b.triax == Approx(1.0 / 3.0).epsilon(0.05));
  // When: the first particle fails as the gauge's most strained particle reaches ε_f (1 %:
  // one step's strain increment is 1e-4 of it), and then the kinematic plastic strain of the
  // middle, ln(gap/gap0) − σ_y/E between the markers, is ε_f to 6 %: measured 0.1475, 5.4 %
  // above every particle's ε̄p (0.057–0.140 over the gauge) — the ring kernel's strain rate
  // reads about 5 % low on this stretched lattice, so a bar fails about 5 % later in
  // kinematic strain than the law says (docs/scene.md, "fracture").
  CHECK(b.ep_max == Approx(b.ef).epsilon(0.01));
  CHECK(b.ep_mid == Approx(b.ef).epsilon(0.06));
  // Where: in the gauge, not at a grip (the grips start at |z| = 5 mm).
  CHECK(std::abs(b.z_first) < 4.5e-3);
}

TEST_CASE("Johnson-Cook damage: with the normalized gradient the bar fails at the law's kinematic strain",
          "[case][damage]") {
  // The same bar with kernel.gradient_correction = "normalized": the particles' strain rates
  // are exact for a linear velocity field, so the plastic strain the particles between the
  // markers carry is the kinematic one, ln(gap/gap0) − σ_y/E: to 2 % (measured 0.3 %: 0.1325
  // against 0.1328; 2 % is a seventh of the plain sums' shortfall, so the check tells the two
  // apart). With the paper's plain sums (test above) the same particles carry 15 %
  // less than the kinematic strain (0.1250 against 0.1475), so damage, which adds up ε̄p,
  // lags the deformation by as much: the first particle fails at 27.1 µs instead of 24.5 µs.
  // (Either way the first to fail is at z ≈ −3.6 to −3.8 mm, where the gauge meets the grips'
  // constraint and strains fastest; so its ε_f is reached before the middle's.)
  const PulledBar b = pull_bar("normalized");
  INFO(describe(b));
  CHECK(b.triax == Approx(1.0 / 3.0).epsilon(0.05));
  CHECK(b.ep_max == Approx(b.ef).epsilon(0.01));
  CHECK(b.ep_between == Approx(b.ep_mid).epsilon(0.02));
  CHECK(std::abs(b.z_first) < 4.5e-3);
}

TEST_CASE("Johnson-Cook damage refuses a material it cannot grow in", "[case][damage]") {
  // Damage grows with plastic strain: an elastic material cannot carry it.
  json mat = damaging_steel();
  mat["strength"] = {{"type", "elastic"}};
  const json shape = {{"type", "cylinder"}, {"radius", 1e-3}, {"length", 2e-3}, {"center", {0.0, 0.0}}};
  json sc = test::base_scene("axisymmetric", json::array({test::body("b", shape)}));
  sc["materials"] = {{"steel", mat}};
  CHECK_THROWS_WITH(test::scene(sc), Catch::Contains("materials.steel.fracture.type") && Catch::Contains("plastic"));
  // D5 needs a temperature, which only a Johnson–Cook strength carries.
  mat = damaging_steel();
  mat["fracture"]["D5"] = 0.6;
  sc["materials"] = {{"steel", mat}};
  CHECK_THROWS_WITH(test::scene(sc), Catch::Contains("fracture.D5"));
}

TEST_CASE("Johnson-Cook damage is built only where a scene asks for it, and combines with P_min", "[case][damage]") {
  const json shape = {{"type", "cylinder"}, {"radius", 1e-3}, {"length", 2e-3}, {"center", {0.0, 0.0}}};
  json sc = test::base_scene("axisymmetric", json::array({test::body("b", shape)}));
  const auto has = [](const Simulation& s, const char* m) {
    return std::find(s.modules().begin(), s.modules().end(), m) != s.modules().end();
  };
  {  // no fracture: neither module, and no damage field in the frames
    Simulation sim(test::scene(sc));
    CHECK_FALSE(has(sim, "fracture_johnson_cook"));
    CHECK_FALSE(has(sim, "fracture_pmin"));
    for (const auto& f : registered_fields(sim)) CHECK(f.name != "damage");
  }
  json mat = damaging_steel();
  mat["fracture"]["pmin"] = -2e9;  // both: a particle fails by whichever comes first
  sc["materials"] = {{"steel", mat}};
  Simulation sim(test::scene(sc));
  CHECK(has(sim, "fracture_johnson_cook"));
  CHECK(has(sim, "fracture_pmin"));
}

TEST_CASE("Johnson-Cook damage: the nonlocal average leaves a uniformly stretched gauge as the local law has it",
          "[case][damage]") {
  // fracture.nonlocal_radius (physics/nonlocal_average.h) averages the plastic strain increment
  // over R: where the flow is uniform the average is the particle's own, so the middle of the
  // gauge (|z| < 1.5 mm, strained uniformly, docs/perforation.md) gathers the same damage as with
  // the local law. R = 0.9 mm = 3h, within the bar's 1.5 mm radius; compared at 20 µs, 0.8 of
  // the local run's first failure. Where the strain is not uniform — the gauge's ends, where the
  // grips' constraint concentrates it and the local bar first fails — the average lowers the
  // peak, so the nonlocal bar fails later (measured 25.6 µs against 24.5 µs). Tolerance 0.5 %
  // on the middle's D (measured 0.05 %: 0.78198 against 0.78241): the average near the bar's
  // surface takes in a neighbourhood cut by it, where the SPH strain is not quite uniform.
  const PulledBar local = pull_bar("normalized", 0.0, 20e-6);
  const PulledBar nonlocal = pull_bar("normalized", 0.9e-3, 20e-6);
  INFO("local: " << describe(local) << "; D of the middle at 20 us " << local.d_mid);
  INFO("nonlocal: " << describe(nonlocal) << "; D of the middle at 20 us " << nonlocal.d_mid);
  CHECK(std::find(nonlocal.modules.begin(), nonlocal.modules.end(), "damage_nonlocal") != nonlocal.modules.end());
  CHECK(std::find(local.modules.begin(), local.modules.end(), "damage_nonlocal") == local.modules.end());
  REQUIRE(local.d_mid > 0.3);  // the comparison is made well into the damage's growth
  CHECK(nonlocal.d_mid == Approx(local.d_mid).epsilon(0.005));
  CHECK(nonlocal.t_first > local.t_first);
}

TEST_CASE("a failed particle that has lost its deviatoric stress signals at the bulk sound speed", "[case][damage]") {
  // The longitudinal speed of a solid is c² = c_bulk² + 4G/(3ρ); debris, which carries no
  // deviatoric stress, has c_bulk alone. (Before: 4G/(3ρ) stayed, and a debris particle flying
  // apart at ρ = 3 kg/m³ read c = 1.7e5 m/s and set the whole run's time step.) A block at rest,
  // half its particles marked failed: after one step each pair of particles at the same density
  // differs by 4G/(3ρ) in c², to round-off (1e-9: the EOS at the same ρ and e).
  const json shape = {{"type", "cylinder"}, {"radius", 1e-3}, {"length", 2e-3}, {"center", {0.0, 0.0}}};
  json sc = test::base_scene("axisymmetric", json::array({test::body("b", shape)}));
  sc["materials"] = {{"steel", damaging_steel()}};
  Simulation sim(test::scene(sc));
  ParticleSet& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); i += 2) ps.failed[i] = 1;
  sim.advance();
  const double G = 80e9;
  int compared = 0;
  for (std::size_t i = 0; i + 1 < ps.size(); i += 2) {
    const double rho = ps.rho[i];
    if (std::abs(ps.rho[i + 1] - rho) > 1e-12 * rho) continue;  // only pairs at one density
    INFO("particle " << i << ": failed c = " << ps.cs[i] << ", intact " << ps.cs[i + 1]);
    CHECK(ps.cs[i + 1] * ps.cs[i + 1] - ps.cs[i] * ps.cs[i] == Approx(4.0 * G / (3.0 * rho)).epsilon(1e-9));
    ++compared;
  }
  INFO("pairs compared: " << compared);
  CHECK(compared > 10);
}

TEST_CASE("fracture.debris_min_density holds a failed particle's density up, and only below the floor",
          "[case][damage]") {
  // A cylinder of debris (every particle failed) set expanding homogeneously, v = λx: debris
  // carries no tension and no deviatoric stress, and the viscosity acts only on approaching pairs,
  // so nothing slows it and each particle flies ballistically, x = x0 (1 + λt). The continuity
  // equation then has ρ = ρ_start / (1 + λt)³ exactly (∇·v = 3λ/(1 + λt) in r, z and θ). At
  // λt = 0.5 that is 0.296 ρ_start: a floor of 0.2 ρ0 must leave it alone, one of 0.5 ρ0 must hold
  // every particle at 0.5 ρ0 exactly. The normalized gradient is exact for a linear field, so
  // the free expansion's error is the leapfrog's O(dt²) and the stretched lattice's round-off
  // (measured 0.12 % at the end, on the interior); tolerance 1 %.
  const double lambda = 1e5, t_end = 5e-6, rho0 = 7850.0;
  const json shape = {{"type", "cylinder"}, {"radius", 1.5e-3}, {"length", 3e-3}, {"center", {0.0, 0.0}}};
  struct Out {
    double worst_free = 0, min_rho = 1e300, worst_floor = 0, worst_v = 0;
    int interior = 0;
  };
  auto run = [&](double floor) {
    json sc = test::base_scene("axisymmetric", json::array({test::body("b", shape)}), "csph", t_end);
    json mat = damaging_steel();
    mat["fracture"]["debris_min_density"] = floor;
    sc["materials"] = {{"steel", mat}};
    // normalized: the lattice stretches to 1.5 times its spacing under a fixed h, where the
    // plain sums' divergence of a linear field reads 17 % low by the end (measured)
    sc["kernel"] = {{"gradient_correction", "normalized"}};
    Simulation sim(test::scene(sc));
    ParticleSet& ps = sim.particles();
    const std::vector<Vec2> x0 = ps.x;
    const std::vector<double> rho_start = ps.rho;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps.failed[i] = 1;
      ps.v[i] = lambda * ps.x[i];
    }
    while (sim.time() < t_end * (1 - 1e-12)) sim.advance();
    Out o;
    const double s = 1.0 + lambda * sim.time();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      o.min_rho = std::min(o.min_rho, ps.rho[i]);
      o.worst_v = std::max(o.worst_v, (ps.v[i] - lambda * x0[i]).norm() / (lambda * 1.5e-3));
      // interior: more than the kernel's reach 2h = 0.4 mm (scaled by the stretch) from a surface
      if (x0[i][0] > 1.0e-3 || std::abs(x0[i][1]) > 1.0e-3) continue;
      ++o.interior;
      o.worst_free = std::max(o.worst_free, std::abs(ps.rho[i] * s * s * s / rho_start[i] - 1.0));
      o.worst_floor = std::max(o.worst_floor, std::abs(ps.rho[i] / (floor * rho0) - 1.0));
    }
    return o;
  };
  const Out low = run(0.2), high = run(0.5);
  INFO("free expansion, floor 0.2: interior " << low.interior << ", worst |rho/exact - 1| = " << low.worst_free
       << ", min rho/rho0 " << low.min_rho / rho0 << "; floor 0.5: min rho/rho0 " << high.min_rho / rho0
       << ", worst |rho/floor - 1| (interior) " << high.worst_floor << "; worst velocity change " << low.worst_v
       << ", " << high.worst_v);
  REQUIRE(low.interior > 50);
  CHECK(low.worst_free < 0.01);
  CHECK(low.min_rho >= 0.2 * rho0);
  CHECK(high.min_rho >= 0.5 * rho0);
  CHECK(high.worst_floor < 1e-12);
  // the floor adds no force: debris in tension has none, so every particle keeps its velocity
  CHECK(low.worst_v < 1e-9);
  CHECK(high.worst_v < 1e-9);
}

TEST_CASE("damage is bounded at 1: a failure strain at its floor fails a particle, D stays 1", "[case][damage]") {
  // tests/cli/scenes/pulled_bar.json (grips at ±5 m/s, 4 µs) with a law whose failure strain is
  // never positive (D1 + D2 = −0.1, D3 = 0): ε_f is floored at 1e-12, so a particle's first
  // plastic step adds Δε̄p/1e-12 to D. Before D was bounded that drove max_damage to 1e9 (the
  // sphere on Al 6061-T6 of issue 33: 5.0e9, and the damage colour bar with it). D = 1 exactly
  // for a failed particle, and no D above it (the bound is min(1, D + ΔD): exact).
  std::ifstream in(std::string(CSPH_SOURCE_DIR) + "/tests/cli/scenes/pulled_bar.json");
  json sc = json::parse(in);
  sc["materials"]["steel"]["fracture"] = {{"type", "johnson_cook"}, {"D1", -0.5}, {"D2", 0.4}, {"D3", 0.0}};
  const SceneDesc desc = parse_scene(sc, "pulled_bar.json");
  REQUIRE(desc.input_warnings.size() == 1);  // and the input says so
  Simulation sim(desc);
  while (sim.time() < desc.end_s * (1 - 1e-12)) sim.advance();
  const auto& ps = sim.particles();
  const long failed = std::count(ps.failed.begin(), ps.failed.end(), 1);
  const double dmax = *std::max_element(ps.damage.begin(), ps.damage.end());
  INFO(failed << " failed, max D " << dmax);
  REQUIRE(failed > 0);
  CHECK(dmax == 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.failed[i]) CHECK(ps.damage[i] == 1.0);
}
