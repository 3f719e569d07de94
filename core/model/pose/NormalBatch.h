#pragma once
// Internal to the pose evaluator (a detail, not model API): the normals' step. A patch's vertex
// normal sums, normalised (and turned with the head) four lanes at a time.

#include "model/pose/PoseEvaluator.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace mien::model::detail
{

// Vertex normal sums of one patch, normalised together (see the normals step of evaluate()).
struct NormalBatch
{
  static constexpr int capacity = PoseEvaluator::patchSize;
  static_assert(capacity % 8 == 0, "normalise() works four or eight lanes at a time");
  std::array<int, capacity> vertex{};
  alignas(32) std::array<float, capacity> x{};
  alignas(32) std::array<float, capacity> y{};
  alignas(32) std::array<float, capacity> z{};
  alignas(32) std::array<float, capacity> length{};
  int count = 0;

  // sum / |sum| (a zero sum leaves a length of 0, for the caller's fallback), then turned by
  // `head` as rotateColumns turns a normal: the same operations in the same order, four lanes at
  // a time (eight with AVX2). Written with intrinsics: Eigen's vectorised square root of floats
  // is an approximation refined by one Newton step (EIGEN_FAST_MATH), not the exact one.
  void normalise(const std::optional<Eigen::Matrix3f>& head);

  // Every lane in [0, count) has a length above 0 (after normalise()): none needs the fallback.
  bool allHaveLength() const
  {
    int without = 0; // no early exit: the loop vectorises
    for (int i = 0; i < count; ++i)
    {
      without |= length[static_cast<size_t>(i)] > 0.0f ? 0 : 1;
    }
    return without == 0;
  }

  // Writes lanes [0, count) as xyz columns from dst on (the batch's vertices being a run of the
  // arrays), eight columns to three stores where simdLevel() is AVX2. Only moves the bits.
  void storeRun(float* dst) const;
};

// The cross products (p1 - p0) × (p2 - p0) of `count` triangles, whose corners are
// corners[3i .. 3i + 2] (vertex indices into xyz `positions`, which must hold one float more
// than the last vertex's), into crosses[4i .. 4i + 2] (16-byte aligned; [4i + 3] is 0): the bits of
// TriangleMesh::triangleCross, a triangle to an SSE register.
void triangleCrosses(const float* positions, const int* corners, int count, float* crosses);

// The vertex sums of a patch's `count` vertices into `batch` (vertex i is vertices[i]): vertex i's
// is 0 + the crosses of its counts[i] slots in `slots` (four floats a slot, as triangleCrosses
// writes them; vertex after vertex), the bits of TriangleMesh::vertexNormal's sum.
void sumCrosses(const float* crosses, const std::uint16_t* slots, const std::uint16_t* counts, const int* vertices,
                int count, NormalBatch& batch);

} // namespace mien::model::detail
