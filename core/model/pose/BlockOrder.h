#pragma once
// Internal to the pose evaluator (a detail, not model API): the order in which vertices are cut
// into blocks. Morton (Z-curve) order of the rest shape, or the mesh's own order when its
// blocks are about as compact.

#include <Eigen/Core>

#include <vector>

namespace mien::model::detail
{

// The mesh's own vertex order when its blocks are about as compact as Morton order's (then every
// pass walks memory in sequence), Morton order otherwise (blocks stay compact; memory access
// goes through the index list).
std::vector<int> chooseBlockOrder(const Eigen::Matrix3Xf& points);

} // namespace mien::model::detail
