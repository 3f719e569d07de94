#pragma once
// Tiny hand-made meshes for tests whose expected values are worked out by hand.

#include "model/rig/Face.h"

#include <vector>

namespace mien::testing
{

// A mesh holding exactly these points first, in this order (padded with far-away points to make
// whole triangles): lets a test place vertices where it wants them.
inline model::TriangleMesh meshFromPoints(std::vector<Eigen::Vector3f> points)
{
  const size_t original = points.size();
  while (points.size() % 3 != 0 || points.size() < 3)
  {
    points.emplace_back(1000.0f + static_cast<float>(points.size()), 1000.0f, 1000.0f);
  }
  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    p.col(static_cast<Eigen::Index>(i)) = points[i];
  }
  Eigen::Matrix3Xi t(3, static_cast<Eigen::Index>(points.size() / 3));
  for (Eigen::Index i = 0; i < t.cols(); ++i)
  {
    t.col(i) = Eigen::Vector3i(static_cast<int>(3 * i), static_cast<int>(3 * i + 1), static_cast<int>(3 * i + 2));
  }
  (void)original;
  return model::TriangleMesh(std::move(p), std::move(t));
}

} // namespace mien::testing
