// Taylor impacts (configs/taylor_copper.json, configs/taylor_4340.json): a Johnson–Cook bar onto
// a rigid frictionless anvil. Three properties, each from theory rather than a fitted number:
//  1. A frictionless rigid wall is a symmetry plane: two identical bars meeting at ±v under
//     conventional SPH (contact.method "rsph", the plane between them an exact mirror plane) are
//     the same problem. With the default "mirror" wall (ghost particles) the length, foot radius
//     and peak plastic strain agree with the two-bar run to round-off growth (measured below 1e-6
//     after 30 µs with the ring kernel and Wendland C2). The old "projection" wall misses by more
//     (Wendland C2: foot −4.0 %, ε̄p −6.3 %); its figures are reported beside them.
//  2. Every kernel option runs the impact to its end stably, with no particle leaving its body
//     (Simulation::escapees, the run-health count of docs/stability.md) and the energy balance
//     within 1 % (the bound).
//  3. The measured final length and foot radius (the scenes' checks, tolerances justified in
//     docs/accuracy.md) at the configs' resolution: [long].
// Coarse runs (h = 0.4 mm, 14 particles across the radius) keep the default suite quick.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cases/run_support.h"

using namespace csph;
using nlohmann::json;

namespace {

json config_json(const std::string& name) {
  std::ifstream in(test::config(name));
  return json::parse(in);
}

struct TaylorResult {
  double length = 0, foot_radius = 0, max_ep = 0;
  double energy_error = 0;  // max over the run of |E − E0| / E0
  long escaped = 0;         // max over the run
  bool stable = true;
  double time = 0;
};

// Runs the scene; the top bar's (body 0's) extent as the history's <body>.length_m and
// max_radius_m measure it (positions ± half a spacing).
TaylorResult run_taylor(const SceneDesc& sc, int sample_every = 50) {
  Simulation sim(sc);
  const auto& ps = sim.particles();
  TaylorResult r;
  const double e0 = sim.energies().total();
  while (sim.time() < sc.end_s * (1 - 1e-12)) {
    sim.advance();
    if (sim.check()) {
      r.stable = false;
      break;
    }
    if (sim.step() % sample_every == 0) {
      r.energy_error = std::max(r.energy_error, std::abs(sim.energies().total() - e0) / e0);
      r.escaped = std::max(r.escaped, sim.escapees().total);
    }
  }
  r.time = sim.time();
  r.energy_error = std::max(r.energy_error, std::abs(sim.energies().total() - e0) / e0);
  r.escaped = std::max(r.escaped, sim.escapees().total);
  double zlo = 1e300, zhi = -1e300;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] != 0) continue;  // the top bar (body 0) in both set-ups
    const double half = 0.5 * ps.spacing[i];
    zlo = std::min(zlo, ps.x[i][1] - half);
    zhi = std::max(zhi, ps.x[i][1] + half);
    r.foot_radius = std::max(r.foot_radius, ps.x[i][0] + half);
    r.max_ep = std::max(r.max_ep, ps.plastic_strain[i]);
  }
  // In the two-bar run the top bar stays above the mid-plane z = 0 (by symmetry), as on the wall.
  r.length = zhi - zlo;
  return r;
}

// The copper scene at h = 0.4 mm to `end_s`, with `kernel` and the given wall method; or, with
// `mirror_bars`, the two-bar problem without a wall.
SceneDesc taylor_scene(const json& kernel, const std::string& wall, bool mirror_bars, double end_s) {
  json j = config_json("taylor_copper.json");
  j["resolution"]["h"] = 4e-4;
  j["time"]["end_s"] = end_s;
  j["kernel"] = kernel;
  j.erase("checks");
  if (mirror_bars) {
    j.erase("walls");
    j["contact"]["method"] = "rsph";
    json bottom = j["bodies"][0];
    bottom["name"] = "bottom";
    bottom["velocity"] = {0, 190};
    bottom["shape"]["center"] = {0, -1.27e-2};
    j["bodies"].push_back(bottom);
  } else {
    j["walls"][0]["method"] = wall;
  }
  return parse_scene(j, test::config("taylor_copper.json"));
}

}  // namespace

TEST_CASE("Taylor impact: a frictionless mirror wall is the symmetry plane of two bars", "[case][taylor][wall]") {
  // 30 µs: the foot has formed (ε̄p ≈ 2 at the corner) and the plastic front is past mid-length.
  for (const json& kernel : {json{{"type", "gaussian_ring"}}, json{{"type", "wendland_c2"}}}) {
    const TaylorResult two = run_taylor(taylor_scene(kernel, "mirror", true, 3e-5));
    const TaylorResult wall = run_taylor(taylor_scene(kernel, "mirror", false, 3e-5));
    const TaylorResult proj = run_taylor(taylor_scene(kernel, "projection", false, 3e-5));
    INFO(kernel.dump() << ": two bars L " << two.length << " R " << two.foot_radius << " ep " << two.max_ep
                       << "; mirror wall L " << wall.length << " R " << wall.foot_radius << " ep " << wall.max_ep
                       << "; projection wall L " << proj.length << " R " << proj.foot_radius << " ep " << proj.max_ep);
    REQUIRE(two.stable);
    REQUIRE(wall.stable);
    CHECK(std::abs(wall.length / two.length - 1) < 1e-6);
    CHECK(std::abs(wall.foot_radius / two.foot_radius - 1) < 1e-6);
    CHECK(std::abs(wall.max_ep / two.max_ep - 1) < 1e-6);
  }
}

TEST_CASE("Taylor impact: every kernel option runs to the end, no particle leaves the bar", "[case][taylor]") {
  // The issue-11 failure: the area-weighted kernels ejected foot particles along the anvil at
  // about 960 m/s and Wendland C2 + normalized stopped unstable at 2.4 µs. Every kernel option
  // now completes the copper impact (h = 0.4 mm, to 60 µs: the bar has stopped by then), with no
  // particle isolated from the bar or faster than 3× the impact speed at any sampled step, and
  // the energy balance within the 1 % throughout.
  const json kernels = json::array({{{"type", "gaussian_ring"}},
                                    {{"type", "gaussian_ring"}, {"gradient_correction", "normalized"}},
                                    {{"type", "gaussian_ring"}, {"cutoff", 3.0}, {"gradient_correction", "normalized"},
                                     {"axis_correction", "uniform_stress"}},
                                    {{"type", "cubic_spline"}},
                                    {{"type", "cubic_spline"}, {"gradient_correction", "normalized"}},
                                    {{"type", "wendland_c2"}},
                                    {{"type", "wendland_c2"}, {"gradient_correction", "normalized"}}});
  for (const json& kernel : kernels) {
    const TaylorResult r = run_taylor(taylor_scene(kernel, "mirror", false, 6e-5), 20);
    INFO(kernel.dump() << ": t " << r.time << " s, L " << r.length << " m, foot radius " << r.foot_radius
                       << " m, max ep " << r.max_ep << ", energy error " << r.energy_error << ", escaped "
                       << r.escaped);
    CHECK(r.stable);
    CHECK(r.escaped == 0);
    CHECK(r.energy_error < 0.01);
  }
}

TEST_CASE("Taylor impact: plastic heating is the Taylor-Quinney share of the plastic work", "[case][taylor]") {
  // dT = χ σ_y dε̄p/(ρ c_p) per particle, so Σ m c_p (T − T_room) = χ W_p exactly (the same
  // σ_y Δε̄p V enters both); and the hottest particle is where ε̄p peaks, at the foot's corner.
  SceneDesc sc = taylor_scene({{"type", "wendland_c2"}}, "mirror", false, 2e-5);
  Simulation sim(sc);
  while (sim.time() < sc.end_s * (1 - 1e-12)) sim.advance();
  const auto& ps = sim.particles();
  const BodyModel& bm = sim.body_models()[0];
  double heat = 0, tmax = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    heat += ps.m[i] * bm.specific_heat * (ps.temperature[i] - bm.jc.T_room);
    tmax = std::max(tmax, ps.temperature[i]);
  }
  const double wp = sim.energies().plastic;
  INFO("Σ m c_p ΔT = " << heat << " J, χ W_p = " << bm.taylor_quinney * wp << " J, T max " << tmax << " K");
  REQUIRE(wp > 1.0);  // the bar has flowed (W_p ≈ 60 J by 20 µs)
  CHECK(heat == Approx(bm.taylor_quinney * wp).epsilon(1e-9));
  CHECK(tmax > bm.jc.T_room + 20);
  CHECK(tmax < bm.jc.T_melt);
}

TEST_CASE("Taylor impact: final length and foot radius against experiment", "[long][known_gap][taylor][!mayfail]") {
  // The scenes' checks (configs/taylor_*.json, tolerances justified in docs/accuracy.md: final
  // length ±3 %, foot radius ±7 %) at the configs' resolution, h = 0.2 mm, with the configs'
  // kernel. Known gap, measured: see docs/accuracy.md, Taylor impacts.
  for (const char* name : {"taylor_copper.json", "taylor_4340.json"}) {
    const SceneDesc sc = load_scene(test::config(name));
    Simulation sim(sc);
    const RunResult res = test::run_driver(sim, std::string("taylor_long_") + name);
    REQUIRE(res.status == "completed");
    std::ifstream in(std::string(CSPH_BINARY_DIR) + "/taylor_long_" + name + "/summary.json");
    const json s = json::parse(in);
    REQUIRE(s["escaped_particles"]["max"] == 0);
    for (const auto& c : s["checks"]) {
      INFO(name << ": " << c["name"] << " " << c["value"] << " vs " << c["reference"] << " ("
                << c["relative_error"] << ", tolerance " << c["tolerance"] << ")");
      CHECK(c["pass"] == true);
    }
  }
}
