// The collar round the base of the neck (see Collar.h).
#include "model/generator/Collar.h"

#include <cmath>

namespace mien::model::detail
{

PartGeometry collar(const HeadBuilder& h, int triangles)
{
  PartGeometry g{"collar", Eigen::Vector3f(0.20f, 0.24f, 0.31f), {}, {}, {}, {}};
  const int around = triangles >= 20000 ? 96 : 48;
  const int profile = triangles >= 20000 ? 24 : 14;
  // The roll's cross-section: an ellipse beside the skin, from just off it to `thick` out, from
  // `bottom` (below the neck's last row, so the cut's rim is inside it) to `top`.
  const float bottom = sections.back().y - 8.0f;
  const float top = sections.back().y + 26.0f;
  const float gap = 0.8f;
  const float thick = 9.0f;
  const auto neck = [&](float y, float theta) { return h.base(std::max(y, sections.back().y), theta); };
  for (int a = 0; a < around; ++a)
  {
    const float theta = 2 * pi * static_cast<float>(a) / static_cast<float>(around);
    for (int p = 0; p < profile; ++p)
    {
      const float phi = 2 * pi * static_cast<float>(p) / static_cast<float>(profile);
      const float y = 0.5f * (top + bottom) + 0.5f * (top - bottom) * std::sin(phi);
      // Fuller below (the fold's lower edge stands out), close to the skin at the top.
      const float out =
        gap + 0.5f * thick * (1.0f - std::cos(phi)) * (1.0f - 0.35f * smoothstep(-1.0f, 1.0f, std::sin(phi)));
      const Eigen::Vector3f at = neck(y, theta);
      const Eigen::Vector3f ahead = neck(y, theta + 1e-3f);
      const Eigen::Vector3f behind = neck(y, theta - 1e-3f);
      const Eigen::Vector3f tangent = ahead - behind;
      // Horizontal, away from the neck's axis.
      Eigen::Vector3f normal(-tangent.z(), 0.0f, tangent.x());
      normal.normalize();
      g.points.push_back(at + out * normal);
      const float shade = 0.75f + 0.25f * std::sin(phi); // darker underneath
      g.colours.push_back(g.colour * shade);
    }
  }
  const auto index = [&](int a, int p) { return (a % around) * profile + (p % profile); };
  for (int a = 0; a < around; ++a)
  {
    for (int p = 0; p < profile; ++p)
    {
      g.triangles.insert(g.triangles.end(), {index(a, p), index(a + 1, p), index(a + 1, p + 1)});
      g.triangles.insert(g.triangles.end(), {index(a, p), index(a + 1, p + 1), index(a, p + 1)});
    }
  }
  // Outwards: the signed volume says which way the sweep turned.
  double volume = 0;
  for (size_t c = 0; c < g.triangles.size(); c += 3)
  {
    const Eigen::Vector3d p0 = g.points[static_cast<size_t>(g.triangles[c])].cast<double>();
    const Eigen::Vector3d p1 = g.points[static_cast<size_t>(g.triangles[c + 1])].cast<double>();
    const Eigen::Vector3d p2 = g.points[static_cast<size_t>(g.triangles[c + 2])].cast<double>();
    volume += p0.dot(p1.cross(p2));
  }
  if (volume < 0)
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
