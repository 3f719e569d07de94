#include "model/transfer/MouthSides.h"

#include "model/mesh/MeshGraph.h"

namespace mien::model
{

namespace
{

// The landmark's vertex, or the outer vertex nearest its point (-1 when there is none).
int landmarkVertex(const Landmark& landmark, const TriangleMesh& mesh, const std::vector<char>& outerVertex)
{
  if (landmark.vertex >= 0)
  {
    return landmark.vertex;
  }
  int best = -1;
  float bestDistance = 3.4e38f;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const float d = (mesh.restPositions().col(v) - landmark.point).squaredNorm();
    if (outerVertex[static_cast<size_t>(v)] && d < bestDistance)
    {
      best = v;
      bestDistance = d;
    }
  }
  return best;
}

} // namespace

std::vector<MouthSide> mouthSides(const TriangleMesh& mesh, const std::vector<char>& outerVertex,
                                  const std::vector<std::vector<int>>& neighbours, const Landmarks& landmarks,
                                  float reach)
{
  std::vector<MouthSide> sides(static_cast<size_t>(mesh.vertexCount()), MouthSide::Neither);
  const Landmark* upper = landmarks.find("upper_lip_inner");
  const Landmark* lower = landmarks.find("lower_lip_inner");
  const Landmark* left = landmarks.find("left_mouth_corner");
  const Landmark* right = landmarks.find("right_mouth_corner");
  if (!upper || !lower || !left || !right)
  {
    return sides;
  }
  const float width =
    (landmarkPosition(*left, mesh.restPositions()) - landmarkPosition(*right, mesh.restPositions())).norm();
  const float limit = reach * width;
  const std::vector<float> fromUpper =
    edgeDistances(mesh, neighbours, {landmarkVertex(*upper, mesh, outerVertex)}, outerVertex, limit);
  const std::vector<float> fromLower =
    edgeDistances(mesh, neighbours, {landmarkVertex(*lower, mesh, outerVertex)}, outerVertex, limit);
  for (size_t v = 0; v < sides.size(); ++v)
  {
    // Unreached (infinite) on both: Neither; reached from one only: that one's side.
    if (fromUpper[v] < fromLower[v])
    {
      sides[v] = MouthSide::Upper;
    }
    else if (fromLower[v] < fromUpper[v])
    {
      sides[v] = MouthSide::Lower;
    }
  }
  return sides;
}

} // namespace mien::model
