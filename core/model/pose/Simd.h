#pragma once
// Which vector width the pose evaluator's lanes use: SSE (four lanes, every x86-64) or AVX2 (eight
// lanes), chosen at run time from the processor. Both do the scalar code's IEEE operations in the
// same order (no fused multiply-add: the model is built with -ffp-contract=off and the AVX2 code
// is compiled for "avx2" alone, not "fma"), so the result is the same bits whichever runs.

namespace mien::model
{

enum class SimdLevel
{
  Sse,  // four lanes (or the scalar code where there is no SSE)
  Avx2, // eight lanes
};

// The processor has AVX2 (and the build can use it).
bool avx2Supported();

// The level in use: AVX2 when the processor has it, unless MIEN_SIMD=sse is set in the
// environment or setSimdLevel chose otherwise.
SimdLevel simdLevel();

// Forces a level (tests run every path); returns false, changing nothing, when the processor
// cannot run it. Not to be called while an evaluation is running.
bool setSimdLevel(SimdLevel level);

const char* simdLevelName(SimdLevel level); // "sse", "avx2"

} // namespace mien::model

// Marks a function compiled for AVX2 (without FMA) beside the baseline code; call it only when
// simdLevel() is Avx2. Defined empty where the compiler cannot target AVX2 (MIEN_HAVE_AVX2 0).
#if defined(__GNUC__) && defined(__x86_64__)
#define MIEN_HAVE_AVX2 1
#define MIEN_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define MIEN_HAVE_AVX2 0
#define MIEN_TARGET_AVX2
#endif
