// FrameSink: background rendering of a snapshot sequence to out_dir/png/<field>_<NNNNN>.png,
// with missing fields skipped, no temporary files left, and colour ranges fixed.
#include <catch2/catch.hpp>

#include "io/render_request.h"
#include "render/frame_sink.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

TEST_CASE("FrameSink writes one PNG per frame and present field, atomically", "[render][sink]") {
  no_display();
  const fs::path dir = temp_dir("sink");
  RenderRequest req;
  req.fields = {"pressure", "velocity.z", "plastic_strain"};  // no plastic_strain in these snapshots
  req.width = 320;
  req.height = 180;
  long written = 0;
  std::optional<Range> pressure_range;
  const auto first =
      value_range(rectangle(Geometry::axisymmetric, 0.0, 2e-3, 0.0, 4e-3, 0.2e-3, -1e8, 3e8).fields[0].data);
  REQUIRE(first);
  {
    FrameSink sink(req, dir.string(), 2);
    for (int k = 0; k < 4; ++k) {
      Snapshot s =
          rectangle(Geometry::axisymmetric, 0.0, 2e-3, 0.0, 4e-3, 0.2e-3, -1e8 * (k + 1), 3e8 * (k + 1));
      s.time_s = k * 1e-6;
      sink.submit(std::move(s));
    }
    sink.finish();
    written = sink.frames_written();
    pressure_range = sink.range_for("pressure");
  }
  CHECK(written == 8);
  for (int k = 0; k < 4; ++k) {
    char p[32], v[32];
    std::snprintf(p, sizeof p, "pressure_%05d.png", k);
    std::snprintf(v, sizeof v, "velocity.z_%05d.png", k);
    CHECK(fs::exists(dir / "png" / p));
    CHECK(fs::exists(dir / "png" / v));
  }
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir / "png")) {
    ++files;
    CHECK(e.path().filename().string().front() != '.');  // no temporary left behind
    CHECK(e.path().filename().string().rfind("plastic_strain", 0) != 0);
  }
  CHECK(files == 8);
  // Fixed from the first frame, widened by 5 % of its span at each end, though later frames
  // reach further.
  REQUIRE(pressure_range);
  const double span = first->second - first->first;
  CHECK(pressure_range->first == Approx(first->first - 0.05 * span));
  CHECK(pressure_range->second == Approx(first->second + 0.05 * span));
  const Image img = read_png(dir / "png" / "pressure_00003.png");
  CHECK(share(img, 0, img.width, 0, img.height, [](auto p) { return !is_background(p); }) > 0.05);
}

TEST_CASE("FrameSink uses requested ranges and waits for a frame with a spread", "[render][sink]") {
  no_display();
  const fs::path dir = temp_dir("sink_ranges");
  RenderRequest req;
  req.fields = {"pressure", "velocity.x"};
  req.ranges["velocity.x"] = {-5.0, 5.0};
  req.width = 160;
  req.height = 120;
  FrameSink sink(req, dir.string());
  Snapshot quiet = rectangle(Geometry::plane_strain, 0.0, 1e-3, 0.0, 1e-3, 0.1e-3, 0.0, 0.0);
  const Snapshot loud = rectangle(Geometry::plane_strain, 0.0, 1e-3, 0.0, 1e-3, 0.1e-3, 0.0, 2e8);
  const Range spread = *value_range(loud.fields[0].data);
  sink.submit(quiet, 10);
  sink.submit(loud);
  sink.finish();
  CHECK(fs::exists(dir / "png" / "pressure_00010.png"));
  CHECK(fs::exists(dir / "png" / "pressure_00011.png"));
  CHECK(sink.range_for("velocity.x") == Range{-5.0, 5.0});
  REQUIRE(sink.range_for("pressure"));
  CHECK(sink.range_for("pressure")->second == Approx(spread.second + 0.05 * (spread.second - spread.first)));
}

TEST_CASE("a disabled or malformed request", "[render][sink]") {
  const fs::path dir = temp_dir("sink_off");
  RenderRequest off;
  off.enabled = false;
  FrameSink sink(off, dir.string());
  sink.submit(rectangle(Geometry::plane_strain, 0.0, 1e-3, 0.0, 1e-3, 0.1e-3));
  sink.finish();
  CHECK(sink.frames_written() == 0);
  CHECK_FALSE(fs::exists(dir / "png"));

  RenderRequest bad;
  bad.ranges["pressure"] = {1.0, -1.0};
  CHECK_THROWS(FrameSink(bad, dir.string()));
}
