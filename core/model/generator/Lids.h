#pragma once
// Internal to the head generator (a detail, not model API): the lids' detail. The upper lid's
// margin (the skin just above the rim proud of it: the lid's thickness), its crease (the
// supratarsal fold), the lash line along the margins (colour), and each eye's corners: a lining
// behind the openings (the conjunctiva, with the caruncle at the inner corner) that closes the
// socket round the eyeball, so no gap shows where the almond is wider than the ball.

#include "model/generator/EyeCut.h"
#include "model/generator/MouthParts.h"
#include "model/rig/Face.h"

#include <Eigen/Core>

namespace mien::model::detail
{

// How far the upper lid's skin just above the rim stands proud of it at dx along the eye: the
// margin's thickness, most in the middle, none at the corners (and none for the lower lid).
float marginThickness(const HeadBuilder& h, float dx, bool upper);

// Shapes a skin vertex near an opening after the wrap (eye-local dx, dy; `p` at size 1; `rim`:
// on the opening's edge, left as it is): above the upper rim the margin's thickness, then the
// crease.
void shapeLid(const HeadBuilder& h, const EyeFit& fit, float side, float dx, float dy, bool rim, Eigen::Vector3f& p);

// The "conjunctiva" part: per eye a sheet behind the opening, inside the eyeball where the ball
// is and just behind the lids' margins at the corners, pink, with the caruncle at the inner
// corner. About `triangles` is the skin's budget.
PartGeometry eyeLining(const HeadBuilder& h, const EyeFit& fit, int triangles);

// The "lashes" part: per upper lid a row of tapered, curling clumps rooted along the margin's
// front edge, longest past the middle towards the outer corner, none in the last corners; each
// clump's vertices take the rim's weight in the eyelid tag, so the lashes close with the lid.
PartGeometry lashes(const HeadBuilder& h, const EyeFit& fit, int triangles);

// After the parts are finished: the lash line's colour on the skin's first `skinVertices`, the
// lining moved by the muscles as the lids' skin is (so it stays behind it), and the lids made to
// follow the gaze (Rig::lidsFollowGaze).
void finishLids(const HeadBuilder& h, const EyeFit& fit, int skinVertices, Face& face);

// The fraction of the gaze's pitch the upper lids follow on the default head.
inline constexpr float defaultLidsFollowGaze = 0.4f;

} // namespace mien::model::detail
