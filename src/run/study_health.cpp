// The health of a study's run from its summary.json (study_health.h).
#include "run/study_health.h"

#include <cstdio>
#include <vector>

namespace csph {

namespace {

using nlohmann::json;

// summary[a][b] as a number, if it is one.
std::optional<double> number_at(const json& summary, const char* a, const char* b) {
  if (!summary.is_object()) return std::nullopt;
  const auto i = summary.find(a);
  if (i == summary.end() || !i->is_object()) return std::nullopt;
  const auto j = i->find(b);
  if (j == i->end() || !j->is_number()) return std::nullopt;
  return j->get<double>();
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

RunHealth run_health(const json& summary, const std::string& status) {
  RunHealth h;
  h.escaped_max = number_at(summary, "escaped_particles", "max");
  h.debris_max = number_at(summary, "failed_debris", "max");
  h.overlap_max_spacings = number_at(summary, "contact", "max_overlap_spacings");
  h.energy_error_max = number_at(summary, "energy", "max_relative_error");
  h.energy_created = number_at(summary, "energy", "created_relative");
  if (summary.is_object()) {
    const auto w = summary.find("warnings");
    if (w != summary.end()) h.warnings = w->is_array() ? long(w->size()) : w->is_null() ? 0 : 1;
  }
  if (status != "completed") return h;

  std::vector<std::string> reasons;
  const auto over = [&](const std::optional<double>& v, double limit, const char* name) {
    if (v && *v > limit) reasons.push_back(std::string(name) + " " + num(*v) + " > " + num(limit));
  };
  over(h.escaped_max, kHealthMaxEscaped, "escaped_max");
  over(h.overlap_max_spacings, kHealthMaxOverlapSpacings, "overlap_max_spacings");
  over(h.energy_error_max, kHealthMaxEnergyError, "energy_error_max");
  over(h.energy_created, kHealthMaxEnergyCreated, "energy_created");
  if (reasons.empty()) {
    h.health = "ok";
  } else {
    h.health = "fail: ";
    for (std::size_t k = 0; k < reasons.size(); ++k) h.health += (k ? "; " : "") + reasons[k];
  }
  return h;
}

}  // namespace csph
