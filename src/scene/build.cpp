// Particle layout from shapes (see build.h).
#include "scene/build.h"

#include <unistd.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "io/files.h"
#include "io/json_reader.h"
#include "scene/shapes.h"

namespace csph {

namespace {

struct Rect {
  double x0, x1, y0, y1;
};

// The meridian-plane rectangle of a rectangular shape (a nosed cylinder's before the nose is cut).
Rect rect_of(const ShapeDesc& s, Geometry g) {
  const bool axi = g == Geometry::axisymmetric;
  if (s.type == "cylinder")
    return {axi ? 0.0 : s.center[0] - s.radius, s.center[0] + s.radius,
            s.center[1] - 0.5 * s.length, s.center[1] + 0.5 * s.length};
  if (s.type == "plate")
    return {axi ? 0.0 : s.center[0] - s.radius, s.center[0] + s.radius,
            s.center[1] - 0.5 * s.thickness, s.center[1] + 0.5 * s.thickness};
  return {s.min[0], s.max[0], s.min[1], s.max[1]};
}

// A tube's wall in the meridian plane (axisymmetric: one, r in [ri, ro]); plane strain: the
// section through the axis, two walls either side of the centre line x = center.x.
std::vector<Rect> tube_walls(const ShapeDesc& s, Geometry g) {
  const double y0 = s.center[1] - 0.5 * s.length, y1 = s.center[1] + 0.5 * s.length;
  const double cx = s.center[0], ri = s.inner_radius, ro = s.outer_radius;
  if (g == Geometry::axisymmetric) return {{ri, ro, y0, y1}};
  return {{cx - ro, cx - ri, y0, y1}, {cx + ri, cx + ro, y0, y1}};
}

struct Box2 {
  Vec2 lo, hi;
};

Box2 bounds_of(const std::vector<Vec2>& p) {
  Box2 b{p[0], p[0]};
  for (const auto& v : p) b.lo = b.lo.cwiseMin(v), b.hi = b.hi.cwiseMax(v);
  return b;
}

// The shape's extent across the axis, [x0, x1]; axisymmetric, x1 is its outer radius (the
// clamped rim's); a polygon's is its largest r (x), a tube's its outer radius.
std::pair<double, double> across(const ShapeDesc& s, Geometry g) {
  const double c = g == Geometry::axisymmetric ? 0.0 : s.center[0];
  if (s.type == "sphere") return {c - s.radius, c + s.radius};
  if (s.type == "tube") return {c - s.outer_radius, c + s.outer_radius};
  if (s.type == "polygon") {
    const Box2 b = bounds_of(s.points);
    return {b.lo[0], b.hi[0]};
  }
  const Rect r = rect_of(s, g);
  return {r.x0, r.x1};
}

double shape_area(const ShapeDesc& s, Geometry g) {
  if (s.type == "sphere") return (g == Geometry::axisymmetric ? 0.5 : 1.0) * M_PI * s.radius * s.radius;
  if (s.type == "polygon") return std::abs(polygon_signed_area(s.points));
  double a = 0.0;
  for (const Rect& r : s.type == "tube" ? tube_walls(s, g) : std::vector<Rect>{rect_of(s, g)})
    a += (r.x1 - r.x0) * (r.y1 - r.y0);
  return a;  // a nosed rod's: its cylinder's (an upper bound, for the count estimate)
}

bool inside_rect(const Rect& r, Geometry g, const Vec2& pt, double inset) {
  const double x0 = (g == Geometry::axisymmetric && r.x0 == 0.0) ? -1.0 : r.x0 + inset;
  return pt[0] > x0 && pt[0] < r.x1 - inset && pt[1] > r.y0 + inset && pt[1] < r.y1 - inset;
}

// Is a point of the rod's cylinder also within its nose's profile (or off the nose)? `inset`
// is measured across the axis (the nose's surface is steep except near the tip).
bool within_nose(const ShapeDesc& s, const Vec2& pt, double inset) {
  const NoseDesc& n = s.nose;
  if (n.type == "flat") return true;
  const double tip = s.center[1] + (n.end == "+z" ? 0.5 : -0.5) * s.length;
  const double from_tip = std::abs(pt[1] - tip);
  if (from_tip >= n.length) return true;
  const double off_axis = std::abs(pt[0] - s.center[0]);  // axisymmetric: center r = 0
  return off_axis < nose_radius_at(n.type, s.radius, n.length, n.crh, from_tip) - inset;
}

constexpr double kBytesPerParticle = 2000.0;  // state, rates, neighbour list (≈ 40 neighbours)

struct Seed {
  Vec2 x;
  double dx, dy;
  int body;
  double volume = -1.0;  // axisymmetric ring volume, m³, where it is not 2π r dx dy
};

// Concentric arcs of radius (k + ½)·d, each split into segments of about d along the arc,
// so the outline is a smooth circle (a lattice has a staircase outline whose boundary
// normals are off by up to 12° at 16 particles a radius). Each particle stands for its
// annular sector: area ρ_k·Δθ·d; in axisymmetry its ring's volume is that of the sector
// revolved, 2π (ρ₂³ − ρ₁³)/3 · (cos θ₁ − cos θ₂) — Pappus with the sector's centroid, not
// 2π r·area at the sample point (that made the innermost ring 17 % light).
void lay_polar_sphere(std::vector<Seed>& seeds, const ShapeDesc& s, bool axi, double d0, int b) {
  const int K = std::max(1, int(std::lround(s.radius / d0)));
  const double dr = s.radius / K;
  const double span = axi ? M_PI : 2.0 * M_PI;  // half disc (meridian plane) or full disc
  for (int k = 0; k < K; ++k) {
    const double rho = (k + 0.5) * dr;
    const int m = std::max(axi ? 1 : 3, int(std::lround(span * rho / dr)));
    const double dth = span / m;
    const double area = rho * dth * dr;
    for (int q = 0; q < m; ++q) {
      const double th = (q + 0.5) * dth;  // axisymmetric: angle from the +z axis, r = ρ sin θ
      const Vec2 p = axi ? Vec2(rho * std::sin(th), s.center[1] + rho * std::cos(th))
                         : Vec2(s.center[0] + rho * std::cos(th), s.center[1] + rho * std::sin(th));
      const double side = std::sqrt(area);
      const double r1 = k * dr, r2 = (k + 1) * dr;
      const double vol = 2.0 * M_PI * (r2 * r2 * r2 - r1 * r1 * r1) / 3.0 *
                         (std::cos(q * dth) - std::cos((q + 1) * dth));
      seeds.push_back({p, side, side, b, axi ? vol : -1.0});
    }
  }
}

// Lattice symmetric about the centre (and starting half a spacing off the axis).
void lay_lattice_sphere(std::vector<Seed>& seeds, const ShapeDesc& s, bool axi, double d0, int b) {
  const int K = int(std::ceil(s.radius / d0)) + 1;
  const int i0 = axi ? 0 : -K;
  for (int i = i0; i < K; ++i)
    for (int k = -K; k < K; ++k) {
      const Vec2 p(axi ? (i + 0.5) * d0 : s.center[0] + (i + 0.5) * d0, s.center[1] + (k + 0.5) * d0);
      const Vec2 c(axi ? 0.0 : s.center[0], s.center[1]);
      if ((p - c).norm() <= s.radius) seeds.push_back({p, d0, d0, b});
    }
}

// A rectangle fitted exactly: the spacing adjusted per direction so that a whole number of
// cells fills it; a nosed rod keeps the cells whose centres are within the nose.
void lay_rect(std::vector<Seed>& seeds, const Rect& r, const ShapeDesc& s, double d0, int b) {
  const int nx = int(std::lround((r.x1 - r.x0) / d0));
  const int ny = int(std::lround((r.y1 - r.y0) / d0));
  const double dx = (r.x1 - r.x0) / nx, dy = (r.y1 - r.y0) / ny;
  for (int k = 0; k < ny; ++k)
    for (int i = 0; i < nx; ++i) {
      const Vec2 p(r.x0 + (i + 0.5) * dx, r.y0 + (k + 0.5) * dy);
      if (within_nose(s, p, 0.0)) seeds.push_back({p, dx, dy, b});
    }
}

// The square lattice of spacing d0 clipped to the polygon (cell centres inside). Its cells
// start at the polygon's lowest z (y) and, across the axis, at r = 0 (axisymmetric: half a
// spacing off the axis, as the cylinder's) or at the polygon's smallest x (plane strain), so
// an edge level with those, or a whole number of spacings from them, is met exactly.
void lay_polygon(std::vector<Seed>& seeds, const ShapeDesc& s, bool axi, double d0, int b) {
  const Box2 box = bounds_of(s.points);
  const double x0 = axi ? 0.0 : box.lo[0], y0 = box.lo[1];
  const long k1 = long(std::ceil((box.hi[1] - y0) / d0));
  const std::size_t n = s.points.size();
  for (long k = 0; k < k1; ++k) {
    // Only the span of the row the outline crosses is tested (a slanted sliver's bounding box
    // may hold far more cells than the sliver).
    const double y = y0 + (k + 0.5) * d0;
    double lo = 1e300, hi = -1e300;
    for (std::size_t e = 0; e < n; ++e) {
      const Vec2 &a = s.points[e], &c = s.points[(e + 1) % n];
      if ((a[1] > y) == (c[1] > y)) continue;
      const double x = a[0] + (y - a[1]) * (c[0] - a[0]) / (c[1] - a[1]);
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    if (!(hi > lo)) continue;
    for (long i = long(std::floor((lo - x0) / d0)); i <= long(std::ceil((hi - x0) / d0)); ++i) {
      const Vec2 p(x0 + (i + 0.5) * d0, y);
      if (point_in_polygon(s.points, p)) seeds.push_back({p, d0, d0, b});
    }
  }
}

}  // namespace

bool inside_shape(const ShapeDesc& s, Geometry g, const Vec2& pt, double inset) {
  if (s.type == "sphere") {
    Vec2 c = s.center;
    if (g == Geometry::axisymmetric) c[0] = 0.0;
    return (pt - c).norm() < s.radius - inset;
  }
  if (s.type == "polygon")
    return point_in_polygon(s.points, pt) && (inset <= 0.0 || distance_to_polygon(s.points, pt) > inset);
  if (s.type == "tube") {
    for (const Rect& r : tube_walls(s, g))
      if (inside_rect(r, g, pt, inset)) return true;
    return false;
  }
  return inside_rect(rect_of(s, g), g, pt, inset) && (s.type != "cylinder" || within_nose(s, pt, inset));
}

double estimate_particle_count(const SceneDesc& scene) {
  const double d0 = scene.spacing();
  double n = 0.0;
  for (const auto& b : scene.bodies) n += shape_area(b.shape, scene.geometry) / (d0 * d0);
  return n;
}

ParticleSet build_particles(const SceneDesc& sc) {
  const double d0 = sc.spacing();
  const bool axi = sc.geometry == Geometry::axisymmetric;
  const std::string& file = sc.file;

  // Refuse, before allocating, a scene this machine cannot hold.
  const double estimate = estimate_particle_count(sc);
  const double mem = memory_guard_bytes() / 0.8;
  if (estimate * kBytesPerParticle > memory_guard_bytes() || estimate > 2e9)
    throw SceneError(file + ": resolution.h: expected a resolution this machine's memory can hold (" +
                     std::to_string(long(mem / 1e9)) + " GB), got about " +
                     std::to_string(long(estimate)) + " particles (" +
                     std::to_string(long(estimate * kBytesPerParticle / 1e9)) + " GB)");

  std::vector<Seed> seeds;
  seeds.reserve(std::size_t(estimate * 1.1) + 16);

  for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
    const ShapeDesc& s = sc.bodies[b].shape;
    const std::size_t first = seeds.size();
    if (s.type == "sphere" && s.layout == "polar")
      lay_polar_sphere(seeds, s, axi, d0, int(b));
    else if (s.type == "sphere")
      lay_lattice_sphere(seeds, s, axi, d0, int(b));
    else if (s.type == "polygon")
      lay_polygon(seeds, s, axi, d0, int(b));
    else if (s.type == "tube")
      for (const Rect& r : tube_walls(s, sc.geometry)) lay_rect(seeds, r, s, d0, int(b));
    else
      lay_rect(seeds, rect_of(s, sc.geometry), s, d0, int(b));
    if (seeds.size() == first)
      throw SceneError(file + ": bodies[" + std::to_string(b) +
                       "].shape: expected a shape holding at least one particle at spacing " +
                       std::to_string(d0) + " m, got none (the shape is smaller than the spacing)");
  }

  // Bodies must not overlap at t = 0: no particle of one body inside another body's shape.
  for (const auto& sd : seeds)
    for (std::size_t b = 0; b < sc.bodies.size(); ++b)
      if (int(b) != sd.body && inside_shape(sc.bodies[b].shape, sc.geometry, sd.x, 1e-9 * d0))
        throw SceneError(file + ": bodies[" + std::to_string(sd.body) + "].shape: expected bodies that do not overlap at t = 0, got body \"" +
                         sc.bodies[sd.body].name + "\" overlapping body \"" + sc.bodies[b].name + "\"");

  ParticleSet ps;
  ps.resize(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const Seed& sd = seeds[i];
    const BodyDesc& bd = sc.bodies[sd.body];
    const MaterialDesc& mat = sc.materials[bd.material_index];
    ps.x[i] = sd.x;
    ps.v[i] = bd.velocity;
    ps.rho[i] = mat.density;
    ps.e[i] = 0.0;
    ps.body[i] = sd.body;
    ps.spacing[i] = std::sqrt(sd.dx * sd.dy);
    const double vol = sd.volume > 0.0 ? sd.volume : (axi ? 2.0 * M_PI * sd.x[0] : 1.0) * sd.dx * sd.dy;
    ps.m[i] = mat.density * vol;
  }

  // Boundary conditions: a clamped outer rim (particles within `width` of the outer radius).
  for (std::size_t b = 0; b < sc.bodies.size(); ++b)
    for (const auto& bc : sc.bodies[b].boundaries) {
      if (bc.type == "prescribed_velocity") {  // a grip: moves at its velocity whatever the forces
        const auto& g = bc.region;
        long held = 0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          const Vec2& x = ps.x[i];
          if (ps.body[i] == int(b) && x[0] >= g[0] && x[0] <= g[1] && x[1] >= g[2] && x[1] <= g[3]) {
            ps.fixed[i] = 1;
            ps.v[i] = bc.velocity;
            ++held;
          }
        }
        if (held == 0)
          throw SceneError(file + ": bodies[" + std::to_string(b) + "].boundary_conditions: expected a "
                           "prescribed_velocity region holding some of the body's particles, got none");
        continue;
      }
      if (bc.type != "clamped_rim") continue;
      const ShapeDesc& s = sc.bodies[b].shape;
      // Distance from the rim: axisymmetric, to the outer radius; plane strain, to either side.
      const auto [x0, x1] = across(s, sc.geometry);
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double x = ps.x[i][0];
        const double to_rim = axi ? x1 - x : std::min(x1 - x, x - x0);
        if (ps.body[i] == int(b) && to_rim < bc.width) {
          ps.fixed[i] = 1;
          ps.v[i] = Vec2(0, 0);
        }
      }
    }
  return ps;
}

}  // namespace csph
