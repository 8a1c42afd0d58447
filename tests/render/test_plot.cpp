// `csph plot` beyond one run's history: several runs overlaid with run labels, the rod theory
// of the mean velocities, and profile mode (a field along the axis at one time, with CSV).
// Figures are judged by pixel statistics, never by exact bytes.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "render/commands.h"
#include "render/rod_theory.h"
#include "render/tools.h"
#include "cli_support.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

using csph::render::test::run_cli;

namespace {

// The line colours of `csph plot`, in order (Wong 2011).
constexpr unsigned char kBlue[3] = {0, 114, 178};
constexpr unsigned char kOrange[3] = {213, 94, 0};
constexpr unsigned char kGreen[3] = {0, 158, 115};
constexpr unsigned char kPink[3] = {204, 121, 167};

double colour_share(const Image& img, const unsigned char* rgb, int tol = 30) {
  return share(img, 0, img.width, 0, img.height, [&](const unsigned char* p) {
    return std::abs(p[0] - rgb[0]) < tol && std::abs(p[1] - rgb[1]) < tol && std::abs(p[2] - rgb[2]) < tol;
  });
}

// Two equal iron rods of length 2 mm meeting at z = 0, with `method` contact.
std::string rod_scene_json(const std::string& name, const std::string& method) {
  return R"({"name": ")" + name + R"(", "geometry": "axisymmetric", "contact": {"method": ")" + method +
         R"("},
    "materials": {"iron": {"density": 7850, "youngs_modulus": 189.6e9, "shear_modulus": 80e9,
                           "eos": {"type": "mie_gruneisen", "c0": 3574}}},
    "bodies": [{"name": "left", "material": "iron", "velocity": [0, 10],
                "shape": {"type": "cylinder", "radius": 0.0005, "length": 0.002, "center": [0, -0.001]}},
               {"name": "right", "material": "iron", "velocity": [0, -10],
                "shape": {"type": "cylinder", "radius": 0.0005, "length": 0.002, "center": [0, 0.001]}}],
    "probes": [{"name": "left_mid", "position": [0, -0.001], "body": "left"},
               {"name": "right_mid", "position": [0, 0.001], "body": "right"}]})";
}

// A history.csv of a 2 mm rod pair: mean velocities going from ±v to ∓v·(bounce) over 1 µs.
void write_history(const fs::path& dir, double bounce) {
  std::ofstream csv(dir / "history.csv");
  csv << "time_s,left.mean_vz_mps,right.mean_vz_mps,probe.left_mid.vz_mps,contact_force_N\n";
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 2e-8, f = std::min(t / 0.8e-6, 1.0);
    const double v = 10.0 - (10.0 + 10.0 * bounce) * f;
    csv << t << "," << v << "," << -v << "," << v << "," << 1000.0 * (f < 1.0) << "\n";
  }
}

// Frames at 0, 1, 2 µs of two 2 mm × 0.5 mm blocks ("left" below z = 0, "right" above), 5
// particles across, spacing 0.1 mm: velocity.z = sign·(10 − 3·k) + 100·z, stress.zz = 1e9·z.
fs::path make_rod_run(const std::string& tag, const std::string& scene, double offset = 0.0) {
  const fs::path dir = temp_dir(tag);
  std::vector<Snapshot> frames;
  for (int k = 0; k < 3; ++k) {
    Snapshot s;
    s.geometry = Geometry::axisymmetric;
    s.time_s = k * 1e-6;
    s.body_names = {"left", "right"};
    SnapshotField v{"velocity", "m/s", 3, {}, {}}, st{"stress", "Pa", 4, {"rr", "zz", "rz", "tt"}, {}},
        p{"pressure", "Pa", 1, {}, {}};
    for (int b = 0; b < 2; ++b)
      for (int j = 0; j < 20; ++j)
        for (int i = 4; i >= 0; --i) {  // outer rows first: the sort must do the work
          const double x = (i + 0.5) * 1e-4, z = (b == 0 ? -2e-3 : 0.0) + (j + 0.5) * 1e-4;
          s.x.push_back(x);
          s.y.push_back(z);
          s.spacing.push_back(1e-4);
          s.body.push_back(b);
          const double sign = b == 0 ? 1.0 : -1.0;
          v.data.insert(v.data.end(), {0.0, sign * (10.0 - 3.0 * k) + 100.0 * z + offset, 0.0});
          st.data.insert(st.data.end(), {0.0, 1e9 * z, 0.0, 0.0});
          p.data.push_back(-1e9 * z / 3.0);
        }
    s.fields = {v, st, p};
    frames.push_back(s);
  }
  write_run(dir, frames, scene);
  return dir;
}


std::vector<std::vector<std::string>> read_csv_cells(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("runs are labelled by scene name, directory name or --label", "[render][plot]") {
  const fs::path a = temp_dir("label_a"), b = temp_dir("label_b"), c = temp_dir("label_c");
  std::ofstream(a / "scene.json") << R"({"name": "rod_impact"})";
  std::ofstream(b / "scene.json") << R"({"name": "rod_impact"})";
  std::ofstream(c / "scene.json") << R"({"name": "other"})";
  CHECK(run_labels({a.string(), c.string()}) == std::vector<std::string>{"rod_impact", "other"});
  CHECK(run_labels({a.string(), b.string(), c.string()}) ==
        std::vector<std::string>{a.filename().string(), b.filename().string(), "other"});
  const fs::path bare = temp_dir("label_bare");
  CHECK(run_labels({bare.string()}) == std::vector<std::string>{bare.filename().string()});
  CHECK(run_labels({a.string(), b.string()}, {"CSPH", "RSPH"}) == std::vector<std::string>{"CSPH", "RSPH"});
  CHECK_THROWS_WITH(run_labels({a.string(), b.string()}, {"CSPH"}), Catch::Contains("--label"));
}

TEST_CASE("history plots overlay several runs, with the mean-velocity theory", "[render][plot]") {
  no_display();
  const fs::path csph_dir = temp_dir("over_csph"), rsph_dir = temp_dir("over_rsph");
  write_history(csph_dir, 1.0);
  write_history(rsph_dir, 0.0);
  std::ofstream(csph_dir / "scene.json") << rod_scene_json("rod", "csph");
  std::ofstream(rsph_dir / "scene.json") << rod_scene_json("rod", "rsph");
  const fs::path out = temp_dir("over_out") / "mean.png";

  PlotOptions o;
  o.dirs = {csph_dir.string(), rsph_dir.string()};
  o.y = {"left.mean_vz_mps", "right.mean_vz_mps"};
  o.theory = "rod1d";
  o.out = out.string();
  o.width = 800;
  o.height = 500;
  CHECK(plot_history(o) == out.string());
  const Image img = read_png(out);
  CHECK(img.width == 800);
  CHECK(img.height == 500);
  // Four data lines in the first four colours, and the black dashed theory.
  for (const unsigned char* rgb : {kBlue, kOrange, kGreen, kPink}) CHECK(colour_share(img, rgb) > 0.0005);
  CHECK(share(img, 0, img.width, 0, img.height, is_dark) > 0.002);

  // Theory is not drawn for runs whose rods do not separate: with only the RSPH run, refused.
  o.dirs = {rsph_dir.string()};
  CHECK_THROWS_WITH(plot_history(o), Catch::Contains("rsph"));
  // Without theory the RSPH run alone is fine; a column missing from one run is refused.
  o.theory = "";
  CHECK_NOTHROW(plot_history(o));
  std::ofstream(rsph_dir / "history.csv") << "time_s,left.mean_vz_mps\n0,10\n1e-6,0\n";
  o.dirs = {csph_dir.string(), rsph_dir.string()};
  CHECK_THROWS_WITH(plot_history(o), Catch::Contains("right.mean_vz_mps") && Catch::Contains(rsph_dir.string()));

  // Command line: several DIRs, --label per DIR, legend placement.
  write_history(rsph_dir, 0.0);
  CHECK(run_cli({"plot", csph_dir.string(), rsph_dir.string(), "--y", "left.mean_vz_mps", "--label", "CSPH",
                 "--label", "RSPH", "--theory", "rod1d", "--legend", "bottom-left", "--title", "Fig. 8",
                 "--out", out.string(), "--size", "640x400"}) == 0);
  CHECK(read_png(out).width == 640);
  CHECK(run_cli({"plot", csph_dir.string(), rsph_dir.string(), "--y", "left.mean_vz_mps", "--label",
                 "CSPH"}) == 2);
  CHECK(run_cli({"plot", csph_dir.string(), "--y", "left.mean_vz_mps", "--csv", "x.csv"}) == 2);
  CHECK(run_cli({"plot", csph_dir.string(), "--y", "left.mean_vz_mps", "--legend", "middle"}) != 0);
  CHECK(run_cli({"plot", csph_dir.string(), "--y", "left.mean_vz_mps", "--yrange", "-20", "12", "--out",
                 out.string()}) == 0);
  CHECK(run_cli({"plot", csph_dir.string(), "--y", "left.mean_vz_mps", "--yrange", "5", "1"}) == 2);
  CHECK(run_cli({"plot", csph_dir.string(), "--y", "left.mean_vz_mps", "--out",
                 (csph_dir / "no_such_dir" / "f.png").string()}) == 2);
}

TEST_CASE("the mid-rod stress theory is drawn for a probe's stress column", "[render][plot]") {
  no_display();
  const fs::path dir = temp_dir("stress_theory");
  {
    std::ofstream csv(dir / "history.csv");
    csv << "time_s,probe.left_mid.stress_zz_Pa\n";
    for (int k = 0; k <= 50; ++k) csv << k * 2e-8 << "," << (k > 10 && k < 30 ? -3.8e8 : 0.0) << "\n";
  }
  std::ofstream(dir / "scene.json") << rod_scene_json("rod", "csph");
  PlotOptions o;
  o.dir = dir.string();
  o.y = {"probe.left_mid.stress_zz_Pa"};
  o.theory = "rod1d";
  o.width = 600;
  o.height = 400;
  const Image img = read_png(plot_history(o));
  CHECK(colour_share(img, kBlue) > 0.001);
  CHECK(share(img, 0, img.width, 0, img.height, is_dark) > 0.002);
}

TEST_CASE("profiles along the axis: first row, sorted, one curve per body, CSV", "[render][plot][profile]") {
  no_display();
  const fs::path run = make_rod_run("profile", rod_scene_json("rod_a", "csph"));
  const fs::path work = temp_dir("profile_out");

  // extract_profile: 20 particles of the first row per body, sorted along z.
  const RunInfo info = open_run(run.string());
  const Snapshot s = read_frame(info, 1);
  const auto curves = extract_profile(s, "velocity.z", true);
  REQUIRE(curves.size() == 2);
  CHECK(curves[0].body_name == "left");
  CHECK(curves[1].body_name == "right");
  for (const auto& c : curves) {
    REQUIRE(c.s.size() == 20);
    CHECK(std::is_sorted(c.s.begin(), c.s.end()));
  }
  CHECK(curves[0].s.front() == Approx(-1.95e-3));
  CHECK(curves[1].value.front() == Approx(-7.0 + 100.0 * 0.05e-3));
  CHECK(extract_profile(s, "velocity.z", false).front().s.size() == 100);
  CHECK(extract_profile(s, "stress.zz", true, true)[1].value.back() == Approx(1e9 * 1.95e-3));
  CHECK_THROWS_WITH(extract_profile(s, "nope", true), Catch::Contains("no field 'nope'"));
  CHECK_THROWS_WITH(extract_profile(s, "velocity.q", true), Catch::Contains("no component"));

  PlotOptions o;
  o.dir = run.string();
  o.y = {"velocity.z"};
  o.profile_at_s = 1.1e-6;  // nearest frame: 1 µs
  o.out = (work / "profile.png").string();
  o.csv = (work / "profile.csv").string();
  o.width = 800;
  o.height = 500;
  CHECK(plot_history(o) == o.out);  // plot_history hands profile mode to plot_profile
  const Image img = read_png(o.out);
  CHECK(img.width == 800);
  CHECK(colour_share(img, kBlue) > 0.001);    // left
  CHECK(colour_share(img, kOrange) > 0.001);  // right
  const auto rows = read_csv_cells(o.csv);
  REQUIRE(rows.size() == 41);
  CHECK(rows[0] == std::vector<std::string>{"z_mm", "velocity.z", "body"});
  double last_z = -1e9;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    REQUIRE(rows[k].size() == 3);
    const double z_mm = std::stod(rows[k][0]), v = std::stod(rows[k][1]);
    CHECK(z_mm > last_z);
    last_z = z_mm;
    const bool left = z_mm < 0.0;
    CHECK(rows[k][2] == (left ? "left" : "right"));
    CHECK(v == Approx((left ? 7.0 : -7.0) + 100.0 * z_mm * 1e-3).margin(1e-9));
  }
  CHECK(std::stod(rows[1][0]) == Approx(-1.95));

  // Every particle, two fields of one unit.
  o.near_axis = false;
  o.y = {"stress.zz", "pressure"};
  plot_profile(o);
  const auto all = read_csv_cells(o.csv);
  REQUIRE(all.size() == 201);
  CHECK(all[0] == std::vector<std::string>{"z_mm", "stress.zz", "pressure", "body"});
  CHECK(std::stod(all[200][1]) == Approx(1e9 * 1.95e-3));
  CHECK(std::stod(all[200][2]) == Approx(-1e9 * 1.95e-3 / 3.0));
  o.y = {"stress.zz", "velocity.z"};
  CHECK_THROWS_WITH(plot_profile(o), Catch::Contains("one unit"));

  // No frame near 5 µs (frames 0, 1, 2 µs).
  o.y = {"velocity.z"};
  o.near_axis.reset();
  o.profile_at_s = 5e-6;
  CHECK_THROWS_WITH(plot_profile(o), Catch::Contains("no frame near"));
  o.profile_at_s = 2.6e-6;
  CHECK_THROWS_WITH(plot_profile(o), Catch::Contains("no frame near"));
}

TEST_CASE("profiles of several runs are coloured and labelled by run", "[render][plot][profile]") {
  no_display();
  const fs::path a = make_rod_run("prof_a", rod_scene_json("rod_impact", "csph"));
  const fs::path b = make_rod_run("prof_b", rod_scene_json("rod_impact", "rsph"), 2.0);
  const fs::path work = temp_dir("prof_out");
  const std::string png = (work / "two.png").string(), csv = (work / "two.csv").string();
  REQUIRE(run_cli({"plot", a.string(), b.string(), "--profile-at", "2us", "--y", "velocity.z", "--out", png,
                   "--csv", csv, "--size", "800x500"}) == 0);
  const Image img = read_png(png);
  CHECK(colour_share(img, kBlue) > 0.001);    // run a, both bodies
  CHECK(colour_share(img, kOrange) > 0.001);  // run b
  CHECK(colour_share(img, kGreen) < 0.0002);  // no third colour
  const auto rows = read_csv_cells(csv);
  REQUIRE(rows.size() == 81);
  CHECK(rows[0] == std::vector<std::string>{"z_mm", "velocity.z", "body", "run"});
  // Same scene names: the runs are told apart by their directory names.
  CHECK(rows[1][3] == a.filename().string());
  CHECK(rows[80][3] == b.filename().string());
  CHECK(std::stod(rows[80][1]) == Approx(-4.0 + 100.0 * 1.95e-3 + 2.0));

  // The CLI's own checks.
  CHECK(run_cli({"plot", a.string(), "--profile-at", "2us", "--y", "velocity.z", "--x", "time_s"}) == 2);
  CHECK(run_cli({"plot", a.string(), "--profile-at", "2us", "--y", "velocity.z", "--near-axis",
                 "--all-particles"}) != 0);
  CHECK(run_cli({"plot", a.string(), "--profile-at", "2us", "--y", "velocity.z", "--along", "r",
                 "--near-axis"}) == 2);
  CHECK(run_cli({"plot", a.string(), "--profile-at", "2us", "--y", "velocity.z", "--along", "r", "--out",
                 png}) == 0);
  CHECK(run_cli({"plot", a.string(), "--profile-at", "soon", "--y", "velocity.z"}) == 2);
  CHECK(run_cli({"plot", a.string(), "--profile-at", "9us", "--y", "velocity.z"}) == 2);
}

TEST_CASE("profiles with the 1D rod theory along both rods", "[render][plot][profile]") {
  no_display();
  const fs::path run = make_rod_run("prof_theory", rod_scene_json("rod", "csph"));
  const fs::path work = temp_dir("prof_theory_out");
  PlotOptions o;
  o.dir = run.string();
  o.y = {"velocity.z"};
  o.theory = "rod1d";
  o.width = 800;
  o.height = 500;
  for (const double t : {0.0, 1e-6, 2e-6}) {
    o.profile_at_s = t;
    o.out = (work / ("v_" + std::to_string(int(t * 1e6)) + ".png")).string();
    const Image img = read_png(plot_profile(o));
    CHECK(colour_share(img, kBlue) > 0.001);
    CHECK(share(img, 0, img.width, 0, img.height, is_dark) > 0.002);  // theory and text
  }
  o.y = {"stress.zz"};
  CHECK_NOTHROW(plot_profile(o));
  o.y = {"pressure"};
  CHECK_THROWS_WITH(plot_profile(o), Catch::Contains("velocity.z"));
  // RSPH rods stay bonded: past the contact time (2L/c = 0.81 µs here) there is no theory.
  const fs::path bonded = make_rod_run("prof_bonded", rod_scene_json("rod", "rsph"));
  o.dir = bonded.string();
  o.y = {"velocity.z"};
  o.profile_at_s = 2e-6;
  CHECK_THROWS_WITH(plot_profile(o), Catch::Contains("rsph"));
}

TEST_CASE("compare panels take --label titles, one per run", "[render][compare]") {
  no_display();
  const fs::path a = make_rod_run("cmp_label_a", rod_scene_json("rod_impact", "csph"));
  const fs::path b = make_rod_run("cmp_label_b", rod_scene_json("rod_impact", "rsph"));
  const std::string out = (temp_dir("cmp_label_out") / "cmp.png").string();
  CompareOptions o;
  o.dirs = {a.string(), b.string()};
  o.time_s = 1e-6;
  o.field = "velocity.z";
  o.out = out;
  o.panel_height = 300;
  o.labels = {"CSPH"};
  CHECK_THROWS_WITH(compare_runs(o), Catch::Contains("--label"));
  CHECK_FALSE(fs::exists(out));
  o.labels = {"CSPH", "RSPH"};
  compare_runs(o);
  CHECK(read_png(out).height == 300);
  CHECK(run_cli({"compare", a.string(), b.string(), "--label", "A", "--label", "B", "--time", "1us", "--field",
                 "pressure", "--out", out}) == 0);
}
