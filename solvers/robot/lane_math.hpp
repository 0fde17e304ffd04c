#pragma once
// Lane-parallel double arithmetic for the batched kernels (GCC vector extensions): a Pack holds
// kLanes independent evaluations, written like scalar code. The kernels are multi-versioned with
// target_clones("avx512f", "avx2", "default"): one zmm, two ymm or four xmm registers per Pack,
// picked at load time, so the binary runs on any x86-64. They are compiled with fp-contract=off
// (AVX-512 has FMA), so every clone rounds identically and results do not depend on the machine.
//
// Everything here must be inlined into its (possibly multi-versioned) caller: a Pack passed by
// value across a real call would have a target-dependent ABI.
#include <bit>
#include <cmath>
#include <cstdint>

// GCC notes that a 32-byte vector passed by value changes the ABI without AVX: every function
// here is always_inline, so no call with that ABI is ever made.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

// The attribute of every multi-versioned kernel. ThreadSanitizer instruments the ifunc resolver
// that target_clones generates, and that resolver runs while the dynamic loader relocates the
// program, before TSan's runtime exists: robotour crashed at startup (SIGSEGV in the resolver of
// evaluate_batches). TSan builds keep the default clone only; every clone rounds alike (above),
// so their results are the same. Clang (the libFuzzer build only) gets a plain function: clang 14
// refuses the 8-lane Pack by value in a clone without AVX-512 (an ABI change), and `optimize` is
// GCC's; the fuzz harnesses exercise the readers, not the kernels' rounding.
#if defined(__clang__)
#define ROBOTOUR_LANE_KERNEL
#elif defined(__SANITIZE_THREAD__)
#define ROBOTOUR_LANE_KERNEL __attribute__((optimize("fp-contract=off")))
#else
#define ROBOTOUR_LANE_KERNEL __attribute__((target_clones("avx512f", "avx2", "default"), optimize("fp-contract=off")))
#endif

namespace robotour::lanes {

inline constexpr int kLanes = 8;
using Pack = double __attribute__((vector_size(kLanes * sizeof(double))));
using Mask = std::int64_t __attribute__((vector_size(kLanes * sizeof(double))));  // lane true = all ones

[[gnu::always_inline]] inline Pack broadcast(double v) { return Pack{} + v; }
[[gnu::always_inline]] inline Pack load(const double* p) {
  Pack v;
  for (int l = 0; l < kLanes; ++l) v[l] = p[l];
  return v;
}
[[gnu::always_inline]] inline void store(double* p, const Pack& v) {
  for (int l = 0; l < kLanes; ++l) p[l] = v[l];
}

// sin and cos of every lane, within ~2 ulp of the correctly rounded values (compared with libm
// in tests/unit/test_dynamics.cpp). Cody–Waite reduction by π/2 in three parts (the first two with 33
// significant bits, so n·C1 and n·C2 are exact for |n| < 2^20), Taylor polynomials on
// |r| ≤ π/4 whose truncation error is below 1e-17, and the quadrant picked by lane masks.
// Lanes beyond kReducible (or not finite) fall back to libm.
[[gnu::always_inline]] inline void sincos(const Pack& x, Pack& s, Pack& c) {
  constexpr double kTwoOverPi = 0.6366197723675814;
  constexpr double kC1 = 0x1.921fb54400000p+0, kC2 = 0x1.0b4611a600000p-34, kC3 = 0x1.3198a2e037073p-69;
  constexpr double kRoundMagic = 0x1.8p52;  // adding it rounds to an integer held in the low mantissa bits
  constexpr double kReducible = 1e5;        // far inside |n| < 2^20
  const Pack shifted = x * kTwoOverPi + kRoundMagic;
  const Pack n = shifted - kRoundMagic;
  const Mask quadrant = std::bit_cast<Mask>(shifted) & 3;
  const Pack r = ((x - n * kC1) - n * kC2) - n * kC3;
  const Pack r2 = r * r;
  // sin r = r + r³ P(r²), cos r = 1 − r²/2 + r⁴ Q(r²), coefficients ±1/k!.
  const Pack sp = ((((((2.8114572543455206e-15 * r2 - 7.647163731819816e-13) * r2 + 1.6059043836821613e-10) * r2 -
                      2.505210838544172e-08) * r2 + 2.7557319223985893e-06) * r2 - 0.0001984126984126984) * r2 +
                   0.008333333333333333) * r2 - 0.16666666666666666;
  const Pack cp = (((((4.779477332387385e-14 * r2 - 1.1470745597729725e-11) * r2 + 2.08767569878681e-09) * r2 -
                     2.755731922398589e-07) * r2 + 2.48015873015873e-05) * r2 - 0.001388888888888889) * r2 +
                  0.041666666666666664;
  const Pack sin_r = r + r * r2 * sp;
  const Pack cos_r = (1.0 - 0.5 * r2) + r2 * r2 * cp;
  const Mask odd = (quadrant & 1) != 0;
  const Mask sin_negative = (quadrant & 2) != 0;
  const Mask cos_negative = ((quadrant + 1) & 2) != 0;
  const Pack s0 = odd ? cos_r : sin_r, c0 = odd ? sin_r : cos_r;
  s = sin_negative ? -s0 : s0;
  c = cos_negative ? -c0 : c0;
  const Mask ok = (x <= kReducible) & (x >= -kReducible);
  bool all_ok = true;
  for (int l = 0; l < kLanes; ++l) all_ok = all_ok && ok[l];
  if (!all_ok)
    for (int l = 0; l < kLanes; ++l)
      if (!ok[l]) {
        s[l] = std::sin(x[l]);
        c[l] = std::cos(x[l]);
      }
}

// sincos() over arrays (count a multiple of kLanes), multi-versioned like the kernels: what the
// tests compare with libm.
void sincos_array(const double* x, double* s, double* c, int count);

}  // namespace robotour::lanes

#pragma GCC diagnostic pop
