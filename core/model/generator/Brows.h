#pragma once
// Internal to the head generator (a detail, not model API): the eyebrows. Each a low strip of
// hair over the brow's skin, from a fuller head above the inner corner, arching over the eye's
// outer third, to a thin tail, standing a fraction of a millimetre off the skin at its rim and a
// little more along its middle. Unlike the other parts the muscles do move it (MeshPart::muscles):
// it lies where the frontalis, the corrugator and the procerus act, and moves as the skin under
// it does.

#include "model/generator/MouthParts.h"

namespace mien::model::detail
{

PartGeometry brows(const HeadBuilder& h, int triangles);

// The brow's middle line (y, mm at size 1) and half-height at t in [0, 1] from its head (inner
// end) to its tail, with the x (towards the face's own side) it is at.
struct BrowSpan
{
  float x, y, halfHeight;
};
BrowSpan browSpan(const HeadBuilder& h, float t);

} // namespace mien::model::detail
