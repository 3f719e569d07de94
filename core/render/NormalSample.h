#pragma once
// Which vertices the normals display draws a line for. One per vertex is a solid mask on a dense
// mesh (15k vertices at 400x400), so the display draws one in N: every N-th vertex along a
// Z-order (Morton) curve through the rest positions. Neighbours on the curve are neighbours on
// the skin, so one in N along it spreads the lines evenly (one per N vertices' patch, denser
// where the mesh is), with no stripes from the grid's numbering, and exactly ceil(n / N) of them.

#include <Eigen/Core>

#include <vector>

namespace mien::render
{

// About this many normals when DisplaySettings::normalsEvery is 0 (automatic).
inline constexpr int autoNormalCount = 1200;

// The stride the display uses: `every` if it is at least 1, else the automatic one for
// `vertexCount` vertices (1 for a mesh of autoNormalCount vertices or fewer).
int normalStride(int every, int vertexCount);

// One flag per vertex (1: its normal is drawn) for a stride of `every` (at least 1).
std::vector<unsigned char> normalSample(const Eigen::Matrix3Xf& positions, int every);

} // namespace mien::render
