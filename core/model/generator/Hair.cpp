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

// How much of a longer cut there is at angle theta: none in front (the face stays clear), all of
// it from the temples back.
float curtainShare(float theta)
{
  return smoothstep(40.0f, 72.0f, std::fabs(theta) * 180.0f / pi);
}

// Where all of a longer cut ends (y, mm at size 1): the jaw's height at the sides, a little
// lower behind (a bob).
float bobEndY(float theta)
{
  return -86.0f - 6.0f * smoothstep(90.0f, 170.0f, std::fabs(theta) * 180.0f / pi);
}

// The height where the hair ends at angle theta (in [-pi, pi)) whose scalp hairline is at
// `hairline`: there for the short cut, lower by the longer cut's share.
float hairEndY(float theta, float hairline, float length)
{
  return hairline + length * curtainShare(theta) * (bobEndY(theta) - hairline);
}

// Column a of `around` (wrapped), and its angle in [-pi, pi): 0 faces +z.
int wrapped(int a, int around)
{
  return ((a % around) + around) % around;
}
float columnAngle(int a, int around)
{
  return 2 * pi * (static_cast<float>(a) / static_cast<float>(around) - (a * 2 >= around ? 1.0f : 0.0f));
}

// The curtain's radius (from the head's vertical axis) at each of `around` angles: clear of the
// skin and of the ears, by `clearance`, at every height it hangs over; widened (a running maximum
// over 16 degrees) and then smoothed (a running mean over as many: every mean takes in the
// maximum over each angle it averages), so it is round, not dented, and still clear everywhere.
std::vector<float> curtainRadii(const HeadBuilder& h, const PartGeometry& ears, int around, float length)
{
  constexpr float clearance = 6.0f;
  std::vector<float> need(static_cast<size_t>(around), 0.0f);
  const auto column = [&](float theta) {
    return wrapped(static_cast<int>(std::lround(theta / (2 * pi) * static_cast<float>(around))), around);
  };
  for (int a = 0; a < around; ++a)
  {
    const float theta = columnAngle(a, around);
    const float end = hairEndY(theta, hairlineY(theta), length);
    for (float y = end - 4.0f; y <= 50.0f; y += 2.0f)
    {
      const Eigen::Vector3f p = h.surface(y, theta);
      need[static_cast<size_t>(a)] = std::max(need[static_cast<size_t>(a)], std::hypot(p.x(), p.z()) + clearance);
    }
  }
  for (const Eigen::Vector3f& p : ears.points)
  {
    float& n = need[static_cast<size_t>(column(std::atan2(p.x(), p.z())))];
    n = std::max(n, std::hypot(p.x(), p.z()) + clearance);
  }
  const auto running = [&](const std::vector<float>& in, float degrees, bool maximum) {
    const int half = std::max(1, static_cast<int>(std::lround(degrees / 360.0f * static_cast<float>(around))));
    std::vector<float> out(in.size());
    for (int a = 0; a < around; ++a)
    {
      float m = 0.0f;
      for (int d = -half; d <= half; ++d)
      {
        const float v = in[static_cast<size_t>(wrapped(a + d, around))];
        m = maximum ? std::max(m, v) : m + v / static_cast<float>(2 * half + 1);
      }
      out[static_cast<size_t>(a)] = m;
    }
    return out;
  };
  return running(running(need, 8.0f, true), 8.0f, false);
}

} // namespace

PartGeometry hair(const HeadBuilder& h, int triangles, const PartGeometry& ears)
{
  const Eigen::Vector3f colour = greyedWithAge(Eigen::Vector3f(0.21f, 0.15f, 0.11f), h.p_.age);
  const Eigen::Vector3f skin(0.80f, 0.64f, 0.55f);
  PartGeometry g{"hair", colour, {}, {}, {}, {}};
  const int around = triangles >= 100000 ? 256 : (triangles >= 20000 ? 128 : 64);
  const float length = h.p_.hairLength;
  // A longer cut hangs further: more rows for it.
  const int rows =
    static_cast<int>(std::lround((triangles >= 100000 ? 96 : (triangles >= 20000 ? 48 : 24)) * (1.0f + 0.8f * length)));
  const auto skull = [&](float s, float theta) { return h.surface(heightAtArc(s), theta); };
  const std::vector<float> radii = length > 0.0f ? curtainRadii(h, ears, around, length) : std::vector<float>();
  // The crown's top, then ring by ring down to the hairline; each point off the skin along its
  // normal.
  g.points.emplace_back(0.0f, 114.0f + hairThickness(0.0f, 1e9f), 0.0f);
  g.colours.push_back(colour);
  std::vector<Eigen::Vector3f> underside{Eigen::Vector3f(0.0f, 114.0f + 0.5f * hairThickness(0.0f, 1e9f), 0.0f)};
  for (int r = 1; r <= rows; ++r)
  {
    for (int a = 0; a < around; ++a)
    {
      const float theta = columnAngle(a, around);
      // The hairline a little irregular, not a drawn curve (the same on both sides, and no step at
      // the back where theta wraps).
      const float hairline = hairlineY(theta) + 1.3f * noise2(std::fabs(theta) * 28.0f, 0.5f) +
                             0.6f * noise2(std::fabs(theta) * 75.0f, 3.5f);
      // A longer cut (HeadParameters::hairLength) goes on past the hairline at the sides and the
      // back, leaving the scalp from above the ears and hanging as a curtain round the head.
      const float share = length * curtainShare(theta);
      const float edge = arcAtHeight(hairEndY(theta, hairline, length));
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
      Eigen::Vector3f point = p + (thickness + lockRelief(s, theta, thickness)) * n;
      // The hair's underside, for a longer cut (below): half way to the scalp on it, and a little
      // inside the curtain where it hangs.
      Eigen::Vector3f under = p + 0.5f * thickness * n;
      if (share > 0.0f)
      {
        // Off the scalp from y = 75 to 15 into the curtain: straight down at its radius, the
        // ends turned a little under (the radius is clear of the skin and ears by more).
        const float y = heightAtArc(s);
        const float hang = share * smoothstep(75.0f, 15.0f, y);
        const float radius = radii[static_cast<size_t>(a)] -
                             2.0f * smoothstep(heightAtArc(edge) + 18.0f, heightAtArc(edge), y) +
                             lockRelief(s, theta, 6.0f);
        const auto curtainAt = [&](float at) { return Eigen::Vector3f(at * std::sin(theta), y, at * std::cos(theta)); };
        point += hang * (curtainAt(radius) - point);
        under += hang * (curtainAt(radius - 2.5f) - under);
      }
      g.points.push_back(point);
      underside.push_back(under);
      // Streaks along the hair's fall, and the last few millimetres thinning to show the skin.
      const float streak = noise2(theta * 40.0f, s / 25.0f) * 0.6f + noise2(theta * 110.0f, s / 9.0f) * 0.4f;
      Eigen::Vector3f c = colour * (1.0f + 0.3f * streak + 0.5f * lockRelief(s, theta, 1.0f));
      // (Where the hair hangs past the hairline its ends are hair, not skin showing through.)
      c = c + (skin * 0.8f - c) * ((1.0f - share) * 0.7f * std::pow(smoothstep(edge - 6.0f, edge, s), 1.3f));
      g.colours.push_back(c.cwiseMax(0.0f).cwiseMin(1.0f));
    }
  }
  const auto ring = [&](int r, int a) { return 1 + (r - 1) * around + wrapped(a, around); };
  for (int a = 0; a < around; ++a)
  {
    g.triangles.insert(g.triangles.end(), {0, ring(1, a), ring(1, a + 1)});
    for (int r = 1; r < rows; ++r)
    {
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r + 1, a), ring(r + 1, a + 1)});
      g.triangles.insert(g.triangles.end(), {ring(r, a), ring(r + 1, a + 1), ring(r, a + 1)});
    }
  }
  const size_t outerTriangles = g.triangles.size();
  if (length > 0.0f)
  {
    // A longer cut hangs free of the head, so its inside shows (between the face and the hair,
    // through an open mouth's culling): the underside as a sheet of its own facing the head, and
    // the ends a strip joining the two; the hair a closed shell. Wound as the outer sheet is (the
    // turn outwards below turns them all).
    const int outer = static_cast<int>(g.points.size());
    for (size_t i = 0; i < underside.size(); ++i)
    {
      g.points.push_back(underside[i]);
      g.colours.push_back(g.colours[i] * 0.55f); // in the hair's own shade
    }
    for (size_t c = 0; c < outerTriangles; c += 3)
    {
      g.triangles.insert(g.triangles.end(),
                         {outer + g.triangles[c], outer + g.triangles[c + 2], outer + g.triangles[c + 1]});
    }
    // The ends: the outer sheet's last-ring triangle {ring(r, a), ring(r + 1, a), ring(r + 1, a + 1)}
    // (r + 1 = rows) runs its edge o0 -> o1; the strip runs it the other way, down to the underside.
    for (int a = 0; a < around; ++a)
    {
      const int o0 = ring(rows, a), o1 = ring(rows, a + 1);
      const int u0 = outer + o0, u1 = outer + o1;
      g.triangles.insert(g.triangles.end(), {o1, o0, u0, o1, u0, u1});
    }
  }
  // Outwards: the outer sheet's normals point away from the head's middle (the underside's then
  // towards it).
  double outward = 0;
  for (size_t c = 0; c < outerTriangles; c += 3)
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
