# csph tests (Catch2 v2). Labels: "unit" (operators, laws), "case" (whole scenes at CI size),
# "render" (off-screen frames), "cli" (the command line, hostile run directories, two writers),
# "replay" (the fuzz corpora without the fuzzer), "long" (opt-in physics runs: ctest -L long).
# Known gaps (docs/known_gaps.md) are [long][known_gap][!mayfail]: the default suite holds no
# test that cannot fail (the test no_mayfail, tests/no_mayfail.cmake, fails on one).
find_package(Catch2 REQUIRED)
find_package(GSL REQUIRED)

file(GLOB CSPH_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cpp)
add_executable(csph_unit_tests main.cpp ${CSPH_UNIT_TESTS})
target_link_libraries(csph_unit_tests PRIVATE csph_solver csph_perf Catch2::Catch2 GSL::gsl)
target_include_directories(csph_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(csph_unit_tests PRIVATE CSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # bench_test: configs/

file(GLOB CSPH_CASE_TESTS CONFIGURE_DEPENDS cases/*.cpp)
add_executable(csph_case_tests main.cpp ${CSPH_CASE_TESTS})
target_link_libraries(csph_case_tests PRIVATE csph_solver Catch2::Catch2)
target_include_directories(csph_case_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(csph_case_tests PRIVATE CSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                   CSPH_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                                   CSPH_EXECUTABLE="$<TARGET_FILE:csph>")
add_dependencies(csph_case_tests csph)  # stability_test.cpp runs the executable

add_test(NAME unit COMMAND csph_unit_tests "~[long]")
set_tests_properties(unit PROPERTIES LABELS "unit")
add_test(NAME unit_long COMMAND csph_unit_tests "[long]")
set_tests_properties(unit_long PROPERTIES LABELS "long" DISABLED $<NOT:$<BOOL:${CSPH_LONG_TESTS}>>)
add_test(NAME cases COMMAND csph_case_tests "~[long]")
set_tests_properties(cases PROPERTIES LABELS "case")
add_test(NAME cases_long COMMAND csph_case_tests "[long]")
set_tests_properties(cases_long PROPERTIES LABELS "long" DISABLED $<NOT:$<BOOL:${CSPH_LONG_TESTS}>>)

# The layers point one way: no include from a lower layer to a higher one (tests/layers.cmake).
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
set_tests_properties(layers PROPERTIES LABELS "unit")

# The default suite holds no [!mayfail] test (known gaps are [long]; docs/known_gaps.md).
add_test(NAME no_mayfail COMMAND ${CMAKE_COMMAND} "-DBINARIES=$<TARGET_FILE:csph_unit_tests>;$<TARGET_FILE:csph_case_tests>"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/no_mayfail.cmake)
set_tests_properties(no_mayfail PROPERTIES LABELS "case")  # not "unit": the sanitizer pass builds no case tests

# The validation matrix at its quick size (docs/accuracy.md): every case under every preset
# completes, and the default preset is healthy in every case (tests/validate_quick.sh).
add_test(NAME validate_quick COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/validate_quick.sh $<TARGET_FILE:csph>
         ${CMAKE_CURRENT_BINARY_DIR}/validate_quick ${PROJECT_SOURCE_DIR}/configs/validation/matrix.json)
set_tests_properties(validate_quick PROPERTIES LABELS "case" TIMEOUT 1800)

# A user's own impact through csph study (tests/cli/user_scene.cmake): warned of its input, D ≤ 1,
# a convergence verdict for its residual velocity.
add_test(NAME user_scene COMMAND ${CMAKE_COMMAND} -DCSPH=$<TARGET_FILE:csph> -DSRC=${PROJECT_SOURCE_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/user_scene -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/user_scene.cmake)
set_tests_properties(user_scene PROPERTIES LABELS "case" TIMEOUT 900)

# The command line: bad input is refused with exit code 2 and a message naming file and key.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -DCSPH=$<TARGET_FILE:csph> -DSRC=${PROJECT_SOURCE_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_work -DRENDER=${CSPH_RENDER} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_tests.cmake)
set_tests_properties(cli PROPERTIES LABELS "cli")

if(CSPH_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

# The fuzz corpora replayed without the fuzzer (label "replay", seconds): every seed and every
# input a campaign found (tests/fuzz/corpus/<target>/) through the fuzz target's own code, built
# by the ordinary compiler; a regression crashes or traps. The run-directory target reads
# frames with VTK, so it is replayed only with the renderer.
set(CSPH_REPLAY_TARGETS scene checkpoint csv profile pvd run_dir)
foreach(t ${CSPH_REPLAY_TARGETS})
  set(extra)
  if(t STREQUAL "run_dir" AND CSPH_RENDER)
    set(extra ${PROJECT_SOURCE_DIR}/render/vtp_reader.cpp)
  endif()
  add_executable(csph_replay_${t} fuzz/replay_main.cpp fuzz/fuzz_${t}.cpp ${extra})
  target_link_libraries(csph_replay_${t} PRIVATE csph_solver)
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${t})
  if(t STREQUAL "scene")
    list(APPEND dirs ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
  endif()
  add_test(NAME replay_${t} COMMAND csph_replay_${t} ${dirs})
  set_tests_properties(replay_${t} PROPERTIES LABELS replay TIMEOUT 120)
endforeach()
if(CSPH_RENDER)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
  target_include_directories(csph_replay_run_dir PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(csph_replay_run_dir PRIVATE CSPH_FUZZ_VTK=1)
  target_link_libraries(csph_replay_run_dir PRIVATE ${VTK_LIBRARIES})
endif()
# DIR/paraview.py run by ParaView's pvpython (skipped, saying so, without one: ParaView is not a
# build dependency; set CSPH_PVPYTHON or put pvpython on PATH).
add_test(NAME paraview COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview_test.sh $<TARGET_FILE:csph>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview_work)
set_tests_properties(paraview PROPERTIES LABELS "paraview" SKIP_RETURN_CODE 77 TIMEOUT 300)
