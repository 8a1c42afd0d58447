// csph bench: particle-steps per second and peak memory of a scene, per thread count; with
// --modules, the per-step cost of each optional module (plasticity, fracture, contact,
// artificial viscosity): the scene as given against the scene with that module switched off.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "io/files.h"
#include "physics/contact.h"
#include "scene/scene.h"
#include "sim/simulation.h"


int bench_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
               const std::vector<int>& threads) {
  const csph::SceneDesc scene = csph::load_scene(scene_path, sets);
  std::printf("scene %s: geometry %s, h = %g m, nph = %g, kernel %s (%s %gh), contact %s\n",
              scene.file.c_str(), csph::to_string(scene.geometry), scene.h, scene.nph, scene.kernel.c_str(),
              scene.kernel == "gaussian_ring" ? "cut-off" : "support",
              scene.kernel == "gaussian_ring" ? scene.kernel_cutoff : 2.0, scene.contact.method.c_str());
  std::printf("%8s %10s %8s %16s %10s %10s %12s\n", "threads", "particles", "steps", "particle-steps/s",
              "ms/step", "contact %", "peak MB");
  for (int nt : threads) {
    omp_set_num_threads(nt);
    csph::SceneDesc sc = scene;
    sc.threads = nt;
    csph::Simulation sim(sc);
    for (int k = 0; k < 10; ++k) sim.advance();
    const auto tm0 = sim.timers();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) sim.advance();
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto tm = sim.timers();
    const double total = (tm.neighbors - tm0.neighbors) + (tm.material - tm0.material) +
                         (tm.continuum - tm0.continuum) + (tm.contact - tm0.contact) + (tm.update - tm0.update);
    const double n = double(sim.particles().size());
    std::printf("%8d %10.0f %8ld %16.4g %10.3f %10.1f %12.1f\n", nt, n, steps, n * steps / w, 1e3 * w / steps,
                total > 0 ? 100.0 * (tm.contact - tm0.contact) / total : 0.0, csph::peak_memory_kb() / 1024.0);
    std::printf("         phases (s): neighbours %.3f, material %.3f, continuum %.3f, contact %.3f, update %.3f\n",
                tm.neighbors - tm0.neighbors, tm.material - tm0.material, tm.continuum - tm0.continuum,
                tm.contact - tm0.contact, tm.update - tm0.update);
  }
  return 0;
}

namespace {

// One optional module: its name in the summary's module list and the scene overrides that
// switch it off (empty if the scene does not use it).
struct OptionalModule {
  std::string label, module;
  std::vector<std::string> off;
};

std::vector<OptionalModule> optional_modules(const csph::SceneDesc& sc) {
  std::vector<OptionalModule> mods{{"plasticity", "plasticity_von_mises", {}},
                                   {"fracture", "fracture_pmin", {}},
                                   {"contact", "contact_csph", {}},
                                   {"artificial viscosity", "artificial_viscosity", {}}};
  for (const auto& m : sc.materials) {
    if (m.strength.type == "von_mises_power_law")
      mods[0].off.push_back("materials." + m.name + ".strength={\"type\": \"elastic\"}");
    if (m.fracture.type != "none") mods[1].off.push_back("materials." + m.name + ".fracture={\"type\": \"none\"}");
  }
  if (sc.bodies.size() > 1 && sc.contact.method == "csph") mods[2].off.push_back("contact.method=\"none\"");
  if (sc.visc_alpha > 0.0 || sc.visc_beta > 0.0) mods[3].off = {"viscosity.alpha=0", "viscosity.beta=0"};
  return mods;
}

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// CPU seconds (all threads) per step of `steps` steps after 10 warm-up steps, and the module
// list. CPU time rather than wall time: on a shared machine it is what the step costs.
double seconds_per_step(const csph::SceneDesc& sc, long steps, std::vector<std::string>& modules) {
  csph::Simulation sim(sc);
  modules = sim.modules();
  for (int s = 0; s < 10; ++s) sim.advance();
  const double t0 = cpu_seconds();
  for (long s = 0; s < steps; ++s) sim.advance();
  return (cpu_seconds() - t0) / steps;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

int bench_modules_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
                       int threads, int repeats) {
  omp_set_num_threads(threads);
  const csph::SceneDesc scene = csph::load_scene(scene_path, sets);
  // Variants: the scene as given, each optional module off, all of them off.
  struct Variant {
    std::string label, module;
    csph::SceneDesc scene;
    double best = 1e300;
    std::vector<std::string> modules;
  };
  std::vector<Variant> variants{{"as given", "", scene, 1e300, {}}};
  std::vector<std::string> skipped, all_off = sets;
  for (const OptionalModule& m : optional_modules(scene)) {
    if (m.off.empty()) {
      skipped.push_back(m.label);
      continue;
    }
    std::vector<std::string> s = sets;
    s.insert(s.end(), m.off.begin(), m.off.end());
    all_off.insert(all_off.end(), m.off.begin(), m.off.end());
    variants.push_back({m.label, m.module, csph::load_scene(scene_path, s), 1e300, {}});
  }
  variants.push_back({"all of them", "", csph::load_scene(scene_path, all_off), 1e300, {}});
  // Rounds over all variants, keeping each one's fastest: the machine may be shared, and a
  // disturbance then spreads over the variants instead of falling on one.
  for (int k = 0; k < repeats; ++k)
    for (Variant& v : variants) {
      v.scene.threads = threads;
      v.best = std::min(v.best, seconds_per_step(v.scene, steps, v.modules));
    }
  const double base = variants.front().best;
  std::printf("scene %s: %d thread(s), %ld steps a run, fastest of %d rounds\nmodules: %s\n", scene.file.c_str(),
              threads, steps, repeats, join(variants.front().modules).c_str());
  std::printf("CPU milliseconds per step (all threads):\n");
  std::printf("%-22s %12s %12s %12s %8s  %s\n", "module off", "on ms/step", "off ms/step", "cost ms/step", "cost %",
              "left out of the module list");
  for (std::size_t k = 1; k < variants.size(); ++k) {
    const Variant& v = variants[k];
    const bool last = k + 1 == variants.size();
    const bool gone = last || std::find(v.modules.begin(), v.modules.end(), v.module) == v.modules.end();
    std::printf("%-22s %12.3f %12.3f %12.3f %8.1f  %s\n", v.label.c_str(), 1e3 * base, 1e3 * v.best,
                1e3 * (base - v.best), 100.0 * (base - v.best) / base,
                last ? ("remaining: " + join(v.modules)).c_str() : gone ? "yes" : "NO");
  }
  for (const auto& s : skipped) std::printf("%-22s (not in this scene)\n", s.c_str());
  return 0;
}

namespace csph::app {

namespace {

struct BenchArgs {
  long steps = 200;
  std::vector<int> threads{1, 2};
  std::string scene = "configs/rod_impact.json";
  bool scene_given = false;
  std::vector<std::string> sets;
  bool modules = false, roofline = false, scaling = false;
  int repeats = 2;
  double min_particles = 1e3, max_particles = 1e6, seconds = 3.0;
  std::string csv = "scaling.csv";
};

int bench_command(const BenchArgs& a) {
  if (a.modules)
    return bench_modules_main(a.scene, a.sets, a.steps, a.threads.front(), std::max(1, a.repeats));
  if (a.roofline) {
    if (a.scene_given) return bench_roofline_main({a.scene}, {a.sets}, a.steps, a.threads);
    // Both scenes; the ball placed on the plate so that contact and yielding are timed.
    std::vector<std::string> ball_sets{"bodies.0.shape.center=[0,5.0e-3]"};
    ball_sets.insert(ball_sets.end(), a.sets.begin(), a.sets.end());
    return bench_roofline_main({"configs/rod_impact.json", "configs/ball_plate.json"}, {a.sets, ball_sets},
                               a.steps, a.threads);
  }
  if (a.scaling)
    return bench_scaling_main(a.scene, a.sets, a.steps, a.threads.front(), a.min_particles,
                              a.max_particles, a.seconds, a.csv);
  return bench_main(a.scene, a.sets, a.steps, a.threads);
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto st = std::make_shared<BenchArgs>();
  CLI::App* bench = app.add_subcommand(
      "bench", "Measure particle-steps per second and peak memory of a scene (no output files but --csv)");
  bench->add_option("scene", st->scene, "Scene file (default configs/rod_impact.json)");
  bench->add_option("--steps", st->steps, "Steps to time (after 10 warm-up steps)");
  bench->add_option("--threads", st->threads, "Thread counts to measure (default 1 2)");
  bench->add_option("--set", st->sets, "Override a scene value, as for run");
  bench->add_flag("--modules", st->modules,
                  "Per-step cost of each optional module (plasticity, fracture, contact, artificial viscosity):\n"
                  "the scene as given against the scene with that module off (first --threads value)");
  bench->add_option("--repeats", st->repeats, "With --modules: runs of each variant, the fastest is kept (default 2)");
  auto* roofline = bench->add_flag(
      "--roofline", st->roofline,
      "Also pairs/s, flops/pair (src/app/bench_flops.h), GFLOP/s against the peak measured in the run (scalar and\n"
      "widest vector FMA loops), bytes/particle and the phase split, per --threads value. Without SCENE: the rod\n"
      "and the ball-plate with the ball on the plate (docs/performance.md)");
  auto* scaling = bench->add_flag(
      "--scaling", st->scaling,
      "Time a step and memory against the particle count: SCENE refined through resolution.h from --min-particles\n"
      "to --max-particles in half decades, first --threads value, --steps at most a size; fitted exponents, --csv");
  scaling->excludes(roofline);
  bench->add_option("--min-particles", st->min_particles, "With --scaling: the smallest size (default 1e3)");
  bench->add_option("--max-particles", st->max_particles, "With --scaling: the largest size (default 1e6)");
  bench->add_option("--seconds", st->seconds, "With --scaling: seconds of timed steps a size (default 3, at least 3 steps)");
  bench->add_option("--csv", st->csv, "With --scaling: the table as CSV (default scaling.csv; \"\" for none)");
  bench->callback([st, bench, &action] {
    st->scene_given = bench->count("scene") > 0;
    action = [st] { return bench_command(*st); };
  });
}

}  // namespace csph::app
