// FrameRenderer: VTK pipeline for particle frames and side-by-side figures (discs drawn as
// point-Gaussian imposters with a hard-edged splat shader, parallel projection, 2D overlays).
#include "render/frame_renderer.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageMapper3D.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRotationalExtrusionFilter.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include "io/files.h"
#include "render/colormap.h"
#include "render/offscreen_window.h"
#include "render/outline.h"
#include "render/text_style.h"

namespace csph::render {

namespace {

// Fragment code for a hard-edged disc of radius 1 (in units of the splat scale).
constexpr const char* kDiscShader =
    "//VTK::Color::Impl\n"
    "  if (dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy) > 1.0) { discard; }\n";

// Fragment code for an open circle: a dark ring around a white disc (failed particles).
constexpr const char* kRingShader =
    "//VTK::Color::Impl\n"
    "  float csphDist = length(offsetVCVSOutput.xy);\n"
    "  if (csphDist > 1.0) { discard; }\n"
    "  ambientColor = csphDist > 0.55 ? vec3(0.08, 0.08, 0.08) : vec3(1.0, 1.0, 1.0);\n"
    "  diffuseColor = vec3(0.0);\n";

// Discs are drawn with a diameter of √2 × spacing: on a square lattice that closes the gaps
// between neighbours, so a body reads as a continuum rather than a dot pattern.
constexpr double kDiscDiameterPerSpacing = 1.41421356;
// Failed particles are never drawn smaller than this (pixels), so they stay visible.
constexpr double kMinFailedDiameterPx = 8.0;

// Depths of the world-space layers (camera on +z looking down -z).
constexpr double kAxisZ = -0.01;
constexpr double kFailedZ = 0.001;
constexpr double kProfileZ = 0.01;

// Text anchored in viewport pixels.
void place_text(vtkTextActor* t, double x, double y) {
  t->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  t->GetPositionCoordinate()->SetValue(x, y);
}

// Largest 1, 2 or 5 × 10^k not above `target` (target > 0).
double nice_length(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

std::string format_mm(double mm) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g mm", mm);
  return buf;
}

std::string format_time_us(double t_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.2f \xC2\xB5s", t_s * 1e6);
  return buf;
}

// Discs of one style (coloured by scalar, or open circles), fed from plain arrays.
struct DiscLayer {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> coords;
  vtkNew<vtkFloatArray> radius;
  vtkNew<vtkFloatArray> value;
  vtkNew<vtkPointGaussianMapper> mapper;
  vtkNew<vtkActor> actor;
  std::size_t count = 0;

  void init(const char* shader, vtkLookupTable* lut) {
    coords->SetNumberOfComponents(3);
    points->SetData(coords);
    poly->SetPoints(points);
    radius->SetName("radius");
    poly->GetPointData()->AddArray(radius);
    mapper->SetInputData(poly);
    mapper->SetScaleArray("radius");
    mapper->SetScaleFactor(1.0);
    mapper->SetSplatShaderCode(shader);
    mapper->SetTriangleScale(1.0);
    mapper->SetEmissive(0);
    if (lut) {
      value->SetName("value");
      poly->GetPointData()->SetScalars(value);
      mapper->SetLookupTable(lut);
      mapper->UseLookupTableScalarRangeOn();
      mapper->SetScalarModeToUsePointData();
      mapper->SetColorModeToMapScalars();
      mapper->ScalarVisibilityOn();
    } else {
      mapper->ScalarVisibilityOff();
    }
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    actor->GetProperty()->SetSpecular(0.0);
    actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  }

  void resize(std::size_t n) {
    count = n;
    coords->SetNumberOfTuples(static_cast<vtkIdType>(n));
    radius->SetNumberOfTuples(static_cast<vtkIdType>(n));
    if (poly->GetPointData()->GetScalars()) value->SetNumberOfTuples(static_cast<vtkIdType>(n));
  }

  void set(std::size_t i, double x, double y, double z, double r, double v) {
    float* c = coords->GetPointer(3 * static_cast<vtkIdType>(i));
    c[0] = static_cast<float>(x);
    c[1] = static_cast<float>(y);
    c[2] = static_cast<float>(z);
    radius->SetValue(static_cast<vtkIdType>(i), static_cast<float>(r));
    if (poly->GetPointData()->GetScalars()) value->SetValue(static_cast<vtkIdType>(i), static_cast<float>(v));
  }

  void commit() {
    coords->Modified();
    radius->Modified();
    value->Modified();
    points->Modified();
    poly->Modified();
    actor->SetVisibility(count > 0);
  }
};

// Polylines in the meridian plane at one depth and colour, optionally mirrored about x = 0.
struct LineLayer {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;

  void init(vtkRenderer* ren, const Rgb& colour, double width) {
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOff();
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    ren->AddActor(actor);
  }

  void set(const std::vector<std::vector<std::array<double, 2>>>& lines_in, bool mirror, double z) {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    for (const auto& line : lines_in) {
      if (line.size() < 2) continue;
      for (int side = 0; side < (mirror ? 2 : 1); ++side) {
        lines->InsertNextCell(static_cast<int>(line.size()));
        for (const auto& p : line) lines->InsertCellPoint(pts->InsertNextPoint(side == 0 ? p[0] : -p[0], p[1], z));
      }
    }
    poly->SetPoints(pts);
    poly->SetLines(lines);
    actor->SetVisibility(lines->GetNumberOfCells() > 0);
  }
};

// Simulated outlines drawn over panels and photographs: a colour in neither colour map, wide and
// under the (black) profile, so that both show where they coincide.
constexpr Rgb kOutlineColor{0.85, 0.0, 0.85};
constexpr double kOutlineWidth = 4.5;
constexpr double kOutlineZ = 0.008;

// Parallel camera showing `view` inside a panel of pw × ph pixels, leaving `top` and
// `bottom` pixels for annotations. Returns the scale in metres per pixel.
double set_camera(vtkRenderer* ren, const Region& view, int pw, int ph, int top, int bottom) {
  const int usable_h = std::max(1, ph - top - bottom);
  const double w = std::max(view[1] - view[0], 1e-12);
  const double h = std::max(view[3] - view[2], 1e-12);
  const double mpp = std::max(w / std::max(1, pw), h / usable_h);
  const double cx = 0.5 * (view[0] + view[1]);
  const double cy = 0.5 * (view[2] + view[3]) + 0.5 * (top - bottom) * mpp;
  vtkCamera* cam = ren->GetActiveCamera();
  cam->ParallelProjectionOn();
  cam->SetFocalPoint(cx, cy, 0.0);
  cam->SetPosition(cx, cy, 1.0);
  cam->SetViewUp(0.0, 1.0, 0.0);
  cam->SetParallelScale(0.5 * mpp * ph);
  cam->SetClippingRange(0.5, 1.5);
  return mpp;
}

// What every panel has: a renderer, a title at the top and a length scale bar.
struct PanelBase {
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkTextActor> label;
  vtkNew<vtkPolyData> scale_poly;
  vtkNew<vtkPolyDataMapper2D> scale_mapper;
  vtkNew<vtkActor2D> scale_actor;
  vtkNew<vtkTextActor> scale_text;
  vtkNew<vtkTextActor> time_text;  // simulated panels only

  PanelBase() {
    ren->SetBackground(1.0, 1.0, 1.0);
    ren->SetErase(false);  // the window's backdrop clears it (FrameRenderer::Impl)
    ren->AddActor2D(label);
    vtkNew<vtkCoordinate> viewport_coords;
    viewport_coords->SetCoordinateSystemToViewport();
    scale_mapper->SetTransformCoordinate(viewport_coords);
    scale_mapper->SetInputData(scale_poly);
    scale_actor->SetMapper(scale_mapper);
    scale_actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
    scale_actor->GetProperty()->SetLineWidth(2.0);
    ren->AddActor2D(scale_actor);
    ren->AddActor2D(scale_text);
    ren->AddActor2D(time_text);
    time_text->SetVisibility(false);
  }

  // The simulated time at the top left, below the title if there is one.
  void show_time(double t_s, bool titled, int ph, int font) {
    time_text->SetInput(format_time_us(t_s).c_str());
    style_text(time_text->GetTextProperty(), font, false);
    time_text->GetTextProperty()->SetVerticalJustificationToTop();
    place_text(time_text, 0.6 * font, ph - (titled ? 1.6 : 0.3) * font);
    time_text->SetVisibility(true);
  }

  // Title at the top centre, scale bar at the bottom left.
  void annotate(const std::string& title, int pw, int ph, int font, double mpp) {
    label->SetInput(title.c_str());
    style_text(label->GetTextProperty(), font, true);
    label->GetTextProperty()->SetJustificationToCentered();
    label->GetTextProperty()->SetVerticalJustificationToTop();
    place_text(label, 0.5 * pw, ph - 0.3 * font);
    label->SetVisibility(!title.empty());

    const double len_mm = nice_length(0.22 * pw * mpp * 1e3);
    const double len_px = len_mm * 1e-3 / mpp;
    const double x0 = 0.6 * font, y0 = 0.8 * font, tick = 0.35 * font;
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(x0, y0, 0);
    pts->InsertNextPoint(x0 + len_px, y0, 0);
    pts->InsertNextPoint(x0, y0 - tick, 0);
    pts->InsertNextPoint(x0, y0 + tick, 0);
    pts->InsertNextPoint(x0 + len_px, y0 - tick, 0);
    pts->InsertNextPoint(x0 + len_px, y0 + tick, 0);
    vtkNew<vtkCellArray> lines;
    for (vtkIdType k = 0; k < 6; k += 2) {
      const vtkIdType ids[2] = {k, k + 1};
      lines->InsertNextCell(2, ids);
    }
    scale_poly->SetPoints(pts);
    scale_poly->SetLines(lines);
    scale_text->SetInput(format_mm(len_mm).c_str());
    style_text(scale_text->GetTextProperty(), static_cast<int>(0.85 * font), false);
    scale_text->GetTextProperty()->SetJustificationToLeft();
    scale_text->GetTextProperty()->SetVerticalJustificationToBottom();
    place_text(scale_text, x0, y0 + 1.2 * tick);
  }
};

// A simulated panel: particles, mirrored copy, failed open circles, axis, profile, time.
struct ParticlePanel : PanelBase {
  DiscLayer intact;
  DiscLayer failed;
  vtkNew<vtkPolyData> axis_poly;
  vtkNew<vtkPolyDataMapper> axis_mapper;
  vtkNew<vtkActor> axis_actor;
  LineLayer profile;
  LineLayer outline;
  vtkNew<vtkTextActor> failed_text;

  explicit ParticlePanel(vtkLookupTable* lut) {
    intact.init(kDiscShader, lut);
    failed.init(kRingShader, nullptr);
    ren->AddActor(intact.actor);
    ren->AddActor(failed.actor);
    axis_mapper->SetInputData(axis_poly);
    axis_actor->SetMapper(axis_mapper);
    axis_actor->GetProperty()->LightingOff();
    axis_actor->GetProperty()->SetColor(0.55, 0.55, 0.55);
    axis_actor->GetProperty()->SetLineWidth(1.0);
    ren->AddActor(axis_actor);
    profile.init(ren, {0.0, 0.0, 0.0}, 2.5);
    outline.init(ren, kOutlineColor, kOutlineWidth);
    ren->AddActor2D(failed_text);
  }

  void update(const Panel& panel, const ScalarField& field, const FrameSpec& spec, double display_scale,
              int pw, int ph, int font) {
    const Snapshot& s = *panel.snapshot;
    const bool mirror = mirrored(s, spec);
    const double mpp =
        set_camera(ren, spec.view, pw, ph, static_cast<int>(2.6 * font), static_cast<int>(2.4 * font));
    const std::vector<char> mask = field.is_flag ? std::vector<char>(s.size(), 0) : failed_mask(s);
    const std::size_t n_failed = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
    const std::size_t copies = mirror ? 2 : 1;
    intact.resize((s.size() - n_failed) * copies);
    failed.resize(n_failed * copies);
    std::size_t ki = 0, kf = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d = i < s.spacing.size() ? s.spacing[i] : 0.0;
      const double r = 0.5 * kDiscDiameterPerSpacing * d;
      double v = field.values[i];
      if (field.is_flag)
        v = v > 0.5 ? 1.0 : 0.0;
      else
        v *= display_scale;
      for (std::size_t c = 0; c < copies; ++c) {
        const double x = c == 0 ? s.x[i] : -s.x[i];
        if (mask[i])
          failed.set(kf++, x, s.y[i], kFailedZ, std::max(r, 0.5 * kMinFailedDiameterPx * mpp), 0.0);
        else
          intact.set(ki++, x, s.y[i], 0.0, r, v);
      }
    }
    intact.commit();
    failed.commit();

    annotate(panel.label, pw, ph, font, mpp);
    update_axis(mirror, spec.view[2], spec.view[3]);
    profile.set({panel.profile}, mirror, kProfileZ);
    outline.set(panel.outlines, mirror, kOutlineZ);

    show_time(s.time_s, !panel.label.empty(), ph, font);

    if (n_failed > 0) {
      const std::string msg = "failed: " + std::to_string(n_failed) + " (open circles)";
      failed_text->SetInput(msg.c_str());
    }
    failed_text->SetVisibility(n_failed > 0);
    style_text(failed_text->GetTextProperty(), static_cast<int>(0.85 * font), false);
    failed_text->GetTextProperty()->SetJustificationToRight();
    place_text(failed_text, pw - 0.6 * font, 0.5 * font);
  }

  // A dashed line along the axis x = 0 over the viewed height, for mirrored frames.
  void update_axis(bool mirror, double y0, double y1) {
    axis_actor->SetVisibility(mirror);
    if (!mirror) return;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> lines;
    const double dash = (y1 - y0) / 60.0;
    for (double y = y0; y < y1; y += 2 * dash) {
      const vtkIdType a = pts->InsertNextPoint(0.0, y, kAxisZ);
      const vtkIdType b = pts->InsertNextPoint(0.0, std::min(y + dash, y1), kAxisZ);
      const vtkIdType ids[2] = {a, b};
      lines->InsertNextCell(2, ids);
    }
    axis_poly->SetPoints(pts);
    axis_poly->SetLines(lines);
  }

  std::vector<vtkProp*> raster_props() { return {intact.actor, failed.actor}; }
};

// A photograph at a given scale, centred in its panel.
struct PhotoView : PanelBase {
  vtkNew<vtkImageActor> image_actor;
  std::string loaded_path;
  vtkSmartPointer<vtkImageData> image;
  LineLayer outline;

  PhotoView() {
    ren->AddActor(image_actor);
    outline.init(ren, kOutlineColor, kOutlineWidth);
  }

  void update(const PhotoPanel& photo, const FrameSpec& spec, int pw, int ph, int font) {
    if (photo.path != loaded_path) {
      vtkNew<vtkImageReader2Factory> factory;
      vtkSmartPointer<vtkImageReader2> reader;
      reader.TakeReference(factory->CreateImageReader2(photo.path.c_str()));
      if (!reader) throw std::invalid_argument("cannot read image '" + photo.path + "'");
      reader->SetFileName(photo.path.c_str());
      // The header's size, before the pixels are allocated: at most 32768 pixels a side, and
      // (8 bytes a value, held twice) within the memory guard.
      reader->UpdateInformation();
      const int* ext = reader->GetDataExtent();
      const double w = double(ext[1]) - ext[0] + 1, h = double(ext[3]) - ext[2] + 1;
      const double values = w * h * std::max(1, reader->GetNumberOfScalarComponents());
      if (!(w >= 1 && h >= 1 && w <= 32768 && h <= 32768) || values * 16.0 > csph::memory_guard_bytes())
        throw std::invalid_argument("image '" + photo.path + "' claims " + std::to_string(long(w)) + "x" +
                                    std::to_string(long(h)) + " pixels: expected at most 32768 a side, "
                                    "within the memory guard");
      reader->Update();
      image = vtkSmartPointer<vtkImageData>::New();
      image->DeepCopy(reader->GetOutput());
      if (image->GetNumberOfPoints() == 0)
        throw std::invalid_argument("image '" + photo.path + "' is empty or unreadable");
      loaded_path = photo.path;
    }
    const int* dims = image->GetDimensions();
    const double s = photo.metres_per_pixel;
    const double mpp =
        set_camera(ren, spec.view, pw, ph, static_cast<int>(2.6 * font), static_cast<int>(2.4 * font));
    const double cx = 0.5 * (spec.view[0] + spec.view[1]);
    const double cy = 0.5 * (spec.view[2] + spec.view[3]);
    image->SetSpacing(s, s, 1.0);
    image->SetOrigin(cx - 0.5 * (dims[0] - 1) * s, cy - 0.5 * (dims[1] - 1) * s, -0.005);
    image_actor->GetMapper()->SetInputData(image);
    image_actor->InterpolateOn();
    outline.set(photo.outlines, photo.mirror, kOutlineZ);
    annotate(photo.label, pw, ph, font, mpp);
  }
};

// An axisymmetric snapshot revolved about its axis: each body's section (outline.h) swept by
// vtkRotationalExtrusionFilter over spec.revolve_deg degrees, capped with the section itself
// (the cut-away faces carry the field), shaded by a light kit and seen obliquely into the cut.
struct RevolvedPanel : PanelBase {
  struct Body {
    vtkNew<vtkRotationalExtrusionFilter> sweep;
    vtkNew<vtkPolyDataNormals> normals;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;
  };
  std::vector<std::unique_ptr<Body>> bodies;
  vtkLookupTable* lut;

  explicit RevolvedPanel(vtkLookupTable* lut_in) : lut(lut_in) {
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(0.85);
    lights->AddLightsToRenderer(ren);
    scale_actor->SetVisibility(false);  // a perspective view has no single scale
    scale_text->SetVisibility(false);
  }

  void update(const Panel& panel, const ScalarField& field, const FrameSpec& spec, double display_scale,
              int pw, int ph, int font) {
    const Snapshot& s = *panel.snapshot;
    std::vector<double> values(field.values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      values[i] = field.is_flag ? (field.values[i] > 0.5 ? 1.0 : 0.0) : field.values[i] * display_scale;
    int nbodies = 0;
    for (int b : s.body) nbodies = std::max(nbodies, b + 1);
    while (static_cast<int>(bodies.size()) < nbodies) {
      auto b = std::make_unique<Body>();
      b->sweep->SetRotationAxis(0.0, 1.0, 0.0);  // the meridian plane's y is the axis
      b->sweep->CappingOn();
      b->normals->SetInputConnection(b->sweep->GetOutputPort());
      b->normals->SetFeatureAngle(60.0);  // the cut edges stay sharp, the grid's steps are smoothed
      b->normals->SplittingOn();
      b->mapper->SetInputConnection(b->normals->GetOutputPort());
      b->mapper->SetLookupTable(lut);
      b->mapper->UseLookupTableScalarRangeOn();
      b->mapper->SetScalarModeToUsePointData();
      b->mapper->ScalarVisibilityOn();
      b->mapper->InterpolateScalarsBeforeMappingOn();
      b->actor->SetMapper(b->mapper);
      b->actor->GetProperty()->SetAmbient(0.35);
      b->actor->GetProperty()->SetDiffuse(0.75);
      b->actor->GetProperty()->SetSpecular(0.15);
      b->actor->GetProperty()->SetSpecularPower(20.0);
      ren->AddActor(b->actor);
      bodies.push_back(std::move(b));
    }
    for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
      Body& body = *bodies[b];
      const auto section = b < nbodies ? body_section(s, values, b, spec.view) : vtkSmartPointer<vtkPolyData>::New();
      body.sweep->SetInputData(section);
      body.sweep->SetAngle(spec.revolve_deg);
      body.sweep->SetResolution(std::max(8, static_cast<int>(std::lround(spec.revolve_deg / 5.0))));
      body.actor->SetVisibility(section->GetNumberOfPolys() > 0);
    }
    // Looking into the missing wedge (the sweep turns +x towards -z), from above its middle.
    const double miss = (spec.revolve_deg + 0.5 * (360.0 - spec.revolve_deg)) * M_PI / 180.0;
    const double dx = std::cos(miss), dz = -std::sin(miss);
    const double r = std::max(std::abs(spec.view[0]), std::abs(spec.view[1]));
    const double cy = 0.5 * (spec.view[2] + spec.view[3]);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->ParallelProjectionOff();
    cam->SetViewAngle(30.0);
    cam->SetFocalPoint(0.0, cy, 0.0);
    // 22° above the horizontal: the section faces and the dish's depth both show.
    cam->SetPosition(dx * r * 4.0, cy + r * 4.0 * std::tan(22.0 * M_PI / 180.0), dz * r * 4.0);
    cam->SetViewUp(0.0, 1.0, 0.0);
    ren->ResetCamera();
    cam->Zoom(1.5);
    ren->ResetCameraClippingRange();

    annotate(panel.label, pw, ph, font, 1.0);
    show_time(s.time_s, !panel.label.empty(), ph, font);
  }

  std::vector<vtkProp*> raster_props() {
    std::vector<vtkProp*> out;
    for (auto& b : bodies) out.push_back(b->actor);
    return out;
  }
};

}  // namespace

Region frame_region(const Snapshot& snap, bool mirror, double margin) {
  return with_margin(particle_bounds(snap, mirror), margin);
}

bool mirrored(const Snapshot& snap, const FrameSpec& spec) {
  return spec.mirror_axis && snap.geometry == Geometry::axisymmetric;
}

// A colour bar in a strip of its own, one per field a renderer draws: the frames of a run
// alternate between fields, and a bar restyled at every frame would rebuild its labels (FreeType)
// and textures every time (about a seventh of a frame's time).
struct ColourBar {
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkScalarBarActor> actor;
  vtkNew<vtkLookupTable> lut;          // a copy of the panels' table, taken when it changes
  vtkNew<vtkDoubleArray> tick_values;  // labels at round numbers
  std::string styled;                  // what the bar was last styled for

  ColourBar() {
    ren->SetBackground(1.0, 1.0, 1.0);
    ren->SetErase(false);  // the window's backdrop clears it (FrameRenderer::Impl)
    actor->SetLookupTable(lut);
    actor->SetOrientationToVertical();
    actor->SetNumberOfLabels(5);
    actor->SetLabelFormat("%.4g");
    actor->UnconstrainedFontSizeOn();
    actor->SetDrawFrame(false);
    actor->SetDrawBackground(false);
    actor->SetTextPositionToSucceedScalarBar();
    actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    ren->AddActor2D(actor);
  }

  // The bar for `table` (the panels' colour table) with its title split before the unit
  // ("pressure" over "[MPa]") and its font shrunk until the longer line fits the strip;
  // nothing is touched when nothing changed since the last frame this bar drew.
  void style(vtkLookupTable* table, const std::string& title, bool is_flag, int bar_w, int font, int h) {
    const double* range = table->GetRange();
    char key[96];
    std::snprintf(key, sizeof key, "|%d|%d|%d|%d|%.17g|%.17g|%lld", is_flag ? 1 : 0, bar_w, font, h, range[0],
                  range[1], static_cast<long long>(table->GetNumberOfTableValues()));
    const std::string signature = title + key;
    if (signature == styled) return;
    styled = signature;
    lut->DeepCopy(table);

    std::string text = title;
    const auto bracket = text.rfind(" [");
    if (bracket != std::string::npos) text[bracket] = '\n';
    std::size_t longest = 0;
    for (std::size_t start = 0; start <= text.size();) {
      const auto end = std::min(text.find('\n', start), text.size());
      longest = std::max(longest, end - start);
      start = end + 1;
    }
    const int title_font = std::max(
        9, std::min(font, static_cast<int>(0.9 * bar_w / (0.62 * std::max<std::size_t>(longest, 1)))));
    actor->SetTitle(text.c_str());
    style_text(actor->GetTitleTextProperty(), title_font, false);
    actor->GetTitleTextProperty()->SetJustificationToCentered();
    // Tick labels (and flag annotations) shrunk to fit beside the bar: about 0.55 of the strip.
    const std::vector<double> ticks = nice_ticks(range[0], range[1]);
    std::size_t label_chars = is_flag ? 6 : 1;  // "intact", "failed"
    for (double t : ticks) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4g", t);
      label_chars = std::max(label_chars, std::strlen(buf));
    }
    const int label_font = std::max(
        9, std::min(static_cast<int>(0.85 * font), static_cast<int>(0.55 * bar_w / (0.62 * label_chars))));
    style_text(actor->GetLabelTextProperty(), label_font, false);
    style_text(actor->GetAnnotationTextProperty(), label_font, false);
    actor->GetPositionCoordinate()->SetValue(0.10, 0.08);
    actor->SetPosition2(0.85, 0.82);
    actor->SetBarRatio(std::min(0.45, 0.22 * 150.0 / std::max(bar_w, 1)));
    actor->SetMaximumWidthInPixels(bar_w);
    actor->SetMaximumHeightInPixels(h);
    actor->SetDrawAnnotations(is_flag);
    actor->SetDrawTickLabels(!is_flag);
    tick_values->Reset();
    for (double t : ticks) tick_values->InsertNextValue(t);
    tick_values->Modified();
    actor->SetCustomLabels(tick_values);
    actor->SetUseCustomLabels(!is_flag && tick_values->GetNumberOfTuples() >= 2);
    actor->Modified();
  }
};

struct FrameRenderer::Impl {
  OffscreenWindow window;
  vtkNew<vtkLookupTable> lut;
  std::vector<std::unique_ptr<ParticlePanel>> panels;
  std::vector<std::unique_ptr<RevolvedPanel>> revolved;
  std::unique_ptr<PhotoView> photo;
  bool last_revolved = false;
  // The colour bars by field, in the order first drawn; all stay in the window (taking a
  // renderer out of it frees its textures), only the frame's own one is drawn.
  std::vector<std::pair<std::string, std::unique_ptr<ColourBar>>> bars;
  std::vector<vtkRenderer*> attached;  // renderers currently in the window, in order
  // One white renderer over the whole window, drawn first, that clears it: the panels and bars
  // do not clear their own viewports. A clear of a part of the window is drawn pixel by pixel
  // (a quad) by Mesa, a clear of all of it is not; so one full clear instead of one a viewport.
  vtkNew<vtkRenderer> backdrop;

  explicit Impl(int w, int h) : window(w, h) {
    backdrop->SetBackground(1.0, 1.0, 1.0);
    backdrop->SetViewport(0.0, 0.0, 1.0, 1.0);
    backdrop->InteractiveOff();
  }

  ColourBar& bar_for(const std::string& field) {
    for (auto& [name, bar] : bars)
      if (name == field) return *bar;
    bars.emplace_back(field, std::make_unique<ColourBar>());
    return *bars.back().second;
  }

  // Puts exactly `wanted` into the window (cheap when nothing changes).
  void attach(const std::vector<vtkRenderer*>& wanted) {
    if (wanted == attached) return;
    vtkRenderWindow* w = window.vtk_window();
    for (vtkRenderer* r : attached) w->RemoveRenderer(r);
    for (vtkRenderer* r : wanted) w->AddRenderer(r);
    attached = wanted;
  }

  void draw(const std::vector<Panel>& in, const FrameSpec& spec, const std::optional<PhotoPanel>& photo_panel,
            const std::string& png_path) {
    if (in.empty() && !photo_panel) throw std::invalid_argument("a figure needs a panel");
    std::vector<ScalarField> fields;
    for (const Panel& p : in) {
      if (!p.snapshot) throw std::invalid_argument("panel without a snapshot");
      auto f = select_field(*p.snapshot, spec.field);
      if (!f) throw std::invalid_argument("snapshot has no field '" + base_field_name(spec.field) + "'");
      fields.push_back(std::move(*f));
    }
    const bool is_flag = !fields.empty() && fields.front().is_flag;
    const DisplayUnit du = display_unit(fields.empty() ? "" : fields.front().unit);
    const double lo = is_flag ? 0.0 : spec.range.first * du.scale;
    const double hi = is_flag ? 1.0 : spec.range.second * du.scale;
    fill_lookup_table(lut, choose_color_map(lo, hi, is_flag), lo, hi);
    lut->ResetAnnotations();
    lut->SetIndexedLookup(is_flag);
    if (is_flag) {
      lut->SetAnnotation(vtkVariant(0.0), "intact");
      lut->SetAnnotation(vtkVariant(1.0), "failed");
    }

    const int W = window.width(), H = window.height();
    const std::size_t n = in.size() + (photo_panel ? 1 : 0);
    const int cols = spec.columns > 0 ? std::min<int>(spec.columns, static_cast<int>(n)) : static_cast<int>(n);
    const int rows = static_cast<int>((n + cols - 1) / cols);
    const int ph = H / rows;
    // Text scales with the panel height, but a tall narrow frame (a portrait of a slender rod)
    // must not get letters too big for its width.
    const int font = std::max(11, static_cast<int>(std::lround(std::min<double>(ph, 1.2 * W) / 34.0)));
    const int bar_w = std::clamp(static_cast<int>(std::lround(0.13 * W)), 110, 260);
    const int pw = (W - bar_w) / cols;
    // Panel k's viewport: column k % cols, rows from the top.
    auto place = [&](vtkRenderer* ren, std::size_t k) {
      const int c = static_cast<int>(k) % cols, r = static_cast<int>(k) / cols;
      ren->SetViewport(double(c * pw) / W, double((rows - 1 - r) * ph) / H, double((c + 1) * pw) / W,
                       double((rows - r) * ph) / H);
    };
    if (spec.revolved)
      for (const Panel& p : in)
        if (p.snapshot->geometry != Geometry::axisymmetric)
          throw std::invalid_argument("a revolved view needs an axisymmetric run (this one is plane strain)");

    std::vector<vtkRenderer*> wanted{backdrop};
    std::vector<vtkProp*> raster;
    // Simulated panel i of either kind: created on first use, placed, drawn.
    auto draw_panel = [&](auto& pool, std::size_t i) {
      using Kind = typename std::decay_t<decltype(pool)>::value_type::element_type;
      while (pool.size() <= i) pool.push_back(std::make_unique<Kind>(lut));
      Kind& p = *pool[i];
      place(p.ren, i);
      p.update(in[i], fields[i], spec, du.scale, pw, ph, font);
      wanted.push_back(p.ren);
      for (vtkProp* a : p.raster_props()) raster.push_back(a);
    };
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (spec.revolved)
        draw_panel(revolved, i);
      else
        draw_panel(panels, i);
    }
    if (photo_panel) {
      if (!photo) photo = std::make_unique<PhotoView>();
      place(photo->ren, in.size());
      photo->update(*photo_panel, spec, pw, ph, font);
      wanted.push_back(photo->ren);
      raster.push_back(photo->image_actor);
    }
    ColourBar& bar = bar_for(spec.field);
    bar.ren->SetViewport(double(W - bar_w) / W, 0.0, 1.0, 1.0);
    bar.style(lut, fields.empty() ? spec.field : fields.front().title, is_flag, bar_w, font, H);
    for (auto& [name, b] : bars) b->ren->SetDraw(b.get() == &bar && !fields.empty());
    for (auto& [name, b] : bars) wanted.push_back(b->ren);
    attach(wanted);
    last_revolved = spec.revolved;
    if (png_path.empty())
      window.render_discarded();
    else
      window.render_to_file(png_path, raster);
  }
};

FrameRenderer::FrameRenderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}

FrameRenderer::~FrameRenderer() = default;

void FrameRenderer::set_size(int width, int height) { impl_->window.set_size(width, height); }
void FrameRenderer::set_png_level(int level) { impl_->window.set_png_level(level); }
int FrameRenderer::width() const { return impl_->window.width(); }
int FrameRenderer::height() const { return impl_->window.height(); }

void FrameRenderer::render(const Snapshot& snap, const FrameSpec& spec, const std::string& png_path,
                           const std::string& label) {
  if (png_path.empty()) throw std::invalid_argument("FrameRenderer::render: no file to write");
  impl_->draw({Panel{&snap, label, {}, {}}}, spec, std::nullopt, png_path);
}

void FrameRenderer::warm_up(const Snapshot& snap, const FrameSpec& spec) {
  impl_->draw({Panel{&snap, "", {}, {}}}, spec, std::nullopt, "");
}

void FrameRenderer::render_panels(const std::vector<Panel>& panels, const FrameSpec& spec,
                                  const std::optional<PhotoPanel>& photo, const std::string& png_path) {
  if (png_path.empty()) throw std::invalid_argument("FrameRenderer::render_panels: no file to write");
  impl_->draw(panels, spec, photo, png_path);
}

std::array<double, 2> FrameRenderer::world_to_pixel(std::size_t panel, double x, double y, double z) const {
  const bool rev = impl_->last_revolved;
  if (panel >= (rev ? impl_->revolved.size() : impl_->panels.size()))
    throw std::out_of_range("no panel " + std::to_string(panel));
  vtkRenderer* ren = rev ? impl_->revolved[panel]->ren.GetPointer() : impl_->panels[panel]->ren.GetPointer();
  ren->SetWorldPoint(x, y, z, 1.0);
  ren->WorldToDisplay();
  const double* d = ren->GetDisplayPoint();
  return {d[0], d[1]};
}

}  // namespace csph::render
