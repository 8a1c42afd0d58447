// The field registry: every per-particle output field, registered by the module that owns it.
// The .vtp writer and the renderer iterate this list, so a new field needs no writer change.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace csph {

class Simulation;

struct FieldSpec {
  std::string name, unit;
  int components = 1;
  std::vector<std::string> component_names;
  std::function<void(const Simulation&, std::vector<double>&)> fill;  // size n × components
};

// Fields the simulation's modules provide (core fields first, then each module's).
std::vector<FieldSpec> registered_fields(const Simulation& sim);

// A self-contained copy of the state; `wanted` empty = every registered field.
Snapshot make_snapshot(const Simulation& sim, const std::vector<FieldSpec>& specs,
                       const std::vector<std::string>& wanted);

}  // namespace csph
