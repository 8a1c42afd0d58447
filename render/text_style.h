// Text style shared by frames, figures and plots: black DejaVu Sans (Debian's
// fonts-dejavu-core) when installed, else VTK's embedded Arial, at a size in pixels.
#pragma once

class vtkTextProperty;

namespace csph::render {

void style_text(vtkTextProperty* property, int size_px, bool bold = false);

}  // namespace csph::render
