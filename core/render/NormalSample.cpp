#include "render/NormalSample.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace mien::render
{
namespace
{

// The bits of a 21-bit value spread to every third bit.
std::uint64_t spread(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

} // namespace

int normalStride(int every, int vertexCount)
{
  if (every >= 1)
  {
    return every;
  }
  return std::max(1, (vertexCount + autoNormalCount - 1) / autoNormalCount);
}

std::vector<unsigned char> normalSample(const Eigen::Matrix3Xf& positions, int every)
{
  const auto n = static_cast<size_t>(positions.cols());
  std::vector<unsigned char> shown(n, 0);
  if (n == 0)
  {
    return shown;
  }
  every = std::max(1, every);
  const Eigen::Vector3f low = positions.rowwise().minCoeff();
  const Eigen::Vector3f extent = (positions.rowwise().maxCoeff() - low).cwiseMax(1e-12f);
  const float cells = static_cast<float>((1 << 21) - 1);
  std::vector<std::uint64_t> code(n);
  for (size_t v = 0; v < n; ++v)
  {
    const Eigen::Vector3f t = (positions.col(static_cast<Eigen::Index>(v)) - low).cwiseQuotient(extent) * cells;
    code[v] = spread(static_cast<std::uint64_t>(t.x())) | spread(static_cast<std::uint64_t>(t.y())) << 1 |
              spread(static_cast<std::uint64_t>(t.z())) << 2;
  }
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  for (size_t i = 0; i < n; i += static_cast<size_t>(every))
  {
    shown[static_cast<size_t>(order[i])] = 1;
  }
  return shown;
}

} // namespace mien::render
