// The hair (see Hair.h).
#include "model/generator/Hair.h"

#include <algorithm>
#include <cmath>

namespace mien::model::detail
{
namespace
{

// Smooth value noise in [-1, 1] on a 2D lattice (the sheet's own parameters), for streaks that
// run along the hair's fall.
float noise2(float u, float v)
{
  const auto hash = [](int x, int y) {
    unsigned h = static_cast<unsigned>(x) * 73856093u ^ static_cast<unsigned>(y) * 19349663u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return static_cast<float>((h ^ (h >> 16)) & 0xffffu) / 32767.5f - 1.0f;
  };
  const float fu = std::floor(u);
  const float fv = std::floor(v);
  const int x = static_cast<int>(fu);
  const int y = static_cast<int>(fv);
  const float tu = u - fu;
  const float tv = v - fv;
  const float wu = tu * tu * (3.0f - 2.0f * tu);
  const float wv = tv * tv * (3.0f - 2.0f * tv);
  const float a = hash(x, y) + (hash(x + 1, y) - hash(x, y)) * wu;
  const float b = hash(x, y + 1) + (hash(x + 1, y + 1) - hash(x, y + 1)) * wu;
  return a + (b - a) * wv;
}

} // namespace

float hairThickness(float s, float edge)
{
  // Fullest on top, closer over the sides and the nape; from 0.5 at the hairline to all of it
  // some 25 in.
  const float full = 2.5f + 7.5f * smoothstep(20.0f, 100.0f, heightAtArc(s));
  return 0.5f + (full - 0.5f) * std::pow(smoothstep(edge, edge - 40.0f, s), 1.4f);
}

namespace
{

// Locks: the sheet's surface rises and falls by a millimetre or so in strands along the hair's
// fall (more on top, where the hair is longer), so its outline and its highlights are not those
// of a smooth cap.
float lockRelief(float s, float theta, float thickness)
{
  const float locks = 0.65f * noise2(theta * 26.0f, s / 30.0f) + 0.35f * noise2(theta * 61.0f, s / 14.0f);
  return 0.16f * thickness * locks;
}

} // namespace

PartGeometry hair(const HeadBuilder& h, int triangles)
{
  const Eigen::Vector3f colour = greyedWithAge(Eigen::Vector3f(0.21f, 0.15f, 0.11f), h.p_.age);
  const Eigen::Vector3f skin(0.80f, 0.64f, 0.55f);
  PartGeometry g{"hair", colour, {}, {}, {}, {}};
  const int around = triangles >= 100000 ? 256 : (triangles >= 20000 ? 128 : 64);
  const int rows = triangles >= 100000 ? 96 : (triangles >= 20000 ? 48 : 24);
  const auto skull = [&](float s, float theta) { return h.surface(heightAtArc(s), theta); };
  // The crown's top, then ring by ring down to the hairline; each point off the skin along its
  // normal.
  g.points.emplace_back(0.0f, 114.0f + hairThickness(0.0f, 1e9f), 0.0f);
  g.colours.push_back(colour);
  for (int r = 1; r <= rows; ++r)
  {
    for (int a = 0; a < around; ++a)
    {
      const float u = static_cast<float>(a) / static_cast<float>(around) - (a * 2 >= around ? 1.0f : 0.0f);
      const float theta = 2 * pi * u;
      // The hairline a little irregular, not a drawn curve (the same on both sides, and no step at
      // the back where theta wraps).
      const float edge = arcAtHeight(hairlineY(theta) + 1.3f * noise2(std::fabs(theta) * 28.0f, 0.5f) +
                                     0.6f * noise2(std::fabs(theta) * 75.0f, 3.5f));
      const float f = static_cast<float>(r) / static_cast<float>(rows);
      // Rows closer together towards the hairline, where the thickness and colour change.
      const float s = edge * (1.0f - (1.0f - f) * (1.0f - f) * 0.35f - (1.0f - f) * 0.65f);
      const Eigen::Vector3f p = skull(s, theta);
      const Eigen::Vector3f ds = skull(s + 0.05f, theta) - skull(s - 0.05f, theta);
      const Eigen::Vector3f dt = skull(s, theta + 1e-3f) - skull(s, theta - 1e-3f);
      Eigen::Vector3f n = dt.cross(ds);
      if (n.dot(p - Eigen::Vector3f(0.0f, -20.0f, 0.0f)) < 0)
      {
        n = -n;
      }
      n.normalize();
      const float thickness = hairThickness(s, edge);
      g.points.push_back(p + (thickness + lockRelief(s, theta, thickness)) * n);
      // Streaks along the hair's fall, and the last few millimetres thinning to show the skin.
      const float streak = noise2(theta * 40.0f, s / 25.0f) * 0.6f + noise2(theta * 110.0f, s / 9.0f) * 0.4f;
      Eigen::Vector3f c = colour * (1.0f + 0.3f * streak + 0.5f * lockRelief(s, theta, 1.0f));
      c = c + (skin * 0.8f - c) * (0.7f * std::pow(smoothstep(edge - 6.0f, edge, s), 1.3f));
      g.colours.push_back(c.cwiseMax(0.0f).cwiseMin(1.0f));
    }
  }
  const auto ring = [&](int r, int a) { return 1 + (r - 1) * around + ((a % around) + around) % around; };
  for (int a = 0; a < around; ++a)
  {
    g.triangles.insert(g.triangles.end(), {0, ring(1, a), ring(1, a + 1)});
    for (int r = 1; r < rows; ++r)
    {
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r + 1, a), ring(r + 1, a + 1)});
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r + 1, a + 1), ring(r, a + 1)});
    }
  }
  // Outwards: the triangles' normals point away from the head's middle.
  double outward = 0;
  for (size_t c = 0; c < g.triangles.size(); c += 3)
  {
    const Eigen::Vector3f& p0 = g.points[static_cast<size_t>(g.triangles[c])];
    const Eigen::Vector3f& p1 = g.points[static_cast<size_t>(g.triangles[c + 1])];
    const Eigen::Vector3f& p2 = g.points[static_cast<size_t>(g.triangles[c + 2])];
    outward += static_cast<double>((p1 - p0).cross(p2 - p0).dot(p0 - Eigen::Vector3f(0.0f, -20.0f, 0.0f)));
  }
  if (outward < 0)
  {
    for (size_t c = 0; c < g.triangles.size(); c += 3)
    {
      std::swap(g.triangles[c + 1], g.triangles[c + 2]);
    }
  }
  g.jaw.assign(g.points.size(), 0.0f);
  return g;
}

} // namespace mien::model::detail
