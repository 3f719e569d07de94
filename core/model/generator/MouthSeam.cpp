// The mouth seam: the lower lip's copies of the seam's vertices (see MouthSeam.h).
#include "model/generator/MouthSeam.h"

#include <cmath>

namespace mien::model::detail
{

int MouthSeam::below(int v) const
{
  const auto it = lowerLip.find(v);
  return it == lowerLip.end() ? v : it->second;
}

std::vector<int> MouthSeam::lowerLipVertices(const std::vector<int>& remap) const
{
  std::vector<int> vertices;
  for (const auto& [upper, lowerCopy] : lowerLip)
  {
    if (remap[static_cast<size_t>(lowerCopy)] >= 0)
    {
      vertices.push_back(remap[static_cast<size_t>(lowerCopy)]);
    }
  }
  return vertices;
}

MouthSeam splitMouthSeam(const HeadBuilder& h, const HeadGrid& grid, std::vector<Eigen::Vector3f>& points)
{
  const int columns = grid.columns;
  const int mouthRow = grid.mouthRow;
  MouthSeam seam;
  std::map<int, int>& lowerLip = seam.lowerLip;
  for (int c = 0; c < columns; ++c)
  {
    const Eigen::Vector3f& p = points[static_cast<size_t>(grid(mouthRow, c))];
    if (p.z() > 0 && std::fabs(p.x()) < h.mouthHalfWidth_)
    {
      lowerLip[grid(mouthRow, c)] = static_cast<int>(points.size());
      points.push_back(p);
    }
  }
  return seam;
}

} // namespace mien::model::detail
