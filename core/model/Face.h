#pragma once
// A face: the skin mesh, the two eyeballs, the weighted tags and the rig that moves them.
// Everything the pose evaluation reads; nothing here changes while a pose is evaluated.

#include "Rig.h"
#include "Tag.h"
#include "TriangleMesh.h"

namespace mien
{

struct Face
{
  TriangleMesh mesh;
  TriangleMesh leftEye;
  TriangleMesh rightEye;
  TagSet tags;
  Rig rig;
  // Per-vertex colour of the skin (RGB in 0..1, one column per vertex), or empty for the
  // renderer's plain skin colour.
  Eigen::Matrix3Xf skinColours;

  bool operator==(const Face&) const = default;
};

// The posed state: current positions and normals of the skin and the eyeballs.
struct PosedFace
{
  Eigen::Matrix3Xf positions;
  Eigen::Matrix3Xf normals;
  Eigen::Matrix3Xf leftEyePositions;
  Eigen::Matrix3Xf leftEyeNormals;
  Eigen::Matrix3Xf rightEyePositions;
  Eigen::Matrix3Xf rightEyeNormals;
};

} // namespace mien
