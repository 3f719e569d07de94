#pragma once
// Internal to the head generator (a detail, not model API): the rig placed on the generated
// skin. Weighted jaw and eyelid tags, eye centres and eyeballs, jaw hinge, neck pivot, the skin's
// colours, and the muscles placed from the head's landmarks: Waters' 18, then the linear muscles
// FACS needs that his lack, then the sphincters of the mouth and eyes (docs/default-face.md).

#include "model/generator/EyeCut.h"
#include "model/generator/HeadShape.h"

#include <vector>

namespace mien::model::detail
{

// `face.mesh` is the finished skin; `lowerLipVertices` are the mouth seam's lower-lip copies.
void rigHead(const HeadBuilder& h, const HeadParameters& p, const EyeFit& eyes,
             const std::vector<int>& lowerLipVertices, Face& face);

// The upper lid's weight in its eyelid tag at dx along the eye (eye-local, mm at size 1) on the
// rim itself: the share of the eyelid primitive's turn the rim takes there (1 in the middle). The
// parts that ride on the rim (the lashes) take the same.
float upperRimLidWeight(const HeadBuilder& h, const EyeFit& eyes, float dx);

} // namespace mien::model::detail
