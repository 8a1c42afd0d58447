// FrameRenderer: draws Snapshots off-screen (OSMesa) as coloured particle discs and writes PNGs.
//
// A frame shows one scalar (see field_view.h for field specs) with a colour bar titled
// "<field> [<unit>]", the simulated time in µs, a length scale bar in mm, failed particles as
// open circles, and an axisymmetric run mirrored about its axis. One renderer keeps one
// OSMesa context and VTK pipeline for all its frames; use it from one thread.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/snapshot.h"
#include "render/field_view.h"

namespace csph::render {

// What to draw, shared by all panels of a figure.
struct FrameSpec {
  std::string field;        // field spec: "pressure", "velocity.z", "stress", …
  Range range{0.0, 1.0};    // colour range in the field's SI unit
  Region view{};            // region of the (mirrored) meridian plane to show, m
  bool mirror_axis = true;  // draw axisymmetric snapshots as the full cross-section
  // Axisymmetric runs only: the bodies revolved about the axis over `revolve_deg` degrees
  // (a cut-away; the section faces carry the field), lit and seen obliquely, instead of the
  // meridian section. Only the part of the bodies within `view` is revolved.
  bool revolved = false;
  double revolve_deg = 270.0;
  int columns = 0;  // panels per row of a figure (rows below each other); 0: all in one row
};

// One simulated panel of a figure.
struct Panel {
  const Snapshot* snapshot = nullptr;
  std::string label;                           // run name drawn at the top, may be empty
  std::vector<std::array<double, 2>> profile;  // polyline overlay (x, y) in m, may be empty
  // Simulated outlines drawn over the panel in magenta (x, y) in m, mirrored like the particles.
  std::vector<std::vector<std::array<double, 2>>> outlines;
};

// A photograph shown as a panel at the same scale as the simulated ones.
struct PhotoPanel {
  std::string path;               // PNG or JPEG file
  double metres_per_pixel = 0.0;  // scale of the photograph
  std::string label = "experiment";
  std::vector<std::vector<std::array<double, 2>>> outlines;  // drawn over it, as on simulated panels
  bool mirror = false;                                       // outlines mirrored about x = 0
};

// Region to frame for a snapshot: its particles with `margin` (a fraction of the larger
// side) on every side; mirrored about the axis when the frame will be.
Region frame_region(const Snapshot& snap, bool mirror, double margin = 0.08);

// True if `spec.mirror_axis` applies to this snapshot (axisymmetric geometry).
bool mirrored(const Snapshot& snap, const FrameSpec& spec);

class FrameRenderer {
 public:
  // Creates the OSMesa context and the VTK pipeline; throws std::runtime_error on failure.
  FrameRenderer(int width, int height);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  void set_size(int width, int height);
  int width() const;
  int height() const;
  // The PNG encoder's level (OffscreenWindow::set_png_level).
  void set_png_level(int level);

  // Renders `spec.field` of `snap` to `png_path` (written atomically; a .pdf or .svg path is
  // written as vector graphics, see OffscreenWindow::render_to_file). Throws
  // std::invalid_argument if the snapshot lacks the field.
  void render(const Snapshot& snap, const FrameSpec& spec, const std::string& png_path,
              const std::string& label = "");

  // Renders `spec.field` of `snap` as render() does, but writes nothing: a warm-up, so that the
  // first frame of a run does not pay for the context's framebuffers, VTK's shaders and the
  // first touch of their memory (about a quarter of a second at 1280×720 on llvmpipe).
  void warm_up(const Snapshot& snap, const FrameSpec& spec);
  // Renders panels side by side (same scale, same colour range, one colour bar), with an
  // optional photograph as the last panel; `spec.columns` panels a row.
  void render_panels(const std::vector<Panel>& panels, const FrameSpec& spec,
                     const std::optional<PhotoPanel>& photo, const std::string& png_path);

  // Where the point (x, y, z), in m, fell in the last image of simulated panel `panel`:
  // {column, row} in pixels, rows counted from the bottom (VTK's image order). Section views
  // draw the meridian plane at z = 0; revolved views sweep (r, z_axial) from (r, y, 0) about y.
  std::array<double, 2> world_to_pixel(std::size_t panel, double x, double y, double z = 0.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csph::render
