// The block order of the pose evaluator: Morton keys and order, and the choice between it and
// the mesh's own order (see BlockOrder.h).
#include "model/pose/BlockOrder.h"

#include "model/pose/PoseEvaluator.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace mien::model::detail
{
namespace
{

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

} // namespace

std::vector<int> chooseBlockOrder(const Eigen::Matrix3Xf& points)
{
  std::vector<int> identity(static_cast<size_t>(points.cols()));
  std::iota(identity.begin(), identity.end(), 0);
  std::vector<int> morton = mortonOrder(points);
  const int size = PoseEvaluator::blockSize;
  return blockSpread(points, identity, size) <= 1.5 * blockSpread(points, morton, size) ? identity : morton;
}

} // namespace mien::model::detail
