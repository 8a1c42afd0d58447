// `csph study` end to end (the executable, as a user runs it): a 2×1 grid of the coarse rod,
// one run stable and one far above the stability limit, gives study.csv with a row a run (the
// unstable one a row with its status, not a crash of the study), each row's check values those
// of the run's own summary.json, and a study.png with drawn points. A non-empty DIR and a bad
// --vary key are refused before anything runs.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../csv_support.h"
#include "render_test_support.h"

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
  // CFL 5 is far above the limit (2.0 already blows up within 90 steps, docs/accuracy.md).
  REQUIRE(run_csph("study " + kRod + kCoarse + " --vary time.cfl=0.3,5 --vary resolution.nph=1.65 --out \"" +
               out.string() + "\" --quiet") == 0);
  const auto rows = csph::test::read_csv_rows((out / "study.csv").string());
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].at("time.cfl") == "0.3");
  CHECK(rows[1].at("time.cfl") == "5");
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
