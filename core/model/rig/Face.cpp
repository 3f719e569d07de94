#include "model/rig/Face.h"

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
