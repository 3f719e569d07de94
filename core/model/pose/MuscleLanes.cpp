// The muscles' step of the pose evaluator: the active kernels, and MuscleKernel::displace four
// vertices at a time with SSE or eight with AVX2 (see MuscleLanes.h).
#include "model/pose/MuscleLanes.h"

#include "model/pose/Simd.h"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h> // displaceRun: exact square roots and divisions four at a time
#endif

namespace mien::model::detail
{
namespace
{

void extend(Eigen::AlignedBox3f& box, const float* p)
{
  box.extend(Eigen::Vector3f(p[0], p[1], p[2]));
}

#if MIEN_HAVE_AVX2
// The eight-lane twin of the SSE loop in displaceRun below, line for line (the same IEEE
// operations in the same order; the comparisons' predicates are the SSE ones': "not greater",
// "not equal" and "not less" are true for NaN). Returns the first vertex it did not do.
MIEN_TARGET_AVX2 int displaceRun8(const MuscleKernel& k, float* positions, int v, int end, unsigned char* moved,
                                  Eigen::AlignedBox3f& box, bool& any)
{
  const __m256 tx = _mm256_set1_ps(k.tail.x()), ty = _mm256_set1_ps(k.tail.y()), tz = _mm256_set1_ps(k.tail.z());
  const __m256 ax = _mm256_set1_ps(k.axis.x()), ay = _mm256_set1_ps(k.axis.y()), az = _mm256_set1_ps(k.axis.z());
  const __m256 reach = _mm256_set1_ps(k.reachSquared);
  const __m256 fallEnd = _mm256_set1_ps(k.end);
  const __m256 axisLength = _mm256_set1_ps(k.axisLength);
  const __m256 cosZone = _mm256_set1_ps(k.cosZone);
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 contraction = _mm256_set1_ps(k.k);
  const bool band = !(k.end <= k.start);
  for (; v + 8 <= end; v += 8)
  {
    float* p = positions + 3 * static_cast<size_t>(v);
    // Eight xyz triples as three vectors of x, y and z: gathered from the 24 floats at p.
    const __m256i stride = _mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21);
    const __m256 vx = _mm256_i32gather_ps(p, stride, 4);
    const __m256 vy = _mm256_i32gather_ps(p + 1, stride, 4);
    const __m256 vz = _mm256_i32gather_ps(p + 2, stride, 4);
    const __m256 bx = _mm256_sub_ps(vx, tx);
    const __m256 by = _mm256_sub_ps(vy, ty);
    const __m256 bz = _mm256_sub_ps(vz, tz);
    const __m256 d2 = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(bx, bx), _mm256_mul_ps(by, by)), _mm256_mul_ps(bz, bz));
    __m256 live = _mm256_cmp_ps(d2, reach, _CMP_NGT_UQ);
    if (_mm256_movemask_ps(live) == 0)
    {
      continue;
    }
    const __m256 d = _mm256_sqrt_ps(d2);
    live = _mm256_and_ps(
      live, _mm256_and_ps(_mm256_cmp_ps(d, fallEnd, _CMP_NGT_UQ), _mm256_cmp_ps(d, _mm256_setzero_ps(), _CMP_NEQ_UQ)));
    const __m256 dot =
      _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ax, bx), _mm256_mul_ps(ay, by)), _mm256_mul_ps(az, bz));
    const __m256 cosAlpha = _mm256_div_ps(dot, _mm256_mul_ps(axisLength, d));
    live = _mm256_and_ps(live, _mm256_cmp_ps(cosAlpha, cosZone, _CMP_NLT_UQ));
    const int mask = _mm256_movemask_ps(live);
    if (mask == 0)
    {
      continue;
    }
    const __m256 angular = _mm256_mul_ps(contraction, _mm256_sub_ps(one, _mm256_div_ps(cosAlpha, cosZone)));
    alignas(32) float radial[8] = {1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f};
    if (band)
    {
      alignas(32) float dist[8];
      _mm256_store_ps(dist, d);
      for (int j = 0; j < 8; ++j)
      {
        if ((mask >> j & 1) != 0 && !(dist[j] < k.start))
        {
          radial[j] = std::cos(std::numbers::pi_v<float> / 2.0f * (dist[j] - k.start) / (k.end - k.start));
        }
      }
    }
    const __m256 f = _mm256_mul_ps(angular, _mm256_load_ps(radial));
    alignas(32) float nx[8], ny[8], nz[8];
    _mm256_store_ps(nx, _mm256_add_ps(vx, _mm256_mul_ps(f, bx)));
    _mm256_store_ps(ny, _mm256_add_ps(vy, _mm256_mul_ps(f, by)));
    _mm256_store_ps(nz, _mm256_add_ps(vz, _mm256_mul_ps(f, bz)));
    for (int j = 0; j < 8; ++j)
    {
      if ((mask >> j & 1) != 0)
      {
        p[3 * j] = nx[j];
        p[3 * j + 1] = ny[j];
        p[3 * j + 2] = nz[j];
        moved[static_cast<size_t>(v + j)] = 1;
        extend(box, p + 3 * j);
      }
    }
    any = true;
  }
  return v;
}
#endif

} // namespace

// One function on purpose (about 90 lines): it is MuscleKernel::displace written out for four
// lanes, step for step in displace()'s order so that the two read side by side and stay bit for
// bit the same, and it is the evaluator's hottest loop, kept as it was tuned.
bool displaceRun(const MuscleKernel& k, float* positions, int first, int end, unsigned char* moved,
                 Eigen::AlignedBox3f& box)
{
  bool any = false;
  int v = first;
#if MIEN_HAVE_AVX2
  if (k.axisLength != 0.0f && simdLevel() == SimdLevel::Avx2)
  {
    v = displaceRun8(k, positions, v, end, moved, box, any);
  }
#endif
#if defined(__SSE2__)
  if (k.axisLength != 0.0f)
  {
    const __m128 tx = _mm_set1_ps(k.tail.x()), ty = _mm_set1_ps(k.tail.y()), tz = _mm_set1_ps(k.tail.z());
    const __m128 ax = _mm_set1_ps(k.axis.x()), ay = _mm_set1_ps(k.axis.y()), az = _mm_set1_ps(k.axis.z());
    const __m128 reach = _mm_set1_ps(k.reachSquared);
    const __m128 fallEnd = _mm_set1_ps(k.end);
    const __m128 axisLength = _mm_set1_ps(k.axisLength);
    const __m128 cosZone = _mm_set1_ps(k.cosZone);
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 contraction = _mm_set1_ps(k.k);
    const bool band = !(k.end <= k.start); // otherwise the radial factor is 1 everywhere
    for (; v + 4 <= end; v += 4)
    {
      float* p = positions + 3 * static_cast<size_t>(v);
      alignas(16) float px[4], py[4], pz[4];
      for (int j = 0; j < 4; ++j)
      {
        px[j] = p[3 * j];
        py[j] = p[3 * j + 1];
        pz[j] = p[3 * j + 2];
      }
      const __m128 bx = _mm_sub_ps(_mm_load_ps(px), tx);
      const __m128 by = _mm_sub_ps(_mm_load_ps(py), ty);
      const __m128 bz = _mm_sub_ps(_mm_load_ps(pz), tz);
      const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(bx, bx), _mm_mul_ps(by, by)), _mm_mul_ps(bz, bz));
      __m128 live = _mm_cmpngt_ps(d2, reach); // !(d2 > reach), as displace() tests it
      if (_mm_movemask_ps(live) == 0)
      {
        continue; // the usual case: all four out of reach
      }
      const __m128 d = _mm_sqrt_ps(d2);
      live = _mm_and_ps(live, _mm_and_ps(_mm_cmpngt_ps(d, fallEnd), _mm_cmpneq_ps(d, _mm_setzero_ps())));
      const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(ax, bx), _mm_mul_ps(ay, by)), _mm_mul_ps(az, bz));
      const __m128 cosAlpha = _mm_div_ps(dot, _mm_mul_ps(axisLength, d));
      live = _mm_and_ps(live, _mm_cmpnlt_ps(cosAlpha, cosZone)); // !(cosAlpha < cosZone)
      const int mask = _mm_movemask_ps(live);
      if (mask == 0)
      {
        continue;
      }
      const __m128 angular = _mm_mul_ps(contraction, _mm_sub_ps(one, _mm_div_ps(cosAlpha, cosZone)));
      alignas(16) float radial[4] = {1.0f, 1.0f, 1.0f, 1.0f};
      if (band)
      {
        alignas(16) float dist[4];
        _mm_store_ps(dist, d);
        for (int j = 0; j < 4; ++j)
        {
          if ((mask >> j & 1) != 0 && !(dist[j] < k.start))
          {
            radial[j] = std::cos(std::numbers::pi_v<float> / 2.0f * (dist[j] - k.start) / (k.end - k.start));
          }
        }
      }
      const __m128 f = _mm_mul_ps(angular, _mm_load_ps(radial));
      alignas(16) float nx[4], ny[4], nz[4];
      _mm_store_ps(nx, _mm_add_ps(_mm_load_ps(px), _mm_mul_ps(f, bx)));
      _mm_store_ps(ny, _mm_add_ps(_mm_load_ps(py), _mm_mul_ps(f, by)));
      _mm_store_ps(nz, _mm_add_ps(_mm_load_ps(pz), _mm_mul_ps(f, bz)));
      for (int j = 0; j < 4; ++j)
      {
        if ((mask >> j & 1) != 0)
        {
          p[3 * j] = nx[j];
          p[3 * j + 1] = ny[j];
          p[3 * j + 2] = nz[j];
          moved[static_cast<size_t>(v + j)] = 1;
          extend(box, p + 3 * j);
        }
      }
      any = true;
    }
  }
#endif
  for (; v < end; ++v) // the tail (and every vertex where there is no SSE)
  {
    if (k.displace(positions + 3 * static_cast<size_t>(v)))
    {
      moved[static_cast<size_t>(v)] = 1;
      extend(box, positions + 3 * static_cast<size_t>(v));
      any = true;
    }
  }
  return any;
}

std::vector<AnyMuscleKernel> activeKernels(const Rig& rig, const PrimitiveValues& values)
{
  std::vector<AnyMuscleKernel> kernels;
  kernels.reserve(rig.muscles.size());
  const PrimitiveLayout layout(rig);
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    AnyMuscleKernel kernel =
      muscleKernel(rig.muscles[i], values[static_cast<size_t>(layout.ofMuscle(static_cast<int>(i)))]);
    if (movesAnything(kernel))
    {
      kernels.push_back(std::move(kernel));
    }
  }
  return kernels;
}

} // namespace mien::model::detail
