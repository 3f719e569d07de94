#pragma once
// A face: the skin mesh, the two eyeballs, the weighted tags and the rig that moves them.
// Everything the pose evaluation reads; nothing here changes while a pose is evaluated.

#include "Rig.h"
#include "Tag.h"
#include "TriangleMesh.h"

#include <string>
#include <vector>

namespace mien
{

// A shape key brought in with an imported mesh (glTF morph targets, FBX blend shapes): one
// displacement per skin vertex. Kept so a user can compare it with muscle expressions; the
// pose evaluation does not read it.
struct MorphTarget
{
  std::string name;
  Eigen::Matrix3Xf deltas; // 3 x vertexCount

  bool operator==(const MorphTarget& other) const
  {
    return name == other.name && deltas.cols() == other.deltas.cols() && deltas == other.deltas;
  }
};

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
  std::vector<MorphTarget> morphTargets;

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
