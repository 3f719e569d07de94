#pragma once
// Conform: the default head (or any rigged head with landmarks) made a person's, keeping its
// topology, rig, eyes, lids, tags and landmarks. The head is warped onto the person's landmarks
// (SpaceWarp: a similarity, then a thin-plate spline through them, held exactly) and, given a
// scan, fitted to its surface by non-rigid ICP: rounds pair the warped head's face-region skin
// with the scan's closest points (normals agreeing, within a reach that shrinks) and refit the
// spline through the landmarks and the pairs with less smoothing each round (a stiffness
// schedule); a last per-vertex step moves the face region onto the scan where it is close and
// facing the same way, blended smoothly into the warp. The rig goes through the fitted warp
// (carryRig, as the rig transfer does). docs/rigging.md ("Conform") has the method and figures.

#include "model/mesh/Landmarks.h"
#include "model/rig/Face.h"
#include "model/transfer/SpaceWarp.h"

#include <string>
#include <vector>

namespace mien::model
{

struct ConformOptions
{
  int rounds = 6;    // closest-point rounds with a scan (0: the landmark warp alone)
  int samples = 900; // face-region skin vertices paired with the scan each round
  bool snap = true;  // the last per-vertex step onto the scan
};

struct LandmarkResidual
{
  std::string name;
  float distance = 0.0f; // of the conformed head's landmark from the person's, in their units
};

struct ConformReport
{
  float scale = 1.0f; // the similarity's: the person's size / the head's
  std::vector<LandmarkResidual> landmarks;
  float landmarkRms = 0.0f;
  float landmarkMax = 0.0f;
  std::string worstLandmark;
  int faceVertices = 0; // the head's face-region skin vertices
  int surfacePairs = 0; // samples paired with the scan in the last round
  int snapped = 0;      // face-region vertices the last step put onto the scan
  int snapBackoffs =
    0; // times the last step was loosened where it made the skin cross itself or stretched an edge by half
  float surfaceRms = 0.0f; // the face region's distance from the scan (0 without one)
  float surfaceP95 = 0.0f;
  std::vector<std::string> notes;
  SpaceWarp warp; // the fitted warp, head to person
};

// How much each vertex of `head` is face: 1 in front of the ears and above the neck, falling
// smoothly to 0 across a band at the region's edges, 0 elsewhere and off the outer skin. The
// region, in the head's frame (it looks along +z, up +y), from its own landmarks: in front of the
// plane a fifth of the way from the ears (tragion) to the nose tip, above the menton less a
// twentieth of the nasion–menton height, below the forehead landmark plus half the forehead–nasion
// height; the band is a tenth of the nasion–menton height.
std::vector<float> faceRegionWeights(const Face& head);

// `head` conformed to `landmarks` (points, or vertices of `scan` when a scan is given) and, with
// a scan, fitted to its outer skin. Throws std::invalid_argument naming the landmark when the
// landmarks are unusable (a required one missing, one off the scan, a vertex without a scan).
Face conformHead(const Face& head, const Landmarks& landmarks, const Face* scan, const ConformOptions& options = {},
                 ConformReport* report = nullptr);

} // namespace mien::model
