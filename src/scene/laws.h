// From the scene's description (scene.h: the parser's validated strings) to the typed options
// the solver's laws read: each choice decided here, once, as the run is built.
#pragma once

#include "physics/contact_options.h"
#include "scene/scene.h"

namespace csph {

// The contact's setup: the formulation and its sub-options as enums (contact.* of the scene).
ContactSetup contact_setup(const SceneDesc& scene);

}  // namespace csph
