#pragma once
// Hermite smoothstep, the soft edge the generator shapes with, the conform's stiffness schedule
// and the head's fade down the neck use: 0 at or before edge0, 1 at or after edge1, 3t² − 2t³
// between (edge1 may be below edge0 for a falling edge).

#include <algorithm>

namespace mien::model
{

inline float smoothstep(float edge0, float edge1, float x)
{
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

} // namespace mien::model
