// Perforation with Johnson–Cook damage: the blunt projectile on a 12 mm Weldox 460 E plate
// (configs/perforation_weldox_blunt.json; Børvik et al. 1999, 2002) and the paper's ball-plate
// case with damage (configs/ball_plate_jc.json). docs/perforation.md.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/ballistic.h"
#include "run_support.h"

using namespace csph;
using json = nlohmann::json;

namespace {

struct Shot {
  std::string status;
  bool perforated = false;
  double residual = 0.0;  // m/s along the flight, 0 unless perforated
};

const json* check_row(const json& summary, const std::string& name) {
  for (const auto& c : summary["checks"])
    if (c["name"] == name) return &c;
  return nullptr;
}

Shot fire(const std::string& config, double speed, const std::vector<std::string>& sets, const std::string& dir) {
  std::vector<std::string> all = sets;
  all.push_back("bodies.0.velocity=[0," + std::to_string(-speed) + "]");
  Simulation sim(load_scene(test::config(config), all));
  const RunResult r = test::run_driver(sim, dir);
  std::ifstream in(std::string(CSPH_BINARY_DIR) + "/" + dir + "/summary.json");
  const json s = json::parse(in);
  Shot out;
  out.status = r.status;
  if (const json* c = check_row(s, "perforated"); c && c->at("value").is_number()) out.perforated = c->at("value").get<double>() > 0.5;
  if (const json* c = check_row(s, "residual_velocity"); c && c->at("value").is_number()) out.residual = c->at("value").get<double>();
  return out;
}

// Recht & Ipson's own a = m_p/(m_p + m_plug) with p = 2: a 197 g projectile and a plug of its
// diameter through 12 mm of steel, π·(10 mm)²·12 mm·7850 kg/m³ = 29.6 g.
constexpr double kBorvikLimit = 184.5;  // m/s, Børvik et al. 2002 (Part I), blunt, 12 mm
constexpr double kRechtIpsonA = 0.197 / (0.197 + 0.0296);

}  // namespace

TEST_CASE("perforation, coarse: the blunt projectile perforates the 12 mm plate well above the limit and stops well below",
          "[case][perforation]") {
  // h = 1.2 mm (10 particles across the plate's thickness, a fifth of the [long] resolution's
  // particle count per direction squared): too coarse for the limit itself (the shear band is
  // 2h wide), enough for the outcome far from it: 150 m/s (0.8 v_bl) stops, 600 m/s (3.3 v_bl) perforates.
  const std::vector<std::string> coarse{"resolution.h=1.2e-3", "time.end_s=1.5e-4"};
  const Shot slow = fire("perforation_weldox_blunt.json", 150.0, coarse, "perforation_coarse_150");
  const Shot fast = fire("perforation_weldox_blunt.json", 600.0, coarse, "perforation_coarse_600");
  INFO("150 m/s: " << slow.status << ", perforated " << slow.perforated << "; 600 m/s: " << fast.status
                   << ", perforated " << fast.perforated << ", residual " << fast.residual << " m/s");
  CHECK(slow.status == "completed");
  CHECK(fast.status == "completed");
  CHECK_FALSE(slow.perforated);
  CHECK(slow.residual == 0.0);
  CHECK(fast.perforated);
  // Far above the limit the residual velocity tends to Recht–Ipson's a·v_i (the plug's share of
  // the momentum): at 600 m/s a·sqrt(v_i² − v_bl²) = 496 m/s for the measured v_bl. A coarse
  // run's higher limit lowers it (h = 0.6 mm: v_bl 240 m/s, the residuals 12–25 % low at
  // 300–400 m/s, docs/perforation.md): within 20 %; measured 452.9 m/s (−8.7 %), 48 s for both.
  CHECK(fast.residual == Approx(kRechtIpsonA * std::sqrt(600.0 * 600.0 - kBorvikLimit * kBorvikLimit)).epsilon(0.2));
}

TEST_CASE("perforation: the ballistic limit and a residual velocity of the blunt projectile on 12 mm Weldox 460 E",
          "[long][perforation][!mayfail]") {
  // The scene's resolution (h = 0.6 mm, 30 particles across the plate), six impact speeds, the
  // Recht–Ipson fit of the simulated residual velocities (a, p free; src/run/ballistic.h).
  // Measured (Børvik et al. 2002, Part I): v_bl = 184.5 m/s. Tolerances: the tests' own scatter
  // about their fit is a few m/s and their v_bl is bracketed by shots ~5 m/s apart, but the
  // model's constants (fitted to smooth and notched bars, not to these tests) and the uncoupled-
  // or-coupled choice of the damage move a simulated limit by more: LS-DYNA with these constants
  // gave limits within about 10 % of the test's (Børvik et al. 2002, Part II). So: v_bl within
  // 10 %, and the residual velocity at 300 m/s within 15 % of Recht–Ipson's with the measured
  // limit and a = m_p/(m_p + m_plug) (205.7 m/s; the measured residuals were not at hand, docs/perforation.md).
  // Known gap (measured, docs/perforation.md): at this resolution the SPH shear band is 2h =
  // 1.2 mm wide against a real adiabatic band of tenths of a millimetre, and takes more energy:
  // the study of these six speeds gave v_bl = 240.0 m/s (+30 %) and 153.9 m/s at 300 m/s
  // (−25 %); at h = 0.4 mm two runs put the limit at 219–222 m/s (+19 %), at h = 0.3 mm two at
  // 216–219 m/s (+17–19 %): refinement alone levels off near 215 m/s, so the band's width is not
  // the whole gap (docs/perforation.md lists what is left to try).
  std::vector<BallisticPoint> pts;
  double residual_300 = NAN;
  for (double v : {200.0, 225.0, 250.0, 300.0, 350.0, 400.0}) {
    const Shot s = fire("perforation_weldox_blunt.json", v, {}, "perforation_" + std::to_string(int(v)));
    INFO(v << " m/s: " << s.status);
    CHECK(s.status == "completed");
    pts.push_back({v, s.perforated ? s.residual : 0.0});
    if (v == 300.0) residual_300 = s.residual;
  }
  const RechtIpsonFit fit = fit_recht_ipson(pts);
  std::string table;
  for (const auto& p : pts) table += std::to_string(p.impact_speed) + " -> " + std::to_string(p.residual_speed) + "; ";
  INFO(table << "Recht-Ipson fit: a = " << fit.a << ", p = " << fit.p << ", v_bl = " << fit.ballistic_limit
             << " m/s (rms " << fit.rms << ")");
  CHECK(fit.ballistic_limit == Approx(kBorvikLimit).epsilon(0.10));
  const double ri_300 = kRechtIpsonA * std::sqrt(300.0 * 300.0 - kBorvikLimit * kBorvikLimit);
  CHECK(residual_300 == Approx(ri_300).epsilon(0.15));
}
