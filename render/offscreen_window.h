// OffscreenWindow: a VTK render window drawn by OSMesa, never on screen, saved as PNG.
#pragma once

#include <memory>
#include <string>
#include <vector>

class vtkRenderWindow;
class vtkProp;

namespace csph::render {

class OsmesaContext;

class OffscreenWindow {
 public:
  // Creates the OSMesa context and a vtkGenericOpenGLRenderWindow bound to it. Needs no X
  // display. Use it from one thread only (the one that created it).
  OffscreenWindow(int width, int height);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  void set_size(int width, int height);
  int width() const { return width_; }
  // zlib's level for render_to_png's PNG encoder (png_encode.h): 1 for the frames of a run, 2
  // by default, for figures (with its Z_RLE strategy the levels 1–9 give the same bytes and time).
  void set_png_level(int level) { png_level_ = level; }
  int height() const { return height_; }

  // The VTK window: add renderers to it. Owned by this object.
  vtkRenderWindow* vtk_window();

  // Renders the window's renderers and writes the image to `png_path`, through a temporary
  // file in the same directory renamed into place (a reader never sees a half-written PNG).
  // Throws std::runtime_error on failure.
  void render_to_png(const std::string& png_path);
  // The work of render_to_png without its file: rendered, read back and encoded, then dropped.
  // A warm-up: the first frame's framebuffers, shaders and buffers are made (and their memory
  // faulted in) before a frame is waited for.
  void render_discarded();

  // Renders to `path` by its extension: .pdf, .svg, .eps or .ps as
  // vector graphics through VTK's GL2PS exporter (text stays text, lines stay lines), with
  // the props in `raster` (particles, lit surfaces, photographs) embedded as one raster
  // image under the vector layer. Written to a temporary name and renamed into place. Any
  // other path is written as a PNG (render_to_png). Throws std::runtime_error on failure.
  void render_to_file(const std::string& path, const std::vector<vtkProp*>& raster = {});

 private:
  // Renders the window and reads it back (RGBA, bottom row first) into a buffer kept from frame
  // to frame; nullptr if the read-back failed.
  const unsigned char* render_and_read_back();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_;
  int height_;
  int png_level_ = 2;
};

// Writes `height` rows of `width` pixels of `in_channels` bytes, the bottom row first, as a PNG
// of their first `out_channels` to `png_path` atomically (csph::AtomicFile, under a hidden
// temporary name that no frame pattern matches; throws csph::IoError, a std::runtime_error). `compression` is zlib's level 0–9; low levels are much faster for large frames.
void write_png_atomically(const unsigned char* pixels, int width, int height, int in_channels, int out_channels,
                          const std::string& png_path, int compression = 2);

}  // namespace csph::render
