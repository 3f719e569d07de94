// The block step's work on a block's x, y, z arrays (see BlockPass.h).
#include "model/pose/BlockPass.h"

#include "model/base/Trig.h"
#include "model/pose/Simd.h"
#include "model/pose/VectorTrig.h"
#include "model/pose/Xyz8.h"

#include <limits>

#if MIEN_HAVE_AVX2
#include <immintrin.h>
#endif

namespace mien::model::detail
{
namespace
{

#if MIEN_HAVE_AVX2
MIEN_TARGET_AVX2 int loadBlock8(const float* src, int count, BlockCoordinates& c)
{
  int i = 0;
  for (; i + 8 <= count; i += 8)
  {
    __m256 x, y, z;
    loadXyz8(src + 3 * static_cast<size_t>(i), x, y, z);
    _mm256_store_ps(c.x + i, x);
    _mm256_store_ps(c.y + i, y);
    _mm256_store_ps(c.z + i, z);
  }
  return i;
}

MIEN_TARGET_AVX2 int storeBlock8(const BlockCoordinates& c, int count, float* dst)
{
  int i = 0;
  for (; i + 8 <= count; i += 8)
  {
    storeXyz8(dst + 3 * static_cast<size_t>(i), _mm256_load_ps(c.x + i), _mm256_load_ps(c.y + i),
              _mm256_load_ps(c.z + i));
  }
  return i;
}

// turnBlockEntries eight entries at a time, each by sinCos8(angle × its weight) (sinCos' bits);
// returns the first entry not done. The vertices are strictly increasing, so eight entries are a
// run of the block's columns exactly when the last is the first + 7: then they load and store as
// one, the entries of weight 0 keeping their bits through a select.
MIEN_TARGET_AVX2 size_t turnBlockEntries8(const HingeTurn& turn, size_t begin, size_t end, int first,
                                          BlockCoordinates& c, unsigned char* moved)
{
  const __m256 angle = _mm256_set1_ps(turn.angle);
  const float* weights = turn.tag->weights.data();
  const int* vertices = turn.tag->vertices.data();
  // Eight weights equal to the previous eight (the fully tagged core, all 1) take the same sines
  // and cosines again: sinCos8 is a function of its lanes, so they are the same bits.
  __m256 lastW = _mm256_set1_ps(std::numeric_limits<float>::quiet_NaN()); // equal to nothing
  __m256 s = _mm256_setzero_ps(), cs = _mm256_set1_ps(1.0f);
  size_t i = begin;
  for (; i + 8 <= end; i += 8)
  {
    const __m256 w = _mm256_loadu_ps(weights + i);
    const __m256 live = _mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_NEQ_UQ);
    const int mask = _mm256_movemask_ps(live);
    if (mask == 0)
    {
      continue;
    }
    const int* v = vertices + i;
    const int at = v[0] - first;
    const bool run = v[7] - v[0] == 7;
    alignas(32) float x[8], y[8], z[8];
    __m256 vx, vy, vz;
    if (run)
    {
      vx = _mm256_loadu_ps(c.x + at);
      vy = _mm256_loadu_ps(c.y + at);
      vz = _mm256_loadu_ps(c.z + at);
    }
    else
    {
      for (int j = 0; j < 8; ++j)
      {
        x[j] = c.x[v[j] - first];
        y[j] = c.y[v[j] - first];
        z[j] = c.z[v[j] - first];
      }
      vx = _mm256_load_ps(x);
      vy = _mm256_load_ps(y);
      vz = _mm256_load_ps(z);
    }
    if (_mm256_movemask_ps(_mm256_cmp_ps(w, lastW, _CMP_EQ_OQ)) != 0xff)
    {
      sinCos8(_mm256_mul_ps(angle, w), s, cs);
      lastW = w;
    }
    __m256 tx = vx, ty = vy, tz = vz;
    turnAboutHinge8(turn.u, turn.pivot, s, cs, tx, ty, tz);
    if (run)
    {
      _mm256_storeu_ps(c.x + at, _mm256_blendv_ps(vx, tx, live));
      _mm256_storeu_ps(c.y + at, _mm256_blendv_ps(vy, ty, live));
      _mm256_storeu_ps(c.z + at, _mm256_blendv_ps(vz, tz, live));
      for (int j = 0; j < 8; ++j)
      {
        moved[at + j] |= static_cast<unsigned char>(mask >> j & 1);
      }
      continue;
    }
    _mm256_store_ps(x, tx);
    _mm256_store_ps(y, ty);
    _mm256_store_ps(z, tz);
    for (int j = 0; j < 8; ++j)
    {
      if ((mask >> j & 1) != 0)
      {
        const int k = v[j] - first;
        c.x[k] = x[j];
        c.y[k] = y[j];
        c.z[k] = z[j];
        moved[k] = 1;
      }
    }
  }
  return i;
}
#endif

} // namespace

void loadBlock(const float* src, int count, BlockCoordinates& c)
{
  int i = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    i = loadBlock8(src, count, c);
  }
#endif
  for (; i < count; ++i)
  {
    c.x[i] = src[3 * i];
    c.y[i] = src[3 * i + 1];
    c.z[i] = src[3 * i + 2];
  }
}

void storeBlock(const BlockCoordinates& c, int count, float* dst)
{
  int i = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    i = storeBlock8(c, count, dst);
  }
#endif
  for (; i < count; ++i)
  {
    dst[3 * i] = c.x[i];
    dst[3 * i + 1] = c.y[i];
    dst[3 * i + 2] = c.z[i];
  }
}

void turnBlockEntries(const HingeTurn& turn, size_t begin, size_t end, int first, BlockCoordinates& c,
                      unsigned char* moved)
{
  size_t i = begin;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    i = turnBlockEntries8(turn, begin, end, first, c, moved);
  }
#endif
  float lastWeight = 0.0f; // runs of equal weight share one sine and cosine, as in rotateTag
  float s = 0.0f;
  float cs = 1.0f;
  for (; i < end; ++i)
  {
    const float w = turn.tag->weights[i];
    if (w == 0.0f)
    {
      continue;
    }
    if (w != lastWeight)
    {
      const SinCos sc = sinCos(turn.angle * w);
      s = sc.sin;
      cs = sc.cos;
      lastWeight = w;
    }
    const int k = turn.tag->vertices[i] - first;
    float p[3] = {c.x[k], c.y[k], c.z[k]};
    turnAboutHinge(turn.u, turn.pivot, s, cs, p);
    c.x[k] = p[0];
    c.y[k] = p[1];
    c.z[k] = p[2];
    moved[k] = 1;
  }
}

} // namespace mien::model::detail
