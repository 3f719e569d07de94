#include "model/rig/Face.h"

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

} // namespace mien::model
