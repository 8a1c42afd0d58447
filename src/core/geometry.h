// The run's geometry: the meridian plane of an axisymmetric body, (r, z), or the plane of plane
// strain, (x, y). The most basic choice of a run: every layer reads it (core/, the lowest).
#pragma once

namespace csph {

enum class Geometry { axisymmetric, plane_strain };

inline const char* to_string(Geometry g) {
  return g == Geometry::axisymmetric ? "axisymmetric" : "plane_strain";
}

}  // namespace csph
