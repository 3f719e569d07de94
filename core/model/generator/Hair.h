#pragma once
// Internal to the head generator (a detail, not model API): the hair. A sheet over the skull from
// the crown to the hairline (hairlineY), standing off the scalp by a few millimetres on top and
// thinning to a fraction of one at the hairline, its colour softening towards the skin's over the
// last few millimetres (a soft hairline). A part of the skin mesh that the muscles do not move
// (MeshPart::muscles): the skull carries it, so the frontalis raising the brows slides the
// forehead's skin under it and the hairline stays where it is.

#include "model/generator/MouthParts.h"

namespace mien::model::detail
{

// `ears`: the ears' part, which a longer cut (HeadParameters::hairLength) hangs clear of.
PartGeometry hair(const HeadBuilder& h, int triangles, const PartGeometry& ears);

// The hair's thickness off the scalp (mm at size 1) at arc length `s` from the crown, where the
// hairline is at arc length `edge`.
float hairThickness(float s, float edge);

} // namespace mien::model::detail
