// The rigid parts of a pose: the fixed primitives' values, tag rotations (jaw, eyelids), rigid
// rotations of column runs, the eyes and the head (see RigidTransforms.h).
#include "model/pose/RigidTransforms.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <numbers>
#include <stdexcept>
#include <string>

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

} // namespace

Fixed fixedValues(const Face& face, const PrimitiveValues& values)
{
  const PrimitiveLayout layout(face.rig);
  if (values.size() != static_cast<size_t>(layout.size()))
  {
    throw std::invalid_argument("pose has " + std::to_string(values.size()) + " primitive values, the rig has " +
                                std::to_string(layout.size()));
  }
  const auto value = [&](PrimitiveKind kind) { return values[static_cast<size_t>(layout.of(kind))]; };
  return {value(PrimitiveKind::Jaw),       value(PrimitiveKind::LeftEyelid), value(PrimitiveKind::RightEyelid),
          value(PrimitiveKind::LeftEyeX),  value(PrimitiveKind::LeftEyeY),   value(PrimitiveKind::RightEyeX),
          value(PrimitiveKind::RightEyeY), value(PrimitiveKind::HeadX),      value(PrimitiveKind::HeadY)};
}

template <bool Parallel>
const Tag* rotateTag(const Face& face, const TagRotation& hinge, float degrees, Eigen::Matrix3Xf& positions,
                     unsigned char* moved, const int* patchOf, unsigned char* patchMoved)
{
  const Tag* tag = face.tags.find(hinge.tag);
  if (degrees == 0.0f || tag == nullptr || hinge.axis.squaredNorm() == 0.0f)
  {
    return nullptr;
  }
  const Eigen::Vector3f u = hinge.axis.normalized();
  const float angle = radians(degrees);
  // A tag's vertices are distinct, so chunks of it may rotate in parallel. Each vertex turns by
  // its own angle (Rodrigues' formula: one sine and cosine, no matrix).
  const auto rotateRange = [&](size_t begin, size_t end) {
    float lastWeight = 0.0f;
    float s = 0.0f;
    float c = 1.0f;
    for (size_t i = begin; i < end; ++i)
    {
      const float w = tag->weights[i];
      if (w == 0.0f)
      {
        continue;
      }
      const int v = tag->vertices[i];
      if (w != lastWeight) // runs of equal weight (the fully tagged core) share one sine and cosine
      {
        s = std::sin(angle * w);
        c = std::cos(angle * w);
        lastWeight = w;
      }
      const Eigen::Vector3f p = positions.col(v) - hinge.pivot;
      positions.col(v) = hinge.pivot + (c * p + s * u.cross(p) + ((1.0f - c) * u.dot(p)) * u);
      if (moved != nullptr)
      {
        moved[v] = 1;
      }
      if (patchMoved != nullptr) // chunks of the tag share patches: one flag, stored by any of them
      {
        std::atomic_ref<unsigned char>(patchMoved[patchOf[v]]).store(1, std::memory_order_relaxed);
      }
    }
  };
  if constexpr (Parallel)
  {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tag->vertices.size(), 2048),
                      [&](const tbb::blocked_range<size_t>& range) { rotateRange(range.begin(), range.end()); });
  }
  else
  {
    rotateRange(0, tag->vertices.size());
  }
  return tag;
}

template const Tag* rotateTag<true>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, unsigned char*,
                                    const int*, unsigned char*);
template const Tag* rotateTag<false>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, unsigned char*,
                                     const int*, unsigned char*);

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

} // namespace mien::model::detail
