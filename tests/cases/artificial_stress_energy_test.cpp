// The artificial stress's work in a whole run (issue 33, item 9): an elastic plane-strain body
// ringing in tension after an impact was reported to close its energy balance only to 2.8 % with
// artificial_stress on (ε = 0.3). docs/scene.md says the term's work enters the energy equation
// exactly; tests/unit/artificial_stress_test.cpp checks that at one state (the net power of the
// pair terms vanishes to round-off). This is the dynamic check: a run's balance with ε = 0.3
// must close to the integrator's error, the one the same run has with ε = 0.
#include <catch2/catch.hpp>
#include <cmath>

#include <nlohmann/json.hpp>

#include "cases/scene_support.h"
#include "physics/continuum.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;

namespace {

// Plane strain, RSPH (the two bodies weld, so no contact term enters the balance): a steel flyer
// 8 × 2 mm at 200 m/s strikes a steel plate 8 × 4 mm, both elastic; the release waves from the
// free faces meet inside the welded 6 mm and it rings between ±3–4 GPa of axial stress (tension
// past 3 GPa in the plate's middle from 1.5 µs on, every 2.5 µs). h = 0.3 mm, NPH 1.5
// (1,200 particles), CFL steps, 10 µs: four periods of the ring.
json ringing_plate(double eps, double cfl) {
  json j;
  j["geometry"] = "plane_strain";
  j["preset"] = "paper";  // the cubic spline, plain sums, α = β = 1
  j["resolution"] = {{"h", 3e-4}, {"nph", 1.5}};
  j["time"] = {{"end_s", 1e-5}, {"cfl", cfl}};
  j["contact"] = {{"method", "rsph"}};
  j["artificial_stress"] = {{"epsilon", eps}};
  j["materials"] = {{"steel", test::steel()}};
  j["bodies"] = json::array(
      {test::body("flyer", {{"type", "box"}, {"min", {-4e-3, 1e-5}}, {"max", {4e-3, 2.01e-3}}}, 0, -200),
       test::body("plate", {{"type", "box"}, {"min", {-4e-3, -4e-3}}, {"max", {4e-3, 0.0}}})});
  j["output"] = json::object();
  return j;
}

struct Ring {
  double max_error = 0;    // max over the steps of |E − E0| / E0
  double max_tension = 0;  // the largest principal tension of any particle, Pa
  long steps = 0;
  double final_kinetic = 0;
};

Ring run(double eps, double cfl) {
  Simulation sim(test::scene(ringing_plate(eps, cfl)));
  const double e0 = sim.energies().total();
  Ring r;
  const auto& ps = sim.particles();
  while (sim.time() < 1e-5 * (1 - 1e-12)) {
    sim.advance();
    REQUIRE_FALSE(sim.check().has_value());
    r.max_error = std::max(r.max_error, std::abs(sim.energies().total() - e0) / e0);
    if (sim.step() % 20 == 0)
      for (std::size_t i = 0; i < ps.size(); ++i) {
        // principal tensions of σ = −(P I − S), as the artificial stress sees them (ε = 1, ρ = 1)
        const Sym4 s{ps.p[i] - ps.S[i].rr, ps.p[i] - ps.S[i].zz, -ps.S[i].rz, ps.p[i] - ps.S[i].tt};
        const Sym4 t = artificial_stress(s, 1.0);
        r.max_tension = std::max(r.max_tension, 0.5 * (t.rr + t.zz) +
                                                    std::sqrt(0.25 * (t.rr - t.zz) * (t.rr - t.zz) + t.rz * t.rz));
      }
  }
  r.steps = sim.step();
  r.final_kinetic = sim.energies().kinetic;
  return r;
}

}  // namespace

TEST_CASE("artificial stress: a plane-strain body ringing in tension closes its energy balance to the "
          "integrator's error",
          "[case][artificial_stress]") {
  // Measured (the largest over every step, 10 µs, principal tension up to 5.3 GPa): ε = 0 at
  // CFL 0.3 1.49e-4, ε = 0.3 1.53e-4, at CFL 0.15 5.4e-5 (2.8× less; second order would be 4:
  // the viscosity's switch on approaching pairs is not smooth); 8 s on one thread for the three
  // runs. The reported 2.8 % was not reproduced here, nor with a
  // mirror or projection wall, Wendland C2, the normalized gradient, NPH 1.0–2.0, 200–600 m/s,
  // the signed gap, the colour potential or axisymmetry (docs/stability.md, "The artificial
  // stress's work"). Tolerances: the artificial stress's power is exact at each evaluation, so
  // what is left is the O(dt²) error of the step on a flow the term changes a little: its
  // balance at the same step within 2× the ε = 0 run's (a missing term of the reported size would
  // be 100× past it), and falling by more than 2 when the step halves (an error that does not
  // come from the step would not fall).
  const Ring off = run(0.0, 0.3), on = run(0.3, 0.3), half = run(0.3, 0.15);
  INFO("largest tension " << on.max_tension << " Pa; energy error: ε = 0 " << off.max_error << ", ε = 0.3 "
                          << on.max_error << " (" << on.steps << " steps), at half the step " << half.max_error
                          << " (" << half.steps << " steps); final kinetic energy " << off.final_kinetic
                          << " and " << on.final_kinetic << " J");
  CHECK(on.max_tension > 2e9);                                          // it rings in tension
  CHECK(std::abs(on.final_kinetic - off.final_kinetic) > 1e-4 * off.final_kinetic);  // and the term acts
  CHECK(on.max_error < 2.0 * off.max_error);
  CHECK(half.max_error < on.max_error / 2.0);
}
