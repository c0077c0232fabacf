#pragma once
// Whether the CPU this runs on has AVX2: the one check behind every run-time choice of an AVX2
// kernel (placement with its joint scan, Bezier samples, stop locations, floor crossings, the flat
// broadphase, sphere link distances).

namespace snakeplan::detail {

inline bool cpu_has_avx2() noexcept {
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
#else
  return false;
#endif
}

}  // namespace snakeplan::detail
