// Field views: selection of scalars from snapshot fields, display units, bounds and ranges.
#include "render/field_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace csph::render {

DisplayUnit display_unit(const std::string& si_unit) {
  if (si_unit == "Pa") return {"MPa", 1e-6};
  if (si_unit == "m") return {"mm", 1e3};
  if (si_unit == "1") return {"-", 1.0};
  return {si_unit, 1.0};
}

std::string base_field_name(const std::string& spec) {
  const auto dot = spec.find('.');
  return dot == std::string::npos ? spec : spec.substr(0, dot);
}

namespace {

// Component names used when a field stores none.
std::vector<std::string> default_component_names(const SnapshotField& f, Geometry g) {
  const bool axi = g == Geometry::axisymmetric;
  if (f.components == 2) return axi ? std::vector<std::string>{"r", "z"} : std::vector<std::string>{"x", "y"};
  if (f.components == 3)
    return axi ? std::vector<std::string>{"r", "z", "theta"} : std::vector<std::string>{"x", "y", "z"};
  if (f.components == 4 && f.name == "stress")
    return axi ? std::vector<std::string>{"rr", "zz", "rz", "tt"}
               : std::vector<std::string>{"xx", "yy", "xy", "zz"};
  return {};
}

// A 4-component in-plane stress (two normal, one shear, out-of-plane normal)?
bool is_stress_like(const SnapshotField& f, const std::vector<std::string>& names) {
  if (f.components != 4) return false;
  return f.name == "stress" || names == std::vector<std::string>{"rr", "zz", "rz", "tt"} ||
         names == std::vector<std::string>{"xx", "yy", "xy", "zz"};
}

// Von Mises stress from (s11, s22, s12, s33) with s12 the only shear component.
double von_mises(const double* s) {
  const double a = s[0] - s[1], b = s[1] - s[3], c = s[3] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s[2] * s[2]);
}

std::string make_title(const std::string& label, const std::string& si_unit) {
  const DisplayUnit du = display_unit(si_unit);
  return du.unit.empty() ? label : label + " [" + du.unit + "]";
}

}  // namespace

std::optional<ScalarField> select_field(const Snapshot& snap, const std::string& spec) {
  const std::string base = base_field_name(spec);
  const SnapshotField* f = snap.find(spec);  // a field whose own name has a dot wins
  std::string component;
  if (!f) {
    f = snap.find(base);
    if (!f) return std::nullopt;
    component = spec.size() > base.size() ? spec.substr(base.size() + 1) : "";
  }
  const std::size_t n = snap.size();
  const int nc = std::max(1, f->components);
  if (f->data.size() != n * static_cast<std::size_t>(nc))
    throw std::invalid_argument("field '" + f->name + "' has " + std::to_string(f->data.size()) +
                                " values for " + std::to_string(n) + " particles × " + std::to_string(nc) +
                                " components");
  ScalarField out;
  out.spec = spec;
  out.unit = f->unit;
  out.values.resize(n);
  std::vector<std::string> names =
      f->component_names.empty() ? default_component_names(*f, snap.geometry) : f->component_names;

  if (nc == 1) {
    if (!component.empty() && component != "0")
      throw std::invalid_argument("field '" + f->name + "' is a scalar: no component '" + component + "'");
    std::copy(f->data.begin(), f->data.end(), out.values.begin());
    out.is_flag = f->name == "failed";
    out.title = make_title(f->name, f->unit);
    return out;
  }

  const bool stress_like = is_stress_like(*f, names);
  if (component.empty()) component = stress_like ? "von_mises" : "magnitude";
  if (component == "von_mises") {
    if (!stress_like)
      throw std::invalid_argument("von_mises needs a 4-component stress, '" + f->name + "' is not");
    for (std::size_t i = 0; i < n; ++i) out.values[i] = von_mises(&f->data[i * nc]);
    out.title = make_title(f->name + " (von Mises)", f->unit);
    return out;
  }
  if (component == "magnitude") {
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0.0;
      for (int c = 0; c < nc; ++c) s += f->data[i * nc + c] * f->data[i * nc + c];
      out.values[i] = std::sqrt(s);
    }
    out.title = make_title("|" + f->name + "|", f->unit);
    return out;
  }
  int index = -1;
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == component) index = static_cast<int>(c);
  if (index < 0 && !component.empty() &&
      std::all_of(component.begin(), component.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    index = std::stoi(component);
  if (index < 0 || index >= nc) {
    std::string known;
    for (const auto& s : names) known += (known.empty() ? "" : ", ") + s;
    throw std::invalid_argument("field '" + f->name + "' has no component '" + component +
                                "' (components: " + (known.empty() ? "0.." + std::to_string(nc - 1) : known) +
                                (stress_like ? ", von_mises" : ", magnitude") + ")");
  }
  for (std::size_t i = 0; i < n; ++i) out.values[i] = f->data[i * nc + index];
  const std::string cname = index < static_cast<int>(names.size()) ? names[index] : std::to_string(index);
  out.title = make_title(f->name + " " + cname, f->unit);
  return out;
}

std::vector<char> failed_mask(const Snapshot& snap) {
  std::vector<char> mask(snap.size(), 0);
  const SnapshotField* f = snap.find("failed");
  if (!f || f->components != 1 || f->data.size() != snap.size()) return mask;
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = f->data[i] > 0.5 ? 1 : 0;
  return mask;
}

Region particle_bounds(const Snapshot& snap, bool mirror) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Region r{inf, -inf, inf, -inf};
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const double h = i < snap.spacing.size() ? 0.5 * snap.spacing[i] : 0.0;
    r[0] = std::min(r[0], snap.x[i] - h);
    r[1] = std::max(r[1], snap.x[i] + h);
    r[2] = std::min(r[2], snap.y[i] - h);
    r[3] = std::max(r[3], snap.y[i] + h);
  }
  if (snap.size() == 0) return {-1e-3, 1e-3, -1e-3, 1e-3};
  if (mirror) {
    const double m = std::max(std::abs(r[0]), std::abs(r[1]));
    r[0] = -m;
    r[1] = m;
  }
  return r;
}

Region region_union(const Region& a, const Region& b) {
  return {std::min(a[0], b[0]), std::max(a[1], b[1]), std::min(a[2], b[2]), std::max(a[3], b[3])};
}

Region with_margin(const Region& r, double fraction) {
  const double d = fraction * std::max({r[1] - r[0], r[3] - r[2], 1e-9});
  return {r[0] - d, r[1] + d, r[2] - d, r[3] + d};
}

bool contains(const Region& outer, const Region& inner) {
  return inner[0] >= outer[0] && inner[1] <= outer[1] && inner[2] >= outer[2] && inner[3] <= outer[3];
}

std::optional<Range> value_range(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double v : values)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (lo > hi) return std::nullopt;
  return Range{lo, hi};
}

Range widen(const Range& r, double fraction) {
  const double d = fraction * (r.second - r.first);
  return {r.first - d, r.second + d};
}

bool is_degenerate(const Range& r) {
  const double mag = std::max(std::abs(r.first), std::abs(r.second));
  return !(r.second - r.first > 1e-12 * mag) || mag == 0.0;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double span = hi - lo;
  const double p = std::pow(10.0, std::floor(std::log10(span / target)));
  // The round step whose tick count comes nearest the target.
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(span / (m * p) - target) < std::abs(span / step - target)) step = m * p;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) ticks.push_back(k * step);
  return ticks;
}

}  // namespace csph::render
