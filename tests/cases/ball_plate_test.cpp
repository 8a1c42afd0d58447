// The paper's penetration case (Tables 3–4) at a coarse, CI-sized resolution (issue 5 checks).
#include <catch2/catch.hpp>
#include <cmath>

#include "cases/run_support.h"

using namespace csph;

TEST_CASE("ball into plate, coarse: stable, conservative, plate dished plastically, no ghost stress",
          "[case][ball_plate]") {
  // h = 0.4 mm, CFL steps, 8 µs. The ball starts 0.5 mm above the plate (first contact after
  // 2.5 µs at 200 m/s, within the kernel's reach all along); stress waves reach the clamped rim
  // (89 mm away, plate elastic speed ≈ 5.1 km/s) after 17 µs, so momentum must be conserved
  // throughout the run.
  SceneDesc sc = load_scene(test::config("ball_plate.json"),
                            {"resolution.h=4e-4", "time.dt_s=null", "time.cfl=0.3", "time.end_s=8e-6",
                             "bodies.0.shape.center=[0, 5.5e-3]"});
  Simulation sim(sc);
  const auto& ps = sim.particles();
  const double p0 = sim.momentum_z(), abs0 = sim.abs_momentum_z();
  const Energies e0 = sim.energies();
  double drift = 0, energy_err = 0;
  bool ghost = false, touched = false;
  // Before the first contact pair acts, every plate particle must be exactly at rest (CSPH: no
  // kernel sum crosses bodies, so nothing reaches the plate before the ball does).
  while (sim.time() < sc.end_s) {
    sim.advance();
    REQUIRE(!sim.check());
    drift = std::max(drift, std::abs(sim.momentum_z() - p0) / abs0);
    const Energies en = sim.energies();
    energy_err = std::max(energy_err, std::abs(en.total() - e0.total()) / e0.total());
    touched = touched || sim.contact()->active_pairs() > 0;
    if (!touched)
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.body[i] == 1 && ps.v[i].norm() > 0.0) ghost = true;
  }
  double plate_mom = 0, max_ep = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.body[i] == 1) plate_mom += ps.m[i] * ps.v[i][1];
    max_ep = std::max(max_ep, ps.plastic_strain[i]);
  }
  INFO("momentum drift " << drift << ", energy balance error " << energy_err << ", plate momentum "
                         << plate_mom << " kg m/s, max plastic strain " << max_ep);
  CHECK(drift < 1e-10);          // issue 5: 1e-10 until the waves reach the clamped rim
  CHECK(energy_err < 0.02);      // issue 5: balance within 2 % (kinetic + internal + contact)
  CHECK(plate_mom < 0.0);        // the plate moves in the direction of flight (−z)
  CHECK(max_ep > 0.0);           // and deforms plastically
  CHECK(touched);
  CHECK_FALSE(ghost);            // CSPH: the plate is untouched until the ball reaches it
}
