#pragma once
// A face: the skin mesh, the two eyeballs, the weighted tags and the rig that moves them.
// Everything the pose evaluation reads; nothing here changes while a pose is evaluated.

#include "model/mesh/FaceImage.h"
#include "model/mesh/Landmarks.h"
#include "model/mesh/TriangleMesh.h"
#include "model/rig/Rig.h"
#include "model/rig/Tag.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mien::model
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

// A named group of skin triangles: an OBJ material group, a glTF primitive, one of ICT-FaceKit's
// face / teeth / eyeball / lash parts, the default head's skin, teeth, gums, tongue and mouth. The
// renderer colours and hides parts one by one. The muscles move every vertex except those of a
// part whose `muscles` is false (teeth and a tongue are not skin: a muscle's cone or ring that
// reaches the lips would drag them); the tags and the head move every vertex.
struct MeshPart
{
  std::string name;
  std::vector<int> triangles;            // indices into the skin's triangles, ascending
  std::optional<Eigen::Vector3f> colour; // the material's diffuse colour (RGB in 0..1), if it has one
  bool muscles = true;                   // whether the muscles move its triangles' vertices
  // Not drawn unless the user shows it: parts meant to be transparent or alpha-textured (eye
  // shells, tear film, lash cards), which drawn opaque would hide what is behind them.
  bool hidden = false;

  bool operator==(const MeshPart&) const = default;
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
  // Texture coordinates of the skin (u, v per vertex, one column per vertex), or empty. A vertex
  // carries one UV: where a source file gives a vertex several (a seam), the importer keeps the
  // first and says so in its warnings, because the mesh's vertex order is the user's.
  Eigen::Matrix2Xf uvs;
  // The base-colour image (PNG or JPEG) that the UVs map onto, or empty: one image for the whole
  // skin (faces have one skin texture; the parts' colours tint it). Absolute, or relative to
  // the project file's folder.
  std::filesystem::path baseColourTexture;
  // The same image embedded in the imported file (a GLB, an FBX), as its compressed bytes; a face
  // has one of the two at most (an importer sets one). Saving a project writes it beside the
  // project and names it in `mesh.texture`, so a loaded project has a baseColourTexture instead.
  EmbeddedImage baseColourImage;
  // Empty: the skin is one part.
  std::vector<MeshPart> parts;
  // The head's named landmarks on the skin (docs/landmarks.md): the default head's are placed by
  // the generator, a rigged mesh keeps the ones it was rigged by. A rig transfer from this face
  // reads them; the pose evaluation does not.
  Landmarks landmarks;

  bool operator==(const Face& other) const;
};

// The vertices the muscles do not move: those of the triangles of the parts whose `muscles` is
// false, ascending (empty for most faces).
std::vector<int> muscleFreeVertices(const Face& face);

// A vertex that keeps only a share of what the muscles move it: after every muscle has acted it is
// put at rest + share · (moved − rest), before the jaw and lids turn it. Tissue below the skin
// (the lining of the mouth behind the lips) follows the muscles less the deeper it lies; teeth do
// not follow them at all.
struct MuscleShare
{
  int vertex = 0;
  float share = 0.0f; // in [0, 1)

  bool operator==(const MuscleShare&) const = default;
};

// The vertices that keep less than all of the muscles' displacement, ascending: 0 for those of the
// parts whose `muscles` is false, 1 − w for a vertex of weight w in the muscle-hold tag
// (tagnames::muscleHold), the smaller where both say. Every other vertex keeps it all.
std::vector<MuscleShare> muscleShares(const Face& face, const Tag* hold);
std::vector<MuscleShare> muscleShares(const Face& face);

// A face of the mesh alone, as the mesh importers bring it: no muscles, no eyes, and no tags for
// the jaw and eyelids (a default Rig names them; an imported mesh has none).
Face meshOnlyFace(TriangleMesh mesh);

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

} // namespace mien::model
