#pragma once
// Internal to the head generator (a detail, not model API): the mouth seam. The grid row on the
// mouth line is doubled between the lips: the lower lip gets its own copies of the row's inner
// vertices, so that the jaw can open the mouth.

#include "model/generator/HeadGrid.h"

#include <map>
#include <vector>

namespace mien::model::detail
{

struct MouthSeam
{
  std::map<int, int> lowerLip; // seam vertex -> its lower-lip copy

  // The vertex the lower lip uses in place of `v` (v itself off the seam).
  int below(int v) const;
  // The lower lip's copies by their index after the mesh was compacted (remap: old -> new, or -1).
  std::vector<int> lowerLipVertices(const std::vector<int>& remap) const;
};

// Appends the lower lip's copies to `points`.
MouthSeam splitMouthSeam(const HeadBuilder& h, const HeadGrid& grid, std::vector<Eigen::Vector3f>& points);

} // namespace mien::model::detail
