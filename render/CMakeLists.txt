# render/: off-screen VTK 9.1 rendering through OSMesa — PNG frames, comparison figures,
# history plots and the `csph render|compare|plot` commands. Needs no X display.
#
# Debian 12's VTK has no OSMesa or EGL window of its own, so csph_render draws with a
# vtkGenericOpenGLRenderWindow over an OSMesa context it creates (osmesa_context.cpp), and
# carries a GLX shim (glx_shim.cpp) that lets GLEW find the GL entry points in libOSMesa.
# See /work/shared/docs/rendering.md for why each step is needed.

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2 ChartsCore
  IOImage IOXML ImagingCore
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling IOExportGL2PS RenderingGL2PSOpenGL2)
find_path(CSPH_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(CSPH_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)  # png_encode.cpp: libpng (Debian libpng-dev)
if(NOT TARGET nlohmann_json::nlohmann_json)
  find_package(nlohmann_json 3.10 REQUIRED)
endif()
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 REQUIRED)
endif()

add_library(csph_render STATIC
  colormap.cpp
  commands.cpp
  compare.cpp
  field_view.cpp
  frame_renderer.cpp
  frame_sink.cpp
  glx_shim.cpp
  offscreen_window.cpp
  osmesa_context.cpp
  outline.cpp
  png_encode.cpp
  plot.cpp
  rerender.cpp
  text_style.cpp
  vtp_reader.cpp)

# `#include "render/commands.h"` (repo root) and `#include "io/snapshot.h"` (src/, as the
# solver sees it) both work for csph_render and everything that links it.
target_include_directories(csph_render PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_include_directories(csph_render PRIVATE ${CSPH_OSMESA_INCLUDE_DIR})

# libOSMesa is a direct dependency (osmesa_context.cpp really calls it, so --as-needed keeps
# it): the dynamic linker then binds VTK's direct gl* calls to Mesa before glvnd's
# libOpenGL. Never link OpenGL::GL / libGL here.
# csph_solver: the run-directory readers (io/run_files.h: pvd, scene.json, CSV, .vtp header),
# shared with `csph run --restart` and fuzzed without VTK.
target_link_libraries(csph_render
  PUBLIC csph_solver CLI11::CLI11 ${CSPH_OSMESA_LIBRARY}
  PRIVATE ${VTK_LIBRARIES} nlohmann_json::nlohmann_json Threads::Threads PNG::PNG ZLIB::ZLIB)

# The GLX shim's functions must be in the executable's dynamic symbol table so that
# libGLEW binds to them instead of libGLX's stubs.
target_link_options(csph_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")

# Registers VTK's object factories (OpenGL2 overrides, FreeType text, context 2D).
vtk_module_autoinit(TARGETS csph_render MODULES ${VTK_LIBRARIES})

# Benchmark (not a test): ms/frame and peak memory at 1280×720 for 10,000 particles.
add_executable(csph_render_bench render_bench.cpp)
target_link_libraries(csph_render_bench PRIVATE csph_render)
