// Colour maps: viridis table, cool-warm through VTK's diverging colour space, flag colours.
#include "render/colormap.h"

#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>

#include <algorithm>
#include <cmath>

namespace csph::render {

namespace {

// matplotlib's viridis sampled at t = 0, 0.1, …, 1 (van der Walt & Smith, 2015; CC0).
constexpr std::array<Rgb, 11> kViridis{{{0.267004, 0.004874, 0.329415},
                                        {0.282623, 0.140926, 0.457517},
                                        {0.253935, 0.265254, 0.529983},
                                        {0.206756, 0.371758, 0.553117},
                                        {0.163625, 0.471133, 0.558148},
                                        {0.127568, 0.566949, 0.550556},
                                        {0.134692, 0.658636, 0.517649},
                                        {0.266941, 0.748751, 0.440573},
                                        {0.477504, 0.821444, 0.318195},
                                        {0.741388, 0.873449, 0.149561},
                                        {0.993248, 0.906157, 0.143936}}};

// End points of Moreland's cool-warm map ("Diverging Color Maps for Scientific
// Visualization", 2009); VTK's diverging colour space interpolates through grey.
constexpr Rgb kCool{0.230, 0.299, 0.754};
constexpr Rgb kWarm{0.706, 0.016, 0.150};

}  // namespace

Rgb viridis(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double s = t * (kViridis.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), kViridis.size() - 2);
  const double f = s - static_cast<double>(i);
  Rgb c;
  for (int k = 0; k < 3; ++k) c[k] = (1 - f) * kViridis[i][k] + f * kViridis[i + 1][k];
  return c;
}

ColorMap choose_color_map(double lo, double hi, bool is_flag) {
  if (is_flag) return ColorMap::flag;
  return lo < 0.0 && hi > 0.0 ? ColorMap::cool_warm : ColorMap::viridis;
}

void fill_lookup_table(vtkLookupTable* lut, ColorMap map, double lo, double hi) {
  if (!(hi > lo)) hi = lo + (lo == 0.0 ? 1.0 : std::abs(lo) * 1e-6);
  lut->SetRange(lo, hi);
  lut->SetBelowRangeColor(0, 0, 0, 1);
  lut->SetAboveRangeColor(0, 0, 0, 1);
  lut->UseBelowRangeColorOff();
  lut->UseAboveRangeColorOff();
  if (map == ColorMap::flag) {
    lut->SetNumberOfTableValues(2);
    lut->SetTableValue(0, kIntactColor[0], kIntactColor[1], kIntactColor[2], 1.0);
    lut->SetTableValue(1, kFailedColor[0], kFailedColor[1], kFailedColor[2], 1.0);
    lut->Modified();
    return;
  }
  constexpr int n = 256;
  lut->SetNumberOfTableValues(n);
  if (map == ColorMap::viridis) {
    for (int i = 0; i < n; ++i) {
      const Rgb c = viridis(i / double(n - 1));
      lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
  } else {
    vtkNew<vtkColorTransferFunction> ctf;
    ctf->SetColorSpaceToDiverging();
    ctf->AddRGBPoint(lo, kCool[0], kCool[1], kCool[2]);
    ctf->AddRGBPoint(0.0, 0.865, 0.865, 0.865);
    ctf->AddRGBPoint(hi, kWarm[0], kWarm[1], kWarm[2]);
    for (int i = 0; i < n; ++i) {
      double c[3];
      ctf->GetColor(lo + (hi - lo) * (i + 0.5) / n, c);
      lut->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
  }
  lut->Modified();
}

}  // namespace csph::render
