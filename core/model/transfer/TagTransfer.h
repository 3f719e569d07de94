#pragma once
// The tags (and wrinkles) of a rigged face read across onto another mesh, for the rig transfer: each vertex of
// the target's outer skin takes the weight of the warped source skin where it lands (on a triangle
// facing its way; near the mouth on its own lip, MouthSides.h), fading out where the target goes
// on past the source and smoothed where it lands far from it; the lower lip off the source (its
// roll into the mouth) keeps the lip's jaw weight. Inside the mouth the jaw's tag takes
// the lower row of teeth, the tongue and the lower gums, and nothing above; no other tag takes an
// inner part.

#include "model/mesh/Landmarks.h"
#include "model/rig/Face.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mien::model
{

struct TagCarryFrame
{
  Eigen::Vector3f up = Eigen::Vector3f::UnitY(); // the target's up, for what lies above the mouth
  float targetSize = 1.0f;                       // the extent of the target's landmarks
  std::string jawTag = "jaw";
  float scale = 1.0f; // target units a source unit (the warp's): the wrinkles' depths grow with it
};

// The tags, and the rig's wrinkles (Rig.h) read the same way (their depths, signed, in place of the
// weights; their muscles by name, as the rig transfer carries the muscles).
struct CarriedSkin
{
  TagSet tags;
  std::vector<Wrinkle> wrinkles;
};

// `warpedSource` is the source's rest skin after the warp (one column per source vertex).
// Appends what it decided about the inner parts to `notes`.
CarriedSkin carryTags(const Face& source, const Eigen::Matrix3Xf& warpedSource, const Face& target,
                      const Landmarks& targetLandmarks, const TagCarryFrame& frame, std::vector<std::string>& notes);

} // namespace mien::model
