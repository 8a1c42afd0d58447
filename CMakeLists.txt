cmake_minimum_required(VERSION 3.20)
project(csph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CSPH_RENDER "Build the off-screen VTK/OSMesa renderer" ON)
option(CSPH_TESTS "Build the Catch2 test suite" ON)
option(CSPH_LONG_TESTS "Enable the long physics tests (ctest -L long)" OFF)
option(CSPH_FUZZ "Build the libFuzzer target of the scene reader (clang; ctest -L fuzz)" OFF)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unknown-pragmas)
if(CSPH_FUZZ)  # coverage for libFuzzer and the sanitizers in every object the fuzzer reaches
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CSPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- the solver: no VTK, no CLI ------------------------------------------------------------
file(GLOB_RECURSE CSPH_SOLVER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER CSPH_SOLVER_SOURCES EXCLUDE REGEX "src/(app|perf)/")
add_library(csph_solver STATIC ${CSPH_SOLVER_SOURCES})
# The pair loops once per instruction set, chosen at run time (src/physics/pair_kernels.h): the
# baseline x86-64 build runs on any x86-64, the others only where the CPU has them. No math
# errno and no trapping math (so that sqrt and the selects vectorise; neither errno nor the FP
# exception flags are ever read) and, on the wide paths, FMA contraction. Functions aligned to
# 64 bytes and branches kept within 32-byte windows, so that the loops' speed does not depend on
# where the linker puts them (it did, by 10 %: docs/performance.md, "Output and rendering").
option(CSPH_VEC_REPORT "Print the compiler's vectorisation report for the pair loops" OFF)
set(CSPH_ISA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/physics/isa)
set(CSPH_ISA_COMMON -fno-math-errno -fno-trapping-math -falign-functions=64 -Wa,-mbranches-within-32B-boundaries)
if(CSPH_VEC_REPORT)
  list(APPEND CSPH_ISA_COMMON -fopt-info-vec-optimized)
endif()
set_source_files_properties(${CSPH_ISA_DIR}/pair_kernels_portable.cpp PROPERTIES COMPILE_OPTIONS "${CSPH_ISA_COMMON}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CSPH_ISA_DIR}/pair_kernels_x86_64_v3.cpp PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v3;-ffp-contract=fast;${CSPH_ISA_COMMON}")
  set_source_files_properties(${CSPH_ISA_DIR}/pair_kernels_x86_64_v4.cpp PROPERTIES COMPILE_OPTIONS
                              "-march=x86-64-v4;-mprefer-vector-width=512;-ffp-contract=fast;${CSPH_ISA_COMMON}")
endif()
target_include_directories(csph_solver PUBLIC src)
target_link_libraries(csph_solver PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)

# --- bench-only code (csph bench --roofline), outside the solver ---------------------------
add_library(csph_perf STATIC src/perf/roofline.cpp)
target_link_libraries(csph_perf PUBLIC csph_solver)

# --- the renderer (VTK 9.1 off-screen through OSMesa) -----------------------------------
if(CSPH_RENDER)
  add_subdirectory(render)
endif()

# --- the executable ---------------------------------------------------------------------
add_executable(csph src/app/main.cpp src/app/run_command.cpp src/app/bench.cpp src/app/bench_roofline.cpp src/app/study.cpp src/app/validate.cpp)
target_link_libraries(csph PRIVATE csph_solver csph_perf CLI11::CLI11)
if(CSPH_RENDER)
  target_link_libraries(csph PRIVATE csph_render)
  target_compile_definitions(csph PRIVATE CSPH_HAVE_RENDER=1)
endif()

if(CSPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSPH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
