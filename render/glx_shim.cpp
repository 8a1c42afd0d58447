// GLX shim: answers GLEW's GLX queries from OSMesa so that glewInit works without an X server.
//
// Debian's GLEW is the GLX flavour: it fetches every GL entry point through
// glXGetProcAddressARB, whose glvnd stubs return nothing useful without a current GLX
// context. These definitions live in the executable (they are exported to the dynamic symbol
// table by render/CMakeLists.txt) and so take precedence over libGLX's for GLEW.
#include <GL/osmesa.h>

#include <cstring>

namespace {

// A non-null stand-in for an X Display*, never dereferenced by GLEW.
int dummy_display_storage = 0;

void* dummy_current_display() { return &dummy_display_storage; }

OSMESAproc lookup(const char* name) {
  if (name && std::strcmp(name, "glXGetCurrentDisplay") == 0)
    return reinterpret_cast<OSMESAproc>(&dummy_current_display);
  return OSMesaGetProcAddress(name);
}

}  // namespace

extern "C" {

// Referenced by OsmesaContext so that the linker always keeps this object file.
int csph_glx_shim_anchor(void) { return 1; }

__attribute__((visibility("default"))) OSMESAproc glXGetProcAddressARB(const unsigned char* name) {
  return lookup(reinterpret_cast<const char*>(name));
}

__attribute__((visibility("default"))) OSMESAproc glXGetProcAddress(const unsigned char* name) {
  return lookup(reinterpret_cast<const char*>(name));
}

__attribute__((visibility("default"))) int glXQueryVersion(void* /*display*/, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}

__attribute__((visibility("default"))) const char* glXGetClientString(void* /*display*/, int /*name*/) {
  return "";
}

}  // extern "C"
