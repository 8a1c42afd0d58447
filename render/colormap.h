// Colour maps: perceptually uniform viridis for one-signed fields, Moreland's cool-warm
// (neutral at zero) for fields that change sign, and a two-colour map for flags.
#pragma once

#include <array>

#include <vtkSmartPointer.h>

class vtkLookupTable;

namespace csph::render {

enum class ColorMap { viridis, cool_warm, flag };

using Rgb = std::array<double, 3>;

// The map to use for a displayed range: cool-warm if it straddles zero, else viridis.
ColorMap choose_color_map(double lo, double hi, bool is_flag);

// Fills `lut` (256 entries, or 2 for flags) for the range [lo, hi]. The cool-warm map puts
// its neutral grey at value 0, so a lopsided range keeps zero neutral.
void fill_lookup_table(vtkLookupTable* lut, ColorMap map, double lo, double hi);

// Viridis at t in [0, 1] (linear between 11 samples of matplotlib's table).
Rgb viridis(double t);

// Colour of intact (0) and failed (1) particles in the flag map.
inline constexpr Rgb kIntactColor{0.70, 0.76, 0.84};
inline constexpr Rgb kFailedColor{0.80, 0.10, 0.10};

}  // namespace csph::render
