// Benchmark support (csph bench --roofline, --scaling): the power-law fit, the peak loops, the
// pair counts and their operations. Nothing here asserts a speed.
#include <catch2/catch.hpp>
#include <cmath>

#include "app/bench_flops.h"
#include "perf/roofline.h"
#include "scene/build.h"
#include "scene/scene.h"
#include "sim/simulation.h"

using namespace csph;

TEST_CASE("fit_power_law recovers a power law's exponent and prefactor", "[unit][bench]") {
  std::vector<double> n, t;
  for (double x : {1e3, 3.2e3, 1e4, 3.2e4, 1e5, 1e6}) {
    n.push_back(x);
    t.push_back(2.5e-6 * std::pow(x, 1.23));
  }
  const auto f = perf::fit_power_law(n, t);
  CHECK(f.points == 6);
  CHECK(f.exponent == Approx(1.23).epsilon(1e-12));
  CHECK(f.prefactor == Approx(2.5e-6).epsilon(1e-9));
  // Points without a positive value are left out; fewer than two give no fit.
  const auto g = perf::fit_power_law({0.0, 10.0, 100.0}, {5.0, 1.0, 0.1});
  CHECK(g.points == 2);
  CHECK(g.exponent == Approx(-1.0));
  CHECK(perf::fit_power_law({10.0}, {1.0}).points == 1);
  CHECK(perf::fit_power_law({10.0}, {1.0}).exponent == 0.0);
}

TEST_CASE("the measured peaks are positive where the CPU has the instructions", "[unit][bench]") {
  const perf::Peak p = perf::measure_peak(1, 0.005, 1);
  CHECK(p.threads == 1);
  CHECK(p.scalar > 0.0);
  CHECK(std::isfinite(p.scalar));
  CHECK(p.avx2 >= 0.0);  // 0 where the CPU lacks AVX2+FMA
  CHECK(p.avx512 >= 0.0);
  CHECK(p.widest() > 0.0);
}

namespace {

// A small ring-kernel rod: its counts and operations, straight from the simulation.
struct Counted {
  perf::PairCounts c;
  ContinuumParams prm;
  std::size_t particles = 0, list_entries = 0;
};

Counted count_scene(const std::vector<std::string>& sets) {
  SceneDesc sc = load_scene(std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json", sets);
  Simulation sim(sc);
  Counted k;
  k.prm = sim.continuum_params();
  k.c = perf::count_pairs(sim.continuum_particles(), sim.continuum_list(), k.prm);
  k.particles = sim.particles().size();
  k.list_entries = sim.continuum_list().index.size();
  return k;
}

}  // namespace

TEST_CASE("pair counts and operations of the ring kernel and the area-weighted loop", "[unit][bench]") {
  const Counted ring = count_scene({"resolution.h=5e-4"});
  CHECK(ring.c.particles == long(ring.particles));
  CHECK(ring.c.entries == long(ring.list_entries));
  CHECK(ring.c.pairs > 0);
  CHECK(ring.c.pairs <= ring.c.entries);         // the skin's entries are not pairs
  CHECK(ring.c.pairs >= long(ring.particles));   // each ring's own self term is within reach
  CHECK(ring.c.approaching <= ring.c.pairs);
  CHECK(ring.c.images == 0);
  CHECK(ring.c.bessel_far <= ring.c.pairs);
  const double f = bench_flops::loop_flops(ring.prm, ring.c);
  // The sum of its parts: the rod scene has the viscosity on, no correction, no axis fix.
  CHECK(f == Approx(5.0 * ring.c.entries + (134.0 + 14.0) * ring.c.pairs + 17.0 * (ring.c.pairs - ring.c.bessel_far) +
                    57.0 * ring.c.bessel_far + 27.0 * ring.c.particles));
  CHECK(&bench_flops::loop_of(ring.prm) == &bench_flops::kRing);

  const Counted area = count_scene({"resolution.h=5e-4", "kernel.type=\"wendland_c2\""});
  CHECK(&bench_flops::loop_of(area.prm) == &bench_flops::kAreaWendland);
  CHECK(area.c.images > 0);  // the rows within 2h of the axis see their images
  CHECK(area.c.pairs < area.c.entries);  // the own entry (j = i) is no pair
  const double fa = bench_flops::loop_flops(area.prm, area.c);
  CHECK(fa == Approx(5.0 * area.c.entries + (47.0 + 25.0) * area.c.pairs + (45.0 + 23.0) * area.c.images +
                     35.0 * area.c.particles));
}

TEST_CASE("memory_use accounts the particle store's arrays", "[unit][bench]") {
  SceneDesc sc = load_scene(std::string(CSPH_SOURCE_DIR) + "/configs/rod_impact.json", {"resolution.h=5e-4"});
  Simulation sim(sc);
  sim.advance();  // the integrator's arrays are sized by the first step
  const auto m = sim.memory_use();
  const std::size_t n = sim.particles().size();
  CHECK(m.particles >= n * (sizeof(Vec2) * 3 + sizeof(Sym4) * 3));
  CHECK(m.neighbor_lists >= sim.continuum_list().index.size() * sizeof(int));
  CHECK(m.contact > 0);  // two rods, CSPH contact
  CHECK(m.integrator > 0);
  CHECK(m.total() == m.particles + m.neighbor_lists + m.contact + m.integrator);
}
