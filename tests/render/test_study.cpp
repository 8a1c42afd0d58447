// `csph study` end to end (the executable, as a user runs it): a 2×1 grid of the coarse rod,
// one run stable and one far above the stability limit, gives study.csv with a row a run (the
// unstable one a row with its status, not a crash of the study), each row's check values those
// of the run's own summary.json (the run-health columns too), and a study.png with drawn points.
// A non-empty DIR and a bad --vary key are refused before anything runs. A 3 × 2 grid over
// resolution.h and resolution.nph of very short runs writes convergence.csv, a row a group and
// check, from the study's own values.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "../csv_support.h"
#include "render_test_support.h"
#include "run/convergence.h"
#include "run/study_health.h"

using namespace csph::render::test;

namespace {

int run_csph(const std::string& args) {
  const std::string cmd = std::string("\"") + CSPH_EXECUTABLE + "\" " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kRod = std::string("\"") + CSPH_SOURCE_DIR + "/configs/rod_impact.json\"";
// h = 0.4 mm (664 particles), 13 µs: the contact is over, every check has a value.
const std::string kCoarse = " --set resolution.h=4e-4 --set time.dt_s=null --set time.end_s=1.3e-5";

}  // namespace

TEST_CASE("csph study: a row a run, failed runs included, and the error-vs-time plot", "[render][study]") {
  no_display();
  const fs::path out = temp_dir("study") / "grid";
  // A fixed step of 2e-7 s is far above the limit (the scene reader refuses a time.cfl above the
  // measured 1.625; at h = 0.4 mm CFL 0.3 takes about 1e-8 s): the run stops at step 3.
  REQUIRE(run_csph("study " + kRod + kCoarse + " --vary time.dt_s=1e-8,2e-7 --vary resolution.nph=1.65 --out \"" +
               out.string() + "\" --quiet") == 0);
  const auto rows = csph::test::read_csv_rows((out / "study.csv").string());
  REQUIRE(rows.size() == 2);
  CHECK(std::stod(rows[0].at("time.dt_s")) == Approx(1e-8));
  CHECK(std::stod(rows[1].at("time.dt_s")) == Approx(2e-7));
  CHECK(rows[0].at("status") == "completed");
  CHECK(rows[1].at("status") == "unstable");
  CHECK(rows[1].at("exit_code") == "3");
  CHECK(rows[0].at("particles") == rows[1].at("particles"));
  CHECK(std::stod(rows[0].at("particles")) > 500);
  CHECK(std::stod(rows[0].at("wall_s")) > 0);
  CHECK(std::stod(rows[0].at("peak_memory_MB")) > 1);
  CHECK(rows[0].at("pareto") == "1");  // the only completed run
  CHECK(rows[1].at("pareto") == "0");

  nlohmann::json summary;
  std::ifstream(out / "run_000" / "summary.json") >> summary;
  double worst = 0;
  for (const auto& c : summary["checks"]) {
    const std::string name = c["name"];
    INFO(name);
    CHECK(std::stod(rows[0].at(name + ".value")) == Approx(c["value"].get<double>()).epsilon(1e-12));
    CHECK(std::stod(rows[0].at(name + ".relative_error")) == Approx(c["relative_error"].get<double>()).epsilon(1e-12));
    worst = std::max(worst, std::abs(c["relative_error"].get<double>()));
  }
  CHECK(summary["checks"].size() == 5);
  CHECK(std::stod(rows[0].at("max_abs_relative_error")) == Approx(worst).epsilon(1e-12));

  // The run-health columns, after the others, copied from summary.json.
  const std::vector<std::string> header = csph::test::split_csv_line([&] {
    std::ifstream in(out / "study.csv");
    std::string line;
    std::getline(in, line);
    return line;
  }());
  const std::vector<std::string> tail{"message",          "escaped_max",    "debris_max", "overlap_max_spacings",
                                      "energy_error_max", "energy_created", "warnings",   "health"};
  REQUIRE(header.size() > tail.size());
  CHECK(std::vector<std::string>(header.end() - long(tail.size()), header.end()) == tail);
  CHECK(std::stod(rows[0].at("escaped_max")) == summary["escaped_particles"]["max"].get<double>());
  CHECK(std::stod(rows[0].at("overlap_max_spacings")) ==
        Approx(summary["contact"]["max_overlap_spacings"].get<double>()).epsilon(1e-12));
  CHECK(std::stod(rows[0].at("energy_error_max")) ==
        Approx(summary["energy"]["max_relative_error"].get<double>()).epsilon(1e-12));
  CHECK(rows[0].at("debris_max").empty() == !summary.contains("failed_debris"));
  CHECK(rows[0].at("energy_created").empty() == !summary["energy"].contains("created_relative"));
  CHECK(std::stol(rows[0].at("warnings")) == long(summary.value("warnings", nlohmann::json::array()).size()));
  // The coarse rod at CFL 0.3 is a healthy run: nothing escapes, the overlap stays well within a
  // spacing, energy within 1 %.
  CHECK(rows[0].at("health") == "ok");
  CHECK(rows[0].at("health") == csph::run_health(summary, "completed").health);
  CHECK(rows[1].at("health").empty());  // not completed: not judged
  CHECK_FALSE(fs::exists(out / "convergence.csv"));  // resolution.h not varied
  CHECK(!fs::exists(out / "run_000" / "png"));  // no PNG frames in a study

  const Image img = read_png(out / "study.png");
  std::size_t coloured = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) coloured += is_coloured(img.at(x, y));
  CHECK(coloured > 20);  // the check points

  SECTION("a non-empty DIR and a bad --vary key are refused, writing nothing") {
    CHECK(run_csph("study " + kRod + kCoarse + " --vary time.cfl=0.3 --out \"" + out.string() + "\" --quiet") == 4);
    const fs::path bad = temp_dir("study") / "bad_key";
    CHECK(run_csph("study " + kRod + " --vary resolution.hh=4e-4 --out \"" + bad.string() + "\" --quiet") == 2);
    CHECK(!fs::exists(bad));
  }
}

TEST_CASE("csph study over three values of resolution.h: convergence.csv, a row a group and check", "[render][study]") {
  no_display();
  const fs::path out = temp_dir("study_convergence") / "h";
  // 2 µs of the coarse rods (396 to 664 particles, under 200 steps: about 0.4 s a run): before the
  // wave returns, so most checks have no value yet (their rows say so) and the rebound velocity
  // has one. The h axis first, so that a group's runs are not adjacent in the grid.
  REQUIRE(run_csph("study " + kRod + " --set time.dt_s=null --set time.end_s=2e-6 --vary resolution.h=5e-4,4.5e-4,4e-4 " +
                   "--vary resolution.nph=1.65,2 --out \"" + out.string() + "\" --quiet") == 0);
  const auto runs = csph::test::read_csv_rows((out / "study.csv").string());
  REQUIRE(runs.size() == 6);
  std::ifstream in(out / "convergence.csv");
  std::string header;
  std::getline(in, header);
  CHECK(header == "resolution.nph,metric,h1,h2,h3,f1,f2,f3,observed_order,extrapolated,gci_fine,verdict");
  const auto rows = csph::test::read_csv_rows((out / "convergence.csv").string());
  REQUIRE(rows.size() == 2 * 5);  // two groups (nph), five checks
  int measured = 0;
  for (const auto& row : rows) {
    const std::string metric = row.at("metric");
    INFO(row.at("resolution.nph") << " " << metric << ": " << row.at("verdict"));
    // The group's completed runs with a value, finest first, read back from study.csv.
    std::vector<csph::GridValue> pts;
    for (const auto& r : runs)
      if (r.at("resolution.nph") == row.at("resolution.nph") && r.at("status") == "completed" && !r.at(metric).empty())
        pts.push_back({std::stod(r.at("resolution.h")), std::stod(r.at(metric))});
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.h < b.h; });
    if (pts.size() < 3) {
      CHECK_THAT(row.at("verdict"), Catch::StartsWith("not converged: " + std::to_string(pts.size()) + " of the 3"));
      CHECK(row.at("observed_order").empty());
      continue;
    }
    ++measured;
    REQUIRE(pts.size() == 3);
    CHECK(std::stod(row.at("h1")) == pts[0].h);
    CHECK(std::stod(row.at("h3")) == pts[2].h);
    CHECK(std::stod(row.at("f1")) == pts[0].value);
    CHECK(std::stod(row.at("f2")) == pts[1].value);
    CHECK(std::stod(row.at("f3")) == pts[2].value);
    const csph::GridConvergence c = csph::grid_convergence({pts[0], pts[1], pts[2]});
    CHECK(row.at("verdict") == c.verdict);
    CHECK(row.at("observed_order").empty() == std::isnan(c.observed_order));
    CHECK(row.at("gci_fine").empty() == std::isnan(c.gci_fine));
    if (c.converged) CHECK(std::stod(row.at("extrapolated")) == Approx(c.extrapolated).epsilon(1e-14));
  }
  CHECK(measured >= 2);  // rebound_right in both groups
}
