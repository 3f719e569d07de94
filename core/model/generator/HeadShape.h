#pragma once
// Internal to the head generator (a detail, not model API): the head's shape. The base profile
// (key cross-sections, Catmull-Rom between, a dome for the crown) and the smooth feature offsets
// (brow, eye sockets, nose, cheeks, lips, chin), with the landmarks the other steps place things
// by (eyes, mouth, chin).

#include "model/generator/HeadGenerator.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace mien::model::detail
{

inline constexpr float pi = std::numbers::pi_v<float>;

inline float smoothstep(float edge0, float edge1, float x)
{
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

inline float gauss(float dx, float sx, float dy, float sy)
{
  return std::exp(-(dx * dx) / (sx * sx) - (dy * dy) / (sy * sy));
}

// The head's cross-section at a height: half-width, front and back extent (before features).
struct Section
{
  float y, halfWidth, front, back;
};

// Key sections from the crown's base to the neck (mm at size 1); smooth (Catmull-Rom) between.
// Crown above y = 40 is a dome over the first section.
inline constexpr std::array<Section, 12> sections{{
  {40, 75, 86, 98},
  {12, 72, 90, 96},
  {-15, 70, 88, 88},
  {-40, 67, 86, 80},
  {-62, 62, 86, 70},
  {-82, 56, 85, 64},
  {-100, 50, 83, 61},
  {-112, 44, 78, 60},
  {-124, 47, 54, 60},
  {-138, 48, 46, 61},
  {-165, 50, 45, 62},
  {-200, 53, 47, 64},
}};

// Where the jaw turns (mm at size 1, on the midline): HeadRig's jaw pivot; the mouth's parts
// keep the lining's floor still behind it.
inline constexpr float jawHingeY = -62.0f;
inline constexpr float jawHingeZ = 5.0f;

class HeadBuilder
{
public:
  explicit HeadBuilder(const HeadParameters& p);

  // Base surface at height y and angle theta (0 faces +z, positive towards +x).
  Eigen::Vector3f base(float y, float theta) const;
  // Offsets of the features, along +z, as a function of the base position (front only).
  float feature(float x, float y, float z) const;
  Eigen::Vector3f surface(float y, float theta) const;
  // Front skin height at (x, y), by bisection on the angle.
  float skinZ(float x, float y) const;

  const HeadParameters& p_;
  float eyeX_, eyeRadius_, eyeHalfWidth_, eyeUp_, eyeDown_, mouthY_, mouthHalfWidth_, chinY_;
};

} // namespace mien::model::detail
