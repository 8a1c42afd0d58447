// Modules are built from the scene (issue 6, item 5): the summary lists exactly the modules a
// scene needs — no contact for one body, no plasticity for an elastic body, no fracture without
// a fracture model, no viscosity with α = β = 0, no deviatoric stress for a fluid — and a module
// left out is not evaluated (its outputs stay untouched).
//
// The energy equation is always built: the internal energy is read by the Mie–Grüneisen EOS
// (Γ0 ρ0 e) and by the energy balance the driver uses to detect an unstable run (status
// "unstable", docs/accuracy.md), so no scene leaves it out (docs/performance.md).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cases/scene_support.h"
#include "run/driver.h"
#include "sim/simulation.h"

using namespace csph;
using json = nlohmann::json;

namespace {

json box(double r0, double z0, double r1, double z1) {
  return {{"type", "box"}, {"min", {r0, z0}}, {"max", {r1, z1}}};
}

// Runs the scene a few steps through the driver and returns summary.json's module list.
std::vector<std::string> summary_modules(const json& j, const std::string& tag) {
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/modules_" + tag;
  std::filesystem::remove_all(dir);
  Simulation sim(test::scene(j));
  prepare_output_dir(dir, false);
  RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  const RunResult r = run_scene(sim, opt);
  REQUIRE(r.status == "completed");
  std::ifstream in(dir + "/summary.json");
  return json::parse(in).at("modules").get<std::vector<std::string>>();
}

using Modules = std::vector<std::string>;

}  // namespace

TEST_CASE("the summary lists only the modules a scene needs", "[case][modules]") {
  const json one = json::array({test::body("block", box(0, 0, 1e-3, 1e-3))});
  const json two = json::array({test::body("a", box(0, 0, 1e-3, 1e-3), 0, 10),
                                test::body("b", box(0, 1.2e-3, 1e-3, 2.2e-3))});
  const double end = 3e-8;  // a few steps of 8 ns

  SECTION("one elastic body, no viscosity: continuum, EOS, elasticity, energy; no contact") {
    json j = test::base_scene("axisymmetric", one, "csph", end);
    j["viscosity"] = {{"alpha", 0.0}, {"beta", 0.0}};
    CHECK(summary_modules(j, "one") ==
          Modules{"continuum_ring_kernel", "eos_mie_gruneisen", "elasticity_jaumann", "energy_equation"});
  }
  SECTION("two bodies with CSPH contact and the default viscosity") {
    json j = test::base_scene("axisymmetric", two, "csph", end);
    CHECK(summary_modules(j, "two") == Modules{"continuum_ring_kernel", "eos_mie_gruneisen", "elasticity_jaumann",
                                               "artificial_viscosity", "energy_equation", "contact_csph"});
  }
  SECTION("two bodies, RSPH: the kernel is the contact, no contact module object") {
    json j = test::base_scene("axisymmetric", two, "rsph", end);
    CHECK(summary_modules(j, "rsph") == Modules{"continuum_ring_kernel", "eos_mie_gruneisen", "elasticity_jaumann",
                                                "artificial_viscosity", "energy_equation", "contact_rsph_kernel"});
  }
  SECTION("plasticity and fracture only with their models; compact kernel, area-weighted") {
    json j = test::base_scene("axisymmetric", one, "csph", end);
    j["kernel"] = {{"type", "cubic_spline"}};
    j["materials"]["steel"]["strength"] = {{"type", "von_mises_power_law"}, {"yield_stress", 6e8},
                                           {"hardening_modulus", 2.75e8}, {"hardening_exponent", 0.36}};
    j["materials"]["steel"]["fracture"] = {{"type", "pmin"}, {"pmin", -13e9}};
    CHECK(summary_modules(j, "plastic") ==
          Modules{"continuum_area_weighted_cubic_spline", "eos_mie_gruneisen", "elasticity_jaumann",
                  "plasticity_von_mises", "fracture_pmin", "artificial_viscosity", "energy_equation"});
  }
  SECTION("a fluid body in plane strain with the Wendland kernel: no deviatoric stress") {
    json j = test::base_scene("plane_strain", one, "csph", end);
    j["kernel"] = {{"type", "wendland_c2"}};
    j["materials"]["steel"]["strength"] = {{"type", "none"}};
    CHECK(summary_modules(j, "fluid") ==
          Modules{"continuum_wendland_c2", "eos_mie_gruneisen", "artificial_viscosity", "energy_equation"});
  }
}

TEST_CASE("a module left out is not evaluated", "[case][modules]") {
  // Two bodies closing at 10 m/s with viscosity off and contact "none": no contact object, and
  // the viscosity's μ_max (written only when the viscosity is evaluated) stays 0; an elastic
  // body's plastic strain and failed flags stay 0 under a stress beyond any yield and P_min.
  const json two = json::array({test::body("a", box(0, 0, 1e-3, 1e-3), 0, 10),
                                test::body("b", box(0, 1.2e-3, 1e-3, 2.2e-3), 0, -10)});
  json j = test::base_scene("axisymmetric", two, "none", 1e-7);
  j["viscosity"] = {{"alpha", 0.0}, {"beta", 0.0}};
  Simulation sim(test::scene(j));
  CHECK(sim.contact() == nullptr);
  // Compress body a by 20 % in z (a stress of tens of GPa, far beyond yield and −P_min).
  ParticleSet& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.body[i] == 0) ps.v[i][1] = -2e3 * (ps.x[i][1] - 5e-4) / 5e-4;
  for (int k = 0; k < 10; ++k) sim.advance();
  double mu = 0, ep = 0;
  int failed = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    mu = std::max(mu, ps.mu_max[i]);
    ep = std::max(ep, ps.plastic_strain[i]);
    failed += ps.failed[i];
  }
  CHECK(mu == 0.0);
  CHECK(ep == 0.0);
  CHECK(failed == 0);
}
