#pragma once
// The rig's wrinkles (Rig.h) in a pose: how far each is driven, and the one formula both
// evaluation paths move a vertex by, so that their bits agree.

#include "model/rig/Primitive.h"
#include "model/rig/Rig.h"

#include <vector>

namespace mien::model::detail
{

// Per wrinkle of the rig, the contraction driving it: its muscle's value where that is above 0,
// else 0 (a muscle relaxed or stretched folds nothing). Throws std::invalid_argument naming a
// wrinkle whose muscle the rig lacks; the rest of what checkWrinkles checks is taken as checked.
std::vector<float> wrinkleContractions(const Rig& rig, const PrimitiveValues& values);

// Throws std::invalid_argument with wrinkleFault's message where the rig's wrinkles do not fit a
// mesh of `vertexCount` vertices (a reader refuses such a file; this guards a rig built in code).
void checkWrinkles(const Rig& rig, int vertexCount);

// A vertex (x, y, z) of rest normal `normal` moved by a wrinkle's `depth` at `contraction`.
inline void wrinkleVertex(float contraction, float depth, const float* normal, float& x, float& y, float& z)
{
  const float s = contraction * depth;
  x += s * normal[0];
  y += s * normal[1];
  z += s * normal[2];
}

} // namespace mien::model::detail
