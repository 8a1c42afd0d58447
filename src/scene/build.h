// Builders: lay out the particles of each body from its shape, resolution.h and resolution.nph.
#pragma once

#include "core/particles.h"
#include "scene/scene.h"

namespace csph {

// Rough number of particles a scene will have, from the shapes' areas (before allocating).
double estimate_particle_count(const SceneDesc& scene);

// Lays out every body on a lattice of spacing d0 = h/nph (rectangles are fitted exactly:
// spacing adjusted per direction so the body has its exact size and mass), sets masses by
// resolution.mass, initial velocities and densities. Throws SceneError for an empty body,
// overlapping bodies or a scene too large for this machine's memory.
ParticleSet build_particles(const SceneDesc& scene);

// Is the point inside the shape (the meridian-plane region it occupies), by at least `inset`?
bool inside_shape(const ShapeDesc& s, Geometry g, const Vec2& pt, double inset = 0.0);

}  // namespace csph
