// Whole-scene basics: a body at rest stays at rest, a translating body keeps its shape.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "cases/run_support.h"
#include "cases/scene_support.h"
#include "run/driver.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;

TEST_CASE("a body at rest with zero stress stays at rest, axis rows included", "[case][basic]") {
  // Issue 2: max speed < 1e-9 m/s after 1,000 steps. Zero stress, ρ = ρ0, e = 0: P(ρ0, 0) = 0,
  // so every force vanishes — including the ring kernel's self terms on the axis rows.
  for (const char* geo : {"axisymmetric", "plane_strain"}) {
    const json shape = {{"type", "cylinder"}, {"radius", 2e-3}, {"length", 4e-3}, {"center", {0, 0}}};
    Simulation sim(test::scene(test::base_scene(geo, json::array({test::body("block", shape)}))));
    for (int k = 0; k < 1000; ++k) sim.advance();
    double vmax = 0;
    for (const auto& v : sim.particles().v) vmax = std::max(vmax, v.norm());
    INFO(geo << ": max speed after 1000 steps " << vmax << " m/s");
    CHECK(vmax < 1e-9);
  }
}

TEST_CASE("a body in uniform translation keeps its shape", "[case][basic]") {
  // A rigid translation has a zero velocity gradient (every bracket of the rates vanishes), so
  // the particles keep their relative positions to round-off. Axisymmetric: along the axis;
  // plane strain: diagonally.
  struct Case { const char* geo; double vx, vy; };
  for (const Case c : {Case{"axisymmetric", 0.0, 50.0}, Case{"plane_strain", 30.0, -40.0}}) {
    const json shape = {{"type", "sphere"}, {"radius", 2e-3}, {"center", {0, 0}}};
    Simulation sim(test::scene(test::base_scene(c.geo, json::array({test::body("ball", shape, c.vx, c.vy)}))));
    const auto x0 = sim.particles().x;
    for (int k = 0; k < 500; ++k) sim.advance();
    const Vec2 shift(c.vx * sim.time(), c.vy * sim.time());
    double worst = 0, stress = 0;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      worst = std::max(worst, (sim.particles().x[i] - x0[i] - shift).norm());
      stress = std::max(stress, std::abs(sim.particles().p[i]) + von_mises(sim.particles().S[i]));
    }
    INFO(c.geo << ": largest deviation from the rigid shift " << worst << " m, largest stress " << stress << " Pa");
    CHECK(worst < 1e-12);
    CHECK(stress < 1e-3);
  }
}

TEST_CASE("a step far above the stability limit stops the run as unstable, keeping its outputs",
          "[case][basic]") {
  // Measured on the rod at h = 0.2 mm: CFL 1.0 is stable (energy error 3e-4), 2.0 is not (the
  // reader now refuses a time.cfl above the measured limit 1.625, so the step is given fixed:
  // 3.5e-8 s, what CFL 2.0 takes there; it stops at step 90, 3.15 µs).
  // The run must stop with status "unstable", exit code 3, a message naming step, time and a
  // particle, and leave every frame written so far listed in frames.pvd.
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/unstable_run";
  SceneDesc sc = load_scene(std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json",
                            {"resolution.h=2e-4", "time.dt_s=3.5e-8", "time.end_s=1.2e-5",
                             "output.render.enabled=false"});
  Simulation sim(sc);
  const RunResult r = test::run_driver(sim, "unstable_run");
  INFO(r.message);
  CHECK(r.status == "unstable");
  CHECK(r.exit_code == 3);
  CHECK(r.message.find("step") != std::string::npos);
  CHECK(r.message.find("particle") != std::string::npos);
  std::ifstream pvd(dir + "/frames.pvd");
  std::string text((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  int listed = 0;
  for (std::size_t p = text.find("<DataSet"); p != std::string::npos; p = text.find("<DataSet", p + 1)) ++listed;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/vtp")) files += e.path().extension() == ".vtp";
  CHECK(listed >= 1);
  CHECK(listed == files);
  std::ifstream summary(dir + "/summary.json");
  CHECK(nlohmann::json::parse(summary)["status"] == "unstable");
}
