#include "model/rig/Face.h"

#include <algorithm>
#include <vector>

namespace mien::model
{

namespace
{

// Eigen's == needs equal sizes; a face with colours and one without are simply different.
template <typename Matrix>
bool sameMatrix(const Matrix& a, const Matrix& b)
{
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

} // namespace

bool Face::operator==(const Face& other) const
{
  return mesh == other.mesh && leftEye == other.leftEye && rightEye == other.rightEye && tags == other.tags &&
         rig == other.rig && sameMatrix(skinColours, other.skinColours) && morphTargets == other.morphTargets &&
         sameMatrix(uvs, other.uvs) && baseColourTexture == other.baseColourTexture &&
         baseColourImage == other.baseColourImage && parts == other.parts && landmarks == other.landmarks;
}

std::vector<int> muscleFreeVertices(const Face& face)
{
  std::vector<char> free;
  for (const MeshPart& part : face.parts)
  {
    if (part.muscles)
    {
      continue;
    }
    free.resize(static_cast<size_t>(face.mesh.vertexCount()), 0);
    for (int t : part.triangles)
    {
      if (t < 0 || t >= face.mesh.triangleCount())
      {
        continue;
      }
      for (int c = 0; c < 3; ++c)
      {
        free[static_cast<size_t>(face.mesh.triangles()(c, t))] = 1;
      }
    }
  }
  std::vector<int> vertices;
  for (size_t v = 0; v < free.size(); ++v)
  {
    if (free[v] != 0)
    {
      vertices.push_back(static_cast<int>(v));
    }
  }
  return vertices;
}

Face meshOnlyFace(TriangleMesh mesh)
{
  Face face;
  face.mesh = std::move(mesh);
  face.rig.jaw.tag.clear();
  face.rig.leftEyelid.tag.clear();
  face.rig.rightEyelid.tag.clear();
  return face;
}

std::vector<MuscleShare> muscleShares(const Face& face, const Tag* hold)
{
  const size_t n = static_cast<size_t>(face.mesh.vertexCount());
  std::vector<float> share;
  const auto lower = [&](size_t v, float s) {
    share.resize(n, 1.0f);
    share[v] = std::min(share[v], s);
  };
  for (const int v : muscleFreeVertices(face))
  {
    lower(static_cast<size_t>(v), 0.0f);
  }
  if (hold != nullptr)
  {
    for (size_t i = 0; i < hold->vertices.size() && i < hold->weights.size(); ++i)
    {
      const int v = hold->vertices[i];
      const float w = hold->weights[i];
      if (v >= 0 && static_cast<size_t>(v) < n && w > 0.0f)
      {
        lower(static_cast<size_t>(v), w >= 1.0f ? 0.0f : 1.0f - w);
      }
    }
  }
  std::vector<MuscleShare> shares;
  for (size_t v = 0; v < share.size(); ++v)
  {
    if (share[v] < 1.0f)
    {
      shares.push_back({static_cast<int>(v), share[v]});
    }
  }
  return shares;
}

std::vector<MuscleShare> muscleShares(const Face& face)
{
  return muscleShares(face, face.tags.find(tagnames::muscleHold));
}

} // namespace mien::model
