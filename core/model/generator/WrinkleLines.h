#pragma once
// Internal to the head generator (a detail, not model API): the lines the default head's skin
// folds into as its muscles contract (Rig::wrinkles): the forehead's over the frontalis, the
// lines between the brows over the corrugator and across the nose's root over the procerus, the
// nose's over the levator alaeque nasi, the crow's feet over the orbicularis oculi and the
// nasolabial fold beside the zygomaticus major (docs/default-face.md, "Wrinkles").

#include "model/generator/HeadShape.h"
#include "model/rig/Face.h"

namespace mien::model::detail
{

// After the muscles are placed (each wrinkle names one); on the first `skinVertices` vertices,
// the skin's, where they face forwards.
void drawWrinkleLines(const HeadBuilder& h, int skinVertices, Face& face);

} // namespace mien::model::detail
