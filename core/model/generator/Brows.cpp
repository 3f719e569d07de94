// The eyebrows (see Brows.h).
#include "model/generator/Brows.h"

#include <algorithm>
#include <cmath>

namespace mien::model::detail
{

BrowSpan browSpan(const HeadBuilder& h, float t)
{
  const float inner = h.eyeX_ - 1.35f * h.eyeHalfWidth_;
  const float outer = h.eyeX_ + 1.1f * h.eyeHalfWidth_;
  // Above the eye's top, arching to its peak about two thirds out, the tail dropping.
  const float base = h.eyeUp_ + 10.0f;
  const float y = base + 1.2f + 3.2f * std::sin(pi * std::pow(t, 0.75f)) - 2.2f * t * t;
  const float halfHeight = 4.2f - 1.6f * t - 1.2f * t * t * t;
  return {inner + (outer - inner) * t, y, halfHeight};
}

PartGeometry brows(const HeadBuilder& h, int triangles)
{
  const Eigen::Vector3f colour = greyedWithAge(Eigen::Vector3f(0.2f, 0.14f, 0.1f), 0.8f * h.p_.age);
  const Eigen::Vector3f skin(0.80f, 0.64f, 0.55f);
  PartGeometry g{"brows", colour, {}, {}, {}, {}};
  g.muscles = true;
  const int along = triangles >= 100000 ? 48 : (triangles >= 20000 ? 28 : 16);
  const int across = triangles >= 100000 ? 12 : (triangles >= 20000 ? 8 : 6);
  const float gap = 0.45f;
  const float raise = 1.5f;
  for (const float side : {1.0f, -1.0f})
  {
    const int first = static_cast<int>(g.points.size());
    for (int i = 0; i <= along; ++i)
    {
      const float t = static_cast<float>(i) / static_cast<float>(along);
      const BrowSpan b = browSpan(h, t);
      for (int j = 0; j <= across; ++j)
      {
        // v in [-1, 1] across the brow; the ends round off (the height goes to nothing there).
        const float v = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(across);
        const float end = std::sqrt(std::max(0.0f, 1.0f - std::pow(2.0f * t - 1.0f, 8.0f)));
        const float x = side * b.x;
        const float y = b.y + v * b.halfHeight * std::max(end, 0.15f);
        const float z = h.skinZ(x, y);
        const float e = 0.05f;
        const Eigen::Vector3f n = Eigen::Vector3f(-(h.skinZ(x + e, y) - h.skinZ(x - e, y)) / (2 * e),
                                                  -(h.skinZ(x, y + e) - h.skinZ(x, y - e)) / (2 * e), 1.0f)
                                    .normalized();
        const float lift = gap + raise * (1.0f - v * v) * end * (1.0f - 0.4f * t);
        g.points.push_back(Eigen::Vector3f(x, y, z) + lift * n);
        // Strands across the brow (fine streaks along it would read as stripes), darker along
        // the middle and at the head, thinning to the skin at the rim and the tail.
        const float strand = 0.5f + 0.5f * std::sin(97.0f * t + 13.0f * v + 5.0f * std::sin(31.0f * t));
        const float density = (1.0f - std::pow(std::fabs(v), 2.5f)) * (1.0f - 0.45f * t) * end;
        Eigen::Vector3f c = colour * (0.9f + 0.2f * strand);
        c = skin + (c - skin) * std::clamp(0.45f + 0.8f * density, 0.0f, 1.0f);
        g.colours.push_back(c);
      }
    }
    // Facing out of the skin (+z), whichever side.
    addSheetTriangles(g, first, along, across, side <= 0);
  }
  g.jaw.assign(g.points.size(), 0.0f);
  return g;
}

} // namespace mien::model::detail
