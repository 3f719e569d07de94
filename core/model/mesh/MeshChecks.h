#pragma once
// Geometric checks of a posed mesh: pairs of triangles that pass through each other. Used by the
// default face's tests (at rest and in every library expression) and by `mien info --check`.

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace mien::model
{

// Pairs (a < b) of triangles that intersect, triangles sharing a vertex excepted (they touch by
// construction). Two triangles intersect when an edge of one crosses the other; coplanar
// overlaps are not reported. A uniform grid over the triangles' boxes keeps it near-linear.
// Stops after `limit` pairs.
std::vector<std::pair<int, int>> selfIntersections(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                                                   size_t limit = 100);

} // namespace mien::model
