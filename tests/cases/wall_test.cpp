// The rigid frictionless wall (scene key `walls`, Simulation::apply_walls) against 1D elastic
// wave theory: an iron rod (configs/rod_anvil.json, the paper's rod of Tables 1–2: L = 20 mm,
// a = 1 mm, 10 m/s) onto an anvil. A rod on a rigid frictionless wall is the mirror half of the
// paper's two-rod impact at ±v (the mid-plane of two identical rods stays at rest and carries no
// shear), so 1D wave theory gives (validation.md's rod values, computed here from the inputs):
// bar speed c = sqrt(E/ρ0) = 4914.6 m/s, wall stress ρ0·c·v = 385.8 MPa while in contact,
// contact time 2L/c = 8.14 µs, rebound at +v, mid-rod stress −ρ0·c·v between L/2c and 3L/2c.
// The wall's own properties: no particle ever crosses the plane, and being frictionless it
// takes no tangential momentum (an oblique plane-strain rod keeps its sliding velocity exactly).
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cases/run_support.h"
#include "cases/scene_support.h"

using namespace csph;
using nlohmann::json;

namespace {

struct RodTheory {
  double rho = 7850, E = 189.6e9, L = 0.02, v = 10.0, a = 1e-3;
  double c() const { return std::sqrt(E / rho); }
  double stress() const { return rho * c() * v; }
  double contact_time() const { return 2 * L / c(); }
};

// What the wall did, step by step: the impulse it gave (the change of the total momentum along
// its normal, as the internal forces conserve momentum to round-off), and its geometry.
struct WallRun {
  double contact_end = -1;       // time of the last step of the first contact episode
  double impulse = 0;            // total normal impulse of that episode, kg·m/s (3D for axisymmetric)
  double mean_wall_stress = 0;   // impulse / (contact time · area), Pa; axisymmetric only
  double szz_mid_3_5us = 0;      // mean σzz at probe 0, 3–5 µs
  double final_mean_vn = 0;      // mean normal velocity at the end
  double final_mean_vt = 0;      // mean tangential velocity at the end
  double initial_mean_vt = 0;
  double min_clearance = 1e300;  // min over steps and particles of (distance to the plane − spacing/2)
  double min_distance = 1e300;   // min over steps and particles of the distance to the plane
  double energy_ratio = 0;       // E_end / E_0 (kinetic + internal)
  double balance_ratio = 0;      // the same with the wall's tally (Energies::total)
  double kinetic_ratio = 0;      // KE_end / KE_0
  int later_contacts = 0;        // steps with an impulse after the first episode ended
  double mean_vn_at_1us = 0, mean_vn_at_6us = 0;  // mean normal velocity at 1 and 6 µs
};

WallRun run_against_wall(const SceneDesc& sc) {
  REQUIRE(sc.walls.size() == 1);
  const WallDesc& wall = sc.walls[0];
  const Vec2 tangent(wall.normal[1], -wall.normal[0]);
  Simulation sim(sc);
  const auto& ps = sim.particles();
  const int probe = sc.probes.empty() ? -1 : sim.probe_particle(sc.probes[0]);
  auto momentum = [&](const Vec2& dir) {
    double p = 0, m = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      p += ps.m[i] * ps.v[i].dot(dir);
      m += ps.m[i];
    }
    return std::pair{p, m};
  };
  WallRun out;
  const auto [pt0, mass] = momentum(tangent);
  out.initial_mean_vt = pt0 / mass;
  const double p_scale = std::abs(momentum(wall.normal).first);
  const double e0 = sim.energies().total(), k0 = sim.energies().kinetic;
  double pn_prev = momentum(wall.normal).first;
  double szz_sum = 0;
  int szz_n = 0;
  bool episode_over = false;
  while (sim.time() < sc.end_s * (1 - 1e-12)) {
    sim.advance();
    if (auto bad = sim.check()) FAIL("unstable: " << bad->what);
    const double t = sim.time();
    const double pn = momentum(wall.normal).first;
    const double dp = pn - pn_prev;
    pn_prev = pn;
    // An impulse above round-off of the momentum means the wall acted in this step.
    const bool touching = std::abs(dp) > 1e-12 * p_scale;
    if (touching && !episode_over) {
      out.contact_end = t;
      out.impulse += dp;
    } else if (touching) {
      ++out.later_contacts;
    } else if (out.contact_end > 0 && t > out.contact_end + 0.5e-6) {
      episode_over = true;  // half a microsecond without an impulse: the body has left
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double d = (ps.x[i] - wall.point).dot(wall.normal);
      out.min_distance = std::min(out.min_distance, d);
      out.min_clearance = std::min(out.min_clearance, d - 0.5 * ps.spacing[i]);
    }
    if (out.mean_vn_at_1us == 0 && t >= 1e-6) out.mean_vn_at_1us = pn / mass;
    if (out.mean_vn_at_6us == 0 && t >= 6e-6) out.mean_vn_at_6us = pn / mass;
    if (probe >= 0 && t >= 3e-6 && t <= 5e-6) {
      szz_sum += -ps.p[probe] + ps.S[probe].zz;
      ++szz_n;
    }
  }
  if (szz_n) out.szz_mid_3_5us = szz_sum / szz_n;
  out.final_mean_vn = momentum(wall.normal).first / mass;
  out.final_mean_vt = momentum(tangent).first / mass;
  out.energy_ratio = (sim.energies().total() - sim.energies().wall) / e0;
  out.balance_ratio = sim.energies().total() / e0;
  out.kinetic_ratio = sim.energies().kinetic / k0;
  return out;
}

SceneDesc anvil(double h, double dt, double cutoff, const char* correction, double end_s,
                const char* method = "projection") {
  auto num = [](double x) { return json(x).dump(); };
  return load_scene(test::config("rod_anvil.json"),
                    {"resolution.h=" + num(h), "time.dt_s=" + num(dt), "kernel.cutoff=" + num(cutoff),
                     std::string("kernel.gradient_correction=\"") + correction + "\"",
                     "time.end_s=" + num(end_s), std::string("walls.0.method=\"") + method + "\""});
}

void report(const WallRun& r, const RodTheory& th) {
  UNSCOPED_INFO("contact ends " << r.contact_end * 1e6 << " µs (theory " << th.contact_time() * 1e6
                << "), mean wall stress " << r.mean_wall_stress / 1e6 << " MPa (theory "
                << th.stress() / 1e6 << "), σzz mid-rod 3–5 µs " << r.szz_mid_3_5us / 1e6
                << " MPa, rebound " << r.final_mean_vn << " m/s, KE ratio " << r.kinetic_ratio
                << ", energy ratio " << r.energy_ratio << ", later contact steps " << r.later_contacts
                << ", min clearance " << r.min_clearance << " m");
}

WallRun rod_on_anvil(const SceneDesc& sc) {
  WallRun r = run_against_wall(sc);
  const RodTheory th;
  r.mean_wall_stress = r.impulse / (r.contact_end * M_PI * th.a * th.a);
  return r;
}

}  // namespace

TEST_CASE("rigid wall: a rod on an anvil stays off the plane, keeps its energy and rebounds",
          "[case][wall]") {
  // The "projection" wall, with the paper's method (2h Gaussian cut-off, plain sums) at
  // h = 0.2 mm, dt = 8 ns. Measured: rebound 9.59 m/s, kinetic energy recovered 92.7 %, total
  // energy kept 99.40 % without the wall's tally; with it (the kinetic energy the projection
  // takes, Energies::wall) the balance closes.
  const RodTheory th;
  const WallRun r = rod_on_anvil(anvil(2e-4, 8e-9, 2.0, "none", 12e-6, "projection"));
  report(r, th);
  // The projection keeps every particle centre at least half a spacing off the plane (to
  // round-off of the coordinates), so none crosses it.
  CHECK(r.min_distance > 0.0);
  CHECK(r.min_clearance > -1e-15);
  // 1D theory: the wall turns −v into +v; ±5 % as for the two rods of the paper's method,
  // whose release leaves the same vibration (rod_impact_test.cpp).
  CHECK(r.final_mean_vn == Approx(th.v).epsilon(0.05));
  CHECK(r.kinetic_ratio > 0.90);
  // A rigid wall does no work. What a projection cannot avoid is the inelastic stop of the
  // first row when it arrives: 1/165 of the kinetic energy (165 rows at h = 0.2 mm, NPH 1.65),
  // 0.6 %; artificial viscosity takes a little more. Before the wall held a pressed particle
  // (dropping its acceleration into the wall) it lost 70 % here.
  CHECK(r.energy_ratio > 0.99);
  CHECK(r.energy_ratio < 1.0 + 1e-3);
  CHECK(r.balance_ratio == Approx(1.0).epsilon(2e-3));
  CHECK(r.later_contacts == 0);
}

TEST_CASE("rigid wall: the mirror wall holds the rod as the welded RSPH pair does", "[case][wall]") {
  // The "mirror" wall (ghost particles) is the symmetry plane of the two-rod RSPH impact, tension
  // included: after the contact time the rod stays on the wall, as the paper's RSPH rods stay
  // bonded (Fig. 8), and nothing is taken but what the viscosity turns into heat. Measured:
  // mean velocity at 12 µs within a few m/s of rest (not the +10 m/s of a rebound), energy
  // kept to 1e-4.
  const RodTheory th;
  const WallRun r = rod_on_anvil(anvil(2e-4, 8e-9, 2.0, "none", 12e-6, "mirror"));
  report(r, th);
  CHECK(r.min_distance > 0.0);
  CHECK(r.final_mean_vn < 0.5 * th.v);  // no rebound: held by its image
  CHECK(r.energy_ratio == Approx(1.0).epsilon(1e-3));
}

TEST_CASE("rigid wall: a rod on an anvil is the mirror half of the symmetric two-rod impact",
          "[case][wall]") {
  // The mid-plane of two identical rods at ±v stays at rest and carries no shear, so until the
  // interface would go into tension (2L/c) one rod on a frictionless wall and the right rod of
  // the pair are the same problem. The conventional-SPH pair (RSPH: one continuum, no contact
  // model) at the same resolution, kernel and step is the reference; the two differ only in the
  // rows next to the plane (the wall's rod has a free-surface kernel there, the pair does not)
  // and at the first instant (the pair's kernels overlap the interface at t = 0 and pass
  // momentum over a kernel radius at once: its mean velocity leads the wall's by 0.24 m/s,
  // about 0.1 µs of loading, from 1 µs on). So: the mid-rod stress and the wall force while
  // pressed (the change of mean velocity from 1 to 6 µs), each within 1 %. Measured: σzz
  // −426.7 vs −426.8 MPa, Δv 10.558 vs 10.564 m/s (the wall before it held pressed particles:
  // σzz −335 MPa).
  auto num = [](double x) { return json(x).dump(); };
  const auto pair = test::run(load_scene(test::config("rod_impact_rsph.json"),
                                         {"resolution.h=" + num(2e-4), "time.dt_s=" + num(8e-9),
                                          "time.end_s=" + num(6.1e-6)}),
                              1);
  const double szz_pair = pair.mean(3e-6, 5e-6, &test::Sample::szz_left_mid);
  auto pair_vz_at = [&](double t) -> double {
    for (const auto& x : pair.s)
      if (x.t >= t) return x.mean_vz[1];
    return NAN;
  };
  const double dv_pair = pair_vz_at(6e-6) - pair_vz_at(1e-6);
  // The mirror wall is that problem exactly (its ghosts are the other rod), so to round-off
  // growth; the projection wall to 1 %.
  for (const char* method : {"mirror", "projection"}) {
    const WallRun wall = rod_on_anvil(anvil(2e-4, 8e-9, 2.0, "none", 6.1e-6, method));
    const double dv_wall = wall.mean_vn_at_6us - wall.mean_vn_at_1us;
    INFO(method << ": σzz mid-rod 3–5 µs: wall " << wall.szz_mid_3_5us / 1e6 << " MPa, pair " << szz_pair / 1e6
         << " MPa; mean v_z 1 → 6 µs: wall " << wall.mean_vn_at_1us << " → " << wall.mean_vn_at_6us
         << " m/s, pair " << pair_vz_at(1e-6) << " → " << pair_vz_at(6e-6) << " m/s");
    const double tol = std::string(method) == "mirror" ? 1e-6 : 0.01;
    CHECK(wall.szz_mid_3_5us == Approx(szz_pair).epsilon(tol));
    CHECK(dv_wall == Approx(dv_pair).epsilon(tol));
  }
}

TEST_CASE("rigid wall: contact time and wall stress of a rod on an anvil against 1D theory",
          "[long][known_gap][wall][!mayfail]") {
  // The rod test's tolerances (issue 2: stress ±5 %, contact time ±3 %, velocity ±3 %) with
  // the improved kernel (3h cut-off, normalized gradient) at h = 0.2 mm. Known gap, measured:
  // contact 8.71 µs (+7.0 %), mean wall stress 352 MPa (−8.8 %), σzz mid-rod −405.3 MPa
  // (+5.1 %), rebound 9.53 m/s (−4.7 %): the slow wave and the axis-row bias of the kernel
  // sums (docs/accuracy.md), the same as the CSPH two-rod impact's (+6 % contact at h = 0.1 mm);
  // the wall itself matches the mirror pair (test above).
  const RodTheory th;
  const WallRun r = rod_on_anvil(anvil(2e-4, 8e-9, 3.0, "normalized", 12e-6));
  report(r, th);
  CHECK(r.contact_end == Approx(th.contact_time()).epsilon(0.03));
  CHECK(r.mean_wall_stress == Approx(th.stress()).epsilon(0.05));
  CHECK(r.szz_mid_3_5us == Approx(-th.stress()).epsilon(0.05));
  CHECK(r.final_mean_vn == Approx(th.v).epsilon(0.03));
}

TEST_CASE("rigid wall: frictionless, an oblique rod keeps its tangential velocity", "[case][wall]") {
  // Plane strain: a 2 mm × 8 mm steel rod at (5, −10) m/s onto the wall y = 0. A frictionless
  // wall exerts only normal impulses, so the rod's tangential momentum Σ m v_x is unchanged to
  // round-off (the internal forces conserve it), while the normal velocity is reversed.
  // Measured: v_x 5 → 5 m/s, v_y −10 → +9.19 m/s, contact ends at 3.56 µs.
  const json rod = {{"type", "box"}, {"min", {0.0, 0.0}}, {"max", {2e-3, 8e-3}}};
  json j = test::base_scene("plane_strain", json::array({test::body("rod", rod, 5.0, -10.0)}), "none", 5e-6);
  j["walls"] = json::array({{{"point", {0.0, 0.0}}, {"normal", {0.0, 1.0}}, {"method", "projection"}}});
  const WallRun r = run_against_wall(test::scene(j));
  INFO("tangential velocity " << r.initial_mean_vt << " → " << r.final_mean_vt << " m/s, normal → "
       << r.final_mean_vn << " m/s, contact ends " << r.contact_end * 1e6 << " µs");
  CHECK(r.contact_end > 0);
  CHECK(r.min_distance > 0.0);
  CHECK(r.final_mean_vt == Approx(r.initial_mean_vt).epsilon(1e-12));
  CHECK(r.final_mean_vn == Approx(10.0).epsilon(0.1));
}
