// `csph plot --study DIR`: a study.csv column against a varied key, with measured points and
// the Recht–Ipson fit. The study.csv is synthetic, written as src/app/study.cpp writes it (the
// varied vector quoted, a run that blew up with empty cells); its residual speeds are the exact
// relation, so the printed v_bl must be the one it was made with. A copy with the run-health
// columns and one failing run: the fit refuses it, naming the run, unless --keep-unhealthy.
// Figures are judged by pixel statistics, never by exact bytes.
#include <catch2/catch.hpp>

#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>

#include "render/tools.h"
#include "render_test_support.h"
#include "run/ballistic.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

namespace {

// The colours of `csph plot`'s points, fit and v_bl line (Wong 2011).
constexpr unsigned char kBlue[3] = {0, 114, 178};     // simulated
constexpr unsigned char kOrange[3] = {213, 94, 0};    // measured
constexpr unsigned char kGreen[3] = {0, 158, 115};    // v_bl

double colour_share(const Image& img, const unsigned char* rgb) {
  return share(img, 0, img.width, 0, img.height, [&](const unsigned char* p) {
    return std::abs(p[0] - rgb[0]) < 30 && std::abs(p[1] - rgb[1]) < 30 && std::abs(p[2] - rgb[2]) < 30;
  });
}

// Off the fit's search grids (v_bl in steps of 0.2 m/s within [300, 340], p of 0.1).
constexpr double kA = 0.85, kP = 2.3, kLimit = 312.3456;

// DIR/study.csv of a plate study over bodies.0.velocity = [0, -v]: stopped below 312 m/s,
// perforated above; run_004 unstable (empty cells), run_009 without the check's value.
fs::path write_study(const std::string& tag) {
  const fs::path dir = temp_dir(tag);
  std::ofstream csv(dir / "study.csv");
  csv << "run,bodies.0.velocity,status,exit_code,particles,steps,wall_s,cpu_s,particle_steps_per_s,"
         "peak_memory_MB,threads,residual.value,residual.relative_error,max_abs_relative_error,pareto,message\n";
  const double speeds[] = {200, 260, 300, 340, 380, 420, 500, 600, 800, 900, 1000};
  for (int k = 0; k < 11; ++k) {
    const double v = speeds[k];
    csv << "run_00" << k << ",\"[0," << -v << "]\",";
    if (k == 4) {
      csv << "unstable,3,5000,90,1.5,1.4,,80,1,,,,0,\"blew up at step 90: |v| > 1e4, \"\"NaN\"\"\"\n";
      continue;
    }
    const double vr = recht_ipson(v, kA, kP, kLimit);
    csv << "completed,0,5000,900,2.5,2.4,1.8e6,80,1,";
    if (k == 9) csv << ",,,0,no residual speed\n";
    else csv << std::setprecision(17) << vr << ",0.01,0.01,1,\n";
  }
  return dir;
}

// Runs the csph executable; its stdout and stderr go to `log`.
int run_logged(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string("\"") + CSPH_EXECUTABLE + "\" " + args + " > \"" + log.string() + "\" 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("plot --study: the Recht-Ipson fit over a varied velocity, with measured points", "[render][plot][study]") {
  no_display();
  const fs::path dir = write_study("plot_study");
  std::ofstream(dir / "measured.csv") << "v_i_mps,v_r_mps\n250,0\n330,120\n450,300\n700,560\n";
  const fs::path png = dir / "fit.png", fit_csv = dir / "fit.csv", log = dir / "log.txt";
  REQUIRE(run_logged("plot --study \"" + dir.string() +
                         "\" --x bodies.0.velocity --y residual.value --fit recht_ipson --measured \"" +
                         (dir / "measured.csv").string() + "\" --measured-label Borvik --out \"" + png.string() +
                         "\" --csv \"" + fit_csv.string() + "\" --size 800x500",
                     log) == 0);
  const std::string out = text_of(log);
  INFO(out);
  // The printed v_bl has 6 significant digits: within 0.5e-3 m/s of the exact one.
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex("v_bl = ([0-9.eE+-]+) m/s")));
  CHECK(std::stod(m[1]) == Approx(kLimit).margin(0.5e-3));
  CHECK_THAT(out, Catch::Contains("9 runs, 6 perforated"));
  CHECK_THAT(out, Catch::Contains("left out 2 of 11 runs") && Catch::Contains("run_004 (status unstable)") &&
                      Catch::Contains("run_009 (no finite value of residual.value)"));
  // Between the stop at 300 and the perforation at 340: 320 +- 20.
  CHECK_THAT(out, Catch::Contains("without a fit: 320 +- 20 m/s"));
  // The CSV's figures to 10 digits: the exact relation is recovered (the fit reaches ~1e-14).
  const auto rows = csph::read_csv_table(fit_csv.string());
  CHECK(rows.values[0][0] == Approx(kA).epsilon(1e-6));
  CHECK(rows.values[1][0] == Approx(kP).epsilon(1e-6));
  CHECK(rows.values[2][0] == Approx(kLimit).epsilon(1e-6));
  CHECK(rows.columns[2] == "v_bl");

  const Image img = read_png(png);
  CHECK(img.width == 800);
  CHECK(img.height == 500);
  CHECK(colour_share(img, kBlue) > 0.001);    // nine circles
  CHECK(colour_share(img, kOrange) > 0.0005); // four squares
  CHECK(colour_share(img, kGreen) > 0.0003);  // the dash-dotted v_bl line across the plot
  CHECK(share(img, 0, img.width, 0, img.height, is_dark) > 0.003);  // the fit curve, axes and text

  SECTION("the function: the points, the component of the velocity, a fixed p") {
    PlotOptions o;
    o.study = dir.string();
    o.x = "bodies.0.velocity";
    o.y = {"residual.value"};
    o.fit = "recht_ipson";
    o.fit_p = 2.0;
    o.out = (dir / "p2.svg").string();
    o.width = 640;
    o.height = 400;
    const StudyFigure f = plot_study_column(o);
    CHECK(f.plotted.size() == 9);
    CHECK(f.left_out.size() == 2);
    REQUIRE(f.fit);
    CHECK(f.fit->p == 2.0);
    CHECK_FALSE(f.fit->p_free);
    CHECK(f.fit->ballistic_limit > 300.0);  // within the bracket, p = 2 is not the data's 2.3
    CHECK(f.fit->ballistic_limit < 340.0);
    CHECK(f.fit->rms > 1.0);
    CHECK(fs::file_size(o.out) > 1000);
    // Component 1 is -v: a plot, but no fit of negative speeds.
    o.x = "bodies.0.velocity[1]";
    o.fit.clear();
    o.fit_p.reset();
    o.out = (dir / "vz.png").string();
    CHECK_NOTHROW(plot_study_column(o));
    o.fit = "recht_ipson";
    CHECK_THROWS_WITH(plot_study_column(o), Catch::Contains("negative impact speed"));
    o.x = "bodies.0.velocity[2]";
    CHECK_THROWS_WITH(plot_study_column(o), Catch::Contains("no component 2"));
    o.x = "wall_s[0]";
    CHECK_THROWS_WITH(plot_study_column(o), Catch::Contains("not an array"));
    // --negate-y: the residual speeds become <= 0, so nothing perforated.
    o.x = "bodies.0.velocity";
    o.negate_y = true;
    CHECK_THROWS_WITH(plot_study_column(o), Catch::Contains("no point perforated"));
  }
}

TEST_CASE("plot --study refuses what it cannot plot, naming the file and the option", "[render][plot][study]") {
  no_display();
  const fs::path dir = write_study("plot_study_bad");
  const fs::path log = dir / "log.txt", png = dir / "x.png";
  const std::string base = "plot --study \"" + dir.string() + "\" --out \"" + png.string() + "\" --size 320x200 ";
  CHECK(run_logged(base + "--x bodies.0.velocity --y residual.valu", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("csph plot: error: --y residual.valu: no such column in " +
                                           (dir / "study.csv").string()) &&
                               Catch::Contains("residual.value"));
  CHECK(run_logged(base + "--x bodies.1.velocity --y residual.value", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--x bodies.1.velocity: no such column or varied key"));
  CHECK(run_logged(base + "--x bodies.0.velocity --y status", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--y status") && Catch::Contains("'completed' is not a number"));
  CHECK(run_logged(base + "--x bodies.0.velocity --y exit_code --fit recht_ipson", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--fit recht_ipson") && Catch::Contains("no point perforated"));
  CHECK(run_logged(base + "--y residual.value", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--study needs --x"));
  CHECK(run_logged(base + "--x bodies.0.velocity --y residual.value --fit-p 2", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--fit-p") && Catch::Contains("--fit recht_ipson"));
  CHECK(run_logged("plot \"" + dir.string() + "\" --y residual.value --measured m.csv", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--measured applies to study plots"));
  CHECK(run_logged(base + "--x bodies.0.velocity --y residual.value --measured \"" + (dir / "none.csv").string() + "\"",
                   log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--measured") && Catch::Contains("none.csv: no such file"));
  CHECK_FALSE(fs::exists(png));

  // No study.csv; a study.csv without a completed run.
  const fs::path empty = temp_dir("plot_study_empty");
  CHECK(run_logged("plot --study \"" + empty.string() + "\" --x a --y b", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains((empty / "study.csv").string()) && Catch::Contains("csph study --out"));
  std::ofstream(empty / "study.csv") << "run,h,status,e.value\nrun_000,1,unstable,\nrun_001,2,completed,\n";
  CHECK(run_logged("plot --study \"" + empty.string() + "\" --x h --y e.value", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("no completed run has a number in both h and e.value") &&
                               Catch::Contains("run_000 (status unstable)"));
}

namespace {

// The study of write_study as csph study now writes it, with the run-health columns after the
// others: every run "ok" but `failing` (a run index), whose health is "fail: …"; the unstable
// run_004 has an empty health, as a run that did not complete has.
fs::path write_health_study(const std::string& tag, int failing) {
  const fs::path dir = write_study(tag);
  std::ifstream in(dir / "study.csv");
  std::string line, text;
  for (int k = -1; std::getline(in, line); ++k) {
    if (k < 0) line += ",escaped_max,debris_max,overlap_max_spacings,energy_error_max,energy_created,warnings,health";
    else if (k == 4) line += ",0,,,,,0,";
    else if (k == failing) line += ",2,,0.3,0.004,,1,fail: escaped_max 2 > 0";
    else line += ",0,,0.3,0.004,0.001,0,ok";
    text += line + "\n";
  }
  in.close();
  std::ofstream(dir / "study.csv") << text;
  return dir;
}

}  // namespace

TEST_CASE("plot --study --fit refuses runs that failed the run-health check, unless --keep-unhealthy",
          "[render][plot][study]") {
  no_display();
  const fs::path dir = write_health_study("plot_study_health", 5);  // run_005: 420 m/s, perforated
  const fs::path log = dir / "log.txt", png = dir / "fit.png";
  const std::string base = "plot --study \"" + dir.string() + "\" --x bodies.0.velocity --y residual.value --out \"" +
                           png.string() + "\" --size 320x200 ";
  CHECK(run_logged(base + "--fit recht_ipson", log) == 2);
  std::string out = text_of(log);
  INFO(out);
  CHECK_THAT(out, Catch::Contains("1 of the 9 runs fitted failed the run-health check") &&
                      Catch::Contains("run_005 (row 6, impact speed 420 m/s): fail: escaped_max 2 > 0") &&
                      Catch::Contains("--keep-unhealthy"));
  CHECK_FALSE(fs::exists(png));  // a refused fit writes nothing

  CHECK(run_logged(base + "--fit recht_ipson --keep-unhealthy", log) == 0);
  out = text_of(log);
  CHECK_THAT(out, Catch::Contains("warning: fitting with --keep-unhealthy") && Catch::Contains("run_005") &&
                      Catch::Contains("v_bl = "));
  // The exact relation was written for every run: the fit is the one without the health columns.
  std::smatch m;
  REQUIRE(std::regex_search(out, m, std::regex("v_bl = ([0-9.eE+-]+) m/s")));
  CHECK(std::stod(m[1]) == Approx(kLimit).margin(0.5e-3));
  CHECK(fs::exists(png));

  // A plot without a fit draws every completed run, failing or not; --keep-unhealthy needs --fit.
  CHECK(run_logged(base, log) == 0);
  CHECK(run_logged(base + "--keep-unhealthy", log) == 2);
  CHECK_THAT(text_of(log), Catch::Contains("--keep-unhealthy with --study applies to a fit"));

  SECTION("the function: healthy runs fit without a word, a failing run left out of the plot is no matter") {
    const fs::path ok = write_health_study("plot_study_healthy", -1);
    PlotOptions o;
    o.study = ok.string();
    o.x = "bodies.0.velocity";
    o.y = {"residual.value"};
    o.fit = "recht_ipson";
    o.out = (ok / "fit.png").string();
    o.width = 320;
    o.height = 200;
    CHECK(plot_study_column(o).fit);
    // run_009 has no residual value: it is left out, so its failing health does not stop the fit.
    const fs::path left_out = write_health_study("plot_study_health_left_out", 9);
    o.study = left_out.string();
    o.out = (left_out / "fit.png").string();
    CHECK(plot_study_column(o).fit);
    o.study = dir.string();
    o.out = (dir / "fit2.png").string();
    CHECK_THROWS_WITH(plot_study_column(o), Catch::Contains("run_005"));
    o.keep_unhealthy = true;
    CHECK(plot_study_column(o).fit);
  }
}
