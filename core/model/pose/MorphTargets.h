#pragma once
// Imported shape keys (Face::morphTargets) shown over a pose: the muscles' result plus weight ×
// each target's deltas, with the skin's normals recomputed. This is how a user compares a
// glTF/FBX face's own blend shapes with muscle expressions; the pose evaluation itself never
// reads the targets.

#include "model/rig/Face.h"

#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

using MorphWeights = std::vector<std::pair<std::string, float>>; // target name, weight

// Throws std::invalid_argument naming an unknown target (and listing the face's) or a weight
// that is not finite.
void addMorphTargets(const Face& face, const MorphWeights& weights, PosedFace& posed);

// "NAME" (weight 1) or "NAME=W", as the command line takes it.
std::pair<std::string, float> parseMorphWeight(const std::string& text);

} // namespace mien::model
