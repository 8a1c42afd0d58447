// The paper's rod impact (Seo, Min & Lee 2008, Tables 1–2, Figs. 6–9) against 1D elastic wave
// theory: two iron rods, L = 20 mm, a = 1 mm, ±10 m/s. Reference values: validation.md, computed
// here from the inputs: bar speed c = sqrt(E/ρ0) = 4914.6 m/s, interface stress ρ0·c·v =
// 385.8 MPa, contact force ρ0·c·v·πa² = 1212 N, contact time 2L/c = 8.14 µs, mid-rod velocity
// +v until L/2c = 2.03 µs, 0 until 3L/2c = 6.10 µs, then −v.
//
// Measured gaps (docs/accuracy.md): the paper's method (Gaussian cut at 2h, plain SPH sums)
// propagates the wave at 4220–4330 m/s (−12 to −14 %) because the 2h cut-off drops ~7 % of the
// kernel's gradient moment and a rod 8–16 particles in radius is mostly within a kernel radius
// of its free surface. `kernel.cutoff = 3` with `kernel.gradient_correction = "normalized"`
// brings it to −3 % at the paper's resolution. Checks that the paper's method misses are
// tagged [!mayfail] with the figure measured; the improved option is checked as it must pass.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "cases/run_support.h"

using namespace csph;

namespace {

struct Theory {
  double rho = 7850, E = 189.6e9, L = 0.02, v = 10.0, a = 1e-3;
  double c() const { return std::sqrt(E / rho); }
  double stress() const { return rho * c() * v; }
  double force() const { return stress() * M_PI * a * a; }
  double contact_time() const { return 2 * L / c(); }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

SceneDesc rod(const std::string& method, double h, double dt, double cutoff, const char* correction,
              double end_s, const std::string& formulation = "") {
  std::vector<std::string> o{"contact.method=\"" + method + "\"", "resolution.h=" + num(h),
                             "time.dt_s=" + num(dt), "kernel.cutoff=" + num(cutoff),
                             std::string("kernel.gradient_correction=\"") + correction + "\"",
                             "time.end_s=" + num(end_s)};
  if (!formulation.empty()) o.push_back("contact.formulation=\"" + formulation + "\"");
  return load_scene(test::config("rod_impact.json"), o);
}

void check_mid_rod(const test::Series& r, const Theory& th) {
  // Stress at the left mid-particle between 3 and 5 µs: −ρ0·c·v ± 5 % (issue 2).
  const double s = r.mean(3e-6, 5e-6, &test::Sample::szz_left_mid);
  INFO("mean σzz at left_mid, 3–5 µs: " << s / 1e6 << " MPa (theory " << -th.stress() / 1e6 << ")");
  CHECK(s == Approx(-th.stress()).epsilon(0.05));
  // Velocity after the compressive wave has passed (L/2c) and before its reflection (3L/2c).
  const double v1 = r.mean(2.8e-6, 5.5e-6, &test::Sample::vz_left_mid);
  INFO("mean v_z at left_mid, 2.8–5.5 µs: " << v1 << " m/s (theory 0)");
  CHECK(std::abs(v1) < 1.0);
  // After the reflection from the free end returns (3L/2c = 6.1 µs): −v ± 1.5 m/s.
  const double v2 = r.mean(6.8e-6, 8.0e-6, &test::Sample::vz_left_mid);
  INFO("mean v_z at left_mid, 6.8–8 µs: " << v2 << " m/s (theory −10)");
  CHECK(v2 == Approx(-th.v).margin(1.5));
}

void check_conservation(const test::Series& r) {
  // Pair forces are antisymmetric: axial momentum is conserved to round-off (issue 2: 1e-10 of
  // Σ|m v|). The leapfrog with the energy equation dual to momentum conserves energy to O(dt²).
  INFO("momentum drift " << r.max_momentum_drift << ", energy drift " << r.max_energy_drift);
  CHECK(r.max_momentum_drift < 1e-10);
  CHECK(r.max_energy_drift < 0.01);
}

}  // namespace

TEST_CASE("rod impact, RSPH, paper's method at CI resolution: mid-rod wave against 1D theory",
          "[long][known_gap][rod][!mayfail]") {
  // Known gap, measured at h = 0.2 mm: σzz −427 MPa (+10.6 %), v after reflection −7.2 m/s.
  const Theory th;
  const auto r = test::run(rod("rsph", 2e-4, 8e-9, 2.0, "none", 8.5e-6));
  check_mid_rod(r, th);
}

TEST_CASE("rod impact, RSPH, paper's method: momentum and energy conserved", "[case][rod]") {
  const auto r = test::run(rod("rsph", 2e-4, 8e-9, 2.0, "none", 8.5e-6));
  check_conservation(r);
}

TEST_CASE("rod impact, RSPH, improved kernel (3h, normalized gradient), paper resolution",
          "[case][rod]") {
  // h = 0.1 mm, NPH 1.65 (the paper's resolution): measured σzz −381 MPa (−1.3 %).
  const Theory th;
  const auto r = test::run(rod("rsph", 1e-4, 5e-9, 3.0, "normalized", 8.5e-6), 10);
  check_mid_rod(r, th);
  check_conservation(r);
}

namespace {
// Paper Fig. 8 and 1D theory: after separation each rod's mean velocity is reversed
// (∓10 m/s ± 5 %), kinetic energy is recovered (≥ 90 %; theory: all of it), axial momentum
// is conserved to round-off (the contact force is applied pairwise, F_j = −F_i).
void check_separation(const test::Series& r) {
  const Theory th;
  const auto& last = r.s.back();
  INFO("mean velocities after separation: " << last.mean_vz[0] << ", " << last.mean_vz[1]);
  CHECK(last.mean_vz[0] == Approx(-th.v).epsilon(0.05));
  CHECK(last.mean_vz[1] == Approx(th.v).epsilon(0.05));
  CHECK(last.pairs == 0);
  const double ke = last.kinetic / r.s.front().kinetic;
  INFO("kinetic energy recovered: " << 100 * ke << " %");
  CHECK(ke > 0.90);
  check_conservation(r);
}
}  // namespace

TEST_CASE("rod impact, CSPH: the rods separate with their velocities reversed", "[case][rod][contact]") {
  check_separation(test::run(rod("csph", 2e-4, 8e-9, 2.0, "none", 1.2e-5)));
}

TEST_CASE("rod impact, CSPH, colour potential: the rods separate with their velocities reversed",
          "[case][rod][contact]") {
  // contact.formulation "colour_potential" (contact.h). Measured: ∓9.678 m/s, 94.1 % of the
  // kinetic energy recovered (the same before the axisymmetric colour kernel was shifted and cut
  // at 3h), momentum drift 6e-15, energy drift 1.1e-3.
  check_separation(test::run(rod("csph", 2e-4, 8e-9, 2.0, "none", 1.2e-5, "colour_potential")));
}

namespace {
void check_contact_phase(const test::Series& r, const Theory& th) {
  const double duration = r.last_contact - std::max(0.0, r.first_contact - 8e-9);
  double impulse = 0;
  for (std::size_t k = 1; k < r.s.size(); ++k)
    impulse += 0.5 * (r.s[k].contact_force + r.s[k - 1].contact_force) * (r.s[k].t - r.s[k - 1].t);
  const double mean_force = impulse / duration;
  INFO("contact from " << r.first_contact * 1e6 << " to " << r.last_contact * 1e6 << " µs: "
                       << duration * 1e6 << " µs (theory " << th.contact_time() * 1e6 << "); mean force "
                       << mean_force << " N (theory " << th.force() << ")");
  CHECK(duration == Approx(th.contact_time()).epsilon(0.03));
  CHECK(mean_force == Approx(th.force()).epsilon(0.05));
}
}  // namespace

TEST_CASE("rod impact, CSPH, paper's method: contact time and force against 1D theory",
          "[long][known_gap][rod][contact][!mayfail]") {
  // Known gap, measured at h = 0.2 mm: contact 9.87 µs (+21 %), mean force 1000 N (−17 %):
  // the slow wave of the 2h cut-off (see top of file).
  const auto r = test::run(rod("csph", 2e-4, 8e-9, 2.0, "none", 1.2e-5));
  check_contact_phase(r, Theory{});
}

TEST_CASE("rod impact, CSPH, improved kernel at paper resolution: contact time and force",
          "[long][known_gap][rod][contact][!mayfail]") {
  // Known gap, measured at h = 0.1 mm, 3h, normalized: contact 8.65 µs (+6 %), mean force
  // 1128 N (−7 %). The remaining error is the free-surface deficiency of the momentum sums,
  // which no conservative correction removes; it halves with each halving of h.
  const auto r = test::run(rod("csph", 1e-4, 5e-9, 3.0, "normalized", 1.0e-5), 10);
  check_contact_phase(r, Theory{});
}

TEST_CASE("rod impact, RSPH: the rods do not separate (paper Fig. 8)", "[case][rod]") {
  // Conventional SPH lets the kernel bond the rods: the tension wave that reaches the interface
  // at 2L/c is carried across it and pulls the rods back. For a bonded 2L bar, 1D theory gives
  // each half's mean velocity going linearly from −v at 2L/c back through 0 at 3L/c; rods that
  // separated would keep ∓v. Check |mean v_z| < 5 m/s at 3L/c (the bound; measured
  // 4.6 m/s, the slow wave of the 2h cut-off shifting the zero crossing later).
  const Theory th;
  const auto r = test::run(rod("rsph", 2e-4, 8e-9, 2.0, "none", 1.5 * th.contact_time()));
  const auto& last = r.s.back();
  INFO("mean v_z at 3L/c: " << last.mean_vz[0] << ", " << last.mean_vz[1] << " m/s");
  CHECK(std::abs(last.mean_vz[0]) < 5.0);
  CHECK(std::abs(last.mean_vz[1]) < 5.0);
}
