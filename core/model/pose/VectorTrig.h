#pragma once
// Internal to the pose evaluator (a detail, not model API): model/base/Trig.h's sinCos and cosine
// eight lanes at a time (AVX2, no FMA), operation for operation, so that every lane has the bits
// the scalar function gives. Lanes beyond trigLimit (and NaN) take the scalar function itself.
// Call only from MIEN_TARGET_AVX2 code, when simdLevel() is Avx2.

#include "model/base/Trig.h"
#include "model/pose/Simd.h"

#if MIEN_HAVE_AVX2
#include <immintrin.h>

namespace mien::model::detail
{

// The lanes' octant j and reduced argument, as trig::reduce; `ok` is |x| <= trigLimit.
MIEN_TARGET_AVX2 inline __m256 reduce8(__m256 x, __m256& ok, __m256i& j)
{
  const __m256 signBit = _mm256_set1_ps(-0.0f);
  __m256 ax = _mm256_andnot_ps(signBit, x);
  ok = _mm256_cmp_ps(ax, _mm256_set1_ps(trigLimit), _CMP_LE_OQ);
  ax = _mm256_and_ps(ax, ok); // the others are done by the scalar function afterwards
  j = _mm256_cvttps_epi32(_mm256_mul_ps(ax, _mm256_set1_ps(trig::fourOverPi)));
  j = _mm256_and_si256(_mm256_add_epi32(j, _mm256_set1_epi32(1)), _mm256_set1_epi32(~1));
  const __m256 y = _mm256_cvtepi32_ps(j);
  return _mm256_sub_ps(_mm256_sub_ps(_mm256_sub_ps(ax, _mm256_mul_ps(y, _mm256_set1_ps(trig::piOver4A))),
                                     _mm256_mul_ps(y, _mm256_set1_ps(trig::piOver4B))),
                       _mm256_mul_ps(y, _mm256_set1_ps(trig::piOver4C)));
}

MIEN_TARGET_AVX2 inline __m256 cosPoly8(__m256 z)
{
  __m256 p = _mm256_sub_ps(_mm256_mul_ps(_mm256_set1_ps(trig::cos0), z), _mm256_set1_ps(trig::cos1));
  p = _mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(p, z), _mm256_set1_ps(trig::cos2)), z);
  return _mm256_add_ps(_mm256_sub_ps(_mm256_mul_ps(p, z), _mm256_mul_ps(_mm256_set1_ps(0.5f), z)),
                       _mm256_set1_ps(1.0f));
}

MIEN_TARGET_AVX2 inline __m256 sinPoly8(__m256 z, __m256 r)
{
  __m256 p = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(trig::sin0), z), _mm256_set1_ps(trig::sin1));
  p = _mm256_mul_ps(_mm256_sub_ps(_mm256_mul_ps(p, z), _mm256_set1_ps(trig::sin2)), z);
  return _mm256_add_ps(_mm256_mul_ps(p, r), r);
}

// The sign bit where j & 4 is set (bit 2 moved to bit 31).
MIEN_TARGET_AVX2 inline __m256 signOfBit4(__m256i j)
{
  return _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_and_si256(j, _mm256_set1_epi32(4)), 29));
}

// sinCos() in eight lanes.
MIEN_TARGET_AVX2 inline void sinCos8(__m256 x, __m256& sine, __m256& cosine)
{
  __m256 ok;
  __m256i j;
  const __m256 r = reduce8(x, ok, j);
  const __m256 z = _mm256_mul_ps(r, r);
  const __m256 c = cosPoly8(z);
  const __m256 s = sinPoly8(z, r);
  const __m256 swap =
    _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(j, _mm256_set1_epi32(2)), _mm256_set1_epi32(2)));
  sine = _mm256_blendv_ps(s, c, swap);
  cosine = _mm256_blendv_ps(c, s, swap);
  sine = _mm256_xor_ps(sine, signOfBit4(j));
  cosine = _mm256_xor_ps(cosine, signOfBit4(_mm256_add_epi32(j, _mm256_set1_epi32(2))));
  sine = _mm256_xor_ps(sine, _mm256_and_ps(_mm256_cmp_ps(x, _mm256_setzero_ps(), _CMP_LT_OQ), _mm256_set1_ps(-0.0f)));
  if (_mm256_movemask_ps(ok) != 0xff)
  {
    alignas(32) float xs[8], ss[8], cs[8];
    _mm256_store_ps(xs, x);
    _mm256_store_ps(ss, sine);
    _mm256_store_ps(cs, cosine);
    const int okMask = _mm256_movemask_ps(ok);
    for (int i = 0; i < 8; ++i)
    {
      if ((okMask >> i & 1) == 0)
      {
        const SinCos sc = sinCos(xs[i]);
        ss[i] = sc.sin;
        cs[i] = sc.cos;
      }
    }
    sine = _mm256_load_ps(ss);
    cosine = _mm256_load_ps(cs);
  }
}

// cosine() in eight lanes.
MIEN_TARGET_AVX2 inline __m256 cosine8(__m256 x)
{
  __m256 ok;
  __m256i j;
  const __m256 r = reduce8(x, ok, j);
  const __m256 z = _mm256_mul_ps(r, r);
  const __m256 swap =
    _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(j, _mm256_set1_epi32(2)), _mm256_set1_epi32(2)));
  __m256 c = _mm256_blendv_ps(cosPoly8(z), sinPoly8(z, r), swap);
  c = _mm256_xor_ps(c, signOfBit4(_mm256_add_epi32(j, _mm256_set1_epi32(2))));
  if (_mm256_movemask_ps(ok) != 0xff)
  {
    alignas(32) float xs[8], cs[8];
    _mm256_store_ps(xs, x);
    _mm256_store_ps(cs, c);
    const int okMask = _mm256_movemask_ps(ok);
    for (int i = 0; i < 8; ++i)
    {
      if ((okMask >> i & 1) == 0)
      {
        cs[i] = cosine(xs[i]);
      }
    }
    c = _mm256_load_ps(cs);
  }
  return c;
}

} // namespace mien::model::detail
#endif
