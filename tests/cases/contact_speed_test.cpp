// Contact at penetration speeds (issue 12): the overlap measure, the signed-gap formulation at
// ±100 to ±1,000 m/s, the energy balance while pairs come and go, the penalty's time-step limit.
// docs/stability.md ("Contact at penetration speeds") has the measurements these tests pin.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cases/run_support.h"
#include "cases/scene_support.h"

using namespace csph;
using nlohmann::json;

namespace {

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::string set(const std::string& key, double v) { return key + "=" + json(v).dump(); }

// Two blocks, the bottom one z ∈ [−10 d0, 0] wide 40 d0 and the top one from −δ up, lattice-fitted
// (multiples of d0 = h/nph); the top one moving down at `speed`.
json blocks(const std::string& geometry, double delta, double speed = 0.0) {
  const double d0 = 2e-4 / 1.65;
  const bool axi = geometry == "axisymmetric";
  const double x0 = axi ? 0.0 : -20 * d0;
  const json lower = {{"type", "box"}, {"min", {x0, -10 * d0}}, {"max", {20 * d0, 0.0}}};
  const json upper = {{"type", "box"}, {"min", {x0, -delta}}, {"max", {20 * d0, 10 * d0 - delta}}};
  json sc = test::base_scene(geometry, json::array({test::body("lower", lower), test::body("upper", upper, 0, -speed)}));
  sc["time"] = {{"end_s", 1e-11}, {"dt_s", 1e-11}};
  return sc;
}

// The paper's rods (configs/rod_impact.json) at ±speed, h = 0.2 mm (2,640 particles), CFL 0.3.
SceneDesc rods(double speed, const std::string& kernel, double end_s, std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"checks=[]", "resolution.h=2e-4", "time.dt_s=null", "time.cfl=0.3",
                             set("time.end_s", end_s), "bodies.0.velocity=[0, " + json(speed).dump() + "]",
                             "bodies.1.velocity=[0, " + json(-speed).dump() + "]", "contact.formulation=\"signed_gap\"",
                             "output.render.enabled=false", "output.history_interval_s=2e-8",
                             "output.frame_interval_s=1",
                             "kernel=" + json{{"type", kernel}}.dump()};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_scene(test::config("rod_impact.json"), o);
}

struct Outcome {
  std::string status;
  double overlap_spacings, energy_error, momentum_ratio;
  long escaped;
};

// Runs through the driver (history every 20 ns: the energy balance is the largest error over the
// rows, so throughout the contact) and reads summary.json.
Outcome run_case(const SceneDesc& sc, const std::string& dir) {
  Simulation sim(sc);
  const RunResult r = test::run_driver(sim, dir);
  const json s = read_json(std::string(CSPH_BINARY_DIR) + "/" + dir + "/summary.json");
  INFO(r.message);
  return {r.status, s["contact"]["max_overlap_spacings"].get<double>(), s["energy"]["max_relative_error"].get<double>(),
          std::abs(s["momentum_z_kgmps"]["final"].get<double>()) / s["momentum_z_kgmps"]["abs_sum"].get<double>(),
          s["escaped_particles"]["max"].get<long>()};
}

// `symmetric`: the bodies' momenta cancel (the rods), so Σ m v_z stays 0 to round-off, and no
// particle may leave its rod; the ball-plate's clamped rim takes momentum (its conservation is
// tests/cases/ball_plate_test.cpp's), and at 1,000 m/s the ball tears through the plate (no
// damage model yet): 3 plate particles leave it at h = 0.2 mm, reported, not checked.
void check_holds(const Outcome& o, const std::string& what, bool symmetric = true) {
  INFO(what << ": " << o.status << ", deepest overlap " << o.overlap_spacings << " spacings, energy error "
            << o.energy_error << ", |Σ m v_z| / Σ |m v_z| = " << o.momentum_ratio << ", escaped " << o.escaped);
  CHECK(o.status == "completed");
  CHECK(o.overlap_spacings < 0.5);   // issue 12: overlap below half a spacing
  CHECK(o.energy_error < 0.02);      // issue 12: balance within 2 %, at every history row
  if (symmetric) CHECK(o.momentum_ratio < 1e-12);  // pair forces equal and opposite: round-off
  if (symmetric) CHECK(o.escaped == 0);
}

}  // namespace

TEST_CASE("overlap: a block driven through another without contact force reads v t", "[case][contact]") {
  // penalty_scale 0: no contact force, so the top block translates rigidly at 100 m/s through the
  // bottom one and the true overlap is δ = v t. The measure reads the other body's colour sum
  // against the continuum half-plane's (contact.h); the lattice sum differs from it by a few per
  // cent (measured at h/d0 = 1.65: 0.194 for 0.206, 1.060 for 1.031, 2.591 for 2.475 spacings,
  // plane strain and axisymmetric alike), hence 6 % + 0.02 spacings up to 2.5 spacings. Past
  // one spacing the summary warns.
  const double d0 = 2e-4 / 1.65, v = 100.0;
  for (const char* geo : {"plane_strain", "axisymmetric"}) {
    json sc = blocks(geo, 0.0, v);
    sc["contact"]["penalty_scale"] = 0.0;
    sc["time"] = {{"end_s", 3e-6}, {"dt_s", 1e-9}};
    sc["output"] = {{"history_interval_s", 2.5e-7}, {"render", {{"enabled", false}}}};
    Simulation sim(test::scene(sc));
    const std::string dir = std::string("overlap_through_") + geo;
    test::run_driver(sim, dir);
    std::ifstream h(std::string(CSPH_BINARY_DIR) + "/" + dir + "/history.csv");
    std::string header, row;
    std::getline(h, header);
    auto column_index = [&](const std::string& name) {
      int k = 0;
      for (std::size_t a = 0; a < header.size(); ++a) {
        if (header.compare(a, name.size() + 1, name + ",") == 0 && (a == 0 || header[a - 1] == ',')) return k;
        if (header[a] == ',') ++k;
      }
      return -1;
    };
    auto field = [](const std::string& line, int k) {
      std::size_t a = 0;
      for (int c = 0; c < k; ++c) a = line.find(',', a) + 1;
      return std::stod(line.substr(a, line.find(',', a) - a));
    };
    const int kt = column_index("time_s"), ko = column_index("overlap_m"), ks = column_index("overlap_spacings");
    REQUIRE(ko > 0);
    int rows = 0;
    while (std::getline(h, row)) {
      const double delta = v * field(row, kt);
      if (delta > 2.5 * d0) break;
      INFO(geo << ": true " << delta / d0 << " spacings, read " << field(row, ko) / d0);
      CHECK(std::abs(field(row, ko) - delta) <= 0.06 * delta + 0.02 * d0);
      CHECK(field(row, ks) == Approx(field(row, ko) / d0).epsilon(1e-9));  // equal spacings
      ++rows;
    }
    CHECK(rows >= 9);
    const json s = read_json(std::string(CSPH_BINARY_DIR) + "/" + dir + "/summary.json");
    // The summary's deepest overlap is the last row's, the true v t at the end (2.475 spacings),
    // within the rows' tolerance (measured: 2.591, the lattice sum's +4.7 %).
    const double end_overlap = v * 3e-6 / d0;
    CHECK(std::abs(s["contact"]["max_overlap_spacings"].get<double>() - end_overlap) <= 0.06 * end_overlap + 0.02);
    CHECK(s["warnings"].dump().find("interpenetrated") != std::string::npos);
  }
  // A block placed 0.3 d0 into the other (the most t = 0 allows: no particle inside the other
  // shape) reads it at t = 0, and is not warned of.
  Simulation placed(test::scene(blocks("plane_strain", 0.3 * d0)));
  CHECK(placed.contact()->max_overlap_m() == Approx(0.3 * d0).epsilon(0.06));
  test::run_driver(placed, "overlap_placed");
  const json s = read_json(std::string(CSPH_BINARY_DIR) + "/overlap_placed/summary.json");
  CHECK_FALSE(s.contains("warnings"));
}

TEST_CASE("signed gap: the paper's rods at ±100 and ±300 m/s hold (ring kernel and Wendland C2)", "[case][contact]") {
  // h = 0.2 mm, 3 µs: the interface shock (≈ 4.6 and 14 GPa) and the rim's release, before the
  // waves return from the rods' ends (2L/c_bar = 8.1 µs). Measured: ring kernel 0.036 and 0.458
  // spacings (the latter in the first row next to the axis), energy error 3.2e-4 and 2.3e-4;
  // Wendland C2 at ±300 m/s 0.088, 4.5e-3. The paper's formulation at ±300 m/s: 3.75 spacings
  // (docs/stability.md).
  check_holds(run_case(rods(100.0, "gaussian_ring", 3e-6), "signed_rods_100"), "±100 m/s, ring kernel");
  check_holds(run_case(rods(300.0, "gaussian_ring", 3e-6), "signed_rods_300_ring"), "±300 m/s, ring kernel");
  check_holds(run_case(rods(300.0, "wendland_c2", 3e-6), "signed_rods_300_w"), "±300 m/s, Wendland C2");
}

TEST_CASE("signed gap: the rods at ±1000 m/s (Wendland C2) hold through the 40 GPa shock", "[case][contact]") {
  // Measured at h = 0.2 mm, 3 µs: overlap 0.41 spacings (at 0.39 µs, the first shock), energy
  // error 4.4e-3, no escapee. The paper's formulation: past one spacing at 0.25 µs.
  check_holds(run_case(rods(1000.0, "wendland_c2", 3e-6), "signed_rods_1000_w"), "±1000 m/s, Wendland C2");
}

TEST_CASE("signed gap: the rods at ±1000 m/s (Wendland C2), the whole contact", "[long][known_gap][contact][!mayfail]") {
  // Known gap, measured at h = 0.2 mm to 20 µs: through the shock (3 µs) 0.39–0.41 spacings, then
  // 0.50–0.55 from 4 µs and 0.77 at 7.3 µs (r = 0.2 mm), just before the rods separate at 7.5 µs;
  // no particle escapes, energy error 5.3e-3. The cause is not established (the release: the
  // rate term cuts the force while the faces part; "approach_only" damping instead goes unstable
  // at 5.7 µs).
  check_holds(run_case(rods(1000.0, "wendland_c2", 2e-5), "signed_rods_1000_w_long"), "±1000 m/s, 20 µs");
}

TEST_CASE("signed gap: the rods at ±1000 m/s with the ring kernel", "[long][known_gap][contact][!mayfail]") {
  // Known gap, measured at h = 0.2 mm, 3 µs: completes (energy error 3.1e-4) with the faces at
  // 0.5–0.75 spacings most of the time, and past one spacing from 2.69 µs on the axis itself
  // (r = 0.007 mm, 3.75 spacings: the measure's ceiling), 2 particles escaped. The ring kernel's
  // rows next to the axis are disordered by the 40 GPa shock (radial velocities of several
  // hundred m/s where the exact flow has none); Wendland C2 (area-weighted) holds the same impact.
  check_holds(run_case(rods(1000.0, "gaussian_ring", 3e-6), "signed_rods_1000_ring"), "±1000 m/s, ring kernel");
}

namespace {

// The paper's ball-plate case (configs/ball_plate.json: steel ball, 10 mm, into the 1 mm clamped
// plate, ring kernel) at `speed`, the signed gap, CFL 0.3, the ball starting 0.44 mm above the
// plate, to 20 µs (the ball goes 4 to 20 mm: through the contact's first, hardest phase).
SceneDesc ball_plate(double speed, double h, const std::string& formulation = "signed_gap") {
  return load_scene(test::config("ball_plate.json"),
                    {"checks=[]", set("resolution.h", h), "time.dt_s=null", "time.cfl=0.3", "time.end_s=2e-5",
                     "bodies.0.velocity=[0, " + json(-speed).dump() + "]", "bodies.0.shape.center=[0, 5.5e-3]",
                     "contact.formulation=\"" + formulation + "\"", "output.render.enabled=false",
                     "output.history_interval_s=5e-8", "output.frame_interval_s=1"});
}

}  // namespace

TEST_CASE("signed gap: the ball-plate case at 500 m/s holds, coarse", "[case][contact]") {
  // h = 0.4 mm (1,904 particles, 3,568 steps). Measured: overlap 0.03 spacings, energy error
  // 1.4e-4; at 200 and 1,000 m/s 0.004 and 0.096; at h = 0.2 mm 0.062 (500 m/s) and 0.185
  // (1,000 m/s, energy error 1.4e-4). The paper's
  // formulation holds the ball-plate to 280 m/s only (docs/stability.md).
  check_holds(run_case(ball_plate(500.0, 4e-4), "signed_ball_plate_500"), "ball-plate 500 m/s, h = 0.4 mm", false);
}

TEST_CASE("signed gap: the ball-plate case at 200, 500 and 1,000 m/s, the paper's resolution", "[long][contact]") {
  for (double v : {200.0, 500.0, 1000.0})
    check_holds(run_case(ball_plate(v, 2e-4), "signed_ball_plate_fine_" + std::to_string(int(v))),
                "ball-plate " + std::to_string(int(v)) + " m/s, h = 0.2 mm", false);
}

TEST_CASE("the contact's time-step limit keeps a stiff penalty stable", "[case][contact]") {
  // penalty_scale 30 at ±100 m/s: the penalty's spring is 30× stiffer and its period ≈ 5× shorter
  // than a particle's sound crossing; CFL steps then take the contact limit (Contact::stable_dt)
  // and the run stays stable and conservative. The same at the sound-speed step, fixed, runs
  // above that limit: the summary warns of it. The rods start 20 µm apart: touching, the
  // anisotropic lattice's faces (spacing √(dr·dz) = 0.123 mm, 0.121 mm apart) start inside each
  // other's springs, which at penalty 30 hold 5.3 % of the impact energy at t = 0 and let it go
  // loaded (energy error 3.5 %, with or without the engagement limit; docs/stability.md, "A stiff
  // penalty"). Apart, before the engagement limit the run went unstable at step 46 (the step the
  // first pairs acted on was the viscous one); now energy error 3.1e-3.
  const SceneDesc sc = rods(100.0, "wendland_c2", 1e-6,
                            {"contact.penalty_scale=30", "bodies.0.shape.center=[0, -0.01001]",
                             "bodies.1.shape.center=[0, 0.01001]"});
  Simulation sim(sc);
  const RunResult r = test::run_driver(sim, "stiff_penalty_cfl");
  const json s = read_json(std::string(CSPH_BINARY_DIR) + "/stiff_penalty_cfl/summary.json");
  INFO(r.message << " " << s["time_step"].dump() << " energy " << s["energy"]["max_relative_error"]);
  CHECK(r.status == "completed");
  CHECK(s["time_step"]["limited_by"].contains("contact"));
  CHECK(s["energy"]["max_relative_error"].get<double>() < 0.02);
  const double sound_dt = 0.3 * 2e-4 / 5900.0;  // CFL h/c_L of elastic iron, above the limit
  SceneDesc fixed = rods(100.0, "wendland_c2", 1e-7,
                         {"contact.penalty_scale=30", "time=" + json{{"end_s", 1e-7}, {"dt_s", sound_dt}}.dump()});
  Simulation sim2(fixed);
  test::run_driver(sim2, "stiff_penalty_fixed");
  const json s2 = read_json(std::string(CSPH_BINARY_DIR) + "/stiff_penalty_fixed/summary.json");
  CHECK(sim2.fixed_dt_over_contact() > 0);
  CHECK(s2["warnings"].dump().find("stability limit") != std::string::npos);
}

TEST_CASE("a stiff penalty at time.cfl 0.9 stays stable: the step holds for pairs about to act", "[case][contact]") {
  // The paper's rods at ±10 m/s, h = 0.4 mm (656 particles), penalty_scale 30, time.cfl 0.9, the
  // rods 20 µm apart at t = 0 (touching, an anisotropic lattice's faces start inside each other's
  // springs: docs/stability.md, "A stiff penalty"). Before the engagement limit
  // (Contact::engagement_limit) each formulation went unstable within 1.6 µs: the step a pair
  // first acted on was the viscous one, 5× its spring's 2/ω (paper 1.56 µs, signed gap 0.83 µs,
  // colour potential 1.02 µs). Checked here to 3 µs (which holds every earlier failure): every
  // step finite, the balance within 1 % at every step (docs/stability.md's "stable"; measured
  // 5.0e-4, 3.6e-3, 5.4e-3; over 20 µs 2.7e-4, 3.5e-3, 5.8e-3 at the history rows), the contact
  // setting the steps, and its limit taken at min(cfl, 0.3) of its bound (Simulation::kContactCfl),
  // not 0.9 (at 0.9 of it the same runs completed with 14-29 % energy error).
  for (const char* f : {"paper", "signed_gap", "colour_potential"}) {
    const SceneDesc sc = load_scene(test::config("rod_impact.json"),
                                    {"checks=[]", "resolution.h=4e-4", "time.dt_s=null", "time.cfl=0.9",
                                     "time.end_s=3e-6", "contact.penalty_scale=30",
                                     std::string("contact.formulation=\"") + f + "\"",
                                     "bodies.0.shape.center=[0, -0.01001]", "bodies.1.shape.center=[0, 0.01001]",
                                     "output.render.enabled=false"});
    Simulation sim(sc);
    const double e0 = sim.energies().total();
    double worst = 0.0, worst_factor = 0.0;
    long contact_steps = 0;
    bool finite = true;
    while (sim.time() < 3e-6 && finite) {
      const double bound = sim.contact()->stable_dt();  // the limit the next step is chosen from
      const StepLimit lim = sim.advance();
      if (lim.reason == "contact") {
        ++contact_steps;
        worst_factor = std::max(worst_factor, lim.dt / bound);
      }
      finite = !sim.check().has_value();
      worst = std::max(worst, std::abs(sim.energies().total() - e0) / e0);
    }
    INFO(f << ": " << sim.step() << " steps to " << sim.time() << " s, " << contact_steps
           << " limited by the contact (largest factor on its bound " << worst_factor << "), energy error " << worst);
    CHECK(finite);
    CHECK(worst < 0.01);
    CHECK(contact_steps > 0);
    CHECK(worst_factor <= Simulation::kContactCfl * (1 + 1e-12));
  }
}

TEST_CASE("the paper's formulation is unchanged: its penetration folds over past the centres", "[case][contact]") {
  // contact.formulation "paper": p = d0 − |r·n| (Eq. 24): driven (with a negligible force) 1.4 d0
  // into each other, the crossed pairs of the face rows fold to p = 0.6 d0 under the paper's
  // and read 1.4 d0 signed (away from the blocks' side edges, whose normals are tilted).
  const double d0 = 2e-4 / 1.65, v = 100.0;
  for (const char* f : {"paper", "signed_gap"}) {
    json sc = blocks("plane_strain", 0.0, v);
    sc["contact"]["penalty_scale"] = 1e-9;
    sc["contact"]["formulation"] = f;
    sc["time"] = {{"end_s", 1.4 * d0 / v}, {"dt_s", 1.4 * d0 / v / 1000}};
    Simulation sim(test::scene(sc));
    while (sim.time() < sc["time"]["end_s"].get<double>() * (1 - 1e-9)) sim.advance();
    double pmax = 0;
    const auto& ps = sim.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (std::abs(ps.x[i][0]) < 10 * d0) pmax = std::max(pmax, sim.contact()->penetration()[i]);
    INFO(f << ": deepest pair penetration " << pmax / d0 << " d0 at a true overlap of 1.4 d0");
    // The paper's fold: 1.4 d0 in, the crossed face pairs have r·n = −0.4 d0, so p = d0 − |r·n| =
    // 0.6 d0 exactly (measured: 0.600 d0); the bound says only that it did not grow with the overlap.
    if (std::string(f) == "paper") CHECK(pmax < 0.61 * d0);
    else CHECK(pmax == Approx(1.4 * d0).epsilon(1e-6));
  }
}

TEST_CASE("colour potential: the paper's rods at ±100, ±300 and ±1000 m/s, and the ball-plate at 500 m/s, hold",
          "[case][contact]") {
  // contact.formulation "colour_potential" (contact.h), the signed gap's checks above, h = 0.2 mm,
  // 3 µs. Measured (the energy error counting what the contact created, docs/stability.md): ring
  // kernel ±100 m/s 0.095 spacings, energy error 1.2e-4; ±300 m/s 0.216, 1.4e-4; ±1000 m/s
  // 0.367, 5.8e-3 (the signed gap: 2.0 spacings on the axis at 2.8 µs, the known gap above);
  // Wendland C2 ±1000 m/s 0.364, 1.1e-2. Ball-plate at 500 m/s, h = 0.4 mm: 0.076 spacings,
  // energy error 4.0e-5 (the signed gap 0.03, 1.4e-4). (Before the axisymmetric colour kernel
  // was shifted and cut at 3h: 0.081, 0.207, 0.363 (6.2e-3), 0.360 (1.1e-2), 0.082: the ±1000 m/s
  // errors are the energy the springs gain as the shock compresses the faces, volume_power.)
  const std::vector<std::string> cp{"contact.formulation=\"colour_potential\""};
  check_holds(run_case(rods(100.0, "gaussian_ring", 3e-6, cp), "potential_rods_100"), "±100 m/s, ring kernel");
  check_holds(run_case(rods(300.0, "gaussian_ring", 3e-6, cp), "potential_rods_300_ring"), "±300 m/s, ring kernel");
  check_holds(run_case(rods(1000.0, "gaussian_ring", 3e-6, cp), "potential_rods_1000_ring"), "±1000 m/s, ring kernel");
  check_holds(run_case(rods(1000.0, "wendland_c2", 3e-6, cp), "potential_rods_1000_w"), "±1000 m/s, Wendland C2");
  check_holds(run_case(ball_plate(500.0, 4e-4, "colour_potential"), "potential_ball_plate_500"),
              "ball-plate 500 m/s, h = 0.4 mm", false);
}

TEST_CASE("colour potential: the rods at ±1000 m/s (Wendland C2), the whole contact", "[long][contact]") {
  // The signed gap's known gap above (0.77 spacings at 7.3 µs). Measured with the colour potential
  // at h = 0.2 mm to 20 µs: 0.36 spacings at most (at 0.94 µs, the shock), the contact over at
  // 7.45 µs, energy error 5.2e-3, no particle escapes.
  check_holds(run_case(rods(1000.0, "wendland_c2", 2e-5, {"contact.formulation=\"colour_potential\""}),
                       "potential_rods_1000_w_long"),
              "±1000 m/s, 20 µs, colour potential");
}

TEST_CASE("colour potential: a flat face pressed by δ carries K δ/d0", "[case][contact]") {
  // Two blocks placed δ = 0.3 d0 into each other (lattice-fitted, at rest, 40 d0 wide), one step:
  // the face stress is the sum of each side's ½ K δ/d0 (contact.h), K = ρc² of the state
  // (stiffness_coefficient "p_wave"). Checked on the face's middle (|x| < 10 d0, half its width: 20 d0
  // per unit depth in plane strain, π(10 d0)² in axisymmetry), where δ is read from the colour
  // as the overlap measure reads it: within 6 % (+0.02 spacings; the test above). Measured: plane
  // strain 1.010, axisymmetric 1.015 (0.951 with the Gaussian ring kernel cut at 2h, whose
  // half-space curve, its far-from-axis form, is 3 % off on the axis; the shifted kernel cut at 3h
  // sums as the uncut Gaussian, alike near the axis and far); the signed gap 0.9996 in both. The whole face
  // carries less, 0.949 and 0.863 (0.813 before) of K δ/d0 × its area: at the blocks' edges the colour of a
  // corner reads the faces farther apart (the signed gap's pair depth does not see the corner).
  const double d0 = 2e-4 / 1.65, delta = 0.3 * d0;
  for (const char* geo : {"plane_strain", "axisymmetric"}) {
    json sc = blocks(geo, delta);
    sc["contact"]["formulation"] = "colour_potential";
    Simulation sim(test::scene(sc));
    sim.advance();
    const ParticleSet& ps = sim.particles();
    const double K = ps.rho[0] * ps.cs[0] * ps.cs[0];
    const bool axi = std::string(geo) == "axisymmetric";
    double inner = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.body[i] == 1 && std::abs(ps.x[i][0]) < 10 * d0) inner += sim.contact()->force()[i][1];
    const double expected = K * delta / d0 * (axi ? M_PI * std::pow(10 * d0, 2) : 20 * d0);
    INFO(geo << ": the face's middle carries " << inner << " N, K δ/d0 × its area " << expected
             << " N, ratio " << inner / expected << "; the whole face " << sim.contact()->axial_force_on(1) << " N");
    CHECK(inner == Approx(expected).epsilon(0.06 + 0.02 * d0 / delta));
  }
}
