#pragma once
// Internal to the pose evaluator (a detail, not model API): the normals' step. A patch's vertex
// normal sums, normalised (and turned with the head) four lanes at a time.

#include "model/pose/PoseEvaluator.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <optional>

namespace mien::model::detail
{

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
  void normalise(const std::optional<Eigen::Matrix3f>& head);
};

} // namespace mien::model::detail
