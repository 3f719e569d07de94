#pragma once
// Eyelids that do not fold into the skin ahead of them, for the rig transfer. A lid's tag turns
// each vertex about the lid's hinge by the lid's angle times the vertex's weight. Carried from
// another face, the weights near the eye's corners can turn the upper lid further than the gap
// below it there: closing, it passes through the lower lid's skin where the two meet (ICT's head
// folded so at Blink: 396 crossing triangle pairs at the outer corners). So the skin ahead of a
// turning vertex is pushed along by it, as the lids bunch where they meet: for a vertex v and a
// skin vertex u that lies ahead of it in the turn's direction on about the same circle round the
// hinge (the same place along the axis, about the same distance from it) by the angle Δ, the lid
// at its largest turn B must not carry v past u:
//
//     (w_v − w_u) · B ≤ Δ,   so   w_u ≥ w_v − Δ / B
//
// raised until nothing changes (u pushes the skin ahead of it in turn). Where anything was in the
// way, the lid is swept again from its carried weights for 1.05 B, so that at B a pushed u stays a
// little ahead of v rather than landing on it. What was raised then spreads to the skin round it,
// falling off over an eighth of the eye's size, so that a pushed vertex does not shear from its
// neighbours beyond the lid's circles. Weights are only raised, so the lid still reaches as far
// and covers the eye; holding the lid back instead leaves the eyeball showing at the corners.
// Raises within 0.01 are left out: carried onto itself, a face's own lids come back as they were
// (the default head's pass by at most 0.006).

#include "model/rig/Face.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

// The turn, in degrees, that takes the upper lid's midpoint `upper` to the lower lid's `lower`
// about `hinge`: what closes the eye (41.5° on the default head, which its Blink uses).
float closingDegrees(const TagRotation& hinge, const Eigen::Vector3f& upper, const Eigen::Vector3f& lower);

// Pushes the skin ahead of the lid of `hinge` along, for a largest turn of `largestDegrees`:
// raises weights of `hinge.tag` and adds vertices to it (after its own, ascending). Only the
// vertices of `skinVertices` (1 per vertex of the rest mesh) are skin. Returns how many weights
// were raised or added.
int pushSkinAheadOfLid(Face& face, const TagRotation& hinge, float largestDegrees,
                       const std::vector<char>& skinVertices);

} // namespace mien::model
