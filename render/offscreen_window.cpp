// OffscreenWindow: vtkGenericOpenGLRenderWindow over an OSMesa context, plus an atomic PNG
// writer. Set-up follows /work/shared/docs/rendering.md (VTK 9.1 without X, EGL or OSMesa
// support of its own).
#include "render/offscreen_window.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "render/osmesa_context.h"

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

}  // namespace

struct OffscreenWindow::Impl {
  std::unique_ptr<OsmesaContext> context;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current_cb;
  vtkNew<vtkCallbackCommand> is_current_cb;
  vtkNew<vtkWindowToImageFilter> grabber;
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
  impl_->make_current_cb->SetCallback(&on_make_current);
  impl_->make_current_cb->SetClientData(impl_->context.get());
  impl_->is_current_cb->SetCallback(&on_is_current);
  impl_->is_current_cb->SetClientData(impl_->context.get());
  w->AddObserver(vtkCommand::WindowMakeCurrentEvent, impl_->make_current_cb);
  w->AddObserver(vtkCommand::WindowIsCurrentEvent, impl_->is_current_cb);

  impl_->grabber->SetInput(w);
  impl_->grabber->SetInputBufferTypeToRGB();
  impl_->grabber->ReadFrontBufferOff();
}

OffscreenWindow::~OffscreenWindow() {
  // Free VTK's GL resources while the context still exists and is current.
  impl_->context->make_current();
  impl_->grabber->SetInput(nullptr);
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

void OffscreenWindow::render_to_png(const std::string& png_path) {
  if (!impl_->context->make_current()) throw std::runtime_error("OSMesaMakeCurrent failed");
  impl_->window->Render();
  impl_->grabber->Modified();
  impl_->grabber->Update();
  write_png_atomically(impl_->grabber->GetOutput(), png_path);
}

void write_png_atomically(vtkImageData* image, const std::string& png_path, int compression) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path target(png_path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A hidden name (leading dot) that no "<field>_%05d.png" pattern matches.
  std::string tmp_name(1, '.');
  tmp_name += target.filename().string();
  tmp_name += ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const fs::path tmp = dir / tmp_name;
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetCompressionLevel(compression);
  writer->SetFileName(tmp.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !fs::exists(tmp)) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write PNG " + tmp.string());
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename a PNG into " + png_path + ": " + ec.message());
  }
}

}  // namespace csph::render
