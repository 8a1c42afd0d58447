// csph bench: particle-steps per second and peak memory of a scene, per thread count.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "io/files.h"
#include "physics/contact.h"
#include "scene/scene.h"
#include "sim/simulation.h"


int bench_main(const std::string& scene_path, const std::vector<std::string>& sets, long steps,
               const std::vector<int>& threads) {
  const csph::SceneDesc scene = csph::load_scene(scene_path, sets);
  std::printf("scene %s: geometry %s, h = %g m, nph = %g, kernel %s (cut-off %gh), contact %s\n",
              scene.file.c_str(), csph::to_string(scene.geometry), scene.h, scene.nph,
              scene.kernel.c_str(), scene.kernel_cutoff, scene.contact.method.c_str());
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
