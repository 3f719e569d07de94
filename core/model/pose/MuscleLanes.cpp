// The muscles' step of the pose evaluator: the active kernels, and MuscleKernel::displace four
// vertices at a time with SSE or eight with AVX2, on a block's coordinates (see MuscleLanes.h).
#include "model/pose/MuscleLanes.h"

#include "model/pose/Simd.h"
#include "model/pose/VectorTrig.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <utility>

#if defined(__SSE2__)
#include <immintrin.h> // exact square roots and divisions four (or eight) at a time
#endif

namespace mien::model::detail
{
namespace
{

// moved[i + j] = 1 for the bits j set in `mask` (up to eight lanes), eight flags in one store.
void flagLanes(int mask, int i, unsigned char* moved)
{
  static const auto spread = [] {
    std::array<std::uint64_t, 256> table{};
    for (int m = 0; m < 256; ++m)
    {
      for (int j = 0; j < 8; ++j)
      {
        table[static_cast<size_t>(m)] |= static_cast<std::uint64_t>(m >> j & 1) << (8 * j);
      }
    }
    return table;
  }();
  std::uint64_t flags;
  std::memcpy(&flags, moved + i, sizeof flags);
  flags |= spread[static_cast<size_t>(mask)];
  std::memcpy(moved + i, &flags, sizeof flags);
}

// The radial fall-off of the lanes in `mask` at distances `dist`, 1 in the others (and before
// the band, or where there is none), eased at its end and from the tail: as displace() computes it.
void radialLanes(const MuscleKernel& k, int mask, const float* dist, float* radial, int lanes)
{
  for (int j = 0; j < lanes; ++j)
  {
    radial[j] = 1.0f;
  }
  for (int j = 0; j < lanes; ++j)
  {
    if ((mask >> j & 1) != 0)
    {
      if (!(k.end <= k.start) && !(dist[j] < k.start))
      {
        radial[j] = cosine(std::numbers::pi_v<float> / 2.0f * (dist[j] - k.start) / (k.end - k.start));
      }
      radial[j] = k.fromTail(k.radialEnd(radial[j]), dist[j]);
    }
  }
}

#if MIEN_HAVE_AVX2
// The eight-lane twin of the SSE loop in displaceLanes below, line for line (the same IEEE
// operations in the same order; the comparisons' predicates are the SSE ones': "not greater",
// "not equal" and "not less" are true for NaN). Returns the first vertex it did not do.
// `Soft` and `SoftEnd` are k.soft and k.endSoft, template arguments so that a muscle at Waters'
// hard edge and end (every one of Waters' 18) runs a loop with no trace of either in it.
template <bool Soft, bool SoftEnd>
MIEN_TARGET_AVX2 int displaceLanes8(const MuscleKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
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
  const __m256 fallStart = _mm256_set1_ps(k.start);
  const __m256 bandWidth = _mm256_set1_ps(k.end - k.start);
  const __m256 halfPi = _mm256_set1_ps(std::numbers::pi_v<float> / 2.0f);
  const __m256 negEdge = _mm256_set1_ps(-k.edge);
  const __m256 edgeTwice = _mm256_set1_ps(k.edgeTwice);
  const __m256 edgeScale = _mm256_set1_ps(k.edgeScale);
  const __m256 endEase = _mm256_set1_ps(k.endEase);
  const __m256 endEaseTwice = _mm256_set1_ps(k.endEaseTwice);
  const __m256 endEaseScale = _mm256_set1_ps(k.endEaseScale);
  const bool softTail = k.tailReach > 0.0f;
  const __m256 tailReach = _mm256_set1_ps(k.tailReach);
  const __m256 two = _mm256_set1_ps(2.0f), three = _mm256_set1_ps(3.0f);
  // The box of the moved lanes' new coordinates (min(new, bound): a NaN leaves the bound, as
  // Eigen's extend does).
  const __m256 inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
  const __m256 negInf = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
  __m256 lowX = inf, lowY = inf, lowZ = inf, highX = negInf, highY = negInf, highZ = negInf;
  int i = 0;
  for (; i + 8 <= count; i += 8)
  {
    const __m256 vx = _mm256_load_ps(c.x + i);
    const __m256 vy = _mm256_load_ps(c.y + i);
    const __m256 vz = _mm256_load_ps(c.z + i);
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
    __m256 term = _mm256_sub_ps(one, _mm256_div_ps(cosAlpha, cosZone));
    if constexpr (Soft) // MuscleKernel::angularTerm's soft edge
    {
      const __m256 eased =
        _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(term, term), _mm256_add_ps(term, edgeTwice)), edgeScale);
      term = _mm256_blendv_ps(term, eased, _mm256_cmp_ps(term, negEdge, _CMP_GT_OQ));
    }
    const __m256 angular = _mm256_mul_ps(contraction, term);
    // The radial fall-off: 1 before its start (and where there is no band), else cosine8 of
    // π/2 (d - start) / (end - start), displace()'s operations; lanes out of reach take 0.
    __m256 radial = one;
    if (band)
    {
      const __m256 inBand = _mm256_and_ps(live, _mm256_cmp_ps(d, fallStart, _CMP_NLT_UQ));
      const __m256 arg = _mm256_div_ps(_mm256_mul_ps(halfPi, _mm256_sub_ps(d, fallStart)), bandWidth);
      radial = _mm256_blendv_ps(one, cosine8(_mm256_and_ps(arg, inBand)), inBand);
      if constexpr (SoftEnd) // MuscleKernel::radialEnd
      {
        const __m256 eased = _mm256_mul_ps(
          _mm256_mul_ps(_mm256_mul_ps(radial, radial), _mm256_sub_ps(endEaseTwice, radial)), endEaseScale);
        radial = _mm256_blendv_ps(radial, eased, _mm256_cmp_ps(radial, endEase, _CMP_LT_OQ));
      }
    }
    if (softTail) // MuscleKernel::fromTail
    {
      const __m256 q = _mm256_div_ps(d, tailReach);
      const __m256 ease = _mm256_mul_ps(_mm256_mul_ps(q, q), _mm256_sub_ps(three, _mm256_mul_ps(two, q)));
      radial = _mm256_blendv_ps(radial, _mm256_mul_ps(radial, ease), _mm256_cmp_ps(d, tailReach, _CMP_LT_OQ));
    }
    const __m256 f = _mm256_mul_ps(angular, radial);
    // The lanes out of reach keep their coordinates, bit for bit.
    const __m256 nx = _mm256_add_ps(vx, _mm256_mul_ps(f, bx));
    const __m256 ny = _mm256_add_ps(vy, _mm256_mul_ps(f, by));
    const __m256 nz = _mm256_add_ps(vz, _mm256_mul_ps(f, bz));
    _mm256_store_ps(c.x + i, _mm256_blendv_ps(vx, nx, live));
    _mm256_store_ps(c.y + i, _mm256_blendv_ps(vy, ny, live));
    _mm256_store_ps(c.z + i, _mm256_blendv_ps(vz, nz, live));
    lowX = _mm256_min_ps(_mm256_blendv_ps(inf, nx, live), lowX);
    lowY = _mm256_min_ps(_mm256_blendv_ps(inf, ny, live), lowY);
    lowZ = _mm256_min_ps(_mm256_blendv_ps(inf, nz, live), lowZ);
    highX = _mm256_max_ps(_mm256_blendv_ps(negInf, nx, live), highX);
    highY = _mm256_max_ps(_mm256_blendv_ps(negInf, ny, live), highY);
    highZ = _mm256_max_ps(_mm256_blendv_ps(negInf, nz, live), highZ);
    flagLanes(mask, i, moved);
    any = true;
  }
  if (any)
  {
    alignas(32) float lx[8], ly[8], lz[8], hx[8], hy[8], hz[8];
    _mm256_store_ps(lx, lowX);
    _mm256_store_ps(ly, lowY);
    _mm256_store_ps(lz, lowZ);
    _mm256_store_ps(hx, highX);
    _mm256_store_ps(hy, highY);
    _mm256_store_ps(hz, highZ);
    for (int j = 0; j < 8; ++j)
    {
      if (lx[j] <= hx[j]) // a lane that moved something
      {
        box.extend(Eigen::Vector3f(lx[j], ly[j], lz[j]));
        box.extend(Eigen::Vector3f(hx[j], hy[j], hz[j]));
      }
    }
  }
  return i;
}
#endif

#if MIEN_HAVE_AVX2
// The moved lanes' new coordinates, gathered into a box eight lanes at a time (min(new, bound): a
// NaN leaves the bound, as Eigen's extend does).
struct LaneBox
{
  __m256 lowX, lowY, lowZ, highX, highY, highZ;

  MIEN_TARGET_AVX2 LaneBox()
  {
    const __m256 inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
    const __m256 negInf = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
    lowX = lowY = lowZ = inf;
    highX = highY = highZ = negInf;
  }

  // Stores the new coordinates of the lanes in `live` (the others keep their bits), flags them and
  // grows the box by them.
  MIEN_TARGET_AVX2 void take(BlockCoordinates& c, int i, __m256 live, int mask, __m256 vx, __m256 vy, __m256 vz,
                             __m256 nx, __m256 ny, __m256 nz, unsigned char* moved)
  {
    const __m256 inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
    const __m256 negInf = _mm256_set1_ps(-std::numeric_limits<float>::infinity());
    _mm256_store_ps(c.x + i, _mm256_blendv_ps(vx, nx, live));
    _mm256_store_ps(c.y + i, _mm256_blendv_ps(vy, ny, live));
    _mm256_store_ps(c.z + i, _mm256_blendv_ps(vz, nz, live));
    lowX = _mm256_min_ps(_mm256_blendv_ps(inf, nx, live), lowX);
    lowY = _mm256_min_ps(_mm256_blendv_ps(inf, ny, live), lowY);
    lowZ = _mm256_min_ps(_mm256_blendv_ps(inf, nz, live), lowZ);
    highX = _mm256_max_ps(_mm256_blendv_ps(negInf, nx, live), highX);
    highY = _mm256_max_ps(_mm256_blendv_ps(negInf, ny, live), highY);
    highZ = _mm256_max_ps(_mm256_blendv_ps(negInf, nz, live), highZ);
    flagLanes(mask, i, moved);
  }

  MIEN_TARGET_AVX2 void into(Eigen::AlignedBox3f& box) const
  {
    alignas(32) float lx[8], ly[8], lz[8], hx[8], hy[8], hz[8];
    _mm256_store_ps(lx, lowX);
    _mm256_store_ps(ly, lowY);
    _mm256_store_ps(lz, lowZ);
    _mm256_store_ps(hx, highX);
    _mm256_store_ps(hy, highY);
    _mm256_store_ps(hz, highZ);
    for (int j = 0; j < 8; ++j)
    {
      if (lx[j] <= hx[j]) // a lane that moved something
      {
        box.extend(Eigen::Vector3f(lx[j], ly[j], lz[j]));
        box.extend(Eigen::Vector3f(hx[j], hy[j], hz[j]));
      }
    }
  }
};

// (a x + b y) + c z, the kernels' dot products.
MIEN_TARGET_AVX2 inline __m256 dot8(const Eigen::Vector3f& a, __m256 x, __m256 y, __m256 z)
{
  return _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(a.x()), x), _mm256_mul_ps(_mm256_set1_ps(a.y()), y)),
                       _mm256_mul_ps(_mm256_set1_ps(a.z()), z));
}

MIEN_TARGET_AVX2 inline __m256 abs8(__m256 v)
{
  return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v);
}

// x ua + y va: the sphincter's pull in the plane along one axis.
MIEN_TARGET_AVX2 inline __m256 inPlane(__m256 x, __m256 y, float ua, float va)
{
  return _mm256_add_ps(_mm256_mul_ps(x, _mm256_set1_ps(ua)), _mm256_mul_ps(y, _mm256_set1_ps(va)));
}

// SphincterKernel::displace in eight lanes, line for line. Returns the first vertex not done.
MIEN_TARGET_AVX2 int displaceSphincter8(const SphincterKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                                        Eigen::AlignedBox3f& box, bool& any)
{
  const __m256 cx = _mm256_set1_ps(k.centre.x()), cy = _mm256_set1_ps(k.centre.y()), cz = _mm256_set1_ps(k.centre.z());
  const __m256 depth = _mm256_set1_ps(k.depth);
  const __m256 lx = _mm256_set1_ps(k.lx), ly = _mm256_set1_ps(k.ly);
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 halfPi = _mm256_set1_ps(std::numbers::pi_v<float> / 2.0f);
  const __m256 contraction = _mm256_set1_ps(k.k);
  LaneBox lanes;
  int i = 0;
  for (; i + 8 <= count; i += 8)
  {
    const __m256 vx = _mm256_load_ps(c.x + i), vy = _mm256_load_ps(c.y + i), vz = _mm256_load_ps(c.z + i);
    const __m256 bx = _mm256_sub_ps(vx, cx), by = _mm256_sub_ps(vy, cy), bz = _mm256_sub_ps(vz, cz);
    const __m256 aw = abs8(dot8(k.n, bx, by, bz));
    __m256 live = _mm256_cmp_ps(aw, depth, _CMP_LT_OQ);
    if (_mm256_movemask_ps(live) == 0)
    {
      continue;
    }
    const __m256 x = dot8(k.u, bx, by, bz);
    const __m256 y = dot8(k.v, bx, by, bz);
    const __m256 xr = _mm256_div_ps(x, lx);
    const __m256 yr = _mm256_div_ps(y, ly);
    const __m256 r2 = _mm256_add_ps(_mm256_mul_ps(xr, xr), _mm256_mul_ps(yr, yr));
    live = _mm256_and_ps(
      live, _mm256_and_ps(_mm256_cmp_ps(r2, one, _CMP_LT_OQ), _mm256_cmp_ps(r2, _mm256_setzero_ps(), _CMP_NEQ_UQ)));
    const int mask = _mm256_movemask_ps(live);
    if (mask == 0)
    {
      continue;
    }
    // Lanes out of reach take 0 into the square root and the cosines (their results are dropped).
    const __m256 r = _mm256_sqrt_ps(_mm256_and_ps(r2, live));
    const __m256 profile = k.cosineProfile ? cosine8(_mm256_mul_ps(halfPi, r)) : _mm256_sub_ps(one, r);
    const __m256 across = cosine8(_mm256_and_ps(_mm256_div_ps(_mm256_mul_ps(halfPi, aw), depth), live));
    const __m256 f = _mm256_mul_ps(_mm256_mul_ps(contraction, profile), across);
    const __m256 nx = _mm256_sub_ps(vx, _mm256_mul_ps(f, inPlane(x, y, k.u.x(), k.v.x())));
    const __m256 ny = _mm256_sub_ps(vy, _mm256_mul_ps(f, inPlane(x, y, k.u.y(), k.v.y())));
    const __m256 nz = _mm256_sub_ps(vz, _mm256_mul_ps(f, inPlane(x, y, k.u.z(), k.v.z())));
    lanes.take(c, i, live, mask, vx, vy, vz, nx, ny, nz, moved);
    any = true;
  }
  if (any)
  {
    lanes.into(box);
  }
  return i;
}

// Waters' radial fall-off (SheetKernel::falloff) in eight lanes: 1 before start (or with no band),
// else the cosine; lanes not in `live` take 1.
MIEN_TARGET_AVX2 inline __m256 falloff8(__m256 x, float start, float end, __m256 live)
{
  const __m256 one = _mm256_set1_ps(1.0f);
  if (end <= start)
  {
    return one;
  }
  const __m256 s = _mm256_set1_ps(start);
  const __m256 in = _mm256_and_ps(live, _mm256_cmp_ps(x, s, _CMP_NLT_UQ));
  const __m256 arg = _mm256_div_ps(_mm256_mul_ps(_mm256_set1_ps(std::numbers::pi_v<float> / 2.0f), _mm256_sub_ps(x, s)),
                                   _mm256_set1_ps(end - start));
  return _mm256_blendv_ps(one, cosine8(_mm256_and_ps(arg, in)), in);
}

// SheetKernel::displace in eight lanes, line for line. Returns the first vertex not done.
MIEN_TARGET_AVX2 int displaceSheet8(const SheetKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                                    Eigen::AlignedBox3f& box, bool& any)
{
  const __m256 ox = _mm256_set1_ps(k.origin.x()), oy = _mm256_set1_ps(k.origin.y()), oz = _mm256_set1_ps(k.origin.z());
  const __m256 length = _mm256_set1_ps(k.length);
  const __m256 halfWidth = _mm256_set1_ps(k.halfWidth);
  const __m256 depth = _mm256_set1_ps(k.depth);
  const __m256 halfPi = _mm256_set1_ps(std::numbers::pi_v<float> / 2.0f);
  const __m256 contraction = _mm256_set1_ps(k.k);
  LaneBox lanes;
  int i = 0;
  for (; i + 8 <= count; i += 8)
  {
    const __m256 vx = _mm256_load_ps(c.x + i), vy = _mm256_load_ps(c.y + i), vz = _mm256_load_ps(c.z + i);
    const __m256 bx = _mm256_sub_ps(vx, ox), by = _mm256_sub_ps(vy, oy), bz = _mm256_sub_ps(vz, oz);
    const __m256 s = dot8(k.f, bx, by, bz);
    __m256 live =
      _mm256_and_ps(_mm256_cmp_ps(s, _mm256_setzero_ps(), _CMP_GT_OQ), _mm256_cmp_ps(s, length, _CMP_LT_OQ));
    if (_mm256_movemask_ps(live) == 0)
    {
      continue;
    }
    const __m256 t = abs8(dot8(k.a, bx, by, bz));
    const __m256 w = abs8(dot8(k.n, bx, by, bz));
    live =
      _mm256_and_ps(live, _mm256_and_ps(_mm256_cmp_ps(t, halfWidth, _CMP_LT_OQ), _mm256_cmp_ps(w, depth, _CMP_LT_OQ)));
    const int mask = _mm256_movemask_ps(live);
    if (mask == 0)
    {
      continue;
    }
    const __m256 along = falloff8(s, k.alongStart, k.length, live);
    const __m256 across = falloff8(t, k.acrossStart, k.halfWidth, live);
    const __m256 deep = cosine8(_mm256_and_ps(_mm256_div_ps(_mm256_mul_ps(halfPi, w), depth), live));
    const __m256 pull = _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(contraction, along), across), deep), s);
    const __m256 nx = _mm256_sub_ps(vx, _mm256_mul_ps(pull, _mm256_set1_ps(k.f.x())));
    const __m256 ny = _mm256_sub_ps(vy, _mm256_mul_ps(pull, _mm256_set1_ps(k.f.y())));
    const __m256 nz = _mm256_sub_ps(vz, _mm256_mul_ps(pull, _mm256_set1_ps(k.f.z())));
    lanes.take(c, i, live, mask, vx, vy, vz, nx, ny, nz, moved);
    any = true;
  }
  if (any)
  {
    lanes.into(box);
  }
  return i;
}
#endif

// The other kinds' lanes where there are, then vertex by vertex.
template <typename Kernel>
bool displaceKind(const Kernel& k, BlockCoordinates& c, int count, unsigned char* moved, Eigen::AlignedBox3f& box,
                  int (*lanes)(const Kernel&, BlockCoordinates&, int, unsigned char*, Eigen::AlignedBox3f&, bool&))
{
  bool any = false;
  int i = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    i = lanes(k, c, count, moved, box, any);
  }
#else
  (void)lanes;
#endif
  for (; i < count; ++i)
  {
    any |= displaceOne(k, c, i, moved, box);
  }
  return any;
}

} // namespace

bool displaceLanes(const SphincterKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                   Eigen::AlignedBox3f& box)
{
#if MIEN_HAVE_AVX2
  return displaceKind(k, c, count, moved, box, displaceSphincter8);
#else
  return displaceKind<SphincterKernel>(k, c, count, moved, box, nullptr);
#endif
}

bool displaceLanes(const SheetKernel& k, BlockCoordinates& c, int count, unsigned char* moved, Eigen::AlignedBox3f& box)
{
#if MIEN_HAVE_AVX2
  return displaceKind(k, c, count, moved, box, displaceSheet8);
#else
  return displaceKind<SheetKernel>(k, c, count, moved, box, nullptr);
#endif
}

// One function on purpose: it is MuscleKernel::displace written out for four lanes, step for
// step in displace()'s order so that the two read side by side and stay bit for bit the same,
// and it is the evaluator's hottest loop.
bool displaceLanes(const MuscleKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                   Eigen::AlignedBox3f& box)
{
  bool any = false;
  int i = 0;
#if MIEN_HAVE_AVX2
  if (k.axisLength != 0.0f && simdLevel() == SimdLevel::Avx2)
  {
    const auto lanes8 = k.soft ? (k.endSoft ? displaceLanes8<true, true> : displaceLanes8<true, false>)
                               : (k.endSoft ? displaceLanes8<false, true> : displaceLanes8<false, false>);
    i = lanes8(k, c, count, moved, box, any);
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
    const __m128 negEdge = _mm_set1_ps(-k.edge);
    const __m128 edgeTwice = _mm_set1_ps(k.edgeTwice);
    const __m128 edgeScale = _mm_set1_ps(k.edgeScale);
    for (; i + 4 <= count; i += 4)
    {
      const __m128 vx = _mm_load_ps(c.x + i);
      const __m128 vy = _mm_load_ps(c.y + i);
      const __m128 vz = _mm_load_ps(c.z + i);
      const __m128 bx = _mm_sub_ps(vx, tx);
      const __m128 by = _mm_sub_ps(vy, ty);
      const __m128 bz = _mm_sub_ps(vz, tz);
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
      __m128 term = _mm_sub_ps(one, _mm_div_ps(cosAlpha, cosZone));
      if (k.soft) // MuscleKernel::angularTerm's soft edge
      {
        const __m128 eased = _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(term, term), _mm_add_ps(term, edgeTwice)), edgeScale);
        const __m128 inEdge = _mm_cmpgt_ps(term, negEdge);
        term = _mm_or_ps(_mm_and_ps(inEdge, eased), _mm_andnot_ps(inEdge, term));
      }
      const __m128 angular = _mm_mul_ps(contraction, term);
      alignas(16) float dist[4];
      alignas(16) float radial[4];
      _mm_store_ps(dist, d);
      radialLanes(k, mask, dist, radial, 4);
      const __m128 f = _mm_mul_ps(angular, _mm_load_ps(radial));
      // The lanes out of reach keep their coordinates, bit for bit (and-or select).
      const auto keep = [&](__m128 old, __m128 now) {
        return _mm_or_ps(_mm_and_ps(live, now), _mm_andnot_ps(live, old));
      };
      _mm_store_ps(c.x + i, keep(vx, _mm_add_ps(vx, _mm_mul_ps(f, bx))));
      _mm_store_ps(c.y + i, keep(vy, _mm_add_ps(vy, _mm_mul_ps(f, by))));
      _mm_store_ps(c.z + i, keep(vz, _mm_add_ps(vz, _mm_mul_ps(f, bz))));
      for (int j = 0; j < 4; ++j)
      {
        if ((mask >> j & 1) != 0)
        {
          const auto at = static_cast<size_t>(i + j);
          moved[at] = 1;
          box.extend(Eigen::Vector3f(c.x[at], c.y[at], c.z[at]));
        }
      }
      any = true;
    }
  }
#endif
  for (; i < count; ++i) // the tail (and every vertex where there is no SSE)
  {
    any |= displaceOne(k, c, i, moved, box);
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
