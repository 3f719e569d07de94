// The ears (see Ears.h).
#include "model/generator/Ears.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mien::model::detail
{
namespace
{

float signedPower(float v, float e)
{
  return std::copysign(std::pow(std::fabs(v), e), v);
}

// The skin's |x| on the side of the head at height y and depth z (behind the face: no features).
float skinSideX(const HeadBuilder& h, float y, float z)
{
  float lo = 0.0f;
  float hi = pi;
  for (int i = 0; i < 22; ++i) // to a few micro-radians
  {
    const float mid = 0.5f * (lo + hi);
    (h.base(y, mid).z() > z ? lo : hi) = mid;
  }
  return h.base(y, 0.5f * (lo + hi)).x();
}

} // namespace

PartGeometry ears(const HeadBuilder& h, int triangles)
{
  PartGeometry g{"ears", Eigen::Vector3f(0.86f, 0.64f, 0.55f), {}, {}, {}, {}};
  const int rings = triangles >= 20000 ? 22 : 14;
  const int around = triangles >= 20000 ? 48 : 28;
  // FACE.md: from about the brow's height to the nose base's, ~60 long, behind the jaw's hinge.
  const float halfLength = 30.0f * h.earLength_; // ears go on growing with age
  const float halfWidth = 18.5f;
  const float halfThickness = 3.2f;
  const Eigen::Vector3f centre(0.0f, -18.0f, -24.0f);
  for (const float side : {1.0f, -1.0f})
  {
    const int first = static_cast<int>(g.points.size());
    // The ear's frame: out from the head, turned back 22 degrees (its back edge stands off), its
    // long axis tilted back 12 degrees from the vertical.
    const float turn = 22.0f * pi / 180.0f;
    const float tilt = 12.0f * pi / 180.0f;
    const Eigen::Vector3f out(side * std::cos(turn), 0.0f, -std::sin(turn));
    Eigen::Vector3f up(0.0f, std::cos(tilt), -std::sin(tilt));
    up = (up - up.dot(out) * out).normalized();
    const Eigen::Vector3f across = up.cross(out).normalized() * side; // towards the face
    std::vector<Eigen::Vector3f> local;                               // (across, up, out) before placing
    const auto shape = [&](float v, float u) {
      const float polar = pi * v; // 0: the inner face's middle, 1: the outer's
      const float ring = signedPower(std::sin(polar), 0.35f);
      const float a = 2 * pi * u;
      // The outline: rounder and wider at the top (the helix), narrower at the lobe.
      const float s = std::sin(a);
      const float width = halfWidth * (0.86f + 0.14f * s);
      const float w = width * ring * std::cos(a);
      const float l = halfLength * ring * s;
      float t = halfThickness * signedPower(-std::cos(polar), 0.35f);
      if (t > 0)
      {
        // The outer face: the helix's raised rim, the antihelix's ridge inside it and the concha's
        // hollow in front of the middle, a little below it.
        const float r = ring;
        t += 2.4f * gauss(r - 0.9f, 0.09f, 0.0f, 1.0f) * smoothstep(-0.8f, -0.2f, s);
        t += 1.2f * gauss(r - 0.62f, 0.1f, 0.0f, 1.0f) * smoothstep(-0.4f, 0.2f, s);
        t -= 4.0f * gauss(w - 4.0f, 7.0f, l + 4.0f, 9.0f);
      }
      return Eigen::Vector3f(w, l, t);
    };
    addClosed(g, rings, around, [&](float v, float u) {
      const Eigen::Vector3f p = shape(v, u);
      return Eigen::Vector3f(centre + p.x() * across + p.y() * up + p.z() * out);
    });
    // Placed just off the skin: moved out until its nearest point is 0.6 from it.
    std::vector<float> skinX;
    float shift = -1e9f;
    for (size_t i = static_cast<size_t>(first); i < g.points.size(); ++i)
    {
      const Eigen::Vector3f& p = g.points[i];
      skinX.push_back(skinSideX(h, p.y(), p.z()));
      shift = std::max(shift, skinX.back() + 0.6f - side * p.x());
    }
    for (size_t i = static_cast<size_t>(first); i < g.points.size(); ++i)
    {
      g.points[i].x() += side * shift;
      // Darker in the hollows (nearer the head's side).
      const float depth =
        std::clamp((side * g.points[i].x() - skinX[i - static_cast<size_t>(first)]) / 8.0f, 0.0f, 1.0f);
      g.colours.push_back(g.colour * (0.72f + 0.28f * depth));
    }
  }
  g.jaw.assign(g.points.size(), 0.0f);
  return g;
}

} // namespace mien::model::detail
