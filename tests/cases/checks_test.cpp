// Scene `checks` (src/run/checks.h): a short coarse rod impact reports in summary.json each
// check's value, reference, relative error and verdict, consistent with its own history.csv;
// a check that cannot be evaluated says why; bad check entries are refused naming the key.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "csv_support.h"
#include "run/checks.h"
#include "run/driver.h"
#include "io/json_reader.h"
#include "sim/simulation.h"

using namespace csph;
using nlohmann::json;

namespace {

std::string rod_config() { return std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json"; }

// history.csv as columns by name (read independently of checks.cpp).
std::map<std::string, std::vector<double>> read_csv(const std::string& path) {
  std::map<std::string, std::vector<double>> cols;
  for (const auto& row : test::read_csv_rows(path))
    for (const auto& [name, cell] : row) cols[name].push_back(std::stod(cell));
  return cols;
}

// Runs the rod at h = 0.4 mm (664 particles, one thread) to `end_s` into a fresh DIR.
SceneDesc run_coarse_rod(const std::string& dir, const std::string& end_s) {
  std::filesystem::remove_all(dir);
  const SceneDesc sc = load_scene(rod_config(), {"resolution.h=4e-4", "time.dt_s=null", "time.end_s=" + end_s,
                                                 "output.render.enabled=false", "threads=1"});
  Simulation sim(sc);
  prepare_output_dir(dir, false);
  RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  REQUIRE(run_scene(sim, opt).status == "completed");
  return sc;
}

const json& row_named(const json& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r["name"] == name) return r;
  FAIL("no check row " << name);
  return rows;
}

}  // namespace

TEST_CASE("a run's checks: value, reference and error in summary.json agree with history.csv", "[case][checks]") {
  // The rod at h = 0.4 mm (664 particles), 13 µs: the contact (≈ 11 µs at this resolution) is over.
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/checks_run";
  const SceneDesc sc = run_coarse_rod(dir, "1.3e-5");
  REQUIRE(sc.checks.size() == 5);
  std::ifstream sin(dir + "/summary.json");
  const json summary = json::parse(sin);
  const json& rows = summary["checks"];
  const auto h = read_csv(dir + "/history.csv");
  const auto& t = h.at("time_s");
  const double interval = sc.output.history_interval_s;

  for (const auto& r : rows) {
    INFO(r.dump());
    REQUIRE(r["value"].is_number());
    const double v = r["value"], ref = r["reference"], err = r["relative_error"];
    CHECK(err == Approx((v - ref) / std::abs(ref)).epsilon(1e-12));
    CHECK(r["pass"] == (std::abs(err) <= r["tolerance"].get<double>()));
    CHECK(!r["source"].get<std::string>().empty());
  }

  // Contact duration: the driver's step-resolution times; the history rows with contact pairs
  // bracket them to one history interval.
  const json& ct = row_named(rows, "contact_time");
  const double first = summary["contact"]["first_time_s"], last = summary["contact"]["last_time_s"];
  CHECK(ct["value"].get<double>() == Approx(last - first).epsilon(1e-12));
  double hfirst = -1, hlast = -1;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (h.at("contact_pairs")[i] > 0) {
      if (hfirst < 0) hfirst = t[i];
      hlast = t[i];
    }
  CHECK(std::abs((hlast - hfirst) - (last - first)) <= interval * 1.001);

  // Mean force: the mean of the history's contact_force_N over the contact.
  double fsum = 0;
  int fn = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= first && t[i] <= last) { fsum += h.at("contact_force_N")[i]; ++fn; }
  REQUIRE(fn > 10);
  CHECK(row_named(rows, "contact_force")["value"].get<double>() == Approx(fsum / fn).epsilon(1e-9));

  // Rebound: the right rod's mean velocity in the last row; for elastic rods it leaves at +v
  // (momentum exchange, 1D theory). Measured +9.66 m/s at this resolution (KE 93 % back); 5 %
  // is the scene's tolerance.
  const json& rb = row_named(rows, "rebound_right");
  CHECK(rb["value"].get<double>() == h.at("right.mean_vz_mps").back());
  CHECK(rb["pass"] == true);

  // Mid-rod stress: mean over the rows in [3, 5] µs.
  double ssum = 0;
  int sn = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 3e-6 * (1 - 1e-12) && t[i] <= 5e-6 * (1 + 1e-12)) { ssum += h.at("probe.left_mid.stress_zz_Pa")[i]; ++sn; }
  CHECK(row_named(rows, "mid_stress")["value"].get<double>() == Approx(ssum / sn).epsilon(1e-9));

  // Wave return: the mid-rod velocity first crosses −5 m/s between two history rows.
  const double tc = row_named(rows, "wave_return")["value"];
  const auto& vz = h.at("probe.left_mid.vz_mps");
  std::size_t k = 1;
  while (k < vz.size() && vz[k] > -5.0) ++k;
  REQUIRE(k < vz.size());
  CHECK(tc >= t[k - 1]);
  CHECK(tc <= t[k]);
}

TEST_CASE("a check the run cannot give has no value and says why", "[case][checks]") {
  // 2 µs: the contact is still on and the stress window [3, 5] µs not reached.
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/checks_short_run";
  const SceneDesc sc = run_coarse_rod(dir, "2e-6");
  const json rows = evaluate_checks(sc, dir, {});
  for (const char* name : {"contact_time", "mid_stress"}) {
    const json& r = row_named(rows, name);
    INFO(r.dump());
    CHECK(r["value"].is_null());
    CHECK(r["pass"].is_null());
    CHECK(!r["message"].get<std::string>().empty());
  }
  CHECK(row_named(rows, "contact_time")["message"].get<std::string>().find("end of the run") != std::string::npos);
}

TEST_CASE("bad checks are refused naming the key", "[case][checks]") {
  auto refused = [](const std::string& set) {
    try {
      (void)load_scene(rod_config(), {set});
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused(R"(checks=[{"name":"a","metric":"contact_duration_s","reference":1e-5}])"),
             Catch::Contains("checks[0].source"));
  CHECK_THAT(refused(R"(checks=[{"name":"a","metric":"speed","reference":1,"source":"x"}])"),
             Catch::Contains("checks[0].metric"));
  CHECK_THAT(refused(R"(checks=[{"name":"a","metric":"history_mean","column":"probe.nowhere.vz_mps",)"
                     R"("window_s":[0,1e-6],"reference":1,"source":"x"}])"),
             Catch::Contains("checks[0].column"));
  CHECK_THAT(refused(R"(checks=[{"name":"a","metric":"final_mean_velocity_mps","body":"left","column":"x",)"
                     R"("reference":1,"source":"x"}])"),
             Catch::Contains("checks[0].column"));
  CHECK_THAT(refused(R"(checks=[{"name":"a","metric":"contact_duration_s","reference":0,"source":"x"}])"),
             Catch::Contains("checks[0].reference"));
}

TEST_CASE("a contact check of a run without the CSPH contact reports no value, not a refusal",
          "[unit][checks]") {
  // `--set contact.method="rsph"` on a scene with contact checks must still run (the README's
  // RSPH example): RSPH has no contact module, so its history has no contact columns.
  const SceneDesc sc = load_scene(rod_config(), {R"(contact.method="rsph")"});
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/checks_rsph";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/history.csv") << "time_s,step,left.mean_vz_mps,right.mean_vz_mps\n0,0,10,-10\n1e-5,10,1,1\n";
  const nlohmann::json rows = evaluate_checks(sc, dir, {});
  bool saw_contact_metric = false;
  for (const auto& r : rows)
    if (r["metric"] == "contact_duration_s" || r["metric"] == "mean_contact_force_N") {
      saw_contact_metric = true;
      CHECK(r["value"].is_null());
      CHECK_THAT(r["message"].get<std::string>(), Catch::Contains("contact.method"));
    }
  CHECK(saw_contact_metric);
}

TEST_CASE("history_max: the largest value of a column, over the run or a window", "[unit][checks]") {
  // A hand-written history: contact_force_N peaks at 900 N at 3 us; inside [0, 2] us at 700 N.
  const SceneDesc sc = load_scene(
      rod_config(),
      {R"(checks=[{"name":"peak","metric":"history_max","column":"contact_force_N","reference":1000,"source":"x","tolerance":0.05},)"
       R"({"name":"early","metric":"history_max","column":"contact_force_N","window_s":[0,2e-6],"reference":700,"source":"x"},)"
       R"({"name":"late","metric":"history_max","column":"contact_force_N","window_s":[0,9e-6],"reference":1,"source":"x"},)"
       R"({"name":"negative","metric":"history_max","column":"left.mean_vz_mps","reference":-1,"source":"x"}])"});
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/checks_history_max";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/history.csv") << "time_s,step,left.mean_vz_mps,contact_force_N,contact_pairs\n"
                                          "0,0,-3,0,0\n1e-6,1,-2,700,2\n2e-6,2,-4,650,2\n3e-6,3,-5,900,3\n4e-6,4,-6,0,0\n";
  const nlohmann::json rows = evaluate_checks(sc, dir, {});
  REQUIRE(rows.size() == 4);
  CHECK(row_named(rows, "peak")["value"].get<double>() == 900.0);
  CHECK(row_named(rows, "peak")["relative_error"].get<double>() == Approx(-0.1));
  CHECK(row_named(rows, "peak")["pass"] == false);
  CHECK(row_named(rows, "early")["value"].get<double>() == 700.0);
  CHECK(row_named(rows, "late")["value"].is_null());  // the run ended before the window's end
  CHECK_THAT(row_named(rows, "late")["message"].get<std::string>(), Catch::Contains("ended before"));
  CHECK(row_named(rows, "negative")["value"].get<double>() == -2.0);  // a maximum, not the largest |value|
}

TEST_CASE("Pareto front of cost and error", "[unit][checks]") {
  const std::vector<double> cost{1, 2, 3, 4, 2, NAN};
  const std::vector<double> err{0.5, 0.3, 0.3, 0.1, 0.6, 0.0};
  const std::vector<bool> front = pareto_front(cost, err);
  CHECK(front == std::vector<bool>{true, true, false, true, false, false});
}
