#pragma once
// The derivatives of the posed skin with respect to the rig's rigid primitives (the jaw, the two
// eyelids and the head's turn), worked out analytically for expression analysis. After the
// muscles a pose only turns things: each tagged vertex about its hinge by the hinge's angle times
// its weight (jaw, then lids), then every vertex about the neck (head_x, then head_y outermost).
// Those turns are smooth in their angles, so their derivatives are exact and cheap: one pose with
// the rigid primitives at zero gives where the muscles leave the points, and the turns are
// replayed on them with the derivative vectors carried through. The muscles' contractions keep
// finite differences (Waters' kernels have kinks at the zone's edge and fall-off bands).
//
// For a turn by φ about the unit axis u through c: d p/dφ = u × (p − c), and a later turn R
// carries a derivative d to R d. The head's R = R_y(b) R_x(a): d p/da = R (e_x × (q − n)),
// d p/db = e_y × (p − n), for q the point before the turn and n the neck pivot; down the neck,
// where a vertex takes w of the turn (Rig::neckFade), R_w = R_y(w b) R_x(w a) and both carry a
// factor w. Values are in degrees, so each column has a factor π/180.

#include "model/rig/Face.h"
#include "model/rig/Primitive.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

// The rigid primitives in the pose's order, as PrimitiveKinds.
inline constexpr PrimitiveKind rigidKinds[] = {PrimitiveKind::Jaw, PrimitiveKind::LeftEyelid,
                                               PrimitiveKind::RightEyelid, PrimitiveKind::HeadX, PrimitiveKind::HeadY};

// `values` with what turns things after the muscles at zero: the five rigid primitives, and the
// eyes' pitch, which the lids follow (Rig::lidsFollowGaze). Posed, they give the skin as the
// muscles alone leave it.
PrimitiveValues musclesOnly(const Face& face, PrimitiveValues values);

// For `values` and the skin positions the muscles alone give (the pose of musclesOnly(values)), the derivative of each point's posed position (`points`: skin
// vertices) with respect to each rigid primitive, in rigidKinds' order: five 3 × points matrices,
// in mesh units per degree. Also the posed positions themselves (as the pose evaluator gives them,
// to float rounding), in `posed` when it is not null.
std::vector<Eigen::Matrix3Xd> rigidDerivatives(const Face& face, const PrimitiveValues& values,
                                               const Eigen::Matrix3Xf& muscled, const std::vector<int>& points,
                                               Eigen::Matrix3Xd* posed = nullptr);

} // namespace mien::model
