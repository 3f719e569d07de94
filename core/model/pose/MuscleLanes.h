#pragma once
// Internal to the pose evaluator (a detail, not model API): the muscles' step. The kernels of the
// muscles a pose contracts, and one kernel run over a run of vertices four lanes at a time.

#include "model/rig/MuscleKernels.h"
#include "model/rig/Primitive.h"
#include "model/rig/Rig.h"

#include <Eigen/Geometry>

#include <vector>

namespace mien::model::detail
{

// MuscleKernel::displace over the vertices [first, end) of a run of xyz positions, four at a
// time: the same IEEE operations in the same order in every lane (square root and division are
// exact), and the fall-off's cosine through the same std::cos, so each vertex ends where
// displace() would put it, bit for bit. Eight at a time where simdLevel() is AVX2. Flags the
// vertices it moves and extends `box` by their new positions; returns whether it moved any.
bool displaceRun(const MuscleKernel& k, float* positions, int first, int end, unsigned char* moved,
                 Eigen::AlignedBox3f& box);

// The kernels of the rig's muscles at `values` (indexed as PrimitiveSet(rig)), in the rig's
// order and of each muscle's kind, leaving out those that move nothing (zero contraction).
std::vector<AnyMuscleKernel> activeKernels(const Rig& rig, const PrimitiveValues& values);

} // namespace mien::model::detail
