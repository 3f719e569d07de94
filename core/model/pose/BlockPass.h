#pragma once
// Internal to the pose evaluator (a detail, not model API): the pieces of the one-pass block step
// (PoseEvaluator's evaluateBlocks) that work on a block's own x, y, z arrays: loading a run of xyz
// columns into them, turning the block's entries of a tag in them, and writing them back. Each
// moves bits or does rotateTag's operations in its order, eight lanes at a time where simdLevel()
// is AVX2.

#include "model/pose/HingeTurn.h"
#include "model/pose/MuscleLanes.h"

#include <Eigen/Core>

#include <cstddef>

namespace mien::model::detail
{

// Columns [0, count) of the xyz array `src` into c (count at most c's capacity).
void loadBlock(const float* src, int count, BlockCoordinates& c);

// c's [0, count) as xyz columns from dst on.
void storeBlock(const BlockCoordinates& c, int count, float* dst);

// rotateTag's turn of the tag entries [begin, end), on c: their vertices must be strictly
// increasing and in [first, first + c's capacity), vertex v being c's column v - first. Flags
// moved[v - first] for every entry whose weight is not 0 (the others are left alone).
void turnBlockEntries(const HingeTurn& turn, size_t begin, size_t end, int first, BlockCoordinates& c,
                      unsigned char* moved);

} // namespace mien::model::detail
