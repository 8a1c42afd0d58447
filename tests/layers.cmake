# The layers of the code point one way (docs/architecture, README "Layout"): a file may include
# its own layer's headers and those of the layers below, never above. From the bottom:
#
#   0 core/                      basic types, the geometry, threads
#   1 kernel/ material/ neighbor/  the kernels, the material laws, the neighbour search
#   2 physics/                   the SPH equations and the contact
#   3 io/                        files, snapshots, the JSON text reader, checkpoints
#   4 scene/                     the scene's description, its parser, its builders
#   5 sim/                       the simulation
#   6 run/                       the run loop, checks, studies' analysis
#   7 perf/ render/              bench-only code; the off-screen renderer (run/ only through
#                                run/for_render.h, the header meant for it)
#   8 app/                       the command line
#
# Usage: cmake -DSRC=<source dir> -P tests/layers.cmake (the default suite's test "layers").
set(rank_core 0)
set(rank_kernel 1)
set(rank_material 1)
set(rank_neighbor 1)
set(rank_physics 2)
set(rank_io 3)
set(rank_scene 4)
set(rank_sim 5)
set(rank_run 6)
set(rank_perf 7)
set(rank_render 7)
set(rank_app 8)

file(GLOB_RECURSE files RELATIVE ${SRC} ${SRC}/src/*.h ${SRC}/src/*.cpp ${SRC}/render/*.h ${SRC}/render/*.cpp)
set(bad "")
set(checked 0)
foreach(f ${files})
  if(f MATCHES "^src/([a-z_]+)/")
    set(layer ${CMAKE_MATCH_1})
  elseif(f MATCHES "^render/")
    set(layer render)
  else()
    continue()
  endif()
  if(NOT DEFINED rank_${layer})
    string(APPEND bad "  ${f}: its directory ${layer}/ has no layer (tests/layers.cmake)\n")
    continue()
  endif()
  file(STRINGS ${SRC}/${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_]+/")
  foreach(line ${includes})
    string(REGEX MATCH "\"([a-z_]+)/([^\"]+)\"" m "${line}")
    set(to ${CMAKE_MATCH_1})
    set(header ${CMAKE_MATCH_1}/${CMAKE_MATCH_2})
    math(EXPR checked "${checked} + 1")
    if(NOT DEFINED rank_${to})
      string(APPEND bad "  ${f}: includes ${header}, of no layer\n")
    elseif(rank_${to} GREATER rank_${layer})
      string(APPEND bad "  ${f} (${layer}/, layer ${rank_${layer}}) includes ${header} (${to}/, layer ${rank_${to}})\n")
    elseif(layer STREQUAL "render" AND to STREQUAL "run" AND NOT header STREQUAL "run/for_render.h")
      string(APPEND bad "  ${f}: render/ includes ${header}; render/ takes run/ only through run/for_render.h\n")
    endif()
  endforeach()
endforeach()
if(checked LESS 100)
  message(FATAL_ERROR "layers: only ${checked} project includes found under ${SRC}: wrong SRC?")
endif()
if(bad)
  message(FATAL_ERROR "layers: includes that point up (tests/layers.cmake lists the layers):\n${bad}")
endif()
message(STATUS "layers: ${checked} includes, every one to its own layer or one below")
