// vtp_reader: .pvd parsing and a .vtp round trip through vtkXMLPolyDataWriter.
#include <catch2/catch.hpp>

#include "render/vtp_reader.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

TEST_CASE("pvd collections are parsed, sorted by time, part 0 only", "[render][vtp]") {
  const std::string text = R"(<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
  <Collection>
    <DataSet timestep="2e-06" group="" part="0" file="vtp/frame_00002.vtp"/>
    <DataSet file="vtp/frame_00000.vtp" timestep="0"/>
    <DataSet timestep="1e-06" part="0" file="vtp/frame_00001.vtp" />
    <DataSet timestep="1e-06" part="1" file="vtp/other_00001.vtp"/>
  </Collection>
</VTKFile>)";
  const auto e = parse_pvd(text);
  REQUIRE(e.size() == 3);
  CHECK(e[0].file == "vtp/frame_00000.vtp");
  CHECK(e[0].time_s == 0.0);
  CHECK(e[1].time_s == Approx(1e-6));
  CHECK(e[2].file == "vtp/frame_00002.vtp");
  CHECK_THROWS(
      parse_pvd("<VTKFile><Collection><DataSet timestep=\"x\" file=\"a.vtp\"/></Collection></VTKFile>"));
  CHECK_THROWS(parse_pvd("<VTKFile><Collection><DataSet timestep=\"0\"/></Collection></VTKFile>"));
  CHECK_THROWS(parse_pvd("<html></html>"));
  CHECK(parse_pvd("<VTKFile><Collection></Collection></VTKFile>").empty());
}

TEST_CASE("a run written as the solver does reads back into snapshots", "[render][vtp]") {
  const fs::path dir = temp_dir("run");
  std::vector<Snapshot> frames;
  for (int k = 0; k < 3; ++k) {
    Snapshot s = rectangle(Geometry::axisymmetric, 0.0, 1e-3, 0.0, 2e-3, 0.1e-3);  // 200 particles
    s.time_s = k * 0.5e-6;
    for (std::size_t i = 0; i < s.size(); ++i) s.body[i] = s.y[i] > 1e-3 ? 1 : 0;
    SnapshotField stress{
        "stress", "Pa", 4, {"rr", "zz", "rz", "tt"}, std::vector<double>(4 * s.size(), -1e6)};
    SnapshotField ps{"plastic_strain", "1", 1, {}, std::vector<double>(s.size(), 0.01 * k)};
    s.fields.push_back(stress);
    s.fields.push_back(ps);
    frames.push_back(s);
  }
  write_run(dir, frames,
            std::string(R"({"name": "rod test", "bodies": [{"name": "rod_a"}, {"name": "rod_b"}]})"));

  const RunInfo run = open_run(dir.string());
  CHECK(run.name == "rod test");
  REQUIRE(run.frames.size() == 3);
  CHECK_FALSE(run.geometry);  // scene.json says none; the files do
  const Snapshot s = read_frame(run, 2);
  CHECK(s.size() == 200);
  CHECK(s.geometry == Geometry::axisymmetric);
  CHECK(s.time_s == Approx(1e-6));
  CHECK(s.spacing.size() == 200);
  CHECK(s.spacing[7] == Approx(0.1e-3));
  CHECK(s.body.size() == 200);
  CHECK(s.body_names == std::vector<std::string>{"rod_a", "rod_b"});
  CHECK(std::count(s.body.begin(), s.body.end(), 1) == 100);
  CHECK(s.x[11] == Approx(frames[2].x[11]));
  CHECK(s.y[11] == Approx(frames[2].y[11]));

  const SnapshotField* v = s.find("velocity");
  REQUIRE(v);
  CHECK(v->components == 3);
  CHECK(v->data.size() == 600);
  CHECK(v->unit == "m/s");
  const SnapshotField* st = s.find("stress");
  REQUIRE(st);
  CHECK(st->components == 4);
  CHECK(st->data.size() == 800);
  CHECK(st->unit == "Pa");
  CHECK(st->component_names == std::vector<std::string>{"rr", "zz", "rz", "tt"});
  REQUIRE(s.find("pressure"));
  CHECK(s.find("pressure")->unit == "Pa");
  REQUIRE(s.find("plastic_strain"));
  CHECK(s.find("plastic_strain")->unit == "1");
  CHECK(s.find("plastic_strain")->data[5] == Approx(0.02));
  CHECK(s.find("failed")->unit == "");
}

TEST_CASE("geometry comes from field data, else scene.json, else it is an error", "[render][vtp]") {
  const Snapshot s = rectangle(Geometry::plane_strain, 0.0, 1e-3, 0.0, 1e-3, 0.25e-3);
  const fs::path with_scene = temp_dir("scene_geometry");
  write_run(with_scene, {s}, std::string(R"({"geometry": "plane_strain"})"), false);
  CHECK(read_frame(open_run(with_scene.string()), 0).geometry == Geometry::plane_strain);

  const fs::path bare = temp_dir("no_geometry");
  write_run(bare, {s}, std::nullopt, false);
  CHECK_THROWS_WITH(read_frame(open_run(bare.string()), 0), Catch::Contains("geometry"));
  CHECK(open_run(bare.string()).name == bare.filename().string());

  CHECK_THROWS_WITH(open_run(temp_dir("empty").string()), Catch::Contains("frames.pvd"));
  CHECK(unit_of("internal_energy") == "J/kg");
  CHECK(unit_of("density") == "kg/m^3");
  CHECK(unit_of("contact_force") == "N");
  CHECK(unit_of("normal") == "");
}
