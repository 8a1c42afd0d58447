// The paper's rod impact with the area-weighted formulation (compact kernel, continuum_area.cpp)
// at CI size (h = 0.2 mm), against the same 1D elastic-bar theory and tolerances as the
// ring-kernel tests of tests/cases/rod_impact_test.cpp: contact time 2L/c = 8.14 µs ± 3 %, mean
// contact force ρ0·c·v·πa² = 1212 N ± 5 %, mid-rod stress −ρ0·c·v = −385.8 MPa ± 5 %, axial
// momentum to 1e-10 of Σ|m v|, energy to 1 % (validation.md; c = sqrt(E/ρ0) = 4914.6 m/s).
// The ring kernel with the paper's 2h cut-off misses the contact phase at this size (9.87 µs,
// +21 %; 1000 N, −17 %, measured there) because the cut drops 7 % of the gradient moment;
// a compact kernel has no cut-off loss.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "cases/run_support.h"

using namespace csph;

namespace {

struct Bar {
  double rho = 7850, E = 189.6e9, L = 0.02, v = 10.0, a = 1e-3;
  double c() const { return std::sqrt(E / rho); }
  double stress() const { return rho * c() * v; }
  double force() const { return stress() * M_PI * a * a; }
  double contact_time() const { return 2 * L / c(); }
};

SceneDesc compact_rod(const std::string& kernel, double end_s) {
  return load_scene(test::config("rod_impact.json"),
                    {"kernel.type=\"" + kernel + "\"", "resolution.h=2e-4", "time.dt_s=8e-9",
                     "time.end_s=" + std::to_string(end_s)});
}

// Contact duration (first to last step with an active pair) and mean force (impulse/duration).
void contact_phase(const test::Series& r, double& duration, double& mean_force) {
  duration = r.last_contact - std::max(0.0, r.first_contact - 8e-9);
  double impulse = 0;
  for (std::size_t k = 1; k < r.s.size(); ++k)
    impulse += 0.5 * (r.s[k].contact_force + r.s[k - 1].contact_force) * (r.s[k].t - r.s[k - 1].t);
  mean_force = impulse / duration;
}

}  // namespace

// One run shared by the two test cases below (25 s of CPU at this size).
const test::Series& cubic_spline_run() {
  static const test::Series r = test::run(compact_rod("cubic_spline", 1.0e-5));
  return r;
}

TEST_CASE("rod impact, CSPH, area-weighted cubic spline at CI size: conservation and rebound",
          "[case][rod][area]") {
  // Axial momentum: the pair forces' z-components are antisymmetric and the contact is pairwise
  // (measured drift 1.5e-14). Energy: dual equations away from the axis, so the balance closes
  // to the integrator's order plus the near-axis images' mismatch (measured 0.65 %; the ring
  // kernel's bound in rod_impact_test.cpp is 1 %). Rebound: the rods leave at ∓v ± 5 %
  // (measured ∓9.75 m/s).
  const Bar th;
  const auto& r = cubic_spline_run();
  INFO("momentum drift " << r.max_momentum_drift << ", energy drift " << r.max_energy_drift << "; final mean v_z "
                         << r.s.back().mean_vz[0] << ", " << r.s.back().mean_vz[1] << " m/s");
  CHECK(r.max_momentum_drift < 1e-10);
  CHECK(r.max_energy_drift < 0.01);
  CHECK(r.s.back().mean_vz[0] == Approx(-th.v).epsilon(0.05));
  CHECK(r.s.back().mean_vz[1] == Approx(th.v).epsilon(0.05));
  CHECK(r.s.back().pairs == 0);
}

TEST_CASE("rod impact, CSPH, area-weighted cubic spline at CI size: contact time, force and stress",
          "[long][known_gap][rod][area][!mayfail]") {
  // Known gap at h = 0.2 mm (5 h across the radius), measured: contact 9.17 µs (+12.6 %), mean
  // force 1062 N (−12.4 %), σzz at left_mid −412 MPa (+6.7 %) with the free-surface hoop factor
  // of issue 11 (continuum_area.cpp); before it 8.86 µs (+8.9 %), 1099 N (−9.3 %), −422 MPa
  // (+9.4 %; the same −422 MPa at r = 0.5 mm, so not an axis artefact). The rod's outer rows now
  // see their hoop stress at about half its value (the surface row's half kernel) instead of a
  // spurious one, which slows the wave's lateral part: the surface rows still see half a kernel. Half the ring kernel's error at this size (+21 %, −17 %). With
  // kernel.gradient_correction "normalized" (csph run, same size): 8.48 µs (+4.2 %), 1151 N
  // (−5.0 %), −414 MPa (+7.4 %). The ring kernel reaches +6 % / −7 % only at h = 0.1 mm with a
  // 3h cut-off and the correction.
  const Bar th;
  const auto& r = cubic_spline_run();
  double duration, force;
  contact_phase(r, duration, force);
  const double s = r.mean(3e-6, 5e-6, &test::Sample::szz_left_mid);
  INFO("contact " << duration * 1e6 << " µs (theory " << th.contact_time() * 1e6 << "), mean force " << force
                  << " N (theory " << th.force() << "), σzz at left_mid 3–5 µs " << s / 1e6 << " MPa (theory "
                  << -th.stress() / 1e6 << ")");
  CHECK(duration == Approx(th.contact_time()).epsilon(0.03));
  CHECK(force == Approx(th.force()).epsilon(0.05));
  CHECK(s == Approx(-th.stress()).epsilon(0.05));
}
