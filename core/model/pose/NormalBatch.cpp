// NormalBatch::normalise: exact square roots and divisions four lanes at a time (see
// NormalBatch.h).
#include "model/pose/NormalBatch.h"

#include "model/pose/RigidTransforms.h"
#include "model/pose/Simd.h"
#include "model/pose/Xyz8.h"

#include <cstddef>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace mien::model::detail
{
namespace
{

#if MIEN_HAVE_AVX2
// Row k of r times (x, y, z), plus the zero pivot, as rotateColumns turns a normal.
MIEN_TARGET_AVX2 inline __m256 turnedRow(const Eigen::Matrix3f& r, int k, __m256 vx, __m256 vy, __m256 vz)
{
  const __m256 sum =
    _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(r(k, 0)), vx), _mm256_mul_ps(_mm256_set1_ps(r(k, 1)), vy)),
                  _mm256_mul_ps(_mm256_set1_ps(r(k, 2)), vz));
  return _mm256_add_ps(_mm256_setzero_ps(), sum);
}

// The eight-lane twin of normalise()'s SSE loop below, operation for operation.
MIEN_TARGET_AVX2 void normalise8(NormalBatch& b, const Eigen::Matrix3f& r, bool turn)
{
  for (int i = 0; i < b.count; i += 8) // the arrays' capacity is a multiple of 8
  {
    const auto at = static_cast<size_t>(i);
    __m256 vx = _mm256_load_ps(b.x.data() + at);
    __m256 vy = _mm256_load_ps(b.y.data() + at);
    __m256 vz = _mm256_load_ps(b.z.data() + at);
    const __m256 len =
      _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(vx, vx), _mm256_add_ps(_mm256_mul_ps(vy, vy), _mm256_mul_ps(vz, vz))));
    _mm256_store_ps(b.length.data() + at, len);
    vx = _mm256_div_ps(vx, len);
    vy = _mm256_div_ps(vy, len);
    vz = _mm256_div_ps(vz, len);
    if (turn)
    {
      const __m256 rx = turnedRow(r, 0, vx, vy, vz), ry = turnedRow(r, 1, vx, vy, vz), rz = turnedRow(r, 2, vx, vy, vz);
      vx = rx;
      vy = ry;
      vz = rz;
    }
    _mm256_store_ps(b.x.data() + at, vx);
    _mm256_store_ps(b.y.data() + at, vy);
    _mm256_store_ps(b.z.data() + at, vz);
  }
}

// triangleCrosses' SSE loop below two triangles to a register (one in each 128-bit half: the
// same shuffles, subtractions and products); returns the triangles done.
MIEN_TARGET_AVX2 int triangleCrosses2(const float* positions, const int* corners, int count, float* crosses)
{
  const __m256 xyz = _mm256_castsi256_ps(_mm256_setr_epi32(-1, -1, -1, 0, -1, -1, -1, 0));
  const auto corner = [positions](int v) { return positions + 3 * static_cast<size_t>(v); };
  int i = 0;
  for (; i + 2 <= count; i += 2)
  {
    const int* c = corners + 3 * i;
    const __m256 p0 = _mm256_loadu2_m128(corner(c[3]), corner(c[0]));
    const __m256 e = _mm256_sub_ps(_mm256_loadu2_m128(corner(c[4]), corner(c[1])), p0);
    const __m256 f = _mm256_sub_ps(_mm256_loadu2_m128(corner(c[5]), corner(c[2])), p0);
    const __m256 eYzx = _mm256_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1));
    const __m256 eZxy = _mm256_shuffle_ps(e, e, _MM_SHUFFLE(3, 1, 0, 2));
    const __m256 fYzx = _mm256_shuffle_ps(f, f, _MM_SHUFFLE(3, 0, 2, 1));
    const __m256 fZxy = _mm256_shuffle_ps(f, f, _MM_SHUFFLE(3, 1, 0, 2));
    const __m256 cross = _mm256_sub_ps(_mm256_mul_ps(eYzx, fZxy), _mm256_mul_ps(eZxy, fYzx));
    _mm256_storeu_ps(crosses + 4 * static_cast<size_t>(i), _mm256_and_ps(cross, xyz));
  }
  return i;
}
MIEN_TARGET_AVX2 int storeRun8(const NormalBatch& b, float* dst)
{
  int i = 0;
  for (; i + 8 <= b.count; i += 8)
  {
    const auto at = static_cast<size_t>(i);
    storeXyz8(dst + 3 * at, _mm256_load_ps(b.x.data() + at), _mm256_load_ps(b.y.data() + at),
              _mm256_load_ps(b.z.data() + at));
  }
  return i;
}
#endif

} // namespace

void NormalBatch::storeRun(float* dst) const
{
  int i = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    i = storeRun8(*this, dst);
  }
#endif
  for (; i < count; ++i)
  {
    const auto at = static_cast<size_t>(i);
    dst[3 * at] = x[at];
    dst[3 * at + 1] = y[at];
    dst[3 * at + 2] = z[at];
  }
}

void triangleCrosses(const float* positions, const int* corners, int count, float* crosses)
{
  int first = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    first = triangleCrosses2(positions, corners, count, crosses);
  }
#endif
  corners += 3 * first;
  crosses += 4 * static_cast<size_t>(first);
  count -= first;
#if defined(__SSE2__)
  // A corner's xyz and the float after it in one load (the caller pads the array); the cross
  // product from shuffles of the two edges: lane by lane (e.y f.z - e.z f.y, e.z f.x - e.x f.z,
  // e.x f.y - e.y f.x), Eigen's cross. The fourth lane is cleared.
  const __m128 xyz = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
  for (int i = 0; i < count; ++i)
  {
    const __m128 p0 = _mm_loadu_ps(positions + 3 * static_cast<size_t>(corners[3 * i]));
    const __m128 e = _mm_sub_ps(_mm_loadu_ps(positions + 3 * static_cast<size_t>(corners[3 * i + 1])), p0);
    const __m128 f = _mm_sub_ps(_mm_loadu_ps(positions + 3 * static_cast<size_t>(corners[3 * i + 2])), p0);
    const __m128 eYzx = _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 0, 2, 1));
    const __m128 eZxy = _mm_shuffle_ps(e, e, _MM_SHUFFLE(3, 1, 0, 2));
    const __m128 fYzx = _mm_shuffle_ps(f, f, _MM_SHUFFLE(3, 0, 2, 1));
    const __m128 fZxy = _mm_shuffle_ps(f, f, _MM_SHUFFLE(3, 1, 0, 2));
    const __m128 cross = _mm_sub_ps(_mm_mul_ps(eYzx, fZxy), _mm_mul_ps(eZxy, fYzx));
    _mm_store_ps(crosses + 4 * static_cast<size_t>(i), _mm_and_ps(cross, xyz));
  }
#else
  for (int i = 0; i < count; ++i)
  {
    const float* p0 = positions + 3 * static_cast<size_t>(corners[3 * i]);
    const float* p1 = positions + 3 * static_cast<size_t>(corners[3 * i + 1]);
    const float* p2 = positions + 3 * static_cast<size_t>(corners[3 * i + 2]);
    const float ex = p1[0] - p0[0], ey = p1[1] - p0[1], ez = p1[2] - p0[2];
    const float fx = p2[0] - p0[0], fy = p2[1] - p0[1], fz = p2[2] - p0[2];
    float* c = crosses + 4 * static_cast<size_t>(i);
    c[0] = ey * fz - ez * fy;
    c[1] = ez * fx - ex * fz;
    c[2] = ex * fy - ey * fx;
    c[3] = 0.0f;
  }
#endif
}

void sumCrosses(const float* crosses, const std::uint16_t* slots, const std::uint16_t* counts, const int* vertices,
                int count, NormalBatch& batch)
{
  batch.count = count;
  for (int i = 0; i < count; ++i)
  {
    const auto at = static_cast<size_t>(i);
    batch.vertex[at] = vertices[i];
    const int n = counts[i];
#if defined(__SSE2__)
    const auto cross = [&](int k) { return _mm_load_ps(crosses + 4 * static_cast<size_t>(slots[k])); };
    __m128 s = _mm_setzero_ps(); // 0 + c0 + c1 + ..., as Eigen's sum of Vector3f from Zero()
    if (n == 6)                  // the usual valence, straight through
    {
      s = _mm_add_ps(
        _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_add_ps(s, cross(0)), cross(1)), cross(2)), cross(3)), cross(4)),
        cross(5));
    }
    else
    {
      for (int k = 0; k < n; ++k)
      {
        s = _mm_add_ps(s, cross(k));
      }
    }
    batch.x[at] = _mm_cvtss_f32(s);
    batch.y[at] = _mm_cvtss_f32(_mm_shuffle_ps(s, s, _MM_SHUFFLE(1, 1, 1, 1)));
    batch.z[at] = _mm_cvtss_f32(_mm_shuffle_ps(s, s, _MM_SHUFFLE(2, 2, 2, 2)));
#else
    float sum[3] = {0.0f, 0.0f, 0.0f};
    for (int k = 0; k < n; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        sum[a] += crosses[4 * static_cast<size_t>(slots[k]) + static_cast<size_t>(a)];
      }
    }
    batch.x[at] = sum[0];
    batch.y[at] = sum[1];
    batch.z[at] = sum[2];
#endif
    slots += n;
  }
}

void NormalBatch::normalise(const std::optional<Eigen::Matrix3f>& head)
{
  const Eigen::Matrix3f r = head ? *head : Eigen::Matrix3f::Identity();
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    normalise8(*this, r, head.has_value());
    return;
  }
#endif
  for (int i = 0; i < count; i += 4) // the arrays' capacity is a multiple of 4
  {
    const auto at = static_cast<size_t>(i);
#if defined(__SSE2__)
    __m128 vx = _mm_load_ps(x.data() + at);
    __m128 vy = _mm_load_ps(y.data() + at);
    __m128 vz = _mm_load_ps(z.data() + at);
    // Eigen's unrolled squaredNorm of a Vector3f: x² + (y² + z²).
    const __m128 len = _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(vx, vx), _mm_add_ps(_mm_mul_ps(vy, vy), _mm_mul_ps(vz, vz))));
    _mm_store_ps(length.data() + at, len);
    vx = _mm_div_ps(vx, len);
    vy = _mm_div_ps(vy, len);
    vz = _mm_div_ps(vz, len);
    if (head)
    {
      const auto row = [&](int k) {
        const __m128 sum =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(r(k, 0)), vx), _mm_mul_ps(_mm_set1_ps(r(k, 1)), vy)),
                     _mm_mul_ps(_mm_set1_ps(r(k, 2)), vz));
        return _mm_add_ps(_mm_setzero_ps(), sum); // rotateColumns adds the (zero) pivot
      };
      const __m128 rx = row(0), ry = row(1), rz = row(2);
      vx = rx;
      vy = ry;
      vz = rz;
    }
    _mm_store_ps(x.data() + at, vx);
    _mm_store_ps(y.data() + at, vy);
    _mm_store_ps(z.data() + at, vz);
#else
    for (size_t j = at; j < at + 4; ++j)
    {
      const Eigen::Vector3f sum(x[j], y[j], z[j]);
      length[j] = sum.norm();
      Eigen::Vector3f n = sum / length[j];
      if (head)
      {
        Eigen::Vector3f turned;
        rotateColumns(r, Eigen::Vector3f::Zero(), n.data(), turned.data(), 1);
        n = turned;
      }
      x[j] = n.x();
      y[j] = n.y();
      z[j] = n.z();
    }
#endif
  }
}

} // namespace mien::model::detail
