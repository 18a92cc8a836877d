// SPDX-License-Identifier: MIT
// The one place that knows the processor (private to dactyl_core and
// dactyl_collision). On x86-64 the hot kernels are compiled twice, once for
// the baseline and once for x86-64-v3 (AVX2 and FMA: fused multiply-adds
// and three-operand instructions), and the second is chosen at run time
// when the processor has it. Elsewhere (ARM, RISC-V, ...) there is one
// copy, the portable one, and these names compile to nothing.
//
//   DACTYL_AVX2_TARGET void Avx2Kernel(...) { Kernel(...); }
//   if (CpuHasAvx2()) Avx2Kernel(...); else Kernel(...);
#ifndef DACTYL_SRC_CPU_DISPATCH_H_
#define DACTYL_SRC_CPU_DISPATCH_H_

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define DACTYL_X86_64 1
#include <xmmintrin.h>  // SSE: part of every x86-64 processor.
#define DACTYL_AVX2_TARGET __attribute__((target("arch=x86-64-v3")))
#else
#define DACTYL_X86_64 0
#define DACTYL_AVX2_TARGET
#endif

namespace dactyl::internal {

// Whether the processor runs x86-64-v3 code (always false off x86-64).
inline bool CpuHasAvx2() {
#if DACTYL_X86_64
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
#else
  return false;
#endif
}

}  // namespace dactyl::internal

#endif  // DACTYL_SRC_CPU_DISPATCH_H_
