// OffscreenWindow: vtkGenericOpenGLRenderWindow over an OSMesa context, plus an atomic PNG
// writer. Set-up follows /work/shared/docs/rendering.md (VTK 9.1 without X, EGL or OSMesa
// support of its own).
#include "render/offscreen_window.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGL2PSExporter.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "io/files.h"
#include "render/osmesa_context.h"
#include "render/png_encode.h"

namespace csph::render {

namespace {

// VTK asks the owner of a generic window to make its context current ...
void on_make_current(vtkObject*, unsigned long, void* client, void*) {
  static_cast<OsmesaContext*>(client)->make_current();
}

// ... and whether it is current (the answer goes into the bool behind call_data).
void on_is_current(vtkObject*, unsigned long, void* client, void* call_data) {
  *static_cast<bool*>(call_data) = static_cast<OsmesaContext*>(client)->is_current();
}

// The lower-case extension of a path, without its dot ("" if none).
std::string extension_of(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  if (!e.empty()) e.erase(0, 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// A hidden temporary name (leading dot) next to `target`, that no frame pattern matches.
std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) of "." + std::string.
  std::string name(1, '.');
  name += target.filename().string();
  name += ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  return dir / name;
}

void rename_into_place(const std::filesystem::path& tmp, const std::string& target, const char* what) {
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(std::string("cannot rename a ") + what + " into " + target + ": " + ec.message());
  }
}

}  // namespace

struct OffscreenWindow::Impl {
  std::unique_ptr<OsmesaContext> context;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current_cb;
  vtkNew<vtkCallbackCommand> is_current_cb;
  vtkNew<vtkUnsignedCharArray> pixels;  // the last frame read back, RGBA, bottom row first
};

OffscreenWindow::OffscreenWindow(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  impl_->context = std::make_unique<OsmesaContext>(width, height);
  if (!impl_->context->make_current()) throw std::runtime_error("OSMesaMakeCurrent failed");

  auto& w = impl_->window;
  w = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  w->SetSize(width, height);
  w->SetOffScreenRendering(1);
  w->SetMultiSamples(0);
  w->SetReadyForRendering(true);
  w->SetIsDirect(1);
  w->SetSupportsOpenGL(1);
  w->SetIsCurrent(true);
  w->SetMapped(1);
  // VTK draws into a framebuffer of its own and, with SwapBuffers on, copies it (colour and
  // depth) to a display framebuffer and on to the context's at every frame. A PNG is read back
  // from VTK's own framebuffer (GetRGBACharPixelData, back buffer), so the copies are skipped:
  // a fifth of a frame's time on llvmpipe. The vector export, which reads the display buffers,
  // turns them on for its frame (render_to_file).
  w->SetSwapBuffers(0);
  impl_->make_current_cb->SetCallback(&on_make_current);
  impl_->make_current_cb->SetClientData(impl_->context.get());
  impl_->is_current_cb->SetCallback(&on_is_current);
  impl_->is_current_cb->SetClientData(impl_->context.get());
  w->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current_cb);
  w->AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current_cb);
}

OffscreenWindow::~OffscreenWindow() {
  // Free VTK's GL resources while the context still exists and is current.
  impl_->context->make_current();
  impl_->window->Finalize();
  impl_->window->GetRenderers()->RemoveAllItems();
  impl_->window = nullptr;
}

void OffscreenWindow::set_size(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  impl_->context->resize(width, height);
  impl_->context->make_current();
  impl_->window->SetSize(width, height);
}

vtkRenderWindow* OffscreenWindow::vtk_window() { return impl_->window; }

const unsigned char* OffscreenWindow::render_and_read_back() {
  if (!impl_->context->make_current()) throw std::runtime_error("OSMesaMakeCurrent failed");
  impl_->window->Render();
  // Straight from the window's back buffer into a buffer kept from frame to frame, as RGBA:
  // Mesa copies it as it is, where RGB would be converted pixel by pixel (and
  // vtkWindowToImageFilter would copy the frame once more, into a fresh image).
  vtkUnsignedCharArray* px = impl_->pixels;
  if (impl_->window->GetRGBACharPixelData(0, 0, width_ - 1, height_ - 1, 0, px, 0) == VTK_ERROR ||
      px->GetNumberOfValues() != vtkIdType(width_) * height_ * 4)
    return nullptr;
  return px->GetPointer(0);
}

void OffscreenWindow::render_to_png(const std::string& png_path) {
  const unsigned char* px = render_and_read_back();
  if (!px) throw std::runtime_error("cannot read the rendered frame back for " + png_path);
  write_png_atomically(px, width_, height_, 4, 3, png_path, png_level_);
}

void OffscreenWindow::render_discarded() {
  const unsigned char* px = render_and_read_back();
  if (!px) throw std::runtime_error("cannot read a rendered frame back");
  encode_png(px, width_, height_, 4, 3, true, png_level_, [](const unsigned char*, std::size_t) {});
}

void OffscreenWindow::render_to_file(const std::string& path, const std::vector<vtkProp*>& raster) {
  namespace fs = std::filesystem;
  const std::string ext = extension_of(path);
  if (ext != "pdf" && ext != "svg" && ext != "eps" && ext != "ps") return render_to_png(path);
  vtkNew<vtkGL2PSExporter> exporter;
  if (ext == "pdf") exporter->SetFileFormatToPDF();
  else if (ext == "svg") exporter->SetFileFormatToSVG();
  else if (ext == "eps") exporter->SetFileFormatToEPS();
  else exporter->SetFileFormatToPS();
  if (!impl_->context->make_current()) throw std::runtime_error("OSMesaMakeCurrent failed");
  struct SwapOnce {
    vtkRenderWindow* w;
    ~SwapOnce() { w->SetSwapBuffers(0); }
  } swap_once{impl_->window};
  impl_->window->SetSwapBuffers(1);
  impl_->window->Render();
  // The exporter appends the format's extension to its prefix.
  const fs::path tmp = temporary_beside(path);
  const fs::path written = fs::path(tmp.string() + "." + ext);
  exporter->SetRenderWindow(impl_->window);
  exporter->SetFilePrefix(tmp.c_str());
  exporter->CompressOff();  // plain text streams: the labels can be found (and diffed) in the file
  exporter->TextAsPathOff();
  exporter->SetSortToSimple();
  exporter->SilentOn();
  if (!raster.empty()) {
    exporter->Write3DPropsAsRasterImageOn();
    // Every 3D prop not in `raster` (lines: axis, profiles, outlines) stays vector graphics.
    vtkNew<vtkPropCollection> vector_props;
    auto* renderers = impl_->window->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* ren = renderers->GetNextItem()) {
      vtkPropCollection* props = ren->GetViewProps();
      props->InitTraversal();
      while (vtkProp* p = props->GetNextProp())
        if (p->IsA("vtkProp3D") && std::find(raster.begin(), raster.end(), p) == raster.end())
          vector_props->AddItem(p);
    }
    exporter->SetRasterExclusions(vector_props);
  }
  exporter->Write();
  std::error_code ec;
  if (!fs::exists(written) || fs::file_size(written, ec) == 0) {
    fs::remove(written, ec);
    throw std::runtime_error("cannot write " + path + " (the GL2PS export produced no file)");
  }
  rename_into_place(written, path, "figure");
  // The export leaves the window in its own state: render it once more for later PNGs.
  impl_->window->Render();
}

void write_png_atomically(const unsigned char* pixels, int width, int height, int in_channels, int out_channels,
                          const std::string& png_path, int compression) {
  // Not synced to the disk: a frame is cheap to render again, and an fsync would hold the render
  // thread (and with it the solver's yielded thread) on the disk.
  csph::AtomicFile f(png_path, false, temporary_beside(std::filesystem::path(png_path)).string());
  encode_png(pixels, width, height, in_channels, out_channels, true, compression,
             [&](const unsigned char* b, std::size_t n) { f.write(b, n); });
  f.commit();
}

}  // namespace csph::render
