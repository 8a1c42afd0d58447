#include "scene/history_columns.h"

namespace csph {

std::vector<std::string> history_columns(const SceneDesc& sc, const HistoryModules& m) {
  std::vector<std::string> c{"time_s",           "step",    "dt_s",           "kinetic_J",
                             "internal_J",       "contact_stored_J", "contact_damped_J", "total_J",
                             "momentum_z_kgmps", "abs_momentum_z_kgmps"};
  for (const auto& b : sc.bodies) {
    c.push_back(b.name + ".mean_vz_mps");
    c.push_back(b.name + ".momentum_z_kgmps");
  }
  for (const auto& p : sc.probes)
    for (const char* q : {".vz_mps", ".vr_mps", ".stress_zz_Pa", ".pressure_Pa", ".uz_m"})
      c.push_back("probe." + p.name + q);
  if (m.contact)
    for (const char* q : {"contact_force_N", "contact_pairs", "overlap_m", "overlap_spacings", "contact_work_J",
                          "contact_created_J"})
      c.push_back(q);
  if (m.walls) c.push_back("wall_J");
  if (m.grips) c.push_back("grip_work_J");
  if (m.plastic) {
    c.push_back("plastic_J");
    c.push_back("max_plastic_strain");
  }
  if (m.fracture) {
    c.push_back("failed_count");
    c.push_back("failed_debris");
  }
  if (m.damage) c.push_back("max_damage");
  if (m.thermal) c.push_back("max_temperature_K");
  c.push_back("escaped_particles");
  for (const auto& b : sc.bodies) {
    c.push_back(b.name + ".length_m");
    c.push_back(b.name + ".max_radius_m");
  }
  return c;
}

}  // namespace csph
