// ParticleSet: the particle store, a structure of arrays with named fields.
//
// One owner of allocation: `resize` sizes every array together, so their lengths cannot
// disagree. Coordinates are the meridian plane (r, z) for axisymmetric runs, (x, y) for plane
// strain. Each particle of an axisymmetric run is a ring: its mass `m` is the whole ring's
// (m = ρ·2π r dr dz), so sums of m·v and m·v²/2 are the 3D body's momentum and energy.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/types.h"

namespace csph {

// Bytes a vector holds allocated (its capacity, not its size): what it costs in memory.
template <class T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

struct ParticleSet {
  // --- state advanced in time ---
  std::vector<Vec2> x;          // position, m
  std::vector<Vec2> v;          // velocity, m/s
  std::vector<double> rho;      // density, kg/m³
  std::vector<double> e;        // specific internal energy, J/kg
  std::vector<Sym4> S;          // deviatoric stress, Pa, tension-positive
  std::vector<double> plastic_strain;  // equivalent plastic strain ε̄p
  std::vector<unsigned char> failed;   // 1 once a fracture model has failed the particle
  std::vector<double> temperature;     // K (Johnson–Cook bodies: room temperature + plastic heating)
  std::vector<double> plastic_rate;    // dε̄p/dt of the last step, 1/s (Johnson–Cook "plastic" rate)
  std::vector<double> damage;          // Johnson–Cook damage D = Σ Δε̄p/ε_f (fails at 1)

  // --- constant per particle ---
  std::vector<double> m;        // mass, kg (axisymmetric: the ring's)
  std::vector<double> spacing;  // representative diameter d, m
  std::vector<int> body;        // body index
  std::vector<unsigned char> fixed;  // held fixed by a boundary condition

  // --- derived at each evaluation ---
  std::vector<double> p;        // pressure, Pa (compression-positive)
  std::vector<double> cs;       // longitudinal sound speed, m/s

  // --- rates at the last evaluation ---
  std::vector<Vec2> dv;         // acceleration, m/s²
  std::vector<double> drho;     // dρ/dt
  std::vector<double> de;       // de/dt
  std::vector<Sym4> D;          // strain rate (symmetric part of the velocity gradient), 1/s
  std::vector<double> spin;     // Ω_rz = (L_rz − L_zr)/2, 1/s
  std::vector<Sym4> dS;         // deviatoric stress rate, Pa/s
  std::vector<double> mu_max;   // largest |μ_ij| of the viscosity (time-step limit)

  std::size_t size() const { return x.size(); }

  // Calls f(name, array) for every array, in a fixed order: the one list of the store's
  // contents (sizing, checkpoints).
  template <class F>
  void for_each_array(F&& f) {
    f("x", x); f("v", v); f("rho", rho); f("e", e); f("S", S);
    f("plastic_strain", plastic_strain); f("failed", failed); f("temperature", temperature);
    f("plastic_rate", plastic_rate); f("damage", damage);
    f("m", m); f("spacing", spacing); f("body", body); f("fixed", fixed);
    f("p", p); f("cs", cs);
    f("dv", dv); f("drho", drho); f("de", de); f("D", D); f("spin", spin); f("dS", dS);
    f("mu_max", mu_max);
  }
  template <class F>
  void for_each_array(F&& f) const {
    const_cast<ParticleSet*>(this)->for_each_array(
        [&f](const char* name, const auto& a) { f(name, a); });
  }

  std::size_t capacity_bytes() const {
    std::size_t b = 0;
    for_each_array([&b](const char*, const auto& a) { b += csph::capacity_bytes(a); });
    return b;
  }

  void resize(std::size_t n) {
    for_each_array([n](const char*, auto& a) { a.resize(n); });
  }
};

}  // namespace csph
