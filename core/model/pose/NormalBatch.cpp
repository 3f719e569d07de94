// NormalBatch::normalise: exact square roots and divisions four lanes at a time (see
// NormalBatch.h).
#include "model/pose/NormalBatch.h"

#include "model/pose/RigidTransforms.h"

#include <cstddef>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace mien::model::detail
{

void NormalBatch::normalise(const std::optional<Eigen::Matrix3f>& head)
{
  const Eigen::Matrix3f r = head ? *head : Eigen::Matrix3f::Identity();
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
