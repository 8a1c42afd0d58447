// Whole-scene basics: a body at rest stays at rest, a translating body keeps its shape.
#include <catch2/catch.hpp>
#include <cmath>

#include "cases/scene_support.h"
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
