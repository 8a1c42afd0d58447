#include "scene/laws.h"

#include <stdexcept>
#include <string>

namespace csph {

namespace {

// The parser (scene.cpp) has refused anything else: a miss here is a bug, not bad input.
[[noreturn]] void unknown(const char* key, const std::string& value) {
  throw std::logic_error(std::string("contact_setup: ") + key + " \"" + value + "\" passed the scene parser");
}

}  // namespace

ContactSetup contact_setup(const SceneDesc& scene) {
  const ContactDesc& c = scene.contact;
  ContactSetup s;
  s.geometry = scene.geometry;
  s.h = scene.h;
  s.kernel_cutoff = scene.kernel_cutoff;
  ContactOptions& o = s.options;
  if (c.formulation == "paper") o.formulation = ContactFormulation::paper;
  else if (c.formulation == "signed_gap") o.formulation = ContactFormulation::signed_gap;
  else if (c.formulation == "colour_potential") o.formulation = ContactFormulation::colour_potential;
  else unknown("contact.formulation", c.formulation);
  if (c.boundary_search == "near") o.boundary_search = BoundarySearch::near;
  else if (c.boundary_search == "all") o.boundary_search = BoundarySearch::all;
  else unknown("contact.boundary_search", c.boundary_search);
  if (c.stiffness_coefficient == "youngs") o.stiffness = StiffnessCoefficient::youngs;
  else if (c.stiffness_coefficient == "p_wave") o.stiffness = StiffnessCoefficient::p_wave;
  else if (c.stiffness_coefficient == "none") o.stiffness = StiffnessCoefficient::none;
  else unknown("contact.stiffness_coefficient", c.stiffness_coefficient);
  if (c.colour_volume == "smaller") o.colour_volume = ColourVolume::smaller;
  else if (c.colour_volume == "mass_density") o.colour_volume = ColourVolume::mass_density;
  else if (c.colour_volume == "spacing_squared") o.colour_volume = ColourVolume::spacing_squared;
  else unknown("contact.colour_volume", c.colour_volume);
  if (c.damping == "paper") o.damping = ContactDamping::paper;
  else if (c.damping == "approach_only") o.damping = ContactDamping::approach_only;
  else unknown("contact.damping", c.damping);
  if (c.debris == "boundary") o.debris = DebrisContact::boundary;
  else if (c.debris == "colour") o.debris = DebrisContact::colour;
  else unknown("contact.debris", c.debris);
  o.boundary_threshold = c.boundary_threshold;
  o.critical_angle_deg = c.critical_angle_deg;
  o.penalty_scale = c.penalty_scale;
  o.friction = c.friction;
  return s;
}

}  // namespace csph
