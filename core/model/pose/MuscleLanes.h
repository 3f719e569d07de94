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

// A block's coordinates, one array per axis (so that lanes load them straight), for the
// muscles to act on before they go back to the xyz positions.
struct BlockCoordinates
{
  static constexpr int capacity = 256; // PoseEvaluator::blockSize
  alignas(32) float x[capacity];
  alignas(32) float y[capacity];
  alignas(32) float z[capacity];
};

// Any kernel's displace() on vertex i of the block: flags it and grows `box` by its new
// position when it moved; returns whether it did.
template <typename Kernel>
bool displaceOne(const Kernel& k, BlockCoordinates& c, int i, unsigned char* moved, Eigen::AlignedBox3f& box)
{
  const auto at = static_cast<size_t>(i);
  float p[3] = {c.x[at], c.y[at], c.z[at]};
  if (!k.displace(p))
  {
    return false;
  }
  c.x[at] = p[0];
  c.y[at] = p[1];
  c.z[at] = p[2];
  moved[at] = 1;
  box.extend(Eigen::Vector3f(p[0], p[1], p[2]));
  return true;
}

// MuscleKernel::displace over the block's vertices [0, count), four at a time (eight where
// simdLevel() is AVX2): the same IEEE operations in the same order in every lane (square root and
// division are exact), and the fall-off's cosine through the same cosine() (model/base/Trig.h;
// eight lanes of it, VectorTrig.h, under AVX2), so each vertex ends where displace() would put
// it, bit for bit. Flags the vertices it moves in moved[i] and grows
// `box` by their new positions; returns whether it moved any.
bool displaceLanes(const MuscleKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                   Eigen::AlignedBox3f& box);

// SphincterKernel::displace and SheetKernel::displace over the block's vertices [0, count), eight
// at a time where simdLevel() is AVX2 (displace()'s operations in its order, the cosines
// VectorTrig.h's), else vertex by vertex; flags and box as displaceLanes.
bool displaceLanes(const SphincterKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                   Eigen::AlignedBox3f& box);
bool displaceLanes(const SheetKernel& k, BlockCoordinates& c, int count, unsigned char* moved,
                   Eigen::AlignedBox3f& box);

// The kernels of the rig's muscles at `values` (indexed as PrimitiveSet(rig)), in the rig's
// order and of each muscle's kind, leaving out those that move nothing (zero contraction).
std::vector<AnyMuscleKernel> activeKernels(const Rig& rig, const PrimitiveValues& values);

} // namespace mien::model::detail
