// Hertz impact of two identical elastic steel spheres (configs/hertz_steel.json): R = 5 mm,
// ±5 m/s, E = 200 GPa, ν = 0.3, ρ0 = 7850 kg/m³, axisymmetric, Wendland C2 + normalized gradient,
// CSPH contact. Theory (computed below from the inputs, Johnson, Contact Mechanics §11.1 with
// E* = E/(2(1−ν²)), R* = R/2, m* = m/2 for identical spheres, v the relative speed):
//   t_c = 2.868 (m*²/(R* E*² v))^{1/5} = 19.35 µs,
//   δ_max = (15 m* v²/(16 E* √R*))^{2/5} = 65.8 µm, F_max = (4/3) E* √R* δ_max^{3/2} = 3907 N,
//   restitution 1 (the upper sphere leaves at +5 m/s).
// Tolerances (issue 12, item 6): contact time 5 %, peak force 10 %, rebound 2 % (the vibration the
// impact leaves in the spheres).
//
// Measured (docs/accuracy.md, "Hertz sphere–sphere contact"): the paper's penalty
// (contact.penalty_stiffness "paper") stiffens a pair face to face by ≈ 0.14 E*·p/d0, a twentieth
// of the confined modulus of the material the gap between the particle centres stands for; the
// penalty springs then hold 65 % (h = 0.4 mm) to 35 % (0.1 mm) of the impact energy at the peak
// and the contact runs +47 % to +15 % long, the peak force −28 % to −7.7 % low, converging at
// first order: it misses the tolerances at every resolution we can afford ([!mayfail]).
// "layer" gives the gap the material's stiffness, and meets them from h = 0.4 mm.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "cases/run_support.h"

using namespace csph;
using nlohmann::json;

namespace {

struct Hertz {
  double R = 5e-3, rho = 7850, E = 200e9, nu = 0.3, v = 10.0;
  double m() const { return 4.0 / 3.0 * M_PI * R * R * R * rho; }
  double ms() const { return 0.5 * m(); }
  double Rs() const { return 0.5 * R; }
  double Es() const { return E / (2.0 * (1.0 - nu * nu)); }
  double contact_time() const { return 2.868 * std::pow(ms() * ms() / (Rs() * Es() * Es() * v), 0.2); }
  double approach() const { return std::pow(15.0 * ms() * v * v / (16.0 * Es() * std::sqrt(Rs())), 0.4); }
  double peak_force() const { return 4.0 / 3.0 * Es() * std::sqrt(Rs()) * std::pow(approach(), 1.5); }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

const json& row(const json& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r["name"] == name) return r;
  FAIL("no check row " << name);
  return rows;
}

// Runs configs/hertz_steel.json at h with the given penalty stiffness through the driver and
// returns summary.json's checks.
json run_hertz(double h, const std::string& stiffness, double end_s, const std::string& dir) {
  const SceneDesc sc = load_scene(test::config("hertz_steel.json"),
                                  {"resolution.h=" + num(h), "time.end_s=" + num(end_s), "threads=1",
                                   "contact.formulation=\"" + stiffness + "\"", "output.render.enabled=false"});
  Simulation sim(sc);
  REQUIRE(test::run_driver(sim, dir).status == "completed");
  std::ifstream in(std::string(CSPH_BINARY_DIR) + "/" + dir + "/summary.json");
  const json summary = json::parse(in);
  // Energy: the elastic impact conserves it (the contact's rate term takes < 0.2 %, the
  // artificial viscosity a little more).
  CHECK(std::abs(summary["energy"]["relative_error"].get<double>()) < 0.01);
  return summary["checks"];
}

void check_hertz(const json& rows, const Hertz& th) {
  // The scene's references are the formulas' values.
  CHECK(row(rows, "contact_time")["reference"].get<double>() == Approx(th.contact_time()).epsilon(1e-4));
  CHECK(row(rows, "peak_force")["reference"].get<double>() == Approx(th.peak_force()).epsilon(1e-4));
  for (const char* name : {"contact_time", "peak_force", "rebound_upper"}) {
    const json& r = row(rows, name);
    INFO(r.dump());
    REQUIRE(r["value"].is_number());
  }
  const double tc = row(rows, "contact_time")["value"], f = row(rows, "peak_force")["value"];
  const double vup = row(rows, "rebound_upper")["value"];
  INFO("contact time " << tc * 1e6 << " us (Hertz " << th.contact_time() * 1e6 << "), peak force " << f
                       << " N (Hertz " << th.peak_force() << "), upper sphere leaves at " << vup << " m/s (+5)");
  CHECK(tc == Approx(th.contact_time()).epsilon(0.05));
  CHECK(f == Approx(th.peak_force()).epsilon(0.10));
  CHECK(vup == Approx(5.0).epsilon(0.02));
}

}  // namespace

// h = 0.4 mm: 1,136 particles, 2,800 steps, ≈ 10 s single-thread. Measured: 19.50 µs (+0.8 %),
// 3989 N (+2.1 %), restitution 0.992.
TEST_CASE("Hertz spheres, layer penalty, h = 0.4 mm: contact time and peak force", "[case][contact]") {
  check_hertz(run_hertz(4e-4, "signed_gap", 3e-5, "hertz_layer_coarse"), Hertz{});
}

// The paper's penalty at the same resolution: measured 28.39 µs (+47 %), 2803 N (−28 %).
TEST_CASE("Hertz spheres, paper penalty, h = 0.4 mm", "[long][known_gap][contact][!mayfail]") {
  check_hertz(run_hertz(4e-4, "paper", 4e-5, "hertz_paper_coarse"), Hertz{});
}

// h = 0.1 mm: 17,674 particles, ≈ 6 min single-thread (the finest resolution measured).
TEST_CASE("Hertz spheres, layer penalty, h = 0.1 mm", "[long][contact]") {
  check_hertz(run_hertz(1e-4, "signed_gap", 2.6e-5, "hertz_layer_fine"), Hertz{});
}

// The paper's penalty at h = 0.1 mm: measured 22.25 µs (+15 %), 3605 N (−7.7 %): the contact
// time misses 5 % (first-order convergence from +47 % at 0.4 mm; 5 % would take h ≈ 0.03 mm).
TEST_CASE("Hertz spheres, paper penalty, h = 0.1 mm", "[long][known_gap][contact][!mayfail]") {
  check_hertz(run_hertz(1e-4, "paper", 3.2e-5, "hertz_paper_fine"), Hertz{});
}

// contact.formulation "colour_potential" (contact.h) at the same resolution. Measured: 18.52 µs
// (−4.3 %), 4073 N (+4.3 %), restitution 0.992: stiffer than the signed gap's, within the
// tolerances at this resolution (before its axisymmetric kernel was shifted and cut at 3h:
// 18.41 µs, −4.9 %, 4139 N, +6.0 %; cut at 2h and shifted it was −10.7 %, +12.6 %).
TEST_CASE("Hertz spheres, colour potential, h = 0.4 mm: contact time and peak force", "[case][contact]") {
  check_hertz(run_hertz(4e-4, "colour_potential", 3e-5, "hertz_potential_coarse"), Hertz{});
}
