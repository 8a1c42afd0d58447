# tests/render/: Catch2 v2 tests of the off-screen renderer (label `render`), run by ctest.
# Images are checked by pixel statistics, never by exact bytes.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage IOXML IOXMLParser)

add_executable(csph_render_tests
  test_main.cpp
  test_field_view.cpp
  test_figures.cpp
  test_frame_renderer.cpp
  test_frame_sink.cpp
  test_kill_restart.cpp
  test_plot.cpp
  test_png_encode.cpp
  test_plot_study.cpp
  test_rod_theory.cpp
  test_solver_vtp.cpp
  test_study.cpp
  test_tools.cpp
  test_vtp_reader.cpp)
# csph_solver: test_solver_vtp.cpp writes with the solver's own .vtp/.pvd writer and runs the
# csph executable (built first) on configs/rod_impact.json.
target_link_libraries(csph_render_tests PRIVATE csph_render csph_solver ${VTK_LIBRARIES})
target_include_directories(csph_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(csph_render_tests PRIVATE CSPH_EXECUTABLE="$<TARGET_FILE:csph>"
                                                     CSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(csph_render_tests csph)

add_test(NAME csph_render_tests COMMAND csph_render_tests)
# The timeout guards a hang, not speed: alone the render tests take about 9 s on two cores, but
# on a VM whose cores are busy with other runs they took over 300 s (measured 2026-12-22: Mesa's
# llvmpipe compiles its shaders at run time, and each mprotect of the compiled code then took about
# 7 ms, 3,923 of them in the revolved-view test alone).
set_tests_properties(csph_render_tests PROPERTIES LABELS render TIMEOUT 900)
