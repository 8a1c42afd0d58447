// The pair loops compiled for the instruction set "portable" (flags: CMakeLists.txt; see
// src/physics/pair_kernels.h).
#define CSPH_ISA_NS isa_portable
#include "physics/pair_kernels_impl.h"
