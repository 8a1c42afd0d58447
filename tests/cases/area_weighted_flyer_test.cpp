// Flyer-plate impact in uniaxial strain with the area-weighted formulation (compact kernel): the
// axis rows carry the same uniaxial state as the rows off the axis. Same set-up as the ring-kernel
// flyer test (tests/cases/plasticity_test.cpp): two 3 mm plates of Table 4's steel, perfectly
// plastic (Y0 = 600 MPa), ±100 m/s, 5 mm radius, RSPH, CFL 0.3; probes 2 mm from the impact face
// on the axis and at r = 1 mm; plateau read between the plastic wave and the back-face release
// (0.64–0.75 µs). Reference: the two-wave plateau of the jump conditions, 3.20 GPa
// (validation.md; plasticity_test.cpp computes it from the EOS). The ring kernel reads 1.64 GPa
// (−49 %) on the axis against 3.11 GPa off it (docs/accuracy.md, "Known gap: the axis rows").
#include <catch2/catch.hpp>
#include <cmath>

#include "cases/scene_support.h"
#include "sim/simulation.h"

using namespace csph;
using json = nlohmann::json;

namespace {

constexpr double kPlateau = 3.20e9;  // Pa, two-wave jump-condition plateau at 100 m/s

struct Plateaus {
  double axis = 0, off = 0;
};

Plateaus flyer_plateaus(double h) {
  const json steel = {{"density", 7850}, {"shear_modulus", 77e9}, {"youngs_modulus", 200e9},
                      {"eos", {{"type", "mie_gruneisen"}, {"c0", 3600}, {"s", 1.9}, {"gamma0", 1.7}}},
                      {"strength", {{"type", "von_mises_power_law"}, {"yield_stress", 600e6},
                                    {"hardening_modulus", 0.0}, {"hardening_exponent", 0.36}}}};
  const json lower = {{"type", "box"}, {"min", {0.0, -3e-3}}, {"max", {5e-3, 0.0}}};
  const json upper = {{"type", "box"}, {"min", {0.0, 0.0}}, {"max", {5e-3, 3e-3}}};
  json j = test::base_scene("axisymmetric",
                            json::array({test::body("lower", lower, 0, 100), test::body("upper", upper, 0, -100)}),
                            "rsph", 0.76e-6);
  j["materials"] = {{"steel", steel}};
  j["resolution"] = {{"h", h}, {"nph", 1.5}};
  j["kernel"] = {{"type", "cubic_spline"}};
  j["time"] = {{"end_s", 0.76e-6}, {"cfl", 0.3}};
  Simulation sim(test::scene(j));
  ProbeDesc on_axis, off_axis;
  on_axis.position = Vec2(0.0, -2e-3);
  off_axis.position = Vec2(1e-3, -2e-3);
  const int ia = sim.probe_particle(on_axis), io = sim.probe_particle(off_axis);
  const auto& ps = sim.particles();
  Plateaus p;
  int n = 0;
  while (sim.time() < 0.76e-6) {
    sim.advance();
    REQUIRE(!sim.check());
    if (sim.time() < 0.64e-6 || sim.time() > 0.75e-6) continue;
    p.axis += ps.p[ia] - ps.S[ia].zz;  // compressive axial stress
    p.off += ps.p[io] - ps.S[io].zz;
    ++n;
  }
  p.axis /= n;
  p.off /= n;
  return p;
}

}  // namespace

TEST_CASE("flyer plate, area-weighted cubic spline, h = 0.1 mm: the axis reads as off the axis",
          "[case][plasticity][area]") {
  // Measured: axis 2.960 GPa, r = 1 mm 2.950 GPa (−7.5 % and −7.8 %: the resolution; h = 0.05 mm
  // below gives −1.6 %). The axis and off-axis plateaus agree to 0.4 %.
  const Plateaus p = flyer_plateaus(1e-4);
  INFO("plateau on the axis " << p.axis / 1e9 << " GPa, at r = 1 mm " << p.off / 1e9 << " GPa (jump conditions "
                              << kPlateau / 1e9 << ")");
  CHECK(p.axis == Approx(p.off).epsilon(0.02));
  CHECK(p.axis == Approx(kPlateau).epsilon(0.10));
}

TEST_CASE("flyer plate, area-weighted cubic spline, h = 0.05 mm (the ring test's size): plateau on the axis",
          "[case][plasticity][area][long]") {
  // The ring-kernel flyer test's resolution and tolerance (±5 %). Measured with csph run: axis
  // 3.147 GPa (−1.6 %), r = 1 mm 3.129 GPa (−2.2 %); radial velocity of the axis probe < 0.02 m/s.
  const Plateaus p = flyer_plateaus(5e-5);
  INFO("plateau on the axis " << p.axis / 1e9 << " GPa, at r = 1 mm " << p.off / 1e9 << " GPa");
  CHECK(p.axis == Approx(kPlateau).epsilon(0.05));
  CHECK(p.off == Approx(kPlateau).epsilon(0.05));
}
