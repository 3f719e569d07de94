#include "model/pose/PoseEvaluator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <cstdint>
#include <utility>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#if defined(__SSE2__)
#include <immintrin.h> // displaceRun, NormalBatch: exact square roots and divisions four at a time
#endif

namespace mien::model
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

struct Fixed // the values of the fixed primitives
{
  float jaw, leftEyelid, rightEyelid, leftEyeX, leftEyeY, rightEyeX, rightEyeY, headX, headY;
};

Fixed fixedValues(const Face& face, const PrimitiveValues& values)
{
  const PrimitiveLayout layout(face.rig);
  if (values.size() != static_cast<size_t>(layout.size()))
  {
    throw std::invalid_argument("pose has " + std::to_string(values.size()) +
                                " primitive values, the rig has " + std::to_string(layout.size()));
  }
  const auto value = [&](PrimitiveKind kind) { return values[static_cast<size_t>(layout.of(kind))]; };
  return {value(PrimitiveKind::Jaw),       value(PrimitiveKind::LeftEyelid), value(PrimitiveKind::RightEyelid),
          value(PrimitiveKind::LeftEyeX),  value(PrimitiveKind::LeftEyeY),   value(PrimitiveKind::RightEyeX),
          value(PrimitiveKind::RightEyeY), value(PrimitiveKind::HeadX),      value(PrimitiveKind::HeadY)};
}

// Rotates the tagged vertices about the hinge, each by angle × its weight; flags each vertex it
// moves in `moved` when given. Returns the tag when it moved anything. Missing tags rotate
// nothing.
template <bool Parallel>
const Tag* rotateTag(const Face& face, const TagRotation& hinge, float degrees,
                     Eigen::Matrix3Xf& positions, unsigned char* moved)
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

// dst = pivot + r (src - pivot) over columns [begin, end). Written out on non-overlapping arrays
// so that the compiler vectorises it (Eigen's per-column product does not, and a possibly
// aliasing loop stays scalar).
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

// The same in place, through a small buffer so that source and destination never overlap.
void rotateInPlace(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, Eigen::Matrix3Xf& columns,
                   int begin, int end)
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

void rotatePositions(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot,
                     Eigen::Matrix3Xf& positions, int begin, int end)
{
  rotateInPlace(r, pivot, positions, begin, end);
}

void rigidRotate(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, Eigen::Matrix3Xf& positions,
                 Eigen::Matrix3Xf& normals, int begin, int end)
{
  rotateInPlace(r, pivot, positions, begin, end);
  rotateInPlace(r, Eigen::Vector3f::Zero(), normals, begin, end);
}

std::optional<Eigen::Matrix3f> headRotation(const Fixed& f)
{
  if (f.headX == 0.0f && f.headY == 0.0f)
  {
    return std::nullopt;
  }
  return rotationXY(f.headX, f.headY);
}

void poseEye(const TriangleMesh& eye, const Eigen::Vector3f& centre, float xDegrees,
             float yDegrees, Eigen::Matrix3Xf& positions, Eigen::Matrix3Xf& normals)
{
  positions = eye.restPositions();
  normals = eye.restNormals();
  if (xDegrees != 0.0f || yDegrees != 0.0f)
  {
    rigidRotate(rotationXY(xDegrees, yDegrees), centre, positions, normals, 0, eye.vertexCount());
  }
}

// Eyes about their centres, then the head about the neck, rigidly. The skin's normals are left
// to the caller when `skinNormalsRotated` (the fast path rotates them as it writes them).
void poseEyesAndHead(const Face& face, const Fixed& f, PosedFace& out, bool parallelSkin,
                     bool skinNormalsRotated)
{
  poseEye(face.leftEye, face.rig.leftEyeCentre, f.leftEyeX, f.leftEyeY, out.leftEyePositions,
          out.leftEyeNormals);
  poseEye(face.rightEye, face.rig.rightEyeCentre, f.rightEyeX, f.rightEyeY,
          out.rightEyePositions, out.rightEyeNormals);
  const std::optional<Eigen::Matrix3f> r = headRotation(f);
  if (!r)
  {
    return;
  }
  const Eigen::Vector3f& pivot = face.rig.neckPivot;
  rigidRotate(*r, pivot, out.leftEyePositions, out.leftEyeNormals, 0, face.leftEye.vertexCount());
  rigidRotate(*r, pivot, out.rightEyePositions, out.rightEyeNormals, 0,
              face.rightEye.vertexCount());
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

// dst = src (or rotation * src), split over the threads in large contiguous chunks.
void copyColumns(const Eigen::Matrix3Xf& src, Eigen::Matrix3Xf& dst,
                 const std::optional<Eigen::Matrix3f>& rotation = std::nullopt)
{
  const Eigen::Index n = src.cols();
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, n, 16384), [&](const tbb::blocked_range<Eigen::Index>& r) {
    if (rotation)
    {
      rotateColumns(*rotation, Eigen::Vector3f::Zero(), src.col(r.begin()).data(), dst.col(r.begin()).data(),
                    static_cast<int>(r.end() - r.begin()));
    }
    else
    {
      dst.middleCols(r.begin(), r.end() - r.begin()) = src.middleCols(r.begin(), r.end() - r.begin());
    }
  });
}

// Vertex normal sums of one patch, normalised together (see the normals step of evaluate()).
struct NormalBatch
{
  static constexpr int capacity = PoseEvaluator::patchSize;
  static_assert(capacity % 4 == 0, "normalise() works four lanes at a time");
  std::array<int, capacity> vertex{};
  alignas(16) std::array<float, capacity> x{};
  alignas(16) std::array<float, capacity> y{};
  alignas(16) std::array<float, capacity> z{};
  alignas(16) std::array<float, capacity> length{};
  int count = 0;

  void add(int v, const Eigen::Vector3f& sum)
  {
    const auto i = static_cast<size_t>(count++);
    vertex[i] = v;
    x[i] = sum.x();
    y[i] = sum.y();
    z[i] = sum.z();
  }

  // sum / |sum| (a zero sum leaves a length of 0, for the caller's fallback), then turned by
  // `head` as rotateColumns turns a normal: the same operations in the same order, four lanes at
  // a time. Written with SSE intrinsics: Eigen's vectorised square root of floats is an
  // approximation refined by one Newton step (EIGEN_FAST_MATH), not the exact one.
  void normalise(const std::optional<Eigen::Matrix3f>& head)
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
          const __m128 sum = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(r(k, 0)), vx), _mm_mul_ps(_mm_set1_ps(r(k, 1)), vy)),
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
};

// MuscleKernel::displace over the vertices [first, end) of a run of xyz positions, four at a
// time: the same IEEE operations in the same order in every lane (square root and division are
// exact), and the fall-off's cosine through the same std::cos, so each vertex ends where
// displace() would put it, bit for bit. Flags the vertices it moves; returns whether it moved any.
bool displaceRun(const MuscleKernel& k, float* positions, int first, int end, unsigned char* moved)
{
  bool any = false;
  int v = first;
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
      any = true;
    }
  }
  return any;
}

std::vector<MuscleKernel> activeKernels(const Rig& rig, const PrimitiveValues& values)
{
  std::vector<MuscleKernel> kernels;
  kernels.reserve(rig.muscles.size());
  const PrimitiveLayout layout(rig);
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const MuscleKernel kernel(rig.muscles[i], values[static_cast<size_t>(layout.ofMuscle(static_cast<int>(i)))]);
    if (kernel.k != 0.0f) // zero contraction moves nothing
    {
      kernels.push_back(kernel);
    }
  }
  return kernels;
}

// Interleaves the low 10 bits of x, y and z into a 30-bit Z-curve key.
std::uint32_t mortonKey(std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  const auto spread = [](std::uint32_t v) {
    v &= 0x3ffu;
    v = (v | (v << 16)) & 0x030000ffu;
    v = (v | (v << 8)) & 0x0300f00fu;
    v = (v | (v << 4)) & 0x030c30c3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

std::vector<int> mortonOrder(const Eigen::Matrix3Xf& points)
{
  const int n = static_cast<int>(points.cols());
  std::vector<int> order(static_cast<size_t>(n));
  if (n == 0)
  {
    return order;
  }
  const Eigen::Vector3f lo = points.rowwise().minCoeff();
  const Eigen::Vector3f extent = (points.rowwise().maxCoeff() - lo).cwiseMax(1e-30f);
  std::vector<std::pair<std::uint32_t, int>> keyed(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v)
  {
    const Eigen::Vector3f q = ((points.col(v) - lo).cwiseQuotient(extent) * 1023.0f).cwiseMax(0.0f).cwiseMin(1023.0f);
    keyed[static_cast<size_t>(v)] = {mortonKey(static_cast<std::uint32_t>(q.x()), static_cast<std::uint32_t>(q.y()),
                                               static_cast<std::uint32_t>(q.z())),
                                     v};
  }
  std::sort(keyed.begin(), keyed.end());
  for (int i = 0; i < n; ++i)
  {
    order[static_cast<size_t>(i)] = keyed[static_cast<size_t>(i)].second;
  }
  return order;
}

// Sum over blocks of the length of their bounding boxes' diagonals: small when blocks are compact.
double blockSpread(const Eigen::Matrix3Xf& points, const std::vector<int>& order, int blockSize)
{
  double spread = 0;
  for (size_t begin = 0; begin < order.size(); begin += static_cast<size_t>(blockSize))
  {
    Eigen::AlignedBox3f box;
    for (size_t i = begin; i < std::min(order.size(), begin + static_cast<size_t>(blockSize)); ++i)
    {
      box.extend(points.col(order[i]));
    }
    spread += box.diagonal().norm();
  }
  return spread;
}

// The mesh's own vertex order when its blocks are about as compact as Morton order's (then every
// pass walks memory in sequence), Morton order otherwise (blocks stay compact; memory access
// goes through the index list).
std::vector<int> chooseBlockOrder(const Eigen::Matrix3Xf& points)
{
  std::vector<int> identity(static_cast<size_t>(points.cols()));
  std::iota(identity.begin(), identity.end(), 0);
  std::vector<int> morton = mortonOrder(points);
  const int size = PoseEvaluator::blockSize;
  return blockSpread(points, identity, size) <= 1.5 * blockSpread(points, morton, size) ? identity : morton;
}

} // namespace

int PoseEvaluator::blockEnd(int b) const
{
  return std::min(static_cast<int>(order_.size()), (b + 1) * blockSize);
}

int PoseEvaluator::patchEnd(int p) const
{
  return std::min(static_cast<int>(order_.size()), (p + 1) * patchSize);
}

PoseEvaluator::PoseEvaluator(const Face& face)
  : face_(face)
{
  const TriangleMesh& mesh = face.mesh;
  const int n = mesh.vertexCount();
  blockCount_ = (n + blockSize - 1) / blockSize;
  order_ = chooseBlockOrder(mesh.restPositions());
  identityOrder_ = std::is_sorted(order_.begin(), order_.end()); // a permutation: sorted is identity
  patchCount_ = (n + patchSize - 1) / patchSize;
  patchOf_.resize(static_cast<size_t>(n));
  restBoxes_.resize(static_cast<size_t>(blockCount_));
  for (int i = 0; i < n; ++i)
  {
    const int v = order_[static_cast<size_t>(i)];
    patchOf_[static_cast<size_t>(v)] = i / patchSize;
    restBoxes_[static_cast<size_t>(i / blockSize)].extend(mesh.restPositions().col(v));
  }
  // Patch p's normals depend on the positions of every vertex sharing a triangle with it.
  std::vector<std::vector<int>> deps(static_cast<size_t>(patchCount_));
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        deps[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(a, t))])].push_back(
          patchOf_[static_cast<size_t>(tris(b, t))]);
      }
    }
  }
  depOffsets_.push_back(0);
  for (auto& list : deps)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    normalDeps_.insert(normalDeps_.end(), list.begin(), list.end());
    depOffsets_.push_back(static_cast<int>(normalDeps_.size()));
  }
  patchMoved_.assign(static_cast<size_t>(patchCount_), 0);
  ownedOffsets_.assign(static_cast<size_t>(patchCount_) + 1, 0);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    ++ownedOffsets_[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(0, t))]) + 1];
  }
  for (int p = 0; p < patchCount_; ++p)
  {
    ownedOffsets_[static_cast<size_t>(p) + 1] += ownedOffsets_[static_cast<size_t>(p)];
  }
  ownedTriangles_.resize(static_cast<size_t>(mesh.triangleCount()));
  std::vector<int> fill(ownedOffsets_.begin(), ownedOffsets_.end() - 1);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    ownedTriangles_[static_cast<size_t>(fill[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(0, t))])]++)] = t;
  }
  ownedPosed_.assign(static_cast<size_t>(patchCount_), 0);
  crosses_ = mesh.restTriangleCrosses();
  triangleMoved_.assign(static_cast<size_t>(mesh.triangleCount()), 0);
  vertexMoved_.assign(static_cast<size_t>(n), 0);
}

void PoseEvaluator::evaluate(const PrimitiveValues& values, PosedFace& out)
{
  const Face& face = face_;
  const Fixed fixed = fixedValues(face, values);
  const TriangleMesh& mesh = face.mesh;
  const int n = mesh.vertexCount();
  const std::vector<MuscleKernel> kernels = activeKernels(face.rig, values);
  out.positions.resize(3, n);
  out.normals.resize(3, n);
  // Contiguous copies of the rest state first (as fast as memcpy); the blocks then revisit only
  // the vertices that something may move.
  // The head's rotation is applied to the normals as they are written (it is the last step).
  const std::optional<Eigen::Matrix3f> head = headRotation(fixed);
  copyColumns(mesh.restPositions(), out.positions);
  copyColumns(mesh.restNormals(), out.normals, head);
  std::fill(vertexMoved_.begin(), vertexMoved_.end(), 0);

  // 1. Muscles, in order, block by block.
  tbb::parallel_for(tbb::blocked_range<int>(0, blockCount_, 2), [&](const tbb::blocked_range<int>& range) {
    for (int b = range.begin(); b != range.end(); ++b)
    {
      const int* begin = order_.data() + blockBegin(b);
      const int* end = order_.data() + blockEnd(b);
      Eigen::AlignedBox3f box = restBoxes_[static_cast<size_t>(b)];
      bool blockMoved = false;
      for (const MuscleKernel& kernel : kernels)
      {
        if (!kernel.mayReach(box))
        {
          continue;
        }
        bool any = false;
        if (identityOrder_) // the block is a run of the arrays: four vertices at a time
        {
          any = displaceRun(kernel, out.positions.data(), blockBegin(b), blockEnd(b), vertexMoved_.data());
        }
        else
        {
          for (const int* v = begin; v != end; ++v)
          {
            if (kernel.displace(out.positions.col(*v).data()))
            {
              vertexMoved_[static_cast<size_t>(*v)] = 1;
              any = true;
            }
          }
        }
        if (any) // later muscles test against where the vertices are now
        {
          blockMoved = true;
          box.setEmpty();
          for (const int* v = begin; v != end; ++v)
          {
            box.extend(out.positions.col(*v));
          }
        }
      }
      for (int p = blockBegin(b) / patchSize; p * patchSize < blockEnd(b); ++p)
      {
        const int* first = order_.data() + patchBegin(p);
        const int* last = order_.data() + patchEnd(p);
        patchMoved_[static_cast<size_t>(p)] =
          blockMoved && std::any_of(first, last, [&](int v) { return vertexMoved_[static_cast<size_t>(v)] != 0; });
      }
    }
  });

  // 2. Jaw and eyelids, in the rig's order; then the patches they touched are flagged from the
  // vertex flags (a pass over patches rather than over the tags, so it runs in parallel).
  bool tagsMoved = false;
  for (const auto& [hinge, degrees] : {std::pair{&face.rig.jaw, fixed.jaw},
                                       std::pair{&face.rig.leftEyelid, fixed.leftEyelid},
                                       std::pair{&face.rig.rightEyelid, fixed.rightEyelid}})
  {
    tagsMoved |= rotateTag<true>(face, *hinge, degrees, out.positions, vertexMoved_.data()) != nullptr;
  }
  if (tagsMoved)
  {
    tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 64), [&](const tbb::blocked_range<int>& range) {
      for (int p = range.begin(); p != range.end(); ++p)
      {
        const int* first = order_.data() + patchBegin(p);
        const int* last = order_.data() + patchEnd(p);
        patchMoved_[static_cast<size_t>(p)] =
          patchMoved_[static_cast<size_t>(p)] || std::any_of(first, last, [&](int v) { return vertexMoved_[static_cast<size_t>(v)] != 0; });
      }
    });
  }

  // 3. Normals where something near moved; elsewhere the rest normals copied above are exact.
  // First the cross products of triangles near a moved block (those with no moved corner keep
  // the rest value, which is the same number), then the vertex sums, in the same order as
  // TriangleMesh::vertexNormal so that the result matches it bit for bit.
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  const auto nearMoved = [&](int b) {
    const auto depsBegin = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b)];
    const auto depsEnd = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b) + 1];
    return std::any_of(depsBegin, depsEnd, [&](int d) { return patchMoved_[static_cast<size_t>(d)] != 0; });
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 16), [&](const tbb::blocked_range<int>& range) {
    for (int b = range.begin(); b != range.end(); ++b)
    {
      const bool posed = nearMoved(b);
      if (!posed && !ownedPosed_[static_cast<size_t>(b)])
      {
        continue;
      }
      ownedPosed_[static_cast<size_t>(b)] = posed ? 1 : 0;
      for (int i = ownedOffsets_[static_cast<size_t>(b)]; i < ownedOffsets_[static_cast<size_t>(b) + 1]; ++i)
      {
        const int t = ownedTriangles_[static_cast<size_t>(i)];
        const bool cornerMoved = posed && (vertexMoved_[static_cast<size_t>(tris(0, t))] | vertexMoved_[static_cast<size_t>(tris(1, t))] |
                                           vertexMoved_[static_cast<size_t>(tris(2, t))]);
        if (cornerMoved)
        {
          crosses_.col(t) = mesh.triangleCross(out.positions, t);
        }
        else if (triangleMoved_[static_cast<size_t>(t)]) // moved last time: back to rest
        {
          crosses_.col(t) = mesh.restTriangleCrosses().col(t);
        }
        triangleMoved_[static_cast<size_t>(t)] = cornerMoved ? 1 : 0;
      }
    }
  });
  const std::vector<int>& vtOffsets = mesh.vertexTriangleOffsets();
  const std::vector<int>& vtTriangles = mesh.vertexTriangles();
  // A patch's new normals are summed first and then normalised (and turned with the head)
  // together, so the square roots and divisions run four to a register: IEEE square roots and
  // quotients are exact in every lane, so the bits are those of TriangleMesh::normalFromSum.
  tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 16), [&](const tbb::blocked_range<int>& range) {
    NormalBatch batch;
    for (int b = range.begin(); b != range.end(); ++b)
    {
      if (!nearMoved(b))
      {
        continue;
      }
      batch.count = 0;
      for (const int* v = order_.data() + patchBegin(b); v != order_.data() + patchEnd(b); ++v)
      {
        const int* first = vtTriangles.data() + vtOffsets[static_cast<size_t>(*v)];
        const int* last = vtTriangles.data() + vtOffsets[static_cast<size_t>(*v) + 1];
        if (std::none_of(first, last, [&](int t) { return triangleMoved_[static_cast<size_t>(t)] != 0; }))
        {
          continue; // nothing around it moved: the (rotated) rest normal written above is exact
        }
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (const int* t = first; t != last; ++t)
        {
          sum += crosses_.col(*t);
        }
        batch.add(*v, sum);
      }
      batch.normalise(head);
      for (int i = 0; i < batch.count; ++i)
      {
        const int v = batch.vertex[static_cast<size_t>(i)];
        if (batch.length[static_cast<size_t>(i)] > 0.0f)
        {
          out.normals.col(v) = Eigen::Vector3f(batch.x[static_cast<size_t>(i)], batch.y[static_cast<size_t>(i)],
                                               batch.z[static_cast<size_t>(i)]);
        }
        else if (head) // no area around it: the rest normal, as normalFromSum falls back to it
        {
          rotateColumns(*head, Eigen::Vector3f::Zero(), mesh.restNormals().col(v).data(), out.normals.col(v).data(), 1);
        }
        else
        {
          out.normals.col(v) = mesh.restNormals().col(v);
        }
      }
    }
  });

  // 4. Eyes about their centres, then the head about the neck, rigidly (normals rotate too).
  poseEyesAndHead(face, fixed, out, true, true);
}

void PoseEvaluator::evaluateReference(const Face& face, const PrimitiveValues& values,
                                      PosedFace& out)
{
  const Fixed fixed = fixedValues(face, values);
  const TriangleMesh& mesh = face.mesh;
  out.positions = mesh.restPositions();
  for (const MuscleKernel& kernel : activeKernels(face.rig, values))
  {
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      kernel.displace(out.positions.col(v).data());
    }
  }
  rotateTag<false>(face, face.rig.jaw, fixed.jaw, out.positions, nullptr);
  rotateTag<false>(face, face.rig.leftEyelid, fixed.leftEyelid, out.positions, nullptr);
  rotateTag<false>(face, face.rig.rightEyelid, fixed.rightEyelid, out.positions, nullptr);
  mesh.computeVertexNormals(out.positions, out.normals);
  poseEyesAndHead(face, fixed, out, false, false);
}

} // namespace mien::model
