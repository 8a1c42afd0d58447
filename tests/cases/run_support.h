// Whole-scene test support: run a scene in process and keep the time series a check needs.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "physics/contact.h"
#include "run/driver.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace csph::test {

inline std::string config(const std::string& name) {
  return std::string(CSPH_SOURCE_DIR) + "/configs/" + name;
}

struct Sample {
  double t;
  double vz_left_mid = 0, szz_left_mid = 0;
  std::vector<double> mean_vz;  // per body
  double momentum_z = 0, abs_momentum_z = 0;
  double energy = 0, kinetic = 0;
  double contact_force = 0;  // on body 1, axial
  int pairs = 0;
};

struct Series {
  std::vector<Sample> s;
  double first_contact = -1, last_contact = -1;
  double max_momentum_drift = 0;  // max |Σ m v_z − initial| / Σ |m v_z|
  double max_energy_drift = 0;    // max |E − E0| / E0
  double mean(double t0, double t1, double Sample::*f) const {
    double sum = 0;
    int n = 0;
    for (const auto& x : s)
      if (x.t >= t0 && x.t <= t1) { sum += x.*f; ++n; }
    return n ? sum / n : NAN;
  }
};

// Runs `sim` through the run driver, quietly, into a fresh `dir_name` under the test build
// directory: the path a `csph run` takes, outputs and status included.
inline RunResult run_driver(Simulation& sim, const std::string& dir_name) {
  const std::string dir = std::string(CSPH_BINARY_DIR) + "/" + dir_name;
  std::filesystem::remove_all(dir);
  prepare_output_dir(dir, false);
  RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  return run_scene(sim, opt);
}

// Runs `scene` to its end (or `end_s`), sampling every `every` steps. Probe 0 is the left mid.
inline Series run(SceneDesc sc, int every = 5) {
  Simulation sim(sc);
  const auto& ps = sim.particles();
  const int probe = sc.probes.empty() ? -1 : sim.probe_particle(sc.probes[0]);
  Series out;
  const double p0 = sim.momentum_z();
  const double e0 = sim.energies().total();
  auto sample = [&] {
    Sample x;
    x.t = sim.time();
    if (probe >= 0) {
      x.vz_left_mid = ps.v[probe][1];
      x.szz_left_mid = -ps.p[probe] + ps.S[probe].zz;
    }
    std::vector<double> m(sc.bodies.size(), 0.0), mv(sc.bodies.size(), 0.0);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      m[ps.body[i]] += ps.m[i];
      mv[ps.body[i]] += ps.m[i] * ps.v[i][1];
    }
    for (std::size_t b = 0; b < m.size(); ++b) x.mean_vz.push_back(mv[b] / m[b]);
    x.momentum_z = sim.momentum_z();
    x.abs_momentum_z = sim.abs_momentum_z();
    const Energies en = sim.energies();
    x.energy = en.total();
    x.kinetic = en.kinetic;
    if (sim.contact()) {
      x.contact_force = sim.contact()->axial_force_on(1);
      x.pairs = sim.contact()->active_pairs();
    }
    out.max_momentum_drift = std::max(out.max_momentum_drift, std::abs(x.momentum_z - p0) / x.abs_momentum_z);
    if (e0 > 0) out.max_energy_drift = std::max(out.max_energy_drift, std::abs(x.energy - e0) / e0);
    out.s.push_back(x);
  };
  sample();
  while (sim.time() < sc.end_s * (1 - 1e-12)) {
    sim.advance();
    if (auto bad = sim.check()) throw std::runtime_error("unstable: " + bad->what);
    if (sim.contact() && sim.contact()->active_pairs() > 0) {
      if (out.first_contact < 0) out.first_contact = sim.time();
      out.last_contact = sim.time();
    }
    if (sim.step() % every == 0) sample();
  }
  sample();
  return out;
}

}  // namespace csph::test
