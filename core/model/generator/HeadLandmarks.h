#pragma once
// Internal to the head generator (a detail, not model API): the default head's own landmarks
// (model/mesh/Landmarks.h), found on the finished skin from what the generator knows: the eye
// openings' rims, the mouth seam, the midline profile and the shape's named heights. Each is a
// skin vertex, so it follows the skin when the head is conformed to a person.

#include "model/generator/HeadShape.h"

#include <vector>

namespace mien::model::detail
{

// `face.mesh` is the finished mesh, whose first `skinVertices` vertices are the skin (the mouth's
// parts, the ears, the hair, the brows and the eyes' lining come after it and hold no landmark); `lowerLipVertices` are the
// mouth seam's lower-lip copies.
void placeLandmarks(const HeadBuilder& h, const HeadParameters& p, const std::vector<int>& lowerLipVertices,
                    int skinVertices, Face& face);

} // namespace mien::model::detail
