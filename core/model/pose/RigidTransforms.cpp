// The rigid parts of a pose: the fixed primitives' values, tag rotations (jaw, eyelids), rigid
// rotations of column runs, the eyes and the head (see RigidTransforms.h).
#include "model/pose/RigidTransforms.h"

#include "model/base/Trig.h"
#include "model/pose/HingeTurn.h"
#include "model/pose/Simd.h"
#include "model/pose/VectorTrig.h"
#include "model/pose/Xyz8.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <numbers>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace mien::model::detail
{
namespace
{

float radians(float degrees)
{
  return degrees * std::numbers::pi_v<float> / 180.0f;
}

// Rotation about x by `xDegrees`, then about y by `yDegrees` (right-handed, world axes).
Eigen::Matrix3f rotationXY(float xDegrees, float yDegrees)
{
  return (Eigen::AngleAxisf(radians(yDegrees), Eigen::Vector3f::UnitY()) *
          Eigen::AngleAxisf(radians(xDegrees), Eigen::Vector3f::UnitX()))
    .toRotationMatrix();
}

// The same in place, through a small buffer so that source and destination never overlap.
void rotateInPlace(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, Eigen::Matrix3Xf& columns, int begin,
                   int end)
{
  constexpr int chunk = 256;
  float buffer[3 * chunk];
  for (int first = begin; first < end; first += chunk)
  {
    const int count = std::min(chunk, end - first);
    float* data = columns.col(first).data();
    std::copy(data, data + 3 * count, buffer);
    rotateColumns(r, pivot, buffer, data, count);
  }
}

void rotatePositions(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, Eigen::Matrix3Xf& positions, int begin,
                     int end)
{
  rotateInPlace(r, pivot, positions, begin, end);
}

void rigidRotate(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, Eigen::Matrix3Xf& positions,
                 Eigen::Matrix3Xf& normals, int begin, int end)
{
  rotateInPlace(r, pivot, positions, begin, end);
  rotateInPlace(r, Eigen::Vector3f::Zero(), normals, begin, end);
}

void poseEye(const TriangleMesh& eye, const Eigen::Vector3f& centre, float xDegrees, float yDegrees,
             Eigen::Matrix3Xf& positions, Eigen::Matrix3Xf& normals)
{
  positions = eye.restPositions();
  normals = eye.restNormals();
  if (xDegrees != 0.0f || yDegrees != 0.0f)
  {
    rigidRotate(rotationXY(xDegrees, yDegrees), centre, positions, normals, 0, eye.vertexCount());
  }
}

#if MIEN_HAVE_AVX2
// turnAboutHinge on the tag's entries [begin, end) eight at a time, each by sinCos8(angle × its
// weight) (sinCos' bits), entries of weight 0 left alone; flags the patch of each vertex it
// moves. Returns the first entry it did not do.
MIEN_TARGET_AVX2 size_t turnLanes8(const Tag& tag, const Eigen::Vector3f& u, const Eigen::Vector3f& pivot, float angle,
                                   size_t begin, size_t end, float* positions, const int* patchOf,
                                   unsigned char* patchMoved)
{
  const __m256 a = _mm256_set1_ps(angle);
  size_t i = begin;
  for (; i + 8 <= end; i += 8)
  {
    const __m256 w = _mm256_loadu_ps(tag.weights.data() + i);
    const int live = _mm256_movemask_ps(_mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_NEQ_UQ));
    if (live == 0)
    {
      continue;
    }
    const int* v = tag.vertices.data() + i;
    // Eight vertices in a run (the usual case: tags list them in order) load and store as one.
    const __m256i expected = _mm256_add_epi32(_mm256_set1_epi32(v[0]), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    const bool run =
      _mm256_movemask_epi8(_mm256_cmpeq_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(v)), expected)) == -1;
    alignas(32) float x[8], y[8], z[8];
    __m256 vx, vy, vz;
    if (run)
    {
      loadXyz8(positions + 3 * static_cast<size_t>(v[0]), vx, vy, vz);
    }
    else
    {
      for (int j = 0; j < 8; ++j)
      {
        const float* p = positions + 3 * static_cast<size_t>(v[j]);
        x[j] = p[0];
        y[j] = p[1];
        z[j] = p[2];
      }
      vx = _mm256_load_ps(x);
      vy = _mm256_load_ps(y);
      vz = _mm256_load_ps(z);
    }
    __m256 s, c;
    sinCos8(_mm256_mul_ps(a, w), s, c);
    __m256 tx = vx, ty = vy, tz = vz;
    turnAboutHinge8(u, pivot, s, c, tx, ty, tz);
    if (run && live == 0xff)
    {
      storeXyz8(positions + 3 * static_cast<size_t>(v[0]), tx, ty, tz);
      for (int j = 0; j < 8; ++j)
      {
        std::atomic_ref<unsigned char>(patchMoved[patchOf[v[j]]]).store(1, std::memory_order_relaxed);
      }
      continue;
    }
    _mm256_store_ps(x, tx);
    _mm256_store_ps(y, ty);
    _mm256_store_ps(z, tz);
    for (int j = 0; j < 8; ++j)
    {
      if ((live >> j & 1) == 0)
      {
        continue;
      }
      float* p = positions + 3 * static_cast<size_t>(v[j]);
      p[0] = x[j];
      p[1] = y[j];
      p[2] = z[j];
      std::atomic_ref<unsigned char>(patchMoved[patchOf[v[j]]]).store(1, std::memory_order_relaxed);
    }
  }
  return i;
}
#endif

} // namespace

std::optional<HingeTurn> hingeTurn(const Face& face, const TagRotation& hinge, float degrees)
{
  const Tag* tag = face.tags.find(hinge.tag);
  if (degrees == 0.0f || tag == nullptr || hinge.axis.squaredNorm() == 0.0f)
  {
    return std::nullopt;
  }
  return HingeTurn{tag, hinge.axis.normalized(), hinge.pivot, radians(degrees)};
}

Fixed fixedValues(const Face& face, const PrimitiveValues& values)
{
  const PrimitiveLayout layout(face.rig);
  if (values.size() != static_cast<size_t>(layout.size()))
  {
    throw std::invalid_argument("pose has " + std::to_string(values.size()) + " primitive values, the rig has " +
                                std::to_string(layout.size()));
  }
  const auto value = [&](PrimitiveKind kind) { return values[static_cast<size_t>(layout.of(kind))]; };
  Fixed f{value(PrimitiveKind::Jaw),       value(PrimitiveKind::LeftEyelid), value(PrimitiveKind::RightEyelid),
          value(PrimitiveKind::LeftEyeX),  value(PrimitiveKind::LeftEyeY),   value(PrimitiveKind::RightEyeX),
          value(PrimitiveKind::RightEyeY), value(PrimitiveKind::HeadX),      value(PrimitiveKind::HeadY)};
  // The upper lids follow the gaze's pitch (Rig::lidsFollowGaze): an eye turned up (negative
  // about x) lifts its lid (negative: opening), one turned down lowers it.
  const float follow = face.rig.lidsFollowGaze;
  if (follow != 0.0f)
  {
    f.leftEyelid += follow * f.leftEyeX;
    f.rightEyelid += follow * f.rightEyeX;
  }
  return f;
}

template <bool Parallel>
const Tag* rotateTag(const Face& face, const TagRotation& hinge, float degrees, Eigen::Matrix3Xf& positions,
                     const int* patchOf, unsigned char* patchMoved)
{
  const std::optional<HingeTurn> turn = hingeTurn(face, hinge, degrees);
  if (!turn)
  {
    return nullptr;
  }
  const Tag* tag = turn->tag;
  const Eigen::Vector3f& u = turn->u;
  const float angle = turn->angle;
  // A tag's vertices are distinct, so chunks of it may rotate in parallel. Each vertex turns by
  // its own angle (Rodrigues' formula: one sine and cosine, no matrix), eight at a time in the
  // fast path where simdLevel() is AVX2.
  const auto rotateRange = [&](size_t begin, size_t end) {
    float lastWeight = 0.0f;
    float s = 0.0f;
    float c = 1.0f;
    size_t first = begin;
#if MIEN_HAVE_AVX2
    if (patchMoved != nullptr && simdLevel() == SimdLevel::Avx2)
    {
      first = turnLanes8(*tag, u, hinge.pivot, angle, begin, end, positions.data(), patchOf, patchMoved);
    }
#endif
    for (size_t i = first; i < end; ++i)
    {
      const float w = tag->weights[i];
      if (w == 0.0f)
      {
        continue;
      }
      const int v = tag->vertices[i];
      if (w != lastWeight) // runs of equal weight (the fully tagged core) share one sine and cosine
      {
        const SinCos sc = sinCos(angle * w);
        s = sc.sin;
        c = sc.cos;
        lastWeight = w;
      }
      turnAboutHinge(u, hinge.pivot, s, c, positions.col(v).data());
      if (patchMoved != nullptr) // chunks of the tag share patches: one flag, stored by any of them
      {
        std::atomic_ref<unsigned char>(patchMoved[patchOf[v]]).store(1, std::memory_order_relaxed);
      }
    }
  };
  if constexpr (Parallel)
  {
    tbb::parallel_for(
      tbb::blocked_range<size_t>(0, tag->vertices.size(), 2048),
      [&](const tbb::blocked_range<size_t>& range) { rotateRange(range.begin(), range.end()); },
      tbb::simple_partitioner()); // small tasks, as the evaluator's (PoseEvaluator.cpp)
  }
  else
  {
    rotateRange(0, tag->vertices.size());
  }
  return tag;
}

template const Tag* rotateTag<true>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, const int*,
                                    unsigned char*);
template const Tag* rotateTag<false>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, const int*,
                                     unsigned char*);

// Written out on non-overlapping arrays so that the compiler vectorises it (Eigen's per-column
// product does not, and a possibly aliasing loop stays scalar).
void rotateColumns(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, const float* __restrict src,
                   float* __restrict dst, int count)
{
  const float r00 = r(0, 0), r01 = r(0, 1), r02 = r(0, 2);
  const float r10 = r(1, 0), r11 = r(1, 1), r12 = r(1, 2);
  const float r20 = r(2, 0), r21 = r(2, 1), r22 = r(2, 2);
  const float px = pivot.x(), py = pivot.y(), pz = pivot.z();
  for (int v = 0; v < count; ++v)
  {
    const float x = src[3 * v] - px, y = src[3 * v + 1] - py, z = src[3 * v + 2] - pz;
    dst[3 * v] = px + (r00 * x + r01 * y + r02 * z);
    dst[3 * v + 1] = py + (r10 * x + r11 * y + r12 * z);
    dst[3 * v + 2] = pz + (r20 * x + r21 * y + r22 * z);
  }
}

#if MIEN_HAVE_AVX2
namespace
{

// p + ((a x + b y) + c z), rotateColumns' row.
MIEN_TARGET_AVX2 inline __m256 turnedRow(__m256 a, __m256 b, __m256 c, __m256 p, __m256 x, __m256 y, __m256 z)
{
  return _mm256_add_ps(p, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(a, x), _mm256_mul_ps(b, y)), _mm256_mul_ps(c, z)));
}

// rotateColumns eight columns at a time: 24 floats in three registers, split into x, y and z
// lanes (Xyz8.h), the same operations in the same order, and put back together. Returns the
// columns done.
MIEN_TARGET_AVX2 int rotateColumns8(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, const float* __restrict src,
                                    float* __restrict dst, int count)
{
  const __m256 r00 = _mm256_set1_ps(r(0, 0)), r01 = _mm256_set1_ps(r(0, 1)), r02 = _mm256_set1_ps(r(0, 2));
  const __m256 r10 = _mm256_set1_ps(r(1, 0)), r11 = _mm256_set1_ps(r(1, 1)), r12 = _mm256_set1_ps(r(1, 2));
  const __m256 r20 = _mm256_set1_ps(r(2, 0)), r21 = _mm256_set1_ps(r(2, 1)), r22 = _mm256_set1_ps(r(2, 2));
  const __m256 px = _mm256_set1_ps(pivot.x()), py = _mm256_set1_ps(pivot.y()), pz = _mm256_set1_ps(pivot.z());
  int v = 0;
  for (; v + 8 <= count; v += 8)
  {
    __m256 x, y, z;
    loadXyz8(src + 3 * static_cast<size_t>(v), x, y, z);
    x = _mm256_sub_ps(x, px);
    y = _mm256_sub_ps(y, py);
    z = _mm256_sub_ps(z, pz);
    const __m256 ox = turnedRow(r00, r01, r02, px, x, y, z);
    const __m256 oy = turnedRow(r10, r11, r12, py, x, y, z);
    const __m256 oz = turnedRow(r20, r21, r22, pz, x, y, z);
    storeXyz8(dst + 3 * static_cast<size_t>(v), ox, oy, oz);
  }
  return v;
}

} // namespace
#endif

void rotateColumnsWide(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, const float* __restrict src,
                       float* __restrict dst, int count)
{
  int done = 0;
#if MIEN_HAVE_AVX2
  if (simdLevel() == SimdLevel::Avx2)
  {
    done = rotateColumns8(r, pivot, src, dst, count);
  }
#endif
  rotateColumns(r, pivot, src + 3 * static_cast<size_t>(done), dst + 3 * static_cast<size_t>(done), count - done);
}

std::optional<Eigen::Matrix3f> headRotation(const Fixed& f)
{
  if (f.headX == 0.0f && f.headY == 0.0f)
  {
    return std::nullopt;
  }
  return rotationXY(f.headX, f.headY);
}

void poseEyes(const Face& face, const Fixed& f, PosedFace& out)
{
  poseEye(face.leftEye, face.rig.leftEyeCentre, f.leftEyeX, f.leftEyeY, out.leftEyePositions, out.leftEyeNormals);
  poseEye(face.rightEye, face.rig.rightEyeCentre, f.rightEyeX, f.rightEyeY, out.rightEyePositions, out.rightEyeNormals);
  const std::optional<Eigen::Matrix3f> r = headRotation(f);
  if (!r)
  {
    return;
  }
  const Eigen::Vector3f& pivot = face.rig.neckPivot;
  rigidRotate(*r, pivot, out.leftEyePositions, out.leftEyeNormals, 0, face.leftEye.vertexCount());
  rigidRotate(*r, pivot, out.rightEyePositions, out.rightEyeNormals, 0, face.rightEye.vertexCount());
}

void poseEyesAndHead(const Face& face, const Fixed& f, PosedFace& out, bool parallelSkin, bool skinNormalsRotated)
{
  poseEyes(face, f, out);
  const std::optional<Eigen::Matrix3f> r = headRotation(f);
  if (!r)
  {
    return;
  }
  const Eigen::Vector3f& pivot = face.rig.neckPivot;
  const int n = face.mesh.vertexCount();
  const auto rotateSkin = [&](int begin, int end) {
    if (skinNormalsRotated)
    {
      rotatePositions(*r, pivot, out.positions, begin, end);
    }
    else
    {
      rigidRotate(*r, pivot, out.positions, out.normals, begin, end);
    }
  };
  if (!parallelSkin)
  {
    rotateSkin(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 8192),
                    [&](const tbb::blocked_range<int>& range) { rotateSkin(range.begin(), range.end()); });
}

void fadeHeadTurn(const Face& face, const Fixed& f, PosedFace& out)
{
  const std::optional<Eigen::Matrix3f> r = headRotation(f);
  if (!r || !face.rig.neckFade)
  {
    return;
  }
  const Eigen::Matrix3f back = r->transpose();
  const Eigen::Vector3f& pivot = face.rig.neckPivot;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  for (Eigen::Index v = 0; v < rest.cols(); ++v)
  {
    const float w = headTurnWeight(face.rig.neckFade, rest.col(v));
    if (w >= 1.0f)
    {
      continue;
    }
    const Eigen::Matrix3f m = rotationXY(w * f.headX, w * f.headY) * back;
    const Eigen::Vector3f p = out.positions.col(v) - pivot;
    out.positions.col(v) = pivot + m * p;
    const Eigen::Vector3f n = out.normals.col(v);
    out.normals.col(v) = m * n;
  }
}

} // namespace mien::model::detail
