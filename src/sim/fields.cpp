// Field registry and snapshots (see fields.h).
#include "sim/fields.h"

#include <algorithm>

#include "core/particles.h"
#include "material/strength.h"
#include "physics/contact.h"
#include "sim/simulation.h"

namespace csph {

namespace {

using Fill = std::function<void(const Simulation&, std::vector<double>&)>;

FieldSpec scalar(std::string name, std::string unit, std::function<double(const ParticleSet&, std::size_t)> f) {
  return {std::move(name), std::move(unit), 1, {},
          [f](const Simulation& s, std::vector<double>& out) {
            const auto& ps = s.particles();
            out.resize(ps.size());
            for (std::size_t i = 0; i < ps.size(); ++i) out[i] = f(ps, i);
          }};
}

FieldSpec vector2(std::string name, std::string unit, std::function<Vec2(const Simulation&, std::size_t)> f) {
  return {std::move(name), std::move(unit), 3, {},
          [f](const Simulation& s, std::vector<double>& out) {
            const std::size_t n = s.particles().size();
            out.resize(3 * n);
            for (std::size_t i = 0; i < n; ++i) {
              const Vec2 v = f(s, i);
              out[3 * i] = v[0];
              out[3 * i + 1] = v[1];
              out[3 * i + 2] = 0.0;
            }
          }};
}

bool has(const Simulation& s, const char* module) {
  const auto& m = s.modules();
  return std::find(m.begin(), m.end(), module) != m.end();
}

}  // namespace

std::vector<FieldSpec> registered_fields(const Simulation& sim) {
  std::vector<FieldSpec> f;
  f.push_back(vector2("velocity", "m/s", [](const Simulation& s, std::size_t i) { return s.particles().v[i]; }));
  f.push_back(scalar("pressure", "Pa", [](const ParticleSet& p, std::size_t i) { return p.p[i]; }));
  f.push_back({"stress", "Pa", 4, {"rr", "zz", "rz", "tt"},
               [](const Simulation& s, std::vector<double>& out) {
                 // Cauchy stress, tension-positive: σ = −P I + S.
                 const auto& ps = s.particles();
                 out.resize(4 * ps.size());
                 for (std::size_t i = 0; i < ps.size(); ++i) {
                   out[4 * i] = -ps.p[i] + ps.S[i].rr;
                   out[4 * i + 1] = -ps.p[i] + ps.S[i].zz;
                   out[4 * i + 2] = ps.S[i].rz;
                   out[4 * i + 3] = -ps.p[i] + ps.S[i].tt;
                 }
               }});
  f.push_back(scalar("density", "kg/m^3", [](const ParticleSet& p, std::size_t i) { return p.rho[i]; }));
  f.push_back(scalar("internal_energy", "J/kg", [](const ParticleSet& p, std::size_t i) { return p.e[i]; }));
  const double h = sim.scene().h;
  f.push_back(scalar("smoothing_length", "m", [h](const ParticleSet&, std::size_t) { return h; }));
  f.push_back(scalar("mass", "kg", [](const ParticleSet& p, std::size_t i) { return p.m[i]; }));
  f.push_back(scalar("sound_speed", "m/s", [](const ParticleSet& p, std::size_t i) { return p.cs[i]; }));
  if (has(sim, "elasticity_jaumann"))
    f.push_back(scalar("von_mises_stress", "Pa", [](const ParticleSet& p, std::size_t i) { return von_mises(p.S[i]); }));
  if (has(sim, "plasticity_von_mises"))
    f.push_back(scalar("plastic_strain", "1", [](const ParticleSet& p, std::size_t i) { return p.plastic_strain[i]; }));
  if (has(sim, "temperature_plastic_heating"))
    f.push_back(scalar("temperature", "K", [](const ParticleSet& p, std::size_t i) { return p.temperature[i]; }));
  if (has(sim, "fracture_pmin") || has(sim, "fracture_johnson_cook"))
    f.push_back(scalar("failed", "", [](const ParticleSet& p, std::size_t i) { return double(p.failed[i]); }));
  if (has(sim, "fracture_johnson_cook"))
    f.push_back(scalar("damage", "1", [](const ParticleSet& p, std::size_t i) { return p.damage[i]; }));
  if (sim.contact()) {
    f.push_back({"boundary", "", 1, {}, [](const Simulation& s, std::vector<double>& out) {
                   const auto& b = s.contact()->boundary();
                   out.assign(b.begin(), b.end());
                 }});
    f.push_back({"colour", "1", 1, {}, [](const Simulation& s, std::vector<double>& out) {
                   out = s.contact()->colour();
                 }});
    f.push_back(vector2("normal", "1", [](const Simulation& s, std::size_t i) { return s.contact()->normal()[i]; }));
    f.push_back(vector2("contact_force", "N", [](const Simulation& s, std::size_t i) { return s.contact()->force()[i]; }));
    f.push_back({"penetration", "m", 1, {}, [](const Simulation& s, std::vector<double>& out) {
                   out = s.contact()->penetration();
                 }});
    f.push_back({"overlap", "m", 1, {}, [](const Simulation& s, std::vector<double>& out) {
                   out = s.contact()->overlap();
                 }});
  }
  return f;
}

Snapshot make_snapshot(const Simulation& sim, const std::vector<FieldSpec>& specs,
                       const std::vector<std::string>& wanted) {
  Snapshot s;
  make_snapshot_into(sim, specs, wanted, s);
  return s;
}

void make_snapshot_into(const Simulation& sim, const std::vector<FieldSpec>& specs,
                        const std::vector<std::string>& wanted, Snapshot& s) {
  const auto& ps = sim.particles();
  s.time_s = sim.time();
  s.step = sim.step();
  s.geometry = sim.scene().geometry;
  const std::size_t n = ps.size();
  s.x.resize(n);
  s.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.x[i] = ps.x[i][0];
    s.y[i] = ps.x[i][1];
  }
  s.spacing = ps.spacing;
  s.body = ps.body;
  s.body_names.clear();
  for (const auto& b : sim.scene().bodies) s.body_names.push_back(b.name);
  std::size_t k = 0;  // fields filled so far; s.fields[k] is reused, its array's memory kept
  for (const auto& spec : specs) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), spec.name) == wanted.end()) continue;
    if (k == s.fields.size()) s.fields.emplace_back();
    SnapshotField& f = s.fields[k++];
    f.name = spec.name;
    f.unit = spec.unit;
    f.components = spec.components;
    f.component_names = spec.component_names;
    spec.fill(sim, f.data);
  }
  s.fields.resize(k);
}

namespace {

// The memory a snapshot's arrays hold, bytes.
std::size_t snapshot_bytes(const Snapshot& s) {
  std::size_t b = capacity_bytes(s.x) + capacity_bytes(s.y) + capacity_bytes(s.spacing) + capacity_bytes(s.body);
  for (const auto& f : s.fields) b += capacity_bytes(f.data);
  return b;
}

}  // namespace

int SnapshotPool::warm(const Simulation& sim, const std::vector<FieldSpec>& specs,
                       const std::vector<std::string>& wanted) {
  std::vector<SharedSnapshot> held{make(sim, specs, wanted)};
  int kept;
  {
    std::lock_guard<std::mutex> lock(free_->mutex);
    kept = free_->kept;
  }
  while (int(held.size()) < kept) held.push_back(make(sim, specs, wanted));
  return kept;
}  // released together: all go back to the pool

SharedSnapshot SnapshotPool::make(const Simulation& sim, const std::vector<FieldSpec>& specs,
                                  const std::vector<std::string>& wanted) {
  std::unique_ptr<Snapshot> s;
  bool sized;
  {
    std::lock_guard<std::mutex> lock(free_->mutex);
    if (!free_->snapshots.empty()) {
      s = std::move(free_->snapshots.back());
      free_->snapshots.pop_back();
    }
    sized = free_->kept > 0;
  }
  if (!s) s = std::make_unique<Snapshot>();
  make_snapshot_into(sim, specs, wanted, *s);
  if (!sized) {  // the first snapshot: its size sets how many are kept (before any comes back)
    const int kept = kept_for(snapshot_bytes(*s));
    std::lock_guard<std::mutex> lock(free_->mutex);
    free_->kept = kept;
  }
  // Back to the pool when the last consumer lets go (on whichever thread that is).
  return SharedSnapshot(s.release(), [free = free_](const Snapshot* done) {
    std::unique_ptr<Snapshot> owned(const_cast<Snapshot*>(done));
    std::lock_guard<std::mutex> lock(free->mutex);
    if (free->snapshots.size() < std::size_t(free->kept)) free->snapshots.push_back(std::move(owned));
  });
}

}  // namespace csph
