#pragma once
// Internal to the pose evaluator (a detail, not model API): eight xyz columns (24 floats, as
// Eigen's Matrix3Xf holds them) to and from eight-lane x, y and z registers, with AVX2. Only
// moves: the values keep their bits. Call only from MIEN_TARGET_AVX2 code.

#include "model/pose/Simd.h"

#if MIEN_HAVE_AVX2
#include <immintrin.h>

namespace mien::model::detail
{

// x, y, z of columns 0-7 at p; lane j of each is column j's.
MIEN_TARGET_AVX2 inline void loadXyz8(const float* p, __m256& x, __m256& y, __m256& z)
{
  const __m256 a = _mm256_loadu_ps(p);      // x0 y0 z0 x1 y1 z1 x2 y2
  const __m256 b = _mm256_loadu_ps(p + 8);  // z2 x3 y3 z3 x4 y4 z4 x5
  const __m256 c = _mm256_loadu_ps(p + 16); // y5 z5 x6 y6 z6 x7 y7 z7
  // Columns 0-3 in the low halves, 4-7 in the high ones.
  const __m256 m03 = _mm256_permute2f128_ps(a, b, 0x30);
  const __m256 m14 = _mm256_permute2f128_ps(a, c, 0x21);
  const __m256 m25 = _mm256_blend_ps(b, c, 0xf0);
  const __m256 xy = _mm256_shuffle_ps(m14, m25, _MM_SHUFFLE(2, 1, 3, 2));
  const __m256 yz = _mm256_shuffle_ps(m03, m14, _MM_SHUFFLE(1, 0, 2, 1));
  x = _mm256_shuffle_ps(m03, xy, _MM_SHUFFLE(2, 0, 3, 0));
  y = _mm256_shuffle_ps(yz, xy, _MM_SHUFFLE(3, 1, 2, 0));
  z = _mm256_shuffle_ps(yz, m25, _MM_SHUFFLE(3, 0, 3, 1));
}

// loadXyz8's inverse: columns 0-7 at p from lanes 0-7 of x, y, z (in loadXyz8's lane order).
MIEN_TARGET_AVX2 inline void storeXyz8(float* p, __m256 x, __m256 y, __m256 z)
{
  const __m256 rxy = _mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 ryz = _mm256_shuffle_ps(y, z, _MM_SHUFFLE(3, 1, 3, 1));
  const __m256 rzx = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));
  const __m256 o03 = _mm256_shuffle_ps(rxy, rzx, _MM_SHUFFLE(2, 0, 2, 0));
  const __m256 o14 = _mm256_shuffle_ps(ryz, rxy, _MM_SHUFFLE(3, 1, 2, 0));
  const __m256 o25 = _mm256_shuffle_ps(rzx, ryz, _MM_SHUFFLE(3, 1, 3, 1));
  _mm256_storeu_ps(p, _mm256_permute2f128_ps(o03, o14, 0x20));
  _mm256_storeu_ps(p + 8, _mm256_permute2f128_ps(o25, o03, 0x30));
  _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(o14, o25, 0x31));
}

} // namespace mien::model::detail
#endif
