# tests/fuzz/: libFuzzer target for the scene reader (opt-in: -DCSPH_FUZZ=ON, clang only).
# `ctest -L fuzz` runs it for CSPH_FUZZ_SECONDS from the seed corpus of configs/ and the
# refused scenes of tests/cli/bad/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CSPH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CSPH_FUZZ_SECONDS 60 CACHE STRING "How long `ctest -L fuzz` fuzzes the scene reader")
add_executable(csph_fuzz_scene fuzz_scene.cpp)
target_compile_options(csph_fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(csph_fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(csph_fuzz_scene PRIVATE csph_solver)

set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz_scene_corpus COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus})
add_test(NAME fuzz_scene
         COMMAND csph_fuzz_scene -max_total_time=${CSPH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                 -max_len=65536 ${corpus} ${PROJECT_SOURCE_DIR}/configs ${PROJECT_SOURCE_DIR}/tests/cli/bad)
set_tests_properties(fuzz_scene_corpus PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_corpus)
set_tests_properties(fuzz_scene PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_corpus
                                           TIMEOUT 600)
