#pragma once
// Internal to the pose evaluator (a detail, not model API): the rigid parts of a pose. The fixed
// primitives' values; tags turned about a hinge (jaw, eyelids); runs of columns turned about a
// pivot; the eyes about their centres and the head about the neck.

#include "model/rig/Face.h"
#include "model/rig/Primitive.h"

#include <Eigen/Geometry>

#include <optional>

namespace mien::model::detail
{

struct Fixed // the values of the fixed primitives
{
  float jaw, leftEyelid, rightEyelid, leftEyeX, leftEyeY, rightEyeX, rightEyeY, headX, headY;
};

// The fixed primitives' values out of `values` (indexed as PrimitiveSet(face.rig)). Throws
// std::invalid_argument when the count does not match the rig.
Fixed fixedValues(const Face& face, const PrimitiveValues& values);

// Rotates the tagged vertices about the hinge, each by angle × its weight (hingeTurn,
// HingeTurn.h); flags the patch (patchOf[v]) of each vertex it moves in `patchMoved` when given.
// Returns the tag when it moved anything. Missing tags rotate nothing.
template <bool Parallel>
const Tag* rotateTag(const Face& face, const TagRotation& hinge, float degrees, Eigen::Matrix3Xf& positions,
                     const int* patchOf = nullptr, unsigned char* patchMoved = nullptr);
extern template const Tag* rotateTag<true>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, const int*,
                                           unsigned char*);
extern template const Tag* rotateTag<false>(const Face&, const TagRotation&, float, Eigen::Matrix3Xf&, const int*,
                                            unsigned char*);

// dst = pivot + r (src - pivot) over `count` xyz columns; src and dst must not overlap.
void rotateColumns(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, const float* __restrict src,
                   float* __restrict dst, int count);

// The same, bit for bit, eight columns at a time where simdLevel() is AVX2 (the fast path's; the
// reference loop keeps the plain loop above).
void rotateColumnsWide(const Eigen::Matrix3f& r, const Eigen::Vector3f& pivot, const float* __restrict src,
                       float* __restrict dst, int count);

// The head's rotation about the neck; none when the head is straight.
std::optional<Eigen::Matrix3f> headRotation(const Fixed& f);

// Eyes about their centres, then the head about the neck, rigidly. The skin's normals are left
// to the caller when `skinNormalsRotated` (the fast path rotates them as it writes them).
void poseEyesAndHead(const Face& face, const Fixed& f, PosedFace& out, bool parallelSkin, bool skinNormalsRotated);
// The eyes' part of it alone (the fast path turns the skin as it writes it).
void poseEyes(const Face& face, const Fixed& f, PosedFace& out);

// The head's turn faded down the neck (Rig::neckFade), after the whole skin was turned rigidly:
// each vertex whose share w of the turn is below 1 is turned back and turned again by w of each
// angle, its normal with it (a turn per vertex: the neck's shear is left out of the normals). One
// function for the fast path and the reference loop, so that they stay equal bit for bit.
void fadeHeadTurn(const Face& face, const Fixed& f, PosedFace& out);

} // namespace mien::model::detail
