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

LipDistances lipDistances(const TriangleMesh& mesh, const std::vector<char>& outerVertex,
                          const std::vector<std::vector<int>>& neighbours, const Landmarks& landmarks, float upperReach,
                          float lowerReach)
{
  const Landmark* upper = landmarks.find("upper_lip_inner");
  const Landmark* lower = landmarks.find("lower_lip_inner");
  const Landmark* left = landmarks.find("left_mouth_corner");
  const Landmark* right = landmarks.find("right_mouth_corner");
  if (!upper || !lower || !left || !right)
  {
    return {};
  }
  const float width =
    (landmarkPosition(*left, mesh.restPositions()) - landmarkPosition(*right, mesh.restPositions())).norm();
  LipDistances d;
  d.upperVertex = landmarkVertex(*upper, mesh, outerVertex);
  d.lowerVertex = landmarkVertex(*lower, mesh, outerVertex);
  d.fromUpper = edgeDistances(mesh, neighbours, {d.upperVertex}, outerVertex, upperReach * width);
  d.fromLower = edgeDistances(mesh, neighbours, {d.lowerVertex}, outerVertex, lowerReach * width);
  return d;
}

std::vector<MouthSide> mouthSides(const TriangleMesh& mesh, const std::vector<char>& outerVertex,
                                  const std::vector<std::vector<int>>& neighbours, const Landmarks& landmarks,
                                  float reach)
{
  std::vector<MouthSide> sides(static_cast<size_t>(mesh.vertexCount()), MouthSide::Neither);
  const LipDistances d = lipDistances(mesh, outerVertex, neighbours, landmarks, reach, reach);
  if (d.fromUpper.empty())
  {
    return sides;
  }
  for (size_t v = 0; v < sides.size(); ++v)
  {
    // Unreached (infinite) on both: Neither; reached from one only: that one's side.
    if (d.fromUpper[v] < d.fromLower[v])
    {
      sides[v] = MouthSide::Upper;
    }
    else if (d.fromLower[v] < d.fromUpper[v])
    {
      sides[v] = MouthSide::Lower;
    }
  }
  return sides;
}

} // namespace mien::model
