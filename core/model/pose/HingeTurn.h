#pragma once
// Internal to the pose evaluator (a detail, not model API): a tag turned about its hinge (the jaw,
// the eyelids). What a pose asks of one hinge, and Rodrigues' formula written out once, one vertex
// at a time and eight lanes at a time (AVX2), so that every path that turns a tag (the reference
// loop, the tag pass, the block pass) does the same operations in the same order.

#include "model/pose/Simd.h"
#include "model/rig/Face.h"

#include <Eigen/Core>

#include <optional>

#if MIEN_HAVE_AVX2
#include <immintrin.h>
#endif

namespace mien::model::detail
{

// A hinge's turn in one pose: its tag's vertices turn about `pivot` and the unit axis `u`, each by
// `angle` (radians) × its weight.
struct HingeTurn
{
  const Tag* tag = nullptr;
  Eigen::Vector3f u;
  Eigen::Vector3f pivot;
  float angle = 0.0f;
};

// The turn `degrees` asks of `hinge`; none when it turns nothing (no angle, no such tag, no axis).
std::optional<HingeTurn> hingeTurn(const Face& face, const TagRotation& hinge, float degrees);

// Rodrigues' formula with q = p - pivot:
// p' = pivot + ((c q + s (u × q)) + ((1 - c) (u · q)) u), with s and c the angle's sine and cosine.
inline void turnAboutHinge(const Eigen::Vector3f& u, const Eigen::Vector3f& pivot, float s, float c, float* p)
{
  const float qx = p[0] - pivot.x(), qy = p[1] - pivot.y(), qz = p[2] - pivot.z();
  const float kx = u.y() * qz - u.z() * qy;
  const float ky = u.z() * qx - u.x() * qz;
  const float kz = u.x() * qy - u.y() * qx;
  const float along = (1.0f - c) * ((u.x() * qx + u.y() * qy) + u.z() * qz);
  p[0] = pivot.x() + ((c * qx + s * kx) + along * u.x());
  p[1] = pivot.y() + ((c * qy + s * ky) + along * u.y());
  p[2] = pivot.z() + ((c * qz + s * kz) + along * u.z());
}

#if MIEN_HAVE_AVX2
// One axis of turnAboutHinge's result: p + ((c q + s k) + along u).
MIEN_TARGET_AVX2 inline __m256 turnedAxis(__m256 p, __m256 q, __m256 k, __m256 u, __m256 s, __m256 c, __m256 along)
{
  return _mm256_add_ps(p,
                       _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(c, q), _mm256_mul_ps(s, k)), _mm256_mul_ps(along, u)));
}

// turnAboutHinge on eight points (x, y, z lanes) in place, lane j by sine s[j] and cosine c[j].
MIEN_TARGET_AVX2 inline void turnAboutHinge8(const Eigen::Vector3f& axis, const Eigen::Vector3f& centre, __m256 s,
                                             __m256 c, __m256& x, __m256& y, __m256& z)
{
  const __m256 ux = _mm256_set1_ps(axis.x()), uy = _mm256_set1_ps(axis.y()), uz = _mm256_set1_ps(axis.z());
  const __m256 px = _mm256_set1_ps(centre.x()), py = _mm256_set1_ps(centre.y()), pz = _mm256_set1_ps(centre.z());
  const __m256 qx = _mm256_sub_ps(x, px);
  const __m256 qy = _mm256_sub_ps(y, py);
  const __m256 qz = _mm256_sub_ps(z, pz);
  const __m256 kx = _mm256_sub_ps(_mm256_mul_ps(uy, qz), _mm256_mul_ps(uz, qy));
  const __m256 ky = _mm256_sub_ps(_mm256_mul_ps(uz, qx), _mm256_mul_ps(ux, qz));
  const __m256 kz = _mm256_sub_ps(_mm256_mul_ps(ux, qy), _mm256_mul_ps(uy, qx));
  const __m256 along =
    _mm256_mul_ps(_mm256_sub_ps(_mm256_set1_ps(1.0f), c),
                  _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(ux, qx), _mm256_mul_ps(uy, qy)), _mm256_mul_ps(uz, qz)));
  x = turnedAxis(px, qx, kx, ux, s, c, along);
  y = turnedAxis(py, qy, ky, uy, s, c, along);
  z = turnedAxis(pz, qz, kz, uz, s, c, along);
}
#endif

} // namespace mien::model::detail
