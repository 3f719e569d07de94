// generateHead: the steps in order. The shape (HeadShape) is sampled on a grid (HeadGrid), the
// mouth seam doubled (MouthSeam), the eye openings cut and fitted to the eyes (EyeCut), the grid
// triangulated and compacted into the skin, the inside of the mouth, the ears, the hair and the brows added after it (MouthParts, Ears, Hair, Brows),
// and the rig placed on it (HeadRig).
#include "model/generator/HeadGenerator.h"

#include "model/generator/Brows.h"
#include "model/generator/Ears.h"
#include "model/generator/EyeCut.h"
#include "model/generator/Hair.h"
#include "model/generator/HeadGrid.h"
#include "model/generator/HeadLandmarks.h"
#include "model/generator/HeadRig.h"
#include "model/generator/HeadShape.h"
#include "model/generator/Lids.h"
#include "model/generator/MouthParts.h"
#include "model/generator/MouthSeam.h"
#include "model/generator/WrinkleLines.h"

#include <utility>
#include <vector>

namespace mien::model
{

using namespace detail;

namespace
{

// The grid's triangles, in `tris`; those of the cells the eye openings cut, in `cut` instead. Across
// the mouth row the upper vertices are the lower lip's copies.
void triangulate(const HeadGrid& grid, const MouthSeam& seam, const std::vector<char>& cutCell, std::vector<int>& tris,
                 std::vector<int>& cut)
{
  const int rows = grid.rows;
  const int columns = grid.columns;
  const int bottom = grid.bottom;
  const int mouthRow = grid.mouthRow;
  const auto below = [&](int v) { return seam.below(v); };
  const auto add = [&](int a, int b, int c) { tris.insert(tris.end(), {a, b, c}); };
  for (int c = 0; c < columns; ++c)
  {
    add(0, grid(0, c), grid(0, c + 1));
    add(bottom, grid(rows - 1, c + 1), grid(rows - 1, c));
  }
  for (int r = 0; r + 1 < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      int a = grid(r, c), b = grid(r, c + 1), d = grid(r + 1, c), e = grid(r + 1, c + 1);
      if (r == mouthRow)
      {
        a = below(a);
        b = below(b);
      }
      // Outward winding seen from outside: columns run towards +x at the front.
      if (cutCell[static_cast<size_t>(r * columns + c)])
      {
        cut.insert(cut.end(), {a, d, e, a, e, b});
        continue;
      }
      add(a, d, e);
      add(a, e, b);
    }
  }
}

// The skin from the grid's points (scaled by `size`) and `tris`, without the vertices the eye
// cut left unused, then the parts' vertices and triangles; `tris` is renumbered, `remap` is old
// index -> new (or -1).
TriangleMesh compactMesh(const std::vector<Eigen::Vector3f>& points, float size, std::vector<int>& tris,
                         std::vector<int>& remap, const std::vector<PartGeometry>& parts)
{
  Eigen::Matrix3Xf rest(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    rest.col(static_cast<Eigen::Index>(i)) = points[i] * size;
  }
  // Drop vertices the eye cut left unused, keeping the others' order.
  std::vector<int> used(points.size(), 0);
  for (int v : tris)
  {
    used[static_cast<size_t>(v)] = 1;
  }
  remap.assign(points.size(), -1);
  int kept = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (used[i])
    {
      rest.col(kept) = rest.col(static_cast<Eigen::Index>(i));
      remap[i] = kept++;
    }
  }
  size_t partPoints = 0;
  for (const PartGeometry& part : parts)
  {
    partPoints += part.points.size();
  }
  rest.conservativeResize(3, kept + static_cast<Eigen::Index>(partPoints));
  for (int& v : tris)
  {
    v = remap[static_cast<size_t>(v)];
  }
  for (const PartGeometry& part : parts)
  {
    const int first = kept;
    for (const Eigen::Vector3f& p : part.points)
    {
      rest.col(kept++) = p * size;
    }
    for (int v : part.triangles)
    {
      tris.push_back(first + v);
    }
  }
  return TriangleMesh(std::move(rest),
                      Eigen::Map<Eigen::Matrix3Xi>(tris.data(), 3, static_cast<Eigen::Index>(tris.size() / 3)));
}

} // namespace

Face generateHead(const HeadParameters& given)
{
  const HeadParameters parameters = resolvedHeadParameters(given);
  const HeadBuilder h(parameters);
  std::vector<Eigen::Vector3f> points;
  const HeadGrid grid = headGrid(h, parameters.triangles, points);
  // The mouth seam: the lower lip gets its own copies of the seam's inner vertices.
  const MouthSeam seam = splitMouthSeam(h, grid, points);
  const std::vector<char> cutCell = eyeCutCells(h, grid, points);
  std::vector<int> tris;
  std::vector<int> cut;
  triangulate(grid, seam, cutCell, tris, cut);

  // The eye openings' rims: snapped onto the almond, and the skin around wrapped onto a spheroid
  // about the eye centre (long axis x), which the lids keep to as they rotate about x.
  const EyeFit eyes = fitEyes(h, points, tris, cut);
  Face face;
  std::vector<int> remap;
  const int skinTriangles = static_cast<int>(tris.size() / 3);
  std::vector<PartGeometry> parts = mouthParts(h, parameters.triangles);
  parts.push_back(ears(h, parameters.triangles));
  parts.push_back(hair(h, parameters.triangles, parts.back())); // the ears, which longer hair clears
  parts.push_back(brows(h, parameters.triangles));
  parts.push_back(eyeLining(h, eyes, parameters.triangles));
  parts.push_back(lashes(h, eyes, parameters.triangles));
  face.mesh = compactMesh(points, parameters.size, tris, remap, parts);
  int skinVertices = face.mesh.vertexCount();
  for (const PartGeometry& part : parts)
  {
    skinVertices -= static_cast<int>(part.points.size());
  }
  // The lower lip's copies, by their new index.
  const std::vector<int> lowerLip = seam.lowerLipVertices(remap);
  rigHead(h, parameters, eyes, lowerLip, face);
  drawWrinkleLines(h, skinVertices, face);
  finishMouthParts(parts, skinVertices, skinTriangles, face);
  finishLids(h, eyes, skinVertices, face);
  placeLandmarks(h, parameters, lowerLip, skinVertices, face);
  return face;
}

} // namespace mien::model
