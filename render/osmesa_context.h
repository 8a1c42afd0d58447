// OsmesaContext: an off-screen Mesa (llvmpipe) OpenGL context that owns its colour buffer.
//
// This header deliberately exposes no GL or OSMesa type: GL/osmesa.h is included only by
// osmesa_context.cpp, away from the GLEW headers that VTK's OpenGL classes pull in.
#pragma once

#include <memory>

namespace csph::render {

class OsmesaContext {
 public:
  // Creates a core-profile 3.2+ context (RGBA, 24 depth bits, 8 stencil bits) and a
  // width × height colour buffer. Throws std::runtime_error if Mesa refuses.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Gives the context a buffer of the new size (takes effect at the next make_current).
  void resize(int width, int height);
  // Binds the context and its buffer to the calling thread; false if Mesa refuses.
  bool make_current();
  // True if this context is the calling thread's current one.
  bool is_current() const;
  // Unbinds whatever OSMesa context is current on the calling thread.
  static void release_current();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace csph::render
