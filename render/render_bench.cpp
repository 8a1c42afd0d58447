// csph_render_bench: milliseconds per frame and peak memory of FrameRenderer at 1280×720 for
// 10,000 particles (two axisymmetric rods, mirrored: 20,000 discs), PNG writing included, with
// the PNG encoder as a run's frames use it (png_encode.h, level 1).
//
//   csph_render_bench [FRAMES=200] [OUT_DIR=a fresh temporary directory]
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_renderer.h"

namespace {

long peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss / 1024;
}

// Two rods of 25 × 200 particles of 0.1 mm (radius 2.5 mm, length 20 mm each) with a
// travelling pressure pulse at time t.
csph::Snapshot rods(double t) {
  csph::Snapshot s;
  s.time_s = t;
  s.geometry = csph::Geometry::axisymmetric;
  s.body_names = {"rod_a", "rod_b"};
  csph::SnapshotField p{"pressure", "Pa", 1, {}, {}};
  csph::SnapshotField v{"velocity", "m/s", 3, {}, {}};
  csph::SnapshotField f{"failed", "", 1, {}, {}};
  const double d = 0.1e-3, c = 4914.6;
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 25; ++i)
      for (int j = 0; j < 200; ++j) {
        const double z = (b == 0 ? -1.0 : 1.0) * (j + 0.5) * d;
        s.x.push_back((i + 0.5) * d);
        s.y.push_back(z);
        s.spacing.push_back(d);
        s.body.push_back(b);
        p.data.push_back(3.858e8 * (std::abs(z) < c * t ? 1.0 : 0.0) * std::cos(300.0 * z));
        v.data.insert(v.data.end(), {0.0, b == 0 ? 10.0 : -10.0, 0.0});
        f.data.push_back(j == 199 && i % 5 == 0 ? 1.0 : 0.0);
      }
  s.fields = {p, v, f};
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  unsetenv("DISPLAY");
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  namespace fs = std::filesystem;
  const fs::path out = argc > 2
                           ? fs::path(argv[2])
                           : fs::temp_directory_path() / ("csph_render_bench_" + std::to_string(::getpid()));
  fs::create_directories(out);

  const auto t_start = std::chrono::steady_clock::now();
  csph::render::FrameRenderer renderer(1280, 720);
  renderer.set_png_level(1);  // as FrameSink sets it
  csph::Snapshot s = rods(0.0);
  csph::render::FrameSpec spec;
  spec.field = "pressure";
  spec.range = {-4e8, 4e8};
  spec.view = csph::render::frame_region(s, true);
  renderer.render(s, spec, (out / "first.png").string());
  const double first_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  const long rss_after_first = peak_rss_mib();

  std::vector<double> ms;
  long rss_at_10 = rss_after_first;
  for (int k = 0; k < frames; ++k) {
    s = rods(k * 8e-6 / frames);
    char name[32];
    std::snprintf(name, sizeof name, "pressure_%05d.png", k % 10);
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(s, spec, (out / name).string());
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (k == 9) rss_at_10 = peak_rss_mib();
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0.0;
  for (double m : ms) mean += m / ms.size();
  std::printf("csph_render_bench: %zu particles (%zu discs mirrored), 1280x720, %d frames\n", s.size(),
              2 * s.size(), frames);
  std::printf("  first frame (context + shaders): %.0f ms\n", first_ms);
  std::printf("  per frame incl. PNG: mean %.1f ms, median %.1f ms, max %.1f ms\n", mean,
              sorted[sorted.size() / 2], sorted.back());
  std::printf("  peak RSS: %ld MiB after the first frame, %ld MiB after 10, %ld MiB after %d\n",
              rss_after_first, rss_at_10, peak_rss_mib(), frames);
  std::printf("  frames in %s\n", out.c_str());
  return 0;
}
