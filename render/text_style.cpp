// Text style: font choice (a TrueType file when available) and colour for VTK text.
#include "render/text_style.h"

#include <vtkTextProperty.h>

#include <filesystem>

namespace csph::render {

namespace {

constexpr const char* kDejaVuSans = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kDejaVuSansBold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// VTK's embedded Arial draws square brackets like parentheses, hence the preference.
const char* font_file(bool bold) {
  static const bool have = std::filesystem::exists(kDejaVuSans) && std::filesystem::exists(kDejaVuSansBold);
  return have ? (bold ? kDejaVuSansBold : kDejaVuSans) : nullptr;
}

}  // namespace

void style_text(vtkTextProperty* p, int size_px, bool bold) {
  if (const char* file = font_file(bold)) {
    p->SetFontFamily(VTK_FONT_FILE);
    p->SetFontFile(file);
    p->SetBold(false);
  } else {
    p->SetFontFamilyToArial();
    p->SetBold(bold);
  }
  p->SetFontSize(size_px);
  p->SetItalic(false);
  p->SetShadow(false);
  p->SetColor(0.0, 0.0, 0.0);
}

}  // namespace csph::render
