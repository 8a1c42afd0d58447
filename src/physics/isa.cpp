// Run-time choice of the pair loops' instruction set (see pair_kernels.h).
#include <atomic>
#include <cstdlib>
#include <stdexcept>

#include "physics/pair_kernels.h"

namespace csph {

namespace {

Isa widest_supported() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw"))
    return Isa::x86_64_v4;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    return Isa::x86_64_v3;
#endif
  return Isa::portable;
}

// The first use reads CSPH_ISA; an unknown name is an error (a silent fallback would make a
// comparison between paths compare a path with itself).
Isa initial_isa() {
  Isa isa = widest_supported();
  if (const char* env = std::getenv("CSPH_ISA"); env && *env && std::string(env) != "auto") {
    const Isa asked = isa_from_name(env);
    if (isa_supported(asked)) isa = asked;
  }
  return isa;
}

std::atomic<int>& current() {
  static std::atomic<int> isa{int(initial_isa())};
  return isa;
}

}  // namespace

bool isa_supported(Isa isa) { return int(isa) <= int(widest_supported()); }

Isa active_isa() { return Isa(current().load(std::memory_order_relaxed)); }

void set_isa(Isa isa) {
  if (!isa_supported(isa)) isa = widest_supported();
  current().store(int(isa), std::memory_order_relaxed);
}

const char* to_string(Isa isa) {
  switch (isa) {
    case Isa::portable: return "portable";
    case Isa::x86_64_v3: return "x86_64_v3";
    case Isa::x86_64_v4: return "x86_64_v4";
  }
  return "?";
}

Isa isa_from_name(const std::string& name) {
  if (name == "portable") return Isa::portable;
  if (name == "x86_64_v3") return Isa::x86_64_v3;
  if (name == "x86_64_v4") return Isa::x86_64_v4;
  throw std::invalid_argument("CSPH_ISA: unknown instruction set \"" + name +
                              "\" (expected portable, x86_64_v3, x86_64_v4 or auto)");
}

}  // namespace csph
