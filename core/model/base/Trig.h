#pragma once
// The sine and cosine every per-vertex formula of a pose uses (muscles' fall-offs, the jaw's and
// eyelids' turns), written out so that the pose evaluator's vector lanes (model/pose/VectorTrig.h)
// can do the same operations in the same order and get the same bits: glibc's sinf and cosf
// choose their code at run time (an FMA variant here) and have no vector twin to match. Both the
// reference loop and the fast path call these, so they agree by construction.
//
// The method is Cephes' sinf/cosf (S. L. Moshier): |x| reduced by the nearest multiple j of π/4
// (j even) in three exact-ish steps (Cody and Waite), then a degree-7 odd polynomial for the sine
// and a degree-8 even one for the cosine on [-π/4, π/4], the octant choosing which and the sign.
// No fused multiply-add: the model is compiled with -ffp-contract=off. Within 1.52 ulp of the exact
// value for |x| ≤ trigLimit (every float from 10^-3 to 4 checked against double precision once;
// TrigTest samples them; glibc's are within 0.56), where the pose's arguments lie (the fall-offs'
// in [0, π/2], a tag's turn up to 229°). Beyond it std::sin and std::cos themselves (and for NaN
// and infinities): near the zeros past π, at 3π/2 first, this reduction leaves ~14 ulp.

#include <cmath>

namespace mien::model
{

inline constexpr float trigLimit = 4.0f;

namespace trig
{
inline constexpr float fourOverPi = 1.27323954473516f;
// π/4 in three parts (Cephes' DP1, DP2, DP3); j × the first is exact for |x| ≤ trigLimit.
inline constexpr float piOver4A = 0.78515625f;
inline constexpr float piOver4B = 2.4187564849853515625e-4f;
inline constexpr float piOver4C = 3.77489497744594108e-8f;
inline constexpr float cos0 = 2.443315711809948e-5f;
inline constexpr float cos1 = 1.388731625493765e-3f;
inline constexpr float cos2 = 4.166664568298827e-2f;
inline constexpr float sin0 = -1.9515295891e-4f;
inline constexpr float sin1 = 8.3321608736e-3f;
inline constexpr float sin2 = 1.6666654611e-1f;

// The reduced argument r = |x| - j π/4 and the octant j (even), for |x| ≤ trigLimit.
inline float reduce(float ax, int& j)
{
  j = static_cast<int>(ax * fourOverPi);
  j = (j + 1) & ~1;
  const float y = static_cast<float>(j);
  return ((ax - y * piOver4A) - y * piOver4B) - y * piOver4C;
}

// cos r and sin r on [-π/4, π/4], z = r².
inline float cosPoly(float z)
{
  const float p = ((cos0 * z - cos1) * z + cos2) * z;
  return (p * z - 0.5f * z) + 1.0f;
}
inline float sinPoly(float z, float r)
{
  const float p = ((sin0 * z + sin1) * z - sin2) * z;
  return p * r + r;
}
} // namespace trig

struct SinCos
{
  float sin;
  float cos;
};

inline SinCos sinCos(float x)
{
  const float ax = std::fabs(x);
  if (!(ax <= trigLimit))
  {
    return {std::sin(x), std::cos(x)};
  }
  int j = 0;
  const float r = trig::reduce(ax, j);
  const float z = r * r;
  const float c = trig::cosPoly(z);
  const float s = trig::sinPoly(z, r);
  const bool swap = (j & 2) != 0;
  float sine = swap ? c : s;
  float cosine = swap ? s : c;
  if ((j & 4) != 0)
  {
    sine = -sine;
  }
  if (((j + 2) & 4) != 0)
  {
    cosine = -cosine;
  }
  if (x < 0.0f)
  {
    sine = -sine;
  }
  return {sine, cosine};
}

// sinCos(x).cos, without the sine's polynomial where it is not needed.
inline float cosine(float x)
{
  const float ax = std::fabs(x);
  if (!(ax <= trigLimit))
  {
    return std::cos(x);
  }
  int j = 0;
  const float r = trig::reduce(ax, j);
  const float z = r * r;
  const float c = (j & 2) != 0 ? trig::sinPoly(z, r) : trig::cosPoly(z);
  return ((j + 2) & 4) != 0 ? -c : c;
}

} // namespace mien::model
