// Helpers for the renderer's tests: synthetic snapshots and runs, temporary directories, PNG
// pixel access (images are judged by pixel statistics only).
#pragma once

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "io/snapshot.h"

namespace csph::render::test {

namespace fs = std::filesystem;

// Rendering must never need an X display.
inline void no_display() { unsetenv("DISPLAY"); }

// Removes the tests' directories when the test program ends, unless CSPH_KEEP_TEST_OUTPUT
// is set (to look at the images).
struct TempDirs {
  std::vector<fs::path> paths;
  ~TempDirs() {
    if (std::getenv("CSPH_KEEP_TEST_OUTPUT")) return;
    std::error_code ec;
    for (const auto& p : paths) fs::remove_all(p, ec);
  }
};
inline TempDirs temp_dirs;

// A fresh, empty directory under the system's temporary directory.
inline fs::path temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const fs::path p = fs::temp_directory_path() / ("csph_render_test_" + std::to_string(::getpid()) + "_" +
                                                  tag + "_" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  temp_dirs.paths.push_back(p);
  return p;
}

// An RGB image read back from a PNG; at(x, y) counts rows from the bottom, as VTK does.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<unsigned char> data;

  const unsigned char* at(int x, int y) const {
    return &data[(static_cast<std::size_t>(y) * width + x) * channels];
  }
};

inline Image read_png(const fs::path& path) {
  if (!fs::exists(path)) throw std::runtime_error("no PNG at " + path.string());
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* img = reader->GetOutput();
  Image out;
  const int* dims = img->GetDimensions();
  out.width = dims[0];
  out.height = dims[1];
  out.channels = img->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  out.data.assign(p, p + static_cast<std::size_t>(out.width) * out.height * out.channels);
  return out;
}

// White background (anti-aliased text edges excepted).
inline bool is_background(const unsigned char* p) { return p[0] > 245 && p[1] > 245 && p[2] > 245; }
// Clearly chromatic: a colour-map colour, not black, white or grey.
inline bool is_coloured(const unsigned char* p) {
  return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40;
}
inline bool is_dark(const unsigned char* p) { return std::max({p[0], p[1], p[2]}) < 70; }

// Share of pixels in [x0, x1) × [y0, y1) (clipped to the image) for which pred holds.
template <class Pred>
double share(const Image& img, int x0, int x1, int y0, int y1, Pred pred) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width);
  y1 = std::min(y1, img.height);
  long hit = 0, all = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      ++all;
      hit += pred(img.at(x, y)) ? 1 : 0;
    }
  return all ? double(hit) / all : 0.0;
}

// Number of distinct RGB colours in a region.
inline std::size_t distinct_colours(const Image& img, int x0, int x1, int y0, int y1) {
  std::vector<unsigned> seen;
  for (int y = std::max(y0, 0); y < std::min(y1, img.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, img.width); ++x) {
      const unsigned char* p = img.at(x, y);
      seen.push_back((unsigned(p[0]) << 16) | (unsigned(p[1]) << 8) | p[2]);
    }
  std::sort(seen.begin(), seen.end());
  return static_cast<std::size_t>(std::unique(seen.begin(), seen.end()) - seen.begin());
}

// A rectangle [x0, x1] × [y0, y1] (m) of particles on a square lattice of spacing d, with
// pressure linear in y from p_low to p_high, velocity (0, 10 m/s, 0), failed = 0, body 0.
inline Snapshot rectangle(Geometry g, double x0, double x1, double y0, double y1, double d,
                          double p_low = -1e8, double p_high = 3e8) {
  Snapshot s;
  s.geometry = g;
  s.time_s = 2.5e-6;
  s.body_names = {"block"};
  SnapshotField p{"pressure", "Pa", 1, {}, {}};
  SnapshotField v{"velocity", "m/s", 3, {}, {}};
  SnapshotField f{"failed", "", 1, {}, {}};
  const int nx = static_cast<int>(std::lround((x1 - x0) / d)),
            ny = static_cast<int>(std::lround((y1 - y0) / d));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = x0 + (i + 0.5) * d, y = y0 + (j + 0.5) * d;
      s.x.push_back(x);
      s.y.push_back(y);
      s.spacing.push_back(d);
      s.body.push_back(0);
      p.data.push_back(p_low + (p_high - p_low) * (y - y0) / (y1 - y0));
      v.data.insert(v.data.end(), {0.0, 10.0, 0.0});
      f.data.push_back(0.0);
    }
  s.fields = {p, v, f};
  return s;
}

// Writes a snapshot as the solver does: VTK XML PolyData, points (x, y, 0), one point array a
// field plus `spacing` and `body`, and optionally the geometry as field data.
inline void write_vtp(const fs::path& path, const Snapshot& s, bool geometry_field_data) {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> pts;
  for (std::size_t i = 0; i < s.size(); ++i) pts->InsertNextPoint(s.x[i], s.y[i], 0.0);
  poly->SetPoints(pts);
  vtkNew<vtkIntArray> body;
  body->SetName("body");
  for (int b : s.body) body->InsertNextValue(b);
  poly->GetPointData()->AddArray(body);
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("spacing");
  for (double d : s.spacing) spacing->InsertNextValue(d);
  poly->GetPointData()->AddArray(spacing);
  for (const auto& f : s.fields) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(f.name.c_str());
    a->SetNumberOfComponents(f.components);
    for (std::size_t c = 0; c < f.component_names.size(); ++c)
      a->SetComponentName(static_cast<vtkIdType>(c), f.component_names[c].c_str());
    a->SetNumberOfTuples(static_cast<vtkIdType>(s.size()));
    for (std::size_t k = 0; k < f.data.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), f.data[k]);
    poly->GetPointData()->AddArray(a);
  }
  if (geometry_field_data) {
    vtkNew<vtkStringArray> g;
    g->SetName("geometry");
    g->InsertNextValue(to_string(s.geometry));
    poly->GetFieldData()->AddArray(g);
  }
  fs::create_directories(path.parent_path());
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(poly);
  w->SetDataModeToBinary();
  if (w->Write() != 1) throw std::runtime_error("cannot write " + path.string());
}

// A run directory: vtp/frame_NNNNN.vtp per snapshot, frames.pvd, and scene.json if given.
inline void write_run(const fs::path& dir, const std::vector<Snapshot>& frames,
                      const std::optional<std::string>& scene_json, bool geometry_field_data = true) {
  std::ofstream pvd(dir / "frames.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[48];
    std::snprintf(name, sizeof name, "vtp/frame_%05zu.vtp", k);
    write_vtp(dir / name, frames[k], geometry_field_data);
    pvd << "    <DataSet timestep=\"" << frames[k].time_s << "\" group=\"\" part=\"0\" file=\"" << name
        << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  if (scene_json) std::ofstream(dir / "scene.json") << *scene_json;
}

}  // namespace csph::render::test
