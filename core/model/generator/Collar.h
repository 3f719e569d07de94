#pragma once
// Internal to the head generator (a detail, not model API): a rolled collar round the base of the
// neck, so the head ends under it instead of in the neck's flat cut. A part of the skin mesh that
// the muscles do not move (the head's turn does).

#include "model/generator/MouthParts.h"

namespace mien::model::detail
{

PartGeometry collar(const HeadBuilder& h, int triangles);

} // namespace mien::model::detail
