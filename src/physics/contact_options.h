// The contact's options as the contact reads them: typed, decided once when the run is built
// (scene/laws.cpp contact_setup turns the scene's contact block, validated strings, into this),
// so that no loop of the contact compares a string. docs/scene.md lists each key; docs/method.md
// the equations they choose between.
#pragma once

#include "core/geometry.h"

namespace csph {

enum class ContactFormulation { paper, signed_gap, colour_potential };  // contact.formulation
enum class BoundarySearch { near, all };                        // contact.boundary_search
enum class StiffnessCoefficient { youngs, p_wave, none };       // contact.stiffness_coefficient
enum class ColourVolume { smaller, mass_density, spacing_squared };  // contact.colour_volume
enum class ContactDamping { paper, approach_only };            // contact.damping
enum class DebrisContact { boundary, colour };                  // contact.debris

struct ContactOptions {
  ContactFormulation formulation = ContactFormulation::signed_gap;
  BoundarySearch boundary_search = BoundarySearch::near;
  double boundary_threshold = 0.99;  // s_b: a colour sum below it marks a boundary particle
  double critical_angle_deg = 70.0;  // θc of Eq. 22
  StiffnessCoefficient stiffness = StiffnessCoefficient::p_wave;
  ColourVolume colour_volume = ColourVolume::smaller;
  double penalty_scale = 1.0;  // multiplies both terms of Eq. 16
  ContactDamping damping = ContactDamping::paper;
  double friction = 0.0;  // Coulomb μ between bodies
  DebrisContact debris = DebrisContact::boundary;
};

// What the contact needs of the run besides its own options.
struct ContactSetup {
  Geometry geometry = Geometry::axisymmetric;
  double h = 0.0;              // smoothing length, m
  double kernel_cutoff = 2.0;  // the ring kernel's cut-off, in h (the paper formulation's weight)
  ContactOptions options;
};

}  // namespace csph
