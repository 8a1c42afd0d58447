// The pair loops compiled for the instruction set "x86_64_v4" (flags: CMakeLists.txt; see
// src/physics/pair_kernels.h).
#define CSPH_ISA_NS isa_x86_64_v4
#include "physics/pair_kernels_impl.h"
