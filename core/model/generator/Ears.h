#pragma once
// Internal to the head generator (a detail, not model API): the ears. Each a thick leaf in the
// ear's outline (wider at the top, the lobe below) with the helix's rim, the antihelix's ridge and
// the concha's hollow on its outer face, set behind the jaw's hinge from the brow's height to the
// nose base's, turned out from the head and standing just off its side. A part of the skin mesh
// that the muscles do not move (the head's turn does).

#include "model/generator/MouthParts.h"

namespace mien::model::detail
{

PartGeometry ears(const HeadBuilder& h, int triangles);

} // namespace mien::model::detail
