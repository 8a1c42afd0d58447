// Perforation with Johnson–Cook damage: the blunt projectile on a 12 mm Weldox 460 E plate
// (configs/perforation_weldox_blunt.json; Børvik et al. 1999, 2002) and the paper's ball-plate
// case with damage (configs/ball_plate_jc.json). docs/perforation.md.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "csv_support.h"
#include "run/ballistic.h"
#include "run_support.h"

using namespace csph;
using json = nlohmann::json;

namespace {

struct Shot {
  std::string status;
  bool perforated = false;
  double residual = 0.0;  // m/s along the flight, 0 unless perforated
  double end_time = 0.0;  // s, where the run ended
  bool ended_early = false;  // time.end_after_perforation_s ended it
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
  out.end_time = s.at("time_s").get<double>();
  out.ended_early = s.contains("ended_early");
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
  // run's higher limit lowers it (h = 0.6 mm with the plain sums: v_bl 240 m/s, the residuals
  // 12–25 % low at 300–400 m/s, docs/perforation.md): within 20 %; measured 440.3 m/s (−11.2 %)
  // with the scene's colour-potential contact (456.0 m/s with the signed gap, 452.9 m/s with the
  // signed gap and the plain sums). The 600 m/s run ends at 84 µs (below).
  CHECK(fast.residual == Approx(kRechtIpsonA * std::sqrt(600.0 * 600.0 - kBorvikLimit * kBorvikLimit)).epsilon(0.2));
  // time.end_after_perforation_s (10 µs in the scene): the perforating run ends early, once the
  // projectile is through with no contact active; the one that stops runs to the end.
  INFO("600 m/s ended at " << fast.end_time * 1e6 << " us; 150 m/s at " << slow.end_time * 1e6 << " us");
  CHECK(fast.ended_early);
  CHECK(fast.end_time < 1.5e-4);
  CHECK_FALSE(slow.ended_early);
  CHECK(slow.end_time >= 1.5e-4 * (1.0 - 1e-12));  // the last step may overshoot end_s
}

TEST_CASE("perforation: the hemispherical scene is the blunt one but for the nose", "[case][perforation]") {
  // configs/perforation_weldox_hemispherical.json checks the blunt scene's choices on another
  // failure mode (docs/perforation.md), so it must keep every one of them: the two files may
  // differ only in the name, the description, the end time, the projectile's shape (nose and
  // length, the same 197 g) and speed, and the checks.
  auto read = [](const std::string& name) {
    std::ifstream in(test::config(name));
    json j = json::parse(in);
    for (const char* k : {"name", "description", "checks"}) j.erase(k);
    j["time"].erase("end_s");
    j["bodies"][0].erase("shape");
    j["bodies"][0].erase("velocity");
    return j;
  };
  const json blunt = read("perforation_weldox_blunt.json"), hemi = read("perforation_weldox_hemispherical.json");
  INFO("differences: " << json::diff(blunt, hemi).dump());
  CHECK(blunt == hemi);
}

namespace {

// The hemispherical nose on the 12 mm plate at 250 m/s, h = 0.6 mm, to 90 µs: the deepest
// overlap of the bodies (summary.json), the scene's settings with `contact` over them.
double hemi_deepest_overlap(const std::vector<std::string>& contact, const std::string& dir) {
  std::vector<std::string> sets{"bodies.0.velocity=[0,-250]", "time.end_s=9e-5"};
  sets.insert(sets.end(), contact.begin(), contact.end());
  Simulation sim(load_scene(test::config("perforation_weldox_hemispherical.json"), sets));
  const RunResult r = test::run_driver(sim, dir);
  std::ifstream in(std::string(CSPH_BINARY_DIR) + "/" + dir + "/summary.json");
  const json s = json::parse(in);
  INFO(dir << ": " << r.status);
  CHECK(r.status == "completed");
  return s.at("contact").at("max_overlap_spacings").get<double>();
}

const std::string kSignedGap = "contact.formulation=\"signed_gap\"";
// The Johnson–Cook rate measure the debris option was measured with (the total strain rate; the
// scenes take the plastic rate since 2026-12-22: docs/perforation.md, "The rate measure").
const std::string kTotalRate = "materials.weldox_460e.strength.rate_measure=\"total\"";

}  // namespace

TEST_CASE("perforation: debris stays out of a hemispherical nose (contact.debris)", "[case][perforation]") {
  // The hemispherical nose on the 12 mm plate (configs/perforation_weldox_hemispherical.json) at
  // 250 m/s, h = 0.6 mm, to 90 µs. The plate's failed particles are squeezed between the nose
  // and the hole's wall. contact.debris sets the signed gap's boundary flags, so its two runs set
  // contact.formulation "signed_gap": packed there, a debris particle's colour sum reads a full
  // support, and with the flag by colour sum alone (contact.debris "colour", the behaviour before)
  // it dropped out of the contact: the nose ran through the debris, the bodies overlapped by 3.5
  // spacings from 81 µs (past one from 66 µs), and at 114 µs a crushed pair flung particles off at
  // 2,400 m/s and put 6 kJ into the bodies (docs/perforation.md, "Debris in the contact").
  // With every failed particle near the other body a boundary particle ("boundary", the
  // default) the deepest overlap to 90 µs is 0.63 spacings (measured; each run takes about
  // 35 s): it must stay below one spacing, where the run's own health check calls the contact
  // failed (docs/stability.md). These two runs keep the plate's rate measure of that measurement,
  // the total strain rate: with the scene's plastic rate the signed gap's debris reaches 1.07
  // spacings (the known-gap test below), the debris formed differently. The scene's own contact,
  // the colour potential, flags nothing: a failed particle pushes by its colour like any other,
  // and it must hold the debris out with the scene's settings as they are (measured: 0.093
  // spacings with the total rate, 0.072 with the plastic rate; the signed gap with the plastic
  // rate: "colour" 3.50).
  const double boundary =
      hemi_deepest_overlap({kSignedGap, "contact.debris=\"boundary\"", kTotalRate}, "perforation_hemi_debris_boundary");
  const double colour =
      hemi_deepest_overlap({kSignedGap, "contact.debris=\"colour\"", kTotalRate}, "perforation_hemi_debris_colour");
  const double potential = hemi_deepest_overlap({}, "perforation_hemi_debris_potential");
  INFO("deepest overlap to 90 us, signed gap (total rate): debris \"boundary\" " << boundary << " spacings, \"colour\" "
                                                                                 << colour << "; the scene's colour potential "
                                                                                 << potential);
  CHECK(boundary < 1.0);
  CHECK(colour > 1.0);  // the failure the option mends is still there without it
  CHECK(potential < 1.0);
}

TEST_CASE("perforation: the signed gap's debris option with the scene's plastic rate measure",
          "[long][known_gap][perforation][!mayfail]") {
  // Known gap (docs/known_gaps.md): the test above's signed gap with contact.debris "boundary" and
  // the scene as it is (the Johnson–Cook rate measure the plastic strain rate): the bodies overlap
  // by 1.07 spacings at 71 µs (measured 2026-12-22), past the one spacing of the run's health;
  // with the total rate 0.63. The scene's contact, the colour potential, is not affected.
  const double boundary = hemi_deepest_overlap({kSignedGap, "contact.debris=\"boundary\""},
                                               "perforation_hemi_debris_boundary_plastic_rate");
  INFO("deepest overlap to 90 us, signed gap, debris \"boundary\", plastic rate: " << boundary << " spacings");
  CHECK(boundary < 1.0);
}

// The [long] checks against the measured limit (Børvik et al. 2002, Part I): v_bl = 184.5 m/s.
// Tolerances: the tests' own scatter about their fit is a few m/s and their v_bl is bracketed
// by shots ~5 m/s apart, but the model's constants (fitted to smooth and notched bars, not to
// these tests) move a simulated limit by more: LS-DYNA with these constants gave limits within
// about 10 % of the tests' (Børvik et al. 2002, Part II). So: v_bl within 10 %, and the residual
// velocity at 300 m/s within 15 % of Recht–Ipson's with the measured limit and a = m_p/(m_p +
// m_plug) (205.7 m/s; the measured residuals were not at hand, docs/perforation.md).
namespace {

struct Curve {
  std::vector<BallisticPoint> points;
  double residual_300 = NAN;
  std::string table;
  bool all_completed = true;
};

// The impact speeds through `csph study` (runs at once, a core each), the scene's options with
// `sets` over them; each run's residual velocity (0 unless perforated) from study.csv.
Curve study_curve(const std::vector<double>& speeds, const std::vector<std::string>& sets, const std::string& dir_name,
                  const std::string& config = "perforation_weldox_blunt.json") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(CSPH_BINARY_DIR) / dir_name;
  fs::remove_all(dir);
  std::string vary = "bodies.0.velocity=";
  for (std::size_t k = 0; k < speeds.size(); ++k) vary += (k ? ",[0," : "[0,") + std::to_string(-speeds[k]) + "]";
  std::string cmd = std::string("\"") + CSPH_EXECUTABLE + "\" study \"" + test::config(config) +
                    "\" --out \"" + dir.string() + "\" --quiet --vary '" + vary + "'";
  for (const auto& s : sets) cmd += " --set '" + s + "'";
  const int status = std::system(cmd.c_str());
  Curve c;
  REQUIRE(WIFEXITED(status));
  for (const auto& row : test::read_csv_rows((dir / "study.csv").string())) {
    const double v = -std::stod(row.at("bodies.0.velocity").substr(row.at("bodies.0.velocity").find(',') + 1));
    const bool perforated = row.at("perforated.value") == "1";
    const double vr = perforated ? std::stod(row.at("residual_velocity.value")) : 0.0;
    c.all_completed = c.all_completed && row.at("status") == "completed";
    c.points.push_back({v, vr});
    if (v == 300.0) c.residual_300 = vr;
    c.table += std::to_string(v) + " -> " + std::to_string(vr) + " (" + row.at("status") + "); ";
  }
  return c;
}

void check_curve(const Curve& c, bool bracket = false) {
  const RechtIpsonFit fit = fit_recht_ipson(c.points);
  const BallisticBracket b = ballistic_bracket(c.points);
  INFO(c.table << "Recht-Ipson fit: a = " << fit.a << ", p = " << fit.p << ", v_bl = " << fit.ballistic_limit
               << " m/s (rms " << fit.rms << "); bracket " << b.highest_stopped << " to " << b.lowest_perforated << " m/s");
  CHECK(c.all_completed);
  CHECK(fit.ballistic_limit == Approx(kBorvikLimit).epsilon(0.10));
  if (bracket) {  // the limit as the tests define theirs: between the highest stop and the lowest perforation
    CHECK(b.bracketed());
    CHECK_FALSE(b.overlap());
    CHECK(b.highest_stopped >= 0.9 * kBorvikLimit * (1.0 - 1e-12));  // the speeds pass through text
    CHECK(b.lowest_perforated <= 1.1 * kBorvikLimit * (1.0 + 1e-12));
  }
  const double ri_300 = kRechtIpsonA * std::sqrt(300.0 * 300.0 - kBorvikLimit * kBorvikLimit);
  CHECK(c.residual_300 == Approx(ri_300).epsilon(0.15));
}

}  // namespace

TEST_CASE("perforation: the ballistic limit and a residual velocity of the blunt projectile on 12 mm Weldox 460 E",
          "[long][perforation]") {
  // The scene (normalized velocity gradient, the colour-potential contact, the Johnson–Cook rate
  // measure the plastic strain rate) at h = 0.3 mm (60 particles across the plate, 35,000 in
  // all), six speeds to 300 µs (each perforating run ends 10 µs after its plug is out), two runs
  // at once. The limit two ways, each within 10 %: the Recht–Ipson fit (a, p free) and the
  // bracket, as Børvik et al. defined theirs (between the highest shot that stopped and the
  // lowest that perforated): 0.9 × 184.5 = 166.05 m/s must stop and 1.1 × 184.5 = 202.95 m/s
  // perforate, the tolerance's two edges. Measured (2026-12-22, docs/perforation.md, "The rate
  // measure"): 166.05 m/s stops; 202.95, 225, 250, 300 and 350 m/s perforate at 58.1, 113.4,
  // 142.8, 197.3 and 248.0 m/s; the fit v_bl = 197.5 m/s (+7.0 %), a = 0.77, p = 2.70. (200 m/s,
  // the speed this test took before, perforates at 38.4 m/s: the limit is between 166.05 and 200
  // m/s; with the total strain rate it stopped and the fit was 202.8 m/s, +9.9 %.) The limit
  // falls with finer particles (a local damage law), so this is the figure at this resolution,
  // not a converged one. The residual at 300 m/s is 4.1 % under Recht–Ipson's through the
  // measured limit. Its runs: 26 minutes for the six of the earlier speed set with two at once,
  // 166.05 m/s on its own.
  check_curve(study_curve({0.9 * kBorvikLimit, 1.1 * kBorvikLimit, 225.0, 250.0, 300.0, 350.0},
                          {"resolution.h=3e-4", "time.end_s=3e-4"}, "perforation_h03"),
              true);
}

TEST_CASE("perforation, the signed gap: the ballistic limit and a residual velocity of the blunt projectile",
          "[long][known_gap][perforation][!mayfail]") {
  // The test above with contact.formulation "signed_gap", the scene's contact until the colour
  // potential: it gave the bodies 229 J at 200 m/s (5.8 % of the impact's energy), the colour
  // potential +1.5 J (docs/stability.md, "A contact that cannot make energy"). Known gap,
  // measured (docs/perforation.md, "The limit bracketed"): the limit is the 10 % line itself.
  // 200 m/s stops (rebound 14.7 m/s); 202.9 m/s (a study apart) cuts the plug free and pushes it
  // out, the projectile at 9.8 m/s at 300 µs; this test's 202.95 m/s leaves the plug hanging on a
  // ligament and the projectile rebounds at 3.2 m/s. 210, 225, 250, 300 and 350 m/s perforate
  // (40.2 m/s, run apart; 87.8, 129.9, 186.1 and 241.8 m/s). This test's run: the fit 202.95 m/s
  // (+10.0 %, the bracket's lower end: it passes by round-off), the bracket 202.95–225 m/s
  // (fails). 90 core-minutes (measured, its runs sharing the cores with others).
  check_curve(study_curve({200.0, 1.1 * kBorvikLimit, 225.0, 250.0, 300.0, 350.0},
                          {"resolution.h=3e-4", "time.end_s=3e-4", "contact.formulation=\"signed_gap\""},
                          "perforation_h03_signed_gap"),
              true);
}

TEST_CASE("perforation, the paper's plain sums: the ballistic limit of the blunt projectile on 12 mm Weldox 460 E",
          "[long][known_gap][perforation][!mayfail]") {
  // Known gap: the same checks with the paper's plain kernel sums (kernel.gradient_correction
  // "none") at the scene's h = 0.6 mm, six speeds: the particles' strain rates read low at the
  // plate's faces and the plastic strain lags the deformation (15 % in the tensile bar,
  // tests/cases/damage_test.cpp), so damage lags too. Measured: v_bl = 240.0 m/s (+30 %), 153.9
  // m/s at 300 m/s (−25 %); at h = 0.4 mm 219–222 m/s, at h = 0.3 mm 216–219 m/s: refinement
  // alone levels off near 215 m/s (+17 %). The normalized gradient (tests above) is the remedy.
  // The contact is the signed gap, with which these figures were measured.
  check_curve(study_curve({200.0, 225.0, 250.0, 300.0, 350.0, 400.0},
                          {"kernel.gradient_correction=\"none\"", "contact.formulation=\"signed_gap\""},
                          "perforation_plain_h06"));
}

TEST_CASE("perforation: the ballistic limit of the hemispherical nose on 12 mm Weldox 460 E",
          "[long][known_gap][perforation][!mayfail]") {
  // The tests' hemispherical nose (Børvik et al. 2002, Part I: v_bl = 292.1 m/s, 278.9 m/s did not
  // perforate) with every setting of the blunt scene but the nose
  // (configs/perforation_weldox_hemispherical.json), at the blunt [long] test's h = 0.3 mm, four
  // speeds to 200 µs, two runs at once (about 50 minutes on two cores). The same tolerance as the
  // blunt limit's, 10 % (above): a check of the blunt scene's choices on a failure mode (bulging,
  // thinning, a torn-out cap) they were not chosen on. Known gap since the scenes took the plastic
  // strain rate in Johnson–Cook's rate term (2026-12-22; docs/known_gaps.md, docs/perforation.md
  // "The rate measure"): 250 m/s stops, 275, 300 and 325 m/s perforate at 115.4, 162.7 and 199.6
  // m/s; with p = 2 (three perforating points) the fit v_bl = 250 m/s (−14.4 %, a = 0.98) sits on
  // the highest stop: the limit is between 250 and 275 m/s. With the total strain rate it was
  // 266.3 m/s (−8.8 %; 65.5, 133.1, 178.1 m/s), with the signed gap 264.7 m/s; the blunt limit
  // moved the other way, to +7.0 %. A likely cause, not established: at the start of yield the
  // plastic rate is zero where the total rate counts the elastic waves' 10⁴ 1/s, so the plate
  // yields at its static stress, about 20 % lower, and the nose's bulging, spread over more of
  // the plate than the blunt plug's shear band, feels it more. Not tried: the plastic rate taken within the step's return (implicit) rather
  // than from the step before.
  const Curve c = study_curve({250.0, 275.0, 300.0, 325.0}, {"resolution.h=3e-4", "time.end_s=2e-4"}, "perforation_hemi_h03",
                              "perforation_weldox_hemispherical.json");
  RechtIpsonOptions p2;
  p2.p = 2.0;
  const RechtIpsonFit fit = fit_recht_ipson(c.points, p2);
  INFO(c.table << "Recht-Ipson fit (p = 2): a = " << fit.a << ", v_bl = " << fit.ballistic_limit << " m/s (rms "
               << fit.rms << ")");
  CHECK(c.all_completed);
  CHECK(fit.ballistic_limit == Approx(292.1).epsilon(0.10));
}
