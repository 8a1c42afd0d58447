// Tools behind `csph render|compare|plot`: frame choice, geometry refusal, figures, history
// plots with the rod theory, and the command-line wiring.
#include <catch2/catch.hpp>

#include <vtkImageData.h>
#include <vtkPNGWriter.h>

#include <fstream>

#include "render/commands.h"
#include "render/tools.h"
#include "cli_support.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

using csph::render::test::run_cli;

namespace {

// A run of `n` frames every 1 µs of a block in geometry g.
fs::path make_run(const std::string& tag, Geometry g, int n = 3, const std::string& scene = "{}") {
  const fs::path dir = temp_dir(tag);
  std::vector<Snapshot> frames;
  for (int k = 0; k < n; ++k) {
    Snapshot s = rectangle(g, 0.0, 2e-3, 0.0, 5e-3, 0.25e-3, -1e8 * k, 2e8 * k);
    s.time_s = k * 1e-6;
    frames.push_back(s);
  }
  write_run(dir, frames, scene);
  return dir;
}


}  // namespace

TEST_CASE("the frame nearest a time, within half an interval", "[render][compare]") {
  RunInfo run;
  run.name = "r";
  for (int k = 0; k < 4; ++k) run.frames.push_back({k * 1e-6, "f"});
  CHECK(nearest_frame(run, 2.4e-6) == 2);
  CHECK(nearest_frame(run, 2.6e-6) == 3);
  CHECK(nearest_frame(run, -0.4e-6) == 0);
  CHECK(nearest_frame(run, 3.45e-6) == 3);
  CHECK_THROWS_WITH(nearest_frame(run, 3.6e-6), Catch::Contains("no frame near"));
  CHECK_THROWS(nearest_frame(run, -0.6e-6));
}

TEST_CASE("compare refuses runs of different geometry", "[render][compare]") {
  no_display();
  const fs::path a = make_run("axi", Geometry::axisymmetric);
  const fs::path b = make_run("plane", Geometry::plane_strain);
  CompareOptions o;
  o.dirs = {a.string(), b.string()};
  o.time_s = 1e-6;
  o.field = "pressure";
  o.out = (temp_dir("cmp_out") / "cmp.png").string();
  CHECK_THROWS_WITH(compare_runs(o), Catch::Contains("geometry"));
  CHECK_FALSE(fs::exists(o.out));
  CHECK(run_cli({"compare", a.string(), b.string(), "--time", "1us", "--field", "pressure", "--out",
                 o.out}) == 2);
}

TEST_CASE("compare draws runs, a photograph and a profile side by side", "[render][compare]") {
  no_display();
  const fs::path a = make_run("cmp_a", Geometry::axisymmetric, 3, R"({"name": "fine"})");
  const fs::path b = make_run("cmp_b", Geometry::axisymmetric, 3);
  const fs::path work = temp_dir("cmp_work");
  // A 100 × 200 px grey "photograph".
  vtkNew<vtkImageData> photo;
  photo->SetDimensions(100, 200, 1);
  photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* px = static_cast<unsigned char*>(photo->GetScalarPointer());
  std::fill(px, px + 100 * 200 * 3, 90);
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(photo);
  w->SetFileName((work / "photo.png").c_str());
  w->Write();
  std::ofstream(work / "shape.csv") << "r_mm,z_mm\n0,5.5\n1.5,5.5\n2.5,4\n";

  CompareOptions o;
  o.dirs = {a.string(), b.string()};
  o.time_s = 2e-6;
  o.field = "pressure";
  o.out = (work / "cmp.png").string();
  o.experiment = (work / "photo.png").string();
  o.mm_per_px = 0.025;  // the photo is 2.5 mm × 5 mm
  o.profile = (work / "shape.csv").string();
  o.panel_height = 400;
  compare_runs(o);
  const Image img = read_png(o.out);
  CHECK(img.height == 400);
  CHECK(img.width > 3 * 150);
  // Three panels: bodies in the first two, the dark-grey photo in the third.
  const int pw = (img.width - 110) / 3;
  for (int p = 0; p < 2; ++p) CHECK(share(img, p * pw, (p + 1) * pw, 0, img.height, is_coloured) > 0.05);
  CHECK(share(img, 2 * pw, 3 * pw, 0, img.height,
              [](auto q) { return q[0] == 90 && q[1] == 90 && q[2] == 90; }) > 0.05);

  CHECK_THROWS_WITH(read_profile_csv((work / "photo.png").string()), Catch::Contains("r_mm,z_mm"));
  const auto profile = read_profile_csv((work / "shape.csv").string());
  REQUIRE(profile.size() == 3);
  CHECK(profile[2][0] == Approx(2.5e-3));
  // A run's own DIR/profile_<body>.csv: the closed outline, upper surface out, lower back.
  std::ofstream(work / "run_profile.csv") << "r_mm,z_upper_mm,z_lower_mm\n0,-1,-2\n1,-0.5,-1.5\n";
  const auto outline = read_profile_csv((work / "run_profile.csv").string());
  REQUIRE(outline.size() == 4);
  CHECK(outline[1][1] == Approx(-0.5e-3));
  CHECK(outline[2][1] == Approx(-1.5e-3));
  CHECK(outline[3][0] == Approx(0.0));
  std::ofstream(work / "bad_profile.csv") << "r_mm,z_upper_mm,z_lower_mm\n0,-1\n";
  CHECK_THROWS_WITH(read_profile_csv((work / "bad_profile.csv").string()), Catch::Contains("expected 3 numbers"));

  o.field = "nope";
  CHECK_THROWS_WITH(compare_runs(o), Catch::Contains("no field"));
  o.field = "pressure";
  o.time_s = 9e-6;
  CHECK_THROWS_WITH(compare_runs(o), Catch::Contains("no frame near"));
}

TEST_CASE("csph render re-renders a run with one range and skips absent fields", "[render][rerender]") {
  no_display();
  const fs::path run = make_run("rerender", Geometry::axisymmetric, 3);
  RerenderOptions o;
  o.dir = run.string();
  o.width = 240;
  o.height = 160;
  CHECK(rerender_run(o) == 6);  // pressure and failed; the run has no plastic_strain
  CHECK(fs::exists(run / "png" / "pressure_00002.png"));
  CHECK(fs::exists(run / "png" / "failed_00000.png"));
  CHECK_FALSE(fs::exists(run / "png" / "plastic_strain_00000.png"));
  o.fields = {"plastic_strain"};
  CHECK_THROWS_WITH(rerender_run(o), Catch::Contains("plastic_strain"));
  CHECK(run_cli({"render", run.string(), "--field", "pressure", "--field", "velocity", "--range", "0",
                 "1"}) == 2);
  CHECK(run_cli({"render", run.string(), "--size", "12x12"}) == 2);
  CHECK(run_cli({"render", (run / "missing").string()}) != 0);
  CHECK(run_cli({"render", run.string(), "--field", "velocity.z", "--range", "-20", "20", "--size",
                 "200x120"}) == 0);
  CHECK(fs::exists(run / "png" / "velocity.z_00001.png"));
  CHECK(usable_range({0.0, 0.0}) == Range{0.0, 1.0});
  CHECK(usable_range({-1.0, 2.0}) == Range{-1.0, 2.0});
}

TEST_CASE("history plots with the rod theory", "[render][plot]") {
  no_display();
  const fs::path dir = temp_dir("plot");
  {
    std::ofstream csv(dir / "history.csv");
    csv << "time_s,probe.left_mid.vz_mps,probe.right_mid.vz_mps,probe.left_mid.stress_zz_Pa,energy_J\n";
    for (int k = 0; k <= 100; ++k) {
      const double t = k * 1e-7;
      csv << t << ","
          << (t < 2.03e-6  ? 10
              : t < 6.1e-6 ? 0
                           : -10)
          << ","
          << (t < 2.03e-6  ? -10
              : t < 6.1e-6 ? 0
                           : 10)
          << "," << (t > 2.03e-6 && t < 6.1e-6 ? -3.858e8 : 0.0) << ",1.0\n";
    }
  }
  // As the solver writes DIR/scene.json for configs/rod_impact.json.
  std::ofstream(dir / "scene.json") << R"({"name": "rod_impact", "geometry": "axisymmetric",
    "materials": {"iron": {"density": 7850, "youngs_modulus": 189.6e9, "shear_modulus": 80e9,
                           "eos": {"type": "mie_gruneisen", "c0": 3574}}},
    "bodies": [{"name": "left", "material": "iron", "velocity": [0, 10],
                "shape": {"type": "cylinder", "radius": 0.001, "length": 0.02, "center": [0, -0.01]}},
               {"name": "right", "material": "iron", "velocity": [0, -10],
                "shape": {"type": "cylinder", "radius": 0.001, "length": 0.02, "center": [0, 0.01]}}],
    "probes": [{"name": "left_mid", "position": [0, -0.01], "body": "left"},
               {"name": "right_mid", "position": [0, 0.01], "body": "right"}]})";
  PlotOptions o;
  o.dir = dir.string();
  o.y = {"probe.left_mid.vz_mps", "probe.right_mid.vz_mps", "probe.left_mid.stress_zz_Pa"};
  o.theory = "rod1d";
  o.width = 640;
  o.height = 400;
  const std::string out = plot_history(o);
  CHECK(out == (dir / "plot_probe.left_mid.vz_mps.png").string());
  const Image img = read_png(out);
  CHECK(img.width == 640);
  CHECK(share(img, 0, img.width, 0, img.height, [](auto p) { return !is_background(p); }) > 0.01);
  // The first line's colour (0, 114, 178) is drawn.
  CHECK(share(img, 0, img.width, 0, img.height, [](auto p) {
          return std::abs(p[0] - 0) < 30 && std::abs(p[1] - 114) < 30 && std::abs(p[2] - 178) < 30;
        }) > 0.001);

  const History h = read_history_csv((dir / "history.csv").string());
  CHECK(h.columns.size() == 5);
  CHECK(h.column("time_s")->size() == 101);
  CHECK(column_unit("probe.left_mid.stress_zz_Pa").unit == "MPa");
  CHECK(column_unit("time_s").scale == 1e6);
  CHECK(column_unit("count").unit.empty());

  o.y = {"nope"};
  CHECK_THROWS_WITH(plot_history(o), Catch::Contains("no column 'nope'"));
  o.y = {"energy_J"};
  CHECK_THROWS_WITH(plot_history(o), Catch::Contains("left_mid"));
  o.theory = "";
  o.y = {"energy_J", "probe.left_mid.vz_mps", "probe.left_mid.stress_zz_Pa"};
  CHECK_THROWS_WITH(plot_history(o), Catch::Contains("units"));
  CHECK(run_cli({"plot", dir.string(), "--y", "probe.right_mid.vz_mps", "--theory", "rod1d", "--size",
                 "400x300"}) == 0);
  CHECK(run_cli({"plot", dir.string(), "--y", "probe.right_mid.vz_mps", "--theory", "other"}) != 0);
  std::ofstream(dir / "scene.json") << R"({"bodies": [{"name": "ball"}]})";
  CHECK(run_cli({"plot", dir.string(), "--y", "probe.right_mid.vz_mps", "--theory", "rod1d"}) == 2);
}

TEST_CASE("times parse with units", "[render][compare]") {
  CHECK(parse_time("6.1e-6") == Approx(6.1e-6));
  CHECK(parse_time("6.1us") == Approx(6.1e-6));
  CHECK(parse_time("6.1 \xC2\xB5s") == Approx(6.1e-6));
  CHECK(parse_time("0.5ms") == Approx(5e-4));
  CHECK_THROWS(parse_time("soon"));
  CHECK_THROWS(parse_time("3 h"));
}
