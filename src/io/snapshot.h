// Snapshot: a self-contained, read-only copy of the particle state at one output time.
//
// This is the one interface between the solver and everything that consumes its state
// (the .vtp writer, the off-screen renderer, a render thread). It owns its data, so it can
// be handed to another thread while the solver goes on. Coordinates are the meridian plane:
// (r, z) for axisymmetric runs, (x, y) for plane strain; SI units throughout.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace csph {

// One named per-particle field, stored as `components` doubles per particle, interleaved.
struct SnapshotField {
  std::string name;   // physical quantity in snake_case: "pressure", "velocity", "stress" …
  std::string unit;   // SI unit as text: "Pa", "m/s", "1" for dimensionless, "" for flags
  int components = 1;
  std::vector<std::string> component_names;  // e.g. {"rr","zz","rz","tt"}; may be empty
  std::vector<double> data;                   // size = components × particle count
};

struct Snapshot {
  double time_s = 0.0;
  long step = 0;
  Geometry geometry = Geometry::axisymmetric;
  std::vector<double> x;        // r (axisymmetric) or x (plane strain), m
  std::vector<double> y;        // z (axisymmetric) or y (plane strain), m
  std::vector<double> spacing;  // representative particle diameter d, m (for drawing discs)
  std::vector<int> body;        // body index of each particle
  std::vector<std::string> body_names;  // index → name
  std::vector<SnapshotField> fields;

  std::size_t size() const { return x.size(); }
  const SnapshotField* find(const std::string& name) const {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
};

// One snapshot shared, read-only, by the consumers of a frame (the .vtp writer, the renderer):
// it is built once on the solver's thread and never copied.
using SharedSnapshot = std::shared_ptr<const Snapshot>;

}  // namespace csph
