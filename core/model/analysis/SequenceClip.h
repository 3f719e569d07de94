#pragma once
// A fitted sequence as a clip: one curve per primitive that leaves its default in some frame,
// keyed at the take's frame times, with the keys a straight line between neighbours already
// gives dropped (Douglas–Peucker), so that the curves stay editable in the curve editor.

#include "model/animation/Clip.h"

#include <string>
#include <vector>

namespace mien::model
{

// `frames[f]` are the values of frame f, shown at f / fps seconds. A key is kept where leaving
// it out would move its curve by more than `tolerance` times the primitive's usual range (0 keeps
// every key). Keys are linear: between two frames the clip moves as the take did.
Clip clipFromFrames(std::string name, const std::vector<PrimitiveValues>& frames, const PrimitiveSet& primitives,
                    double fps, double tolerance = 0.0);

} // namespace mien::model
