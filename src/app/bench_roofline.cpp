// csph bench --roofline: beside particle-steps/s, the continuum pair loop's pairs a second,
// its operations a pair (bench_flops.h), the GFLOP/s they make against the machine's peak
// measured in the same run, the bytes a particle and each phase's share of a step.
// csph bench --scaling: time a step and memory against the particle count, the scene refined
// through resolution.h, with the fitted exponents and a CSV (docs/performance.md).
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/bench_flops.h"
#include "io/files.h"
#include "io/vtp.h"
#include "perf/roofline.h"
#include "scene/build.h"
#include "scene/scene.h"
#include "sim/fields.h"
#include "sim/simulation.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Timers = csph::Simulation::Timers;
Timers minus(const Timers& a, const Timers& b) {
  return {a.neighbors - b.neighbors, a.material - b.material, a.continuum - b.continuum, a.contact - b.contact,
          a.update - b.update};
}

// A timed stretch of steps: wall time of the steps alone, the phases, the pair loop's work a
// step (counted after a sample of the steps, outside the timing: the positions a step's rates
// were evaluated at are its end positions).
struct Stretch {
  long particles = 0, steps = 0;
  double wall = 0.0;
  Timers phases;
  csph::perf::PairCounts per_step;  // averaged over the samples
  double flops_per_step = 0.0;
};

Stretch time_steps(csph::Simulation& sim, long steps, int samples) {
  Stretch s;
  s.particles = long(sim.particles().size());
  s.steps = steps;
  const Timers tm0 = sim.timers();
  const long stride = std::max(1L, steps / std::max(1, samples));
  csph::perf::PairCounts sum;
  int counted = 0;
  for (long k = 0; k < steps; ++k) {
    const auto t0 = Clock::now();
    sim.advance();
    s.wall += seconds_since(t0);
    if (k % stride != 0) continue;
    sum += csph::perf::count_pairs(sim.continuum_particles(), sim.continuum_list(), sim.continuum_params());
    ++counted;
  }
  s.phases = minus(sim.timers(), tm0);
  const auto avg = [counted](long v) { return counted ? v / counted : 0L; };
  s.per_step = {avg(sum.particles), avg(sum.entries), avg(sum.pairs), avg(sum.approaching), avg(sum.images),
                avg(sum.images_approaching), avg(sum.bessel_far)};
  s.flops_per_step = counted ? csph::bench_flops::loop_flops(sim.continuum_params(), sum) / counted : 0.0;
  return s;
}

double phase_total(const Timers& t) { return t.neighbors + t.material + t.continuum + t.contact + t.update; }

void print_peaks(const std::vector<csph::perf::Peak>& peaks) {
  std::printf("measured peak, double precision (independent multiply-add chains on every thread, best of 3):\n");
  std::printf("%8s %16s %18s %17s\n", "threads", "scalar GFLOP/s", "avx2+fma GFLOP/s", "avx512f GFLOP/s");
  for (const auto& p : peaks) std::printf("%8d %16.2f %18.2f %17.2f\n", p.threads, p.scalar, p.avx2, p.avx512);
  std::printf("(scalar: the portable build's separate multiply and add, as the solver is compiled; 0: not on this CPU)\n");
}

struct SummaryRow {
  std::string scene;
  int threads;
  long particles;
  double psteps, pairs_s, flops_pair, gf_cont, gf_step, share_scalar, share_vector, bytes_particle;
};

SummaryRow report(const std::string& name, const csph::Simulation& sim, const Stretch& s, const csph::perf::Peak& pk) {
  const auto& c = s.per_step;
  const double n = double(s.particles), st = double(s.steps);
  const double pairs_s = double(c.pairs) * st / s.wall;
  const double flops_pair = c.pairs ? s.flops_per_step / double(c.pairs) : 0.0;
  const double gf_cont = s.phases.continuum > 0 ? 1e-9 * s.flops_per_step * st / s.phases.continuum : 0.0;
  const double gf_step = 1e-9 * s.flops_per_step * st / s.wall;
  const auto mem = sim.memory_use();
  const csph::bench_flops::LoopFlops& lf = csph::bench_flops::loop_of(sim.continuum_params());
  std::printf("  threads %d: %ld steps in %.4g s\n", pk.threads, s.steps, s.wall);
  std::printf("    particle-steps/s  %.4g\n", n * st / s.wall);
  std::printf("    pairs/s           %.4g  (a step: %ld pairs within the kernel's reach, %.1f a particle, of %ld list "
              "entries%s)\n",
              pairs_s, c.pairs, double(c.pairs) / n, c.entries,
              c.images ? (", " + std::to_string(c.images) + " axis images").c_str() : "");
  std::printf("    flops/pair        %.1f  (%s loop: %g a pair + %g an entry%s, %.0f %% of pairs approaching (viscous %g)%s)\n",
              flops_pair, lf.loop, lf.pair, lf.entry,
              &lf == &csph::bench_flops::kRing
                  ? (", Bessel: " + std::to_string(int(100.0 * double(c.bessel_far) / std::max(1L, c.pairs))) +
                     " % far series").c_str()
                  : "",
              100.0 * double(c.approaching) / std::max(1L, c.pairs), lf.viscous + lf.viscous_every,
              c.images ? (", image " + std::to_string(int(lf.image))).c_str() : "");
  std::printf("    GFLOP/s           continuum phase %.3f, whole step %.3f\n", gf_cont, gf_step);
  std::printf("    peak share        continuum %.1f %% of the scalar peak (%.2f), %.2f %% of the %s peak (%.2f); "
              "whole step %.1f %% / %.2f %%\n",
              100.0 * gf_cont / pk.scalar, pk.scalar, 100.0 * gf_cont / pk.widest(), pk.widest_name(), pk.widest(),
              100.0 * gf_step / pk.scalar, 100.0 * gf_step / pk.widest());
  std::printf("    bytes/particle    %.0f  (particles %.0f, neighbour lists %.0f, contact %.0f, integrator %.0f); "
              "%.1f MB, peak RSS %.1f MB\n",
              double(mem.total()) / n, double(mem.particles) / n, double(mem.neighbor_lists) / n,
              double(mem.contact) / n, double(mem.integrator) / n, double(mem.total()) / 1048576.0,
              csph::peak_memory_kb() / 1024.0);
  const Timers& p = s.phases;
  const double w = s.wall / 100.0;
  std::printf("    phases            neighbours %.1f %%, material %.1f %%, continuum %.1f %%, contact %.1f %%, "
              "update %.1f %%, other %.1f %% (of the wall time)\n",
              p.neighbors / w, p.material / w, p.continuum / w, p.contact / w, p.update / w,
              (s.wall - phase_total(p)) / w);
  return {name, pk.threads, s.particles, n * st / s.wall, pairs_s, flops_pair, gf_cont, gf_step,
          100.0 * gf_cont / pk.scalar, 100.0 * gf_cont / pk.widest(), double(mem.total()) / n};
}

}  // namespace

int bench_roofline_main(const std::vector<std::string>& scene_paths, const std::vector<std::vector<std::string>>& sets,
                        long steps, const std::vector<int>& threads) {
  std::vector<csph::perf::Peak> peaks;
  for (int nt : threads) peaks.push_back(csph::perf::measure_peak(nt));
  print_peaks(peaks);
  std::vector<SummaryRow> rows;
  for (std::size_t s = 0; s < scene_paths.size(); ++s) {
    const csph::SceneDesc scene = csph::load_scene(scene_paths[s], sets[s]);
    std::printf("\nscene %s: %s, h = %g m, kernel %s, contact %s\n", scene.file.c_str(),
                csph::to_string(scene.geometry), scene.h, scene.kernel.c_str(), scene.contact.method.c_str());
    for (std::size_t k = 0; k < threads.size(); ++k) {
      omp_set_num_threads(threads[k]);
      csph::SceneDesc sc = scene;
      sc.threads = threads[k];
      csph::Simulation sim(sc);
      for (int w = 0; w < 10; ++w) sim.advance();
      const Stretch st = time_steps(sim, steps, 8);
      rows.push_back(report(scene.name, sim, st, peaks[k]));
    }
  }
  std::printf("\nsummary (continuum-loop GFLOP/s; peak shares of the continuum phase's rate):\n");
  std::printf("%-12s %7s %9s %11s %10s %10s %9s %9s %9s %9s %10s\n", "scene", "threads", "particles", "p-steps/s",
              "pairs/s", "flops/pair", "GF/s cont", "GF/s step", "% scalar", "% vector", "B/particle");
  for (const auto& r : rows)
    std::printf("%-12s %7d %9ld %11.3g %10.3g %10.1f %9.3f %9.3f %9.1f %9.2f %10.0f\n", r.scene.c_str(), r.threads,
                r.particles, r.psteps, r.pairs_s, r.flops_pair, r.gf_cont, r.gf_step, r.share_scalar, r.share_vector,
                r.bytes_particle);
  return 0;
}

namespace {

// One size of the scaling benchmark.
struct SizePoint {
  double h = 0.0;
  long particles = 0, steps = 0;
  double step_ms = 0.0, setup_s = 0.0, rebuild_ms = 0.0;
  double frame_ms = 0.0, snapshot_ms = 0.0, encode_ms = 0.0, write_ms = 0.0, frame_mb = 0.0;  // one .vtp frame
  Timers phase_ms;  // per step
  double pairs_per_particle = 0.0, bytes = 0.0, rss = 0.0, peak_rss = 0.0;
};

// Steps enough for about `seconds` of timing (from two warm-up steps), at least 3, at most max_steps.
long steps_for(csph::Simulation& sim, double seconds, long max_steps) {
  const auto t0 = Clock::now();
  sim.advance();
  sim.advance();
  const double per_step = seconds_since(t0) / 2.0;
  return std::clamp(long(seconds / std::max(per_step, 1e-9)), 3L, std::max(3L, max_steps));
}

SizePoint measure_size(const std::string& scene_path, std::vector<std::string> sets, double h, int threads,
                       double seconds, long max_steps) {
  char hs[64];
  std::snprintf(hs, sizeof hs, "resolution.h=%.6g", h);
  sets.push_back(hs);
  csph::SceneDesc sc = csph::load_scene(scene_path, sets);
  sc.threads = threads;
  SizePoint pt;
  pt.h = sc.h;
  auto t0 = Clock::now();
  csph::Simulation sim(sc);
  pt.setup_s = seconds_since(t0);
  pt.particles = long(sim.particles().size());
  const Stretch st = time_steps(sim, steps_for(sim, seconds, max_steps), 1);
  pt.steps = st.steps;
  pt.step_ms = 1e3 * st.wall / double(st.steps);
  const double ms = 1e3 / double(st.steps);
  pt.phase_ms = {st.phases.neighbors * ms, st.phases.material * ms, st.phases.continuum * ms, st.phases.contact * ms,
                 st.phases.update * ms};
  pt.pairs_per_particle = double(st.per_step.pairs) / double(pt.particles);
  pt.bytes = double(sim.memory_use().total());
  pt.rss = csph::perf::resident_bytes();  // before the frame's copies of the state
  // The list and contact candidates rebuilt as a step does when the skin is used up (rare in a
  // few steps, so timed apart; the fastest of 3, the machine may be shared), and one frame of
  // the scene's output fields written.
  pt.rebuild_ms = 1e300;
  for (int k = 0; k < 3; ++k) {
    t0 = Clock::now();
    sim.rebuild_neighbors();
    pt.rebuild_ms = std::min(pt.rebuild_ms, 1e3 * seconds_since(t0));
  }
  const auto frame = std::filesystem::temp_directory_path() / ("csph_bench_frame_" + std::to_string(getpid()) + ".vtp");
  t0 = Clock::now();
  const csph::Snapshot snap = csph::make_snapshot(sim, csph::registered_fields(sim), sc.output.fields);
  pt.snapshot_ms = 1e3 * seconds_since(t0);
  t0 = Clock::now();
  const std::string doc = csph::vtp_document(snap);  // write_vtp's two parts, timed apart
  pt.encode_ms = 1e3 * seconds_since(t0);
  t0 = Clock::now();
  csph::write_file_atomic(frame.string(), doc);
  pt.write_ms = 1e3 * seconds_since(t0);
  pt.frame_ms = pt.snapshot_ms + pt.encode_ms + pt.write_ms;
  pt.frame_mb = double(doc.size()) / 1048576.0;
  std::filesystem::remove(frame);
  pt.peak_rss = 1024.0 * double(csph::peak_memory_kb());  // the frame's document included
  return pt;
}

// The quantities the scaling benchmark fits, by name and value of a point.
struct Series {
  const char* name;
  double (*of)(const SizePoint&);
};
const Series kSeries[] = {
    {"pairs a step", [](const SizePoint& p) { return p.pairs_per_particle * double(p.particles); }},
    {"time a step", [](const SizePoint& p) { return p.step_ms; }},
    {"  neighbours (a step)", [](const SizePoint& p) { return p.phase_ms.neighbors; }},
    {"  material", [](const SizePoint& p) { return p.phase_ms.material; }},
    {"  continuum", [](const SizePoint& p) { return p.phase_ms.continuum; }},
    {"  contact", [](const SizePoint& p) { return p.phase_ms.contact; }},
    {"  update", [](const SizePoint& p) { return p.phase_ms.update; }},
    {"list rebuild", [](const SizePoint& p) { return p.rebuild_ms; }},
    {"frame written", [](const SizePoint& p) { return p.frame_ms; }},
    {"set-up", [](const SizePoint& p) { return p.setup_s; }},
    {"bytes (accounted)", [](const SizePoint& p) { return p.bytes; }},
    {"resident set", [](const SizePoint& p) { return p.rss; }},
};

void write_scaling_csv(const std::string& path, const std::vector<SizePoint>& pts) {
  std::ofstream out(path);
  out << "particles,h_m,steps,ms_per_step,neighbours_ms,material_ms,continuum_ms,contact_ms,update_ms,rebuild_ms,"
         "frame_ms,frame_snapshot_ms,frame_encode_ms,frame_write_ms,frame_MB,setup_s,pairs_per_particle,bytes,bytes_per_particle,rss_MB,peak_rss_MB,log10_particles,"
         "log10_ms_per_step,log10_us_per_particle_step,log10_bytes\n";
  for (const auto& p : pts) {
    const double n = double(p.particles);
    out << p.particles << ',' << p.h << ',' << p.steps << ',' << p.step_ms << ',' << p.phase_ms.neighbors << ','
        << p.phase_ms.material << ',' << p.phase_ms.continuum << ',' << p.phase_ms.contact << ',' << p.phase_ms.update
        << ',' << p.rebuild_ms << ',' << p.frame_ms << ',' << p.snapshot_ms << ',' << p.encode_ms << ',' << p.write_ms
        << ',' << p.frame_mb << ',' << p.setup_s << ',' << p.pairs_per_particle << ','
        << p.bytes << ',' << p.bytes / n << ',' << p.rss / 1048576.0 << ',' << p.peak_rss / 1048576.0 << ','
        << std::log10(n) << ',' << std::log10(p.step_ms) << ',' << std::log10(1e3 * p.step_ms / n) << ','
        << std::log10(p.bytes) << '\n';
  }
  if (!out) throw csph::IoError("cannot write " + path);
}

}  // namespace

int bench_scaling_main(const std::string& scene_path, const std::vector<std::string>& sets, long max_steps,
                       int threads, double min_particles, double max_particles, double seconds,
                       const std::string& csv_path) {
  omp_set_num_threads(threads);
  const csph::SceneDesc scene = csph::load_scene(scene_path, sets);
  const double n0 = double(csph::build_particles(scene).size());
  std::printf("scene %s: kernel %s, %d thread(s), h refined from %g m (%.0f particles); about %g s of steps a size\n",
              scene.file.c_str(), scene.kernel.c_str(), threads, scene.h, n0, seconds);
  std::printf("%10s %10s %6s %10s %9s %9s %9s %10s %9s %10s %9s %8s %8s %9s %9s\n", "particles", "h m", "steps",
              "ms/step", "neigh ms", "mater ms", "cont ms", "contact ms", "upd ms", "rebuild ms", "frame ms", "setup s",
              "pairs/p", "bytes/p", "RSS MB");
  std::vector<SizePoint> pts;
  // Particle counts N_min, 3.16 N_min, 10 N_min, ... (half decades): h ∝ N^(-1/2) for a 2D layout.
  for (double target = min_particles; target <= max_particles * 1.05; target *= std::sqrt(10.0)) {
    const SizePoint p = measure_size(scene_path, sets, scene.h * std::sqrt(n0 / target), threads, seconds, max_steps);
    pts.push_back(p);
    std::printf("%10ld %10.4g %6ld %10.3f %9.3f %9.3f %9.3f %10.3f %9.3f %10.2f %9.1f %8.2f %8.1f %9.0f %9.1f\n",
                p.particles, p.h, p.steps, p.step_ms, p.phase_ms.neighbors, p.phase_ms.material, p.phase_ms.continuum,
                p.phase_ms.contact, p.phase_ms.update, p.rebuild_ms, p.frame_ms, p.setup_s, p.pairs_per_particle,
                p.bytes / double(p.particles), p.rss / 1048576.0);
    std::fflush(stdout);
  }
  // Exponents b of y = a N^b: over all sizes, and over the largest four (where fixed costs
  // no longer hide a super-linear term).
  std::printf("\nfitted exponents b of y = a N^b (least squares of log y against log N):\n");
  std::printf("%-24s %10s %14s\n", "quantity", "all sizes", "largest four");
  std::vector<double> n;
  for (const auto& p : pts) n.push_back(double(p.particles));
  for (const Series& s : kSeries) {
    std::vector<double> y;
    for (const auto& p : pts) y.push_back(s.of(p));
    const std::size_t k0 = y.size() > 4 ? y.size() - 4 : 0;
    const auto all = csph::perf::fit_power_law(n, y);
    const auto top = csph::perf::fit_power_law({n.begin() + long(k0), n.end()}, {y.begin() + long(k0), y.end()});
    std::printf("%-24s %10.3f %14.3f%s\n", s.name, all.exponent, top.exponent,
                top.points >= 2 && top.exponent > 1.1 ? "  super-linear" : "");
  }
  if (!pts.empty()) {
    const SizePoint& p = pts.back();
    std::printf("frame at %ld particles: %.1f MB, snapshot %.1f ms, encoding %.1f ms, write and fsync %.1f ms\n",
                p.particles, p.frame_mb, p.snapshot_ms, p.encode_ms, p.write_ms);
  }
  if (!csv_path.empty()) {
    write_scaling_csv(csv_path, pts);
    std::printf("wrote %s\n", csv_path.c_str());
  }
  return 0;
}
