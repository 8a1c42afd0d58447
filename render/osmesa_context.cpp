// OsmesaContext: creation, buffer management and binding of an OSMesa context (the only
// translation unit that sees GL/osmesa.h).
#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>
#include <vector>

extern "C" int csph_glx_shim_anchor(void);

// LeakSanitizer (CSPH_SANITIZE builds) reads its default suppressions from this hook. Mesa's
// OSMesa keeps a small record per context and buffer (about 200 bytes) for the life of the
// process, which LSan would report at exit of every program that rendered; the suppression
// covers allocations made inside libOSMesa only. Without a sanitizer the hook is never called.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace csph::render {

struct OsmesaContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, 8 bits a channel, bottom row first
  int width = 0;
  int height = 0;
  bool buffer_bound = false;  // the current buffer has been handed to Mesa
};

OsmesaContext::OsmesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  // The GLX shim must be linked into every program that uses this context: GLEW resolves
  // all GL entry points through it. Calling its anchor keeps the linker from dropping it.
  if (csph_glx_shim_anchor() != 1) throw std::logic_error("GLX shim missing");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         2,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesaCreateContextAttribs failed (core profile 3.2 requested)");
  resize(width, height);
}

OsmesaContext::~OsmesaContext() {
  if (is_current()) release_current();
  OSMesaDestroyContext(impl_->ctx);
}

void OsmesaContext::resize(int width, int height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("OSMesa buffer size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  if (width == impl_->width && height == impl_->height) return;
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  impl_->buffer_bound = false;
}

bool OsmesaContext::make_current() {
  if (impl_->buffer_bound && is_current()) return true;
  const bool ok = OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width,
                                    impl_->height) == GL_TRUE;
  impl_->buffer_bound = ok;
  return ok;
}

bool OsmesaContext::is_current() const { return OSMesaGetCurrentContext() == impl_->ctx; }

void OsmesaContext::release_current() { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

}  // namespace csph::render
