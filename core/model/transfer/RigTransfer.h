#pragma once
// Rig transfer: a rigged face carried onto another mesh by their landmarks. The source is warped
// onto the target (SpaceWarp: a similarity, a thin-plate spline through the landmarks, then
// rounds of closest-point pairs between the warped source skin and the target's outer surface
// with a stiffness schedule), and every rig element goes through the warp: muscle heads onto the
// target's skin, tails, fall-offs and shapes scaled by the warp's local change of size, the jaw
// hinge and axis, the lid pivots, eye centres and eyeballs, the neck pivot, and the tags' weights
// (each target vertex reads the warped source surface's weight where it lands, smoothed where it
// lands far from it). The target's parts are respected: the teeth and gums below the mouth
// line and the tongue go with the jaw, those above and the eyeballs with nothing.
// docs/rigging.md has the method and its figures.

#include "model/mesh/Landmarks.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/rig/Face.h"
#include "model/transfer/SpaceWarp.h"
#include "model/transfer/TargetParts.h"

#include <string>
#include <vector>

namespace mien::model
{

struct RigTransferOptions
{
  int refinementRounds = 4; // closest-point rounds after the landmark warp (0: landmarks only)
  int samples = 600;        // source skin vertices paired with the target's surface each round
  // Parts the target's materials do not separate, by vertex range (a known topology's file gives
  // them: ICT-FaceKit's mouth and eye sockets); carvePartRanges says which are used.
  std::vector<PartRange> partRanges;
  // Loops along which the target's mouth and eyes open (a known topology's file gives them); a
  // closed one is cut open first (cutOpenings).
  std::vector<Opening> openings;
  // Carry the source's teeth, gums, tongue and mouth lining in behind the target's lips where it
  // has no mouth parts (a face mask: MouthInterior.h). Off by default: the parts' vertices come
  // after the target's own, so the rigged mesh no longer has the target's vertex count.
  bool carryMouth = false;
};

// The options a landmarks file brings beside its landmarks: its part ranges and its openings (a
// known topology's file has both; a user's usually neither).
RigTransferOptions transferOptionsFor(const LandmarkFile& file, RigTransferOptions options = {});

struct RigTransferReport
{
  int landmarkPairs = 0;
  float landmarkRms = 0.0f; // of the warped source landmarks from the target's, in target units
  float landmarkMax = 0.0f;
  std::string worstLandmark;
  int surfacePairs = 0;           // samples paired with the target's surface in the last round
  float surfaceRms = 0.0f;        // their distance, in target units
  float scale = 1.0f;             // the similarity's: target size / source size
  std::vector<std::string> notes; // what was decided about parts and eyes, for the user
  SpaceWarp warp;
};

// Whether a part's name says it is inside the head or not skin (teeth, gums, tongue, eyeballs,
// lashes, the mouth and eye sockets, tear film, hair and brows: the default head's hair stands off
// its scalp): such parts are not the surface a warp fits to.
bool isInnerPartName(const std::string& name);
// Whether a part's name says it is inside the mouth: teeth, gums, a tongue or the mouth's lining
// (not an eye's socket).
bool isMouthPartName(const std::string& name);

// `target` is the mesh to rig (as an importer brought it: its parts, colours and UVs are kept),
// `targetLandmarks` its landmarks; the source's are `source.landmarks`. Throws
// std::invalid_argument naming the landmark when either set is unusable (landmarkFault).
Face transferRig(const Face& source, const Face& target, const Landmarks& targetLandmarks,
                 const RigTransferOptions& options = {}, RigTransferReport* report = nullptr);

// The rig of `source` carried by `warp` onto `out` (whose mesh is already the warped or target
// skin): muscle tails through the warp, each linear muscle's head kept where it is relative to the
// skin (its foot on the source's skin goes onto `out`'s outer skin), fall-offs, semi-axes, depths,
// widths and lengths scaled by the warp's derivative, directions and normals through it; the jaw
// hinge and axis, the lid pivots and axes, eye and neck centres; the eyeballs carried rigidly (the
// warp's rotation and scale at each eye's centre). Sets out.rig, out.leftEye and out.rightEye;
// returns notes for the user (a muscle whose carried shape was unusable keeps the source's).
std::vector<std::string> carryRig(const Face& source, const SpaceWarp& warp, Face& out);

// Pieces the rig transfer and the conform step share.
// The triangles of the outer skin: all, or those of the parts that are not inner parts.
std::vector<int> outerTriangles(const Face& face);
// A closest-point search over the triangles `ids` of a mesh.
SurfaceLocator locatorOf(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                         const std::vector<int>& ids);
// Which vertices the triangles use (1 per vertex of the mesh that one of them uses).
std::vector<char> verticesOf(const TriangleMesh& mesh, const std::vector<int>& triangles);
// About `count` of the marked vertices, spread evenly: one per cell of a grid over their box.
std::vector<int> spreadSample(const Eigen::Matrix3Xf& positions, const std::vector<char>& marked, int count);
// A normal carried by the warp: by the inverse transpose of its derivative.
Eigen::Vector3f carriedNormal(const SpaceWarp& warp, const Eigen::Vector3f& p, const Eigen::Vector3f& n);
// Landmarks at one place on the source (the lips along its mouth seam) made one control point,
// carried to the middle of their targets: a spline cannot send one point to two places.
LandmarkPairs mergeCoincidentLandmarks(const LandmarkPairs& pairs);

} // namespace mien::model
