// The columns of a run's history.csv, in their order: one list, read by the run driver (its
// header; run/driver.cpp), the scene's checks (a `history_mean` or `first_crossing_s` check may
// name any column a run of the scene can write: scene.cpp) and the docs (docs/scene.md).
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace csph {

// Which optional groups of columns a run writes (the driver decides from its Simulation).
struct HistoryModules {
  bool contact = false;   // a contact between bodies: contact_force_N … contact_created_J
  bool walls = false;     // a wall that is not a mirror plane: wall_J
  bool grips = false;     // particles held by a boundary condition: grip_work_J
  bool plastic = false;   // plasticity: plastic_J, max_plastic_strain
  bool fracture = false;  // a fracture model: failed_count, failed_debris
  bool damage = false;    // Johnson–Cook damage: max_damage
  bool thermal = false;   // plastic heating: max_temperature_K
  static HistoryModules all() { return {true, true, true, true, true, true, true}; }
};

std::vector<std::string> history_columns(const SceneDesc& scene, const HistoryModules& modules);

}  // namespace csph
