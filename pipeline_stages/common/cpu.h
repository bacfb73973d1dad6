// What this CPU can do that changes results: llvmpipe's JIT uses fused
// multiply-adds where the CPU has them, so to match it bit for bit the
// model does too (and uses separate roundings where it has not).
#pragma once

namespace gfx {

inline bool cpu_has_fma() {
#if defined(__x86_64__) || defined(__i386__)
  static const bool has = __builtin_cpu_supports("fma");
  return has;
#else
  return false;
#endif
}

}  // namespace gfx
