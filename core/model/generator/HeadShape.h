#pragma once
// Internal to the head generator (a detail, not model API): the head's shape. The base profile
// (key cross-sections, Catmull-Rom between, a dome for the crown) and the smooth feature offsets
// (brow, eye sockets, nose, cheeks, lips, chin), with the landmarks the other steps place things
// by (eyes, mouth, chin).

#include "model/base/Smoothstep.h"
#include "model/generator/HeadGenerator.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace mien::model::detail
{

inline constexpr float pi = std::numbers::pi_v<float>;

inline float gauss(float dx, float sx, float dy, float sy)
{
  return std::exp(-(dx * dx) / (sx * sx) - (dy * dy) / (sy * sy));
}

// Hair and brows grey with age (HeadParameters::age above about 0: from none to four fifths grey).
inline Eigen::Vector3f greyedWithAge(const Eigen::Vector3f& colour, float age)
{
  const Eigen::Vector3f grey(0.60f, 0.58f, 0.57f);
  return colour + (grey - colour) * (0.8f * smoothstep(0.1f, 1.0f, age));
}

// How much beard shadow the skin has: the default head's, more on a masculine-typical face,
// almost none on a feminine-typical one.
inline float beardShadow(float masculinity)
{
  return masculinity >= 0 ? 1.0f + 0.4f * masculinity : 1.0f + 0.9f * masculinity;
}

// The head's cross-section at a height: half-width, front and back extent (before features).
struct Section
{
  float y, halfWidth, front, back;
};

// Key sections from the crown's base to the bust's cut (mm at size 1); smooth (Catmull-Rom)
// between. Crown above y = 40 is a dome over the first section. The back is fullest at the
// occiput (y ~ 12) and curves in under it to the nape, so the skull bulges behind the neck; the
// neck (narrower than the jaw's angles, hw 50 at y = -100) rises from the bust: the trapezius's
// slope to the shoulders at the sides and back, the top of the chest in front, cut at y = -218.
inline constexpr std::array<Section, 15> sections{{
  {40, 75, 86, 100},
  {12, 72, 90, 102},
  {-15, 70, 88, 95},
  {-40, 67, 86, 80},
  {-62, 61, 86, 63},
  {-82, 55, 85, 54},
  {-100, 49, 83, 51},
  {-112, 45, 78, 51},
  {-124, 45, 52, 51},
  {-138, 46, 46, 52},
  {-154, 49, 45, 55},
  {-168, 60, 48, 62},
  {-183, 92, 60, 74},
  {-199, 124, 74, 84},
  {-218, 145, 86, 90},
}};

// The neck's muscles and cartilage as radial offsets of the base surface (mm): the
// sternocleidomastoid, a ridge from behind the ear (the mastoid) down and forwards to the top of
// the sternum, either side of the suprasternal notch; and the thyroid cartilage (the Adam's
// apple), subtle, on the midline of the throat.
inline float neckOffset(float y, float theta, float adamsApple = 2.2f)
{
  if (y > -50.0f || y < -180.0f)
  {
    return 0.0f;
  }
  const float t = std::clamp((-60.0f - y) / 105.0f, 0.0f, 1.0f);
  const float line = (118.0f - 104.0f * t) * std::numbers::pi_v<float> / 180.0f;
  const float a = std::fabs(theta);
  const float envelope = smoothstep(-52.0f, -80.0f, y) * smoothstep(-175.0f, -158.0f, y);
  const float width = 0.2f + 0.06f * t;
  float d = 3.2f * envelope * std::exp(-(a - line) * (a - line) / (width * width));
  d += adamsApple * std::exp(-(theta * theta) / (0.15f * 0.15f) - (y + 134.0f) * (y + 134.0f) / (8.0f * 8.0f));
  return d;
}

// Where the jaw turns (mm at size 1, on the midline): HeadRig's jaw pivot; the mouth's parts
// keep the lining's floor still behind it.
inline constexpr float jawHingeY = -62.0f;
inline constexpr float jawHingeZ = 5.0f;

// The hairline's height (mm at size 1) at an angle round the head (0 faces +z): high over the
// forehead, receding at the temples (a shallow M), above the ear (its top is near y = 12, its
// front edge near 94 degrees), down just behind it and on to the nape: Catmull-Rom through a value
// every 7.5 degrees. A sideburn comes down in front of the ear, a band from 81 to 95 degrees with
// its front edge straight down from the temple, to about the middle of the ear's height.
inline float hairlineY(float theta)
{
  static constexpr std::array<float, 25> keys{63, 63, 62, 59, 55, 51,  48,  45,  40,  33,  26,  21, 17,
                                              16, 16, 16, 11, -8, -30, -45, -54, -59, -62, -64, -65};
  const float a = std::min(std::fabs(theta), pi) / (pi / 24.0f);
  const int i = std::min(23, static_cast<int>(a));
  const float t = a - static_cast<float>(i);
  const auto key = [&](int k) { return keys[static_cast<size_t>(k < 0 ? -k : (k > 24 ? 48 - k : k))]; };
  const float p0 = key(i - 1), p1 = key(i), p2 = key(i + 1), p3 = key(i + 2);
  const float line = 0.5f * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                             (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  const float degrees = std::fabs(theta) * 180.0f / pi;
  const float sideburn = smoothstep(80.0f, 83.5f, degrees) * smoothstep(96.0f, 92.5f, degrees);
  return line + (-8.0f - line) * sideburn;
}

// The height of the head's arc parameter s (mm along it from the crown's top, as the grid's
// rows are spread): the crown a quarter circle of radius 74 down to y = 40, straight below.
inline constexpr float crownArc = 74.0f * pi / 2;
inline float heightAtArc(float s)
{
  return s < crownArc ? 40.0f + 74.0f * std::cos(s / 74.0f) : 40.0f - (s - crownArc);
}
inline float arcAtHeight(float y)
{
  return y > 40.0f ? 74.0f * std::acos(std::clamp((y - 40.0f) / 74.0f, -1.0f, 1.0f)) : crownArc + 40.0f - y;
}

class HeadBuilder
{
public:
  explicit HeadBuilder(const HeadParameters& p);

  // Base surface at height y and angle theta (0 faces +z, positive towards +x).
  Eigen::Vector3f base(float y, float theta) const;
  // Offsets of the features, along +z, as a function of the base position (front only).
  float feature(float x, float y, float z) const;
  Eigen::Vector3f surface(float y, float theta) const;
  // The upper lip's vermilion border (y) at x: the cupid's bow, falling towards the corners.
  float vermilionBorder(float x) const;
  // Front skin height at (x, y), by bisection on the angle.
  float skinZ(float x, float y) const;

  const HeadParameters& p_;
  float eyeX_, eyeRadius_, eyeHalfWidth_, eyeUp_, eyeDown_, mouthY_, mouthHalfWidth_, chinY_;
  // What the character (age, build, masculinity) shapes beyond the proportions: the heights of
  // the brow ridge and the glabella, the eye sockets' depth, the cheekbones, the cheeks' fat, the
  // jowls and the fat under the chin (mm), the neck's width (a factor), the Adam's apple (mm) and
  // the ears' length (a factor). At the default head: 5, 2, 11, 6, 3, 0, 0, 1, 2.2, 1.
  float browRidge_, glabella_, socketDepth_, cheekbone_, cheekFat_, jowl_, underChin_, neckWidth_, adamsApple_,
    earLength_;
  // The nasolabial fold's depth (mm): none on the default head, deepening with age.
  float nasolabial_;
};

} // namespace mien::model::detail
