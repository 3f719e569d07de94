#pragma once
// A mouth to open into, for the rig transfer. A face mask (MediaPipe's canonical face) has lips
// but nothing behind them: once its mouth opening is cut, Jaw open shows the background through
// it. Where the target has no mouth parts of its own (no part named for teeth, gums, a tongue or
// the mouth), the source's are carried in through the landmark warp, as Mien's eyeballs are
// placed in sockets that have none: teeth, gums, tongue and the mouth's lining, each a part of
// its own that the muscles do not move, the jaw's tag taking what it takes on the source (the
// lower teeth and gums, the tongue, the lining's floor).

#include "model/rig/Face.h"
#include "model/transfer/SpaceWarp.h"

#include <string>
#include <vector>

namespace mien::model
{

// Whether `face` has a part for the inside of the mouth (teeth, gums, tongue, the mouth's lining).
bool hasMouthInterior(const Face& face);

// Appends the source's mouth parts, warped, to `out` (its mesh, parts, colours, UVs, morph
// targets and jaw tag grow together; nothing else changes) when `out` has none and the source
// has them. A target without parts first gets one part, "skin", for all its own triangles.
// Returns notes for the rig transfer's report (empty when nothing was carried).
std::vector<std::string> carryMouthInterior(const Face& source, const SpaceWarp& warp, Face& out);

} // namespace mien::model
