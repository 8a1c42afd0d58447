// The health of one run of a study, from its DIR/run_NNN/summary.json: the figures `csph study`
// writes into study.csv beside each run's cost and checks, and the verdict `csph plot --study
// --fit` reads (a fit refuses runs that fail it unless --keep-unhealthy). No I/O.
//
// The summary.json keys read:
//   escaped_particles.max          particles that left their body, most at any history row
//                                  (docs/stability.md, run health)
//   failed_debris.max              failed (damaged) particles thrown off, most at any row; newer
//                                  runs only (older ones count them in escaped_particles)
//   contact.max_overlap_spacings   deepest interpenetration of two bodies, in particle spacings
//   energy.max_relative_error      largest |E − E0| / scale over the history rows
//   energy.created_relative        energy created by contact, walls and grips, as a fraction of
//                                  the initial energy; newer runs only
//   warnings                       the run's warnings (an array of texts)
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace csph {

// A completed run fails its health check when any of these is exceeded. They are the run's own
// warnings: `csph run` warns of particles leaving their body (any), of bodies interpenetrating
// by more than one particle spacing and of energy created past 1 % of the initial energy. The
// energy balance bound is the one docs/stability.md measures stability by ("stable" = the run
// completes with its energy balance within 1 %).
inline constexpr double kHealthMaxEscaped = 0.0;          // escaped_particles.max
inline constexpr double kHealthMaxOverlapSpacings = 1.0;  // contact.max_overlap_spacings
inline constexpr double kHealthMaxEnergyError = 0.01;     // energy.max_relative_error
inline constexpr double kHealthMaxEnergyCreated = 0.01;   // energy.created_relative

struct RunHealth {
  // Empty where the summary has no such key (no contact: no overlap; older runs: no debris and
  // no created energy).
  std::optional<double> escaped_max, debris_max, overlap_max_spacings, energy_error_max, energy_created;
  long warnings = 0;  // entries of summary["warnings"], 0 without any
  // "ok", or "fail: <reasons>" (reasons joined by "; ", e.g. "fail: escaped_max 3 > 0;
  // energy_error_max 0.023 > 0.01"); empty for a run whose status is not "completed" (its status
  // says what went wrong; the health of a run that did not finish is not judged).
  std::string health;
};

// The figures and the verdict of a run with the given status and summary.json (any JSON; a
// missing or malformed key is an empty figure, and does not fail the run).
RunHealth run_health(const nlohmann::json& summary, const std::string& status);

}  // namespace csph
