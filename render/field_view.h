// Field views: turn a Snapshot field (scalar, vector component, magnitude, von Mises) into
// one value per particle, with the unit and scaling used to display it; bounds and ranges.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/snapshot.h"

namespace csph::render {

// A range of values (lo ≤ hi), in a field's SI unit unless said otherwise.
using Range = std::pair<double, double>;
// An axis-aligned region of the meridian plane, {xmin, xmax, ymin, ymax}, in m.
using Region = std::array<double, 4>;

// How a unit is shown: a value v in SI units is displayed as v × scale in `unit`.
struct DisplayUnit {
  std::string unit;  // "MPa" for "Pa", "mm" for "m", "-" for "1", else the SI unit itself
  double scale = 1.0;
};
DisplayUnit display_unit(const std::string& si_unit);

// One scalar per particle, selected from a snapshot by a field spec:
//   "pressure"              a scalar field
//   "velocity"              magnitude of a vector field (any field of 2–3 components)
//   "stress"                von Mises equivalent of a 4-component stress (rr,zz,rz,tt or
//                           xx,yy,xy,zz)
//   "velocity.z", "stress.zz", "velocity.1"
//                           one component, by component name or index; without stored
//                           names, 3-vectors are r,z,theta (axisymmetric) or x,y,z
//   "velocity.magnitude", "stress.von_mises"   explicit forms of the two above
struct ScalarField {
  std::string spec;            // as requested
  std::string unit;            // SI unit of `values`
  std::string title;           // "pressure [MPa]": field, component, display unit
  std::vector<double> values;  // one per particle, SI
  bool is_flag = false;        // the `failed` field: shown with two colours
};

// The spec's field name before any ".component".
std::string base_field_name(const std::string& spec);
// The scalar for `spec`, or nullopt if the snapshot has no such field. Throws
// std::invalid_argument for an unknown component of a present field.
std::optional<ScalarField> select_field(const Snapshot& snap, const std::string& spec);

// Per particle: 1 where the snapshot's `failed` field is > 0.5, else 0 (all 0 without it).
std::vector<char> failed_mask(const Snapshot& snap);

// Bounds of all particle discs (centre ± spacing/2); with `mirror`, x spans ±max|x|.
Region particle_bounds(const Snapshot& snap, bool mirror);
// The smallest region containing both.
Region region_union(const Region& a, const Region& b);
// `r` grown by `fraction` of its larger side on every side.
Region with_margin(const Region& r, double fraction);
// True if `inner` lies inside `outer`.
bool contains(const Region& outer, const Region& inner);

// Min and max of finite values; nullopt if there are none.
std::optional<Range> value_range(const std::vector<double>& values);
// The range grown by `fraction` of its span at both ends (a range straddling zero keeps
// zero inside); a degenerate range (span 0) is returned unchanged.
Range widen(const Range& r, double fraction);
// True if the range is too narrow to map colours on (span ≤ 1e-12 × magnitude, or 0).
bool is_degenerate(const Range& r);

// Round tick values (multiples of 1, 2 or 5 × 10^k) within [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

}  // namespace csph::render
