#pragma once
// Copies of a kernel compiled for an instruction set the build does not assume but the CPU may
// have (target attribute, everything inlined into the copy by flatten), chosen at run time.
// Portable builds target the x86-64 baseline: SSE2, no POPCNT, no AVX.
//   with_fast_popcount: without POPCNT, std::popcount is a dozen-op bit-twiddling sequence,
//     which dominates the triangle and Brandes kernels.
//   with_avx2: 4-wide double lanes (no FMA: the copy rounds as the portable code does, so a
//     trajectory does not depend on the CPU it runs on).
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#if !defined(__POPCNT__)
#define ACTO_DETAIL_POPCNT_DISPATCH 1
#endif
#if !defined(__AVX2__)
#define ACTO_DETAIL_AVX2_DISPATCH 1
#endif
#endif

namespace acto::detail {

/// False: every kernel runs its portable code (tests check the copies against it).
inline bool cpu_dispatch = true;

#ifdef ACTO_DETAIL_POPCNT_DISPATCH
template <class F>
[[gnu::target("popcnt"), gnu::flatten]] inline decltype(auto) call_with_popcnt(F& f) {
  return f();
}
#endif
/// f(), on a POPCNT-enabled copy of its code when the build lacks it and the CPU has it.
template <class F>
decltype(auto) with_fast_popcount(F&& f) {
#ifdef ACTO_DETAIL_POPCNT_DISPATCH
  if (cpu_dispatch && __builtin_cpu_supports("popcnt")) return call_with_popcnt(f);
#endif
  return f();
}

#ifdef ACTO_DETAIL_AVX2_DISPATCH
template <class F>
[[gnu::target("avx2"), gnu::flatten]] inline decltype(auto) call_with_avx2(F& f) {
  return f();
}
#endif
/// f(), on an AVX2 copy of its code when the build lacks AVX2 and the CPU has it.
template <class F>
decltype(auto) with_avx2(F&& f) {
#ifdef ACTO_DETAIL_AVX2_DISPATCH
  if (cpu_dispatch && __builtin_cpu_supports("avx2")) return call_with_avx2(f);
#endif
  return f();
}

}  // namespace acto::detail
