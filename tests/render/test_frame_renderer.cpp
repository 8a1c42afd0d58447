// FrameRenderer: frames of synthetic scenes judged by pixel statistics (not blank, body where
// it is, colour bar present, mirrored frames symmetric, failed particles marked).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

#include "render/frame_renderer.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;
using namespace csph::render::test;

namespace {

constexpr int kW = 800, kH = 450;

// Pixel box of a world rectangle in panel 0 of the last frame: {x0, x1, y0, y1}.
std::array<int, 4> pixel_box(const FrameRenderer& r, double x0, double x1, double y0, double y1) {
  const auto a = r.world_to_pixel(0, x0, y0), b = r.world_to_pixel(0, x1, y1);
  return {static_cast<int>(std::lround(a[0])), static_cast<int>(std::lround(b[0])),
          static_cast<int>(std::lround(a[1])), static_cast<int>(std::lround(b[1]))};
}

std::string numbered(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "f%d.png", k);
  return name;
}

FrameSpec spec_for(const Snapshot& s, const std::string& field, Range range) {
  FrameSpec spec;
  spec.field = field;
  spec.range = range;
  spec.view = frame_region(s, mirrored(s, spec));
  return spec;
}

}  // namespace

TEST_CASE("a plane-strain block is drawn where it is, in many colours, with a colour bar",
          "[render][frame]") {
  no_display();
  const fs::path dir = temp_dir("frame");
  // 10 mm × 4 mm block of 0.1 mm particles (4,000), pressure linear in y from -100 to 300 MPa.
  const Snapshot s = rectangle(Geometry::plane_strain, -5e-3, 5e-3, 0.0, 4e-3, 0.1e-3);
  FrameRenderer r(kW, kH);
  const FrameSpec spec = spec_for(s, "pressure", {-1e8, 3e8});
  r.render(s, spec, (dir / "frame.png").string());
  const Image img = read_png(dir / "frame.png");
  REQUIRE(img.width == kW);
  REQUIRE(img.height == kH);

  // Not blank: the block fills a good part of the frame.
  CHECK(share(img, 0, kW, 0, kH, [](auto p) { return !is_background(p); }) > 0.15);

  const auto box = pixel_box(r, -5e-3, 5e-3, 0.0, 4e-3);
  const double px_per_mm = (box[1] - box[0]) / 10.0;
  REQUIRE(px_per_mm > 30);  // the block is framed large
  // Inside its outline (3 px in) the block is fully drawn …
  CHECK(share(img, box[0] + 3, box[1] - 3, box[2] + 3, box[3] - 3, [](auto p) { return !is_background(p); }) >
        0.99);
  // … in many colours (40 rows of particles at distinct pressures) …
  CHECK(distinct_colours(img, box[0] + 3, box[1] - 3, box[2] + 3, box[3] - 3) >= 30);
  // … low pressure (blue) at the bottom, high (red) at the top.
  const unsigned char* bottom = img.at((box[0] + box[1]) / 2, box[2] + 2);
  const unsigned char* top = img.at((box[0] + box[1]) / 2, box[3] - 2);
  CHECK(int(bottom[2]) - int(bottom[0]) > 60);
  CHECK(int(top[0]) - int(top[2]) > 60);
  // Outside the outline (beyond the discs' overlap and 3 px more), bands of 30 px are empty.
  const int gap = static_cast<int>(std::ceil(0.25 * 0.1 * px_per_mm)) + 3;
  const auto empty = [](auto p) { return !is_background(p); };
  CHECK(share(img, box[0] - gap - 30, box[0] - gap, box[2], box[3], empty) < 0.005);
  CHECK(share(img, box[1] + gap, box[1] + gap + 30, box[2], box[3], empty) < 0.005);
  CHECK(share(img, box[0], box[1], box[3] + gap, box[3] + gap + 30, empty) < 0.005);
  CHECK(share(img, box[0], box[1], box[2] - gap - 30, box[2] - gap, empty) < 0.005);

  // The colour bar occupies the right strip: many coloured pixels, both ends of cool-warm.
  const int strip = kW - kW / 9;
  CHECK(share(img, strip, kW, 0, kH, is_coloured) > 0.04);
  CHECK(share(img, strip, kW, 0, kH, [](auto p) { return int(p[2]) - int(p[0]) > 80; }) > 0.005);
  CHECK(share(img, strip, kW, 0, kH, [](auto p) { return int(p[0]) - int(p[2]) > 80; }) > 0.005);
}

TEST_CASE("an axisymmetric frame is mirrored about the axis and symmetric", "[render][frame]") {
  no_display();
  const fs::path dir = temp_dir("mirror");
  // r in [0, 3] mm, z in [0, 8] mm; pressure varies with r as well as z.
  Snapshot s = rectangle(Geometry::axisymmetric, 0.0, 3e-3, 0.0, 8e-3, 0.1e-3);
  for (std::size_t i = 0; i < s.size(); ++i)
    s.fields[0].data[i] = 1e8 * std::sin(1500.0 * s.x[i]) + 2e10 * s.y[i];
  FrameRenderer r(kW, kH);
  const FrameSpec spec = spec_for(s, "pressure", {-1e8, 2.6e8});
  r.render(s, spec, (dir / "mirror.png").string());
  const Image img = read_png(dir / "mirror.png");

  const auto box = pixel_box(r, -3e-3, 3e-3, 0.0, 8e-3);
  const int axis = static_cast<int>(std::lround(r.world_to_pixel(0, 0.0, 4e-3)[0]));
  const int half = axis - box[0];
  REQUIRE(half > 40);
  int rows = 0, asymmetric_rows = 0, samples = 0, mismatches = 0;
  for (int y = box[2] + 3; y < box[3] - 3; y += 2) {
    int left = -1, right = -1;
    for (int x = axis - 2 * half; x <= axis + 2 * half; ++x)
      if (x >= 0 && x < img.width && !is_background(img.at(x, y))) {
        if (left < 0) left = x;
        right = x;
      }
    ++rows;
    // The particle-free bands beside the block are clean, so left/right are its edges.
    if (left < 0 || std::abs((axis - left) - (right - axis)) > 3) ++asymmetric_rows;
    for (int d = 4; d < half - 4; d += 5) {
      const unsigned char *a = img.at(axis - d, y), *b = img.at(axis + d, y);
      ++samples;
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 40) ++mismatches;
    }
  }
  CHECK(asymmetric_rows == 0);
  CHECK(rows > 100);
  // Pixel colours mirror each other within a few pixels' misregistration.
  CHECK(mismatches <= samples / 50);
  // And the mirrored half really is drawn (x < 0 covered).
  CHECK(share(img, box[0] + 3, axis - 3, box[2] + 3, box[3] - 3, [](auto p) { return !is_background(p); }) >
        0.99);
}

TEST_CASE("failed particles stand out as dark open circles", "[render][frame]") {
  no_display();
  const fs::path dir = temp_dir("failed");
  Snapshot s = rectangle(Geometry::plane_strain, 0.0, 8e-3, 0.0, 4e-3, 0.2e-3);
  auto& failed = s.fields[2].data;
  for (std::size_t i = 0; i < s.size(); ++i) failed[i] = (s.x[i] > 6e-3 && s.y[i] > 2e-3) ? 1.0 : 0.0;
  FrameRenderer r(kW, kH);
  r.render(s, spec_for(s, "pressure", {-1e8, 3e8}), (dir / "failed.png").string());
  const Image img = read_png(dir / "failed.png");
  const auto bad = pixel_box(r, 6e-3, 8e-3, 2e-3, 4e-3);
  const auto good = pixel_box(r, 0.0, 5.5e-3, 0.0, 4e-3);
  CHECK(share(img, bad[0] + 3, bad[1] - 3, bad[2] + 3, bad[3] - 3, is_dark) > 0.15);
  CHECK(share(img, good[0] + 3, good[1] - 3, good[2] + 3, good[3] - 3, is_dark) < 0.002);

  // The `failed` field itself is drawn in two colours.
  FrameSpec flag = spec_for(s, "failed", {0.0, 1.0});
  r.render(s, flag, (dir / "flag.png").string());
  const Image f = read_png(dir / "flag.png");
  const auto bad2 = pixel_box(r, 6e-3, 8e-3, 2e-3, 4e-3);
  const auto good2 = pixel_box(r, 0.0, 5.5e-3, 0.0, 4e-3);
  CHECK(distinct_colours(f, bad2[0] + 3, bad2[1] - 3, bad2[2] + 3, bad2[3] - 3) <= 3);
  const unsigned char* b = f.at((bad2[0] + bad2[1]) / 2, (bad2[2] + bad2[3]) / 2);
  const unsigned char* g = f.at((good2[0] + good2[1]) / 2, (good2[2] + good2[3]) / 2);
  CHECK(int(b[0]) - int(b[2]) > 100);  // failed: red
  CHECK(int(g[2]) - int(g[0]) > 20);   // intact: blue-grey
}

TEST_CASE("one renderer draws many frames and several panels", "[render][frame]") {
  no_display();
  const fs::path dir = temp_dir("panels");
  const Snapshot a = rectangle(Geometry::axisymmetric, 0.0, 2e-3, 0.0, 6e-3, 0.1e-3);
  const Snapshot b = rectangle(Geometry::axisymmetric, 0.0, 2e-3, 0.0, 6e-3, 0.2e-3);
  FrameRenderer r(kW, kH);
  FrameSpec spec = spec_for(a, "velocity", {0.0, 20.0});
  for (int k = 0; k < 5; ++k) r.render(a, spec, (dir / numbered(k)).string());
  r.set_size(900, 400);
  r.render_panels({Panel{&a, "fine", {}, {}}, Panel{&b, "coarse", {{0.0, 6.5e-3}, {2.5e-3, 6.5e-3}}, {}}}, spec,
                  std::nullopt, (dir / "panels.png").string());
  const Image img = read_png(dir / "panels.png");
  REQUIRE(img.width == 900);
  const auto pa = r.world_to_pixel(0, 0.0, 3e-3), pb = r.world_to_pixel(1, 0.0, 3e-3);
  CHECK(pb[0] - pa[0] > 300);            // panels side by side …
  CHECK(std::abs(pb[1] - pa[1]) < 1.0);  // … at the same height …
  const auto sa = r.world_to_pixel(0, 2e-3, 3e-3), sb = r.world_to_pixel(1, 2e-3, 3e-3);
  CHECK(std::abs((sa[0] - pa[0]) - (sb[0] - pb[0])) < 1.0);  // … and scale
  CHECK(!is_background(img.at(static_cast<int>(pa[0]) + 5, static_cast<int>(pa[1]))));
  CHECK(!is_background(img.at(static_cast<int>(pb[0]) + 5, static_cast<int>(pb[1]))));
  for (int k = 0; k < 5; ++k) CHECK(fs::exists(dir / numbered(k)));
}

TEST_CASE("a snapshot without the field is refused", "[render][frame]") {
  no_display();
  const Snapshot s = rectangle(Geometry::plane_strain, 0.0, 1e-3, 0.0, 1e-3, 0.1e-3);
  FrameRenderer r(64, 64);
  FrameSpec spec = spec_for(s, "plastic_strain", {0.0, 1.0});
  CHECK_THROWS_AS(r.render(s, spec, (temp_dir("none") / "x.png").string()), std::invalid_argument);
}

namespace {

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

// A run's renderer is warmed up before its first frame and draws fields in turn, keeping a
// colour bar per field that it restyles only when something about it changed
// (frame_renderer.cpp, ColourBar). Neither may show in the image: each frame must be the very
// file a fresh renderer writes for it alone.
TEST_CASE("a frame does not depend on the warm-up or on the frames drawn before it", "[render][frame]") {
  no_display();
  const fs::path dir = temp_dir("history");
  Snapshot s = rectangle(Geometry::axisymmetric, 0.0, 2e-3, 0.0, 6e-3, 0.1e-3);
  auto& failed = s.fields[2].data;
  for (std::size_t i = 0; i < s.size(); ++i) failed[i] = s.y[i] > 5e-3 && s.x[i] > 1.5e-3 ? 1.0 : 0.0;
  Snapshot later = s;
  later.time_s = 3.0e-6;
  for (double& p : later.fields[0].data) p *= 0.5;
  struct Frame {
    const Snapshot* snap;
    std::string field;
    Range range;
  };
  // Two fields in turn, as a run draws them; then the flag field; then a changed range (the
  // bar must be restyled) and the first range again (and restyled back).
  const std::vector<Frame> frames{{&s, "pressure", {-1e8, 3e8}},    {&s, "velocity", {0.0, 20.0}},
                                  {&later, "pressure", {-1e8, 3e8}}, {&later, "velocity", {0.0, 20.0}},
                                  {&s, "failed", {0.0, 1.0}},       {&s, "pressure", {-2e8, 4e8}},
                                  {&later, "pressure", {-1e8, 3e8}}};
  FrameRenderer kept(kW, kH);
  kept.set_png_level(1);  // as a run's FrameSink
  Snapshot warm = rectangle(Geometry::axisymmetric, 0.0, 1e-3, 0.0, 1e-3, 0.5e-3);
  kept.warm_up(warm, spec_for(warm, "pressure", {-1.0, 1.0}));
  CHECK(fs::is_empty(dir));  // the warm-up writes nothing
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const fs::path a = dir / ("kept_" + numbered(int(k))), b = dir / ("fresh_" + numbered(int(k)));
    kept.render(*f.snap, spec_for(*f.snap, f.field, f.range), a.string());
    FrameRenderer fresh(kW, kH);
    fresh.set_png_level(1);
    fresh.render(*f.snap, spec_for(*f.snap, f.field, f.range), b.string());
    INFO("frame " << k << ": " << f.field);
    CHECK(file_bytes(a) == file_bytes(b));
  }
  // And a renderer is never asked for a frame without a file.
  CHECK_THROWS_AS(kept.render(s, spec_for(s, "pressure", {-1e8, 3e8}), ""), std::invalid_argument);
}

// The vector export writes the text of the renderers in the window: the bars of fields drawn
// before (kept, not drawn, for the PNGs' sake) must not reach a figure of another field.
TEST_CASE("a vector figure carries only its own field's colour bar", "[render][frame][vector]") {
  no_display();
  const fs::path dir = temp_dir("vector_bar");
  const Snapshot s = rectangle(Geometry::plane_strain, 0.0, 4e-3, 0.0, 2e-3, 0.2e-3);
  FrameRenderer r(kW, kH);
  r.render(s, spec_for(s, "pressure", {-1e8, 3e8}), (dir / "p.png").string());
  r.render(s, spec_for(s, "velocity", {0.0, 20.0}), (dir / "v.svg").string());
  const std::string svg = file_bytes(dir / "v.svg");
  REQUIRE(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("velocity") != std::string::npos);  // its own bar's title, as text
  CHECK(svg.find("pressure") == std::string::npos);  // not the earlier field's
  // And a PNG after the figure is still the very file a fresh renderer writes.
  r.render(s, spec_for(s, "pressure", {-1e8, 3e8}), (dir / "p2.png").string());
  FrameRenderer fresh(kW, kH);
  fresh.render(s, spec_for(s, "pressure", {-1e8, 3e8}), (dir / "p_fresh.png").string());
  CHECK(file_bytes(dir / "p2.png") == file_bytes(dir / "p_fresh.png"));
}
