// The lids' detail: margin, crease, lash line and the eyes' corners (see Lids.h).
#include "model/generator/Lids.h"

#include "model/generator/HeadRig.h"

#include <algorithm>
#include <cmath>

namespace mien::model::detail
{
namespace
{

float alongEye(const HeadBuilder& h, float dx)
{
  return std::max(0.0f, 1.0f - (dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_));
}

// The distance from the eye's axis (x through its centre) of the wrap's spheroid of radius b at dx.
float wrapDistance(const EyeFit& fit, float b, float dx)
{
  return b * std::sqrt(std::max(0.0f, 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX)));
}

// The angle about the eye's axis (0 ahead, up positive) of the rim at dx: the upper one's or the
// lower one's.
float rimAngle(const HeadBuilder& h, const EyeFit& fit, float dx, bool upper)
{
  const float dy = (upper ? h.eyeUp_ : -h.eyeDown_) * std::sqrt(alongEye(h, dx));
  const float b = wrapRadius(fit, dy);
  const float dz = b * std::sqrt(std::max(0.0f, 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b)));
  return std::atan2(dy, dz);
}

// The least distance from the eye's axis of either rim at dx: the lids keep to at least this as
// they turn about the axis.
float innerRimDistance(const EyeFit& fit, float dx)
{
  return std::min(wrapDistance(fit, fit.wrapUpper, dx), wrapDistance(fit, fit.wrapLower, dx));
}

Eigen::Vector3f mixColour(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t)
{
  return a + (b - a) * std::clamp(t, 0.0f, 1.0f);
}

} // namespace

float marginThickness(const HeadBuilder& h, float dx, bool upper)
{
  // The upper lid's tarsal plate: the skin just above the rim stands this far proud of it, so
  // the margin between is a band facing down and forward (its thickness). The rim itself stays
  // on the wrap, clear of the cornea as the eye turns and in front of the lower lid when the lid
  // closes; the lower lid keeps its rim flush (a proud lower lid would meet the closed upper one).
  if (!upper)
  {
    return 0.0f;
  }
  return 0.8f * h.p_.eyeSize *
         smoothstep(h.eyeHalfWidth_ - 0.5f * h.p_.eyeSize, h.eyeHalfWidth_ - 5.0f * h.p_.eyeSize, std::fabs(dx));
}

void shapeLid(const HeadBuilder& h, const EyeFit& fit, float side, float dx, float dy, bool rim, Eigen::Vector3f& p)
{
  (void)fit;
  (void)side;
  const float e = h.p_.eyeSize;
  if (rim || dy <= 0)
  {
    return;
  }
  const float s = dy - h.eyeUp_ * std::sqrt(alongEye(h, dx));
  if (s <= 0)
  {
    return;
  }
  // Just above the rim the tarsal plate (the margin's thickness); above it the crease (the
  // supratarsal fold), a groove following the rim, with the fold of skin above it a little proud;
  // both fading out before the corners.
  const float fade = smoothstep(h.eyeHalfWidth_ - 1.0f * e, h.eyeHalfWidth_ - 6.0f * e, std::fabs(dx));
  p.z() += marginThickness(h, dx, true) * (1.0f - smoothstep(2.2f * e, 4.0f * e, s));
  p.z() -= fade * (1.0f * e * gauss(s - 4.4f * e, 1.2f * e, 0.0f, 1.0f) -
                   0.45f * e * gauss(s - 7.2f * e, 1.7f * e, 0.0f, 1.0f));
}

PartGeometry eyeLining(const HeadBuilder& h, const EyeFit& fit, int triangles)
{
  PartGeometry g{"conjunctiva", Eigen::Vector3f(0.86f, 0.78f, 0.75f), {}, {}, {}, {}};
  const int nx = triangles >= 20000 ? 48 : 28;
  const int na = triangles >= 20000 ? 20 : 12;
  const float e = h.p_.eyeSize;
  const float w = h.eyeHalfWidth_;
  const float ballInside = h.eyeRadius_ - 0.4f * e;
  // The conjunctiva over the white of the eye, pinker towards the inner corner; the caruncle
  // pink-red; darker deeper in the corners.
  const Eigen::Vector3f white(0.86f, 0.78f, 0.75f);
  const Eigen::Vector3f pink(0.82f, 0.58f, 0.55f);
  const Eigen::Vector3f caruncle(0.82f, 0.46f, 0.46f);
  const Eigen::Vector3f deep(0.50f, 0.36f, 0.34f);
  const float reach = w + 0.6f * e;
  for (const float side : {1.0f, -1.0f})
  {
    const int first = static_cast<int>(g.points.size());
    for (int i = 0; i <= nx; ++i)
    {
      const float dx = -reach + 2.0f * reach * static_cast<float>(i) / static_cast<float>(nx);
      const float up = rimAngle(h, fit, dx, true) + 0.35f;  // 20 degrees above the upper rim
      const float low = rimAngle(h, fit, dx, false) - 0.2f; // 12 below the lower one
      const float rim = innerRimDistance(fit, dx);
      // Inside the eyeball where the ball is (so it never shows in front of it, however the eye
      // turns), and at the corners, where the almond is wider than the ball, a pocket just behind
      // the margins: deeper towards the ball.
      const float ball = std::sqrt(std::max(0.0f, ballInside * ballInside - dx * dx));
      const float pocket = (1.0f + 3.0f * smoothstep(w, h.eyeRadius_ - 2.0f * e, std::fabs(dx))) * e;
      for (int j = 0; j <= na; ++j)
      {
        const float a = low + (up - low) * static_cast<float>(j) / static_cast<float>(na);
        float distance = std::max(ball, rim - pocket);
        // The caruncle: a soft mound in the inner corner (towards the nose: dx < 0).
        const float mound = gauss(dx + w - 2.2f * e, 1.7f * e, a - 0.5f * (up + low - 0.15f), 0.18f);
        distance += 1.8f * e * mound;
        distance = std::min(distance, rim - 0.6f * e);
        g.points.emplace_back(side * (h.eyeX_ + dx), distance * std::sin(a), fit.centreZ + distance * std::cos(a));
        const float depth = rim - distance;
        Eigen::Vector3f c = mixColour(white, pink, smoothstep(-4.0f * e, -w, dx));
        c = mixColour(c, caruncle, 1.5f * mound);
        c = mixColour(c, deep, smoothstep(0.8f * e, 4.0f * e, depth));
        g.colours.push_back(c);
        g.jaw.push_back(0.0f);
      }
    }
    // Facing out of the eye (towards the viewer): x then up is +z on the left side.
    addSheetTriangles(g, first, nx, na, side <= 0);
  }
  return g;
}

PartGeometry lashes(const HeadBuilder& h, const EyeFit& fit, int triangles)
{
  const Eigen::Vector3f dark = greyedWithAge(Eigen::Vector3f(0.07f, 0.05f, 0.045f), 0.5f * h.p_.age);
  PartGeometry g{"lashes", dark, {}, {}, {}, {}};
  g.muscles = true; // they stay on the lid's margin as the muscles move its skin
  const int clumps = triangles >= 20000 ? 40 : 22;
  constexpr int segments = 3;
  const float e = h.p_.eyeSize;
  const float w = h.eyeHalfWidth_;
  const auto jitter = [](int i, unsigned salt) {
    unsigned v = static_cast<unsigned>(i) * 2654435761u ^ salt;
    v = (v ^ (v >> 15)) * 2246822519u;
    return static_cast<float>((v ^ (v >> 13)) & 0xffffu) / 32767.5f - 1.0f; // in [-1, 1]
  };
  for (const float side : {1.0f, -1.0f})
  {
    for (int c = 0; c < clumps; ++c)
    {
      // From near the inner corner (dx < 0, towards the nose) to near the outer one.
      const float f = (static_cast<float>(c) + 0.5f + 0.15f * jitter(c, 17u)) / static_cast<float>(clumps);
      const float dx = w * (-0.7f + 1.58f * f);
      // The rim's point, then the margin's front edge just above and in front of it.
      const float dy = h.eyeUp_ * std::sqrt(alongEye(h, dx));
      const float b = wrapRadius(fit, dy);
      const float dz = b * std::sqrt(std::max(0.0f, 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b)));
      const float margin = marginThickness(h, dx, true);
      const Eigen::Vector3f root(side * (h.eyeX_ + dx), dy + 0.1f * e, fit.centreZ + dz + 0.3f * e + 0.6f * margin);
      // Longest a little past the middle towards the outer corner, short at the inner one.
      const float ends = dx < 0 ? smoothstep(0.75f * w, 0.35f * w, -dx) : smoothstep(0.92f * w, 0.6f * w, dx);
      const float length = (3.6f + 2.0f * smoothstep(-0.6f * w, 0.4f * w, dx)) * e * (0.35f + 0.65f * ends) *
                           (1.0f + 0.12f * jitter(c, 91u));
      const float width = (0.3f + 0.1f * ends) * e;
      // Out of the lid (along the rim's angle about the eye's axis), curling up along
      // their length; towards the outer corner they fan outwards.
      const float start = std::atan2(dy, dz) - 0.15f;
      const float fan = side * 0.35f * (dx / w);
      const int first = static_cast<int>(g.points.size());
      Eigen::Vector3f p = root;
      for (int k = 0; k <= segments; ++k)
      {
        const float t = static_cast<float>(k) / static_cast<float>(segments);
        const float half = 0.5f * width * (1.0f - 0.85f * t);
        g.points.push_back(p - Eigen::Vector3f(half, 0.0f, 0.0f));
        g.points.push_back(p + Eigen::Vector3f(half, 0.0f, 0.0f));
        const float angle = start + 0.4f * t * t + 0.15f * t;
        const Eigen::Vector3f direction = Eigen::Vector3f(fan, std::sin(angle), std::cos(angle)).normalized();
        p += direction * (length / static_cast<float>(segments));
      }
      for (int k = 0; k < segments; ++k)
      {
        const int a = first + 2 * k;
        g.triangles.insert(g.triangles.end(), {a, a + 1, a + 3});
        g.triangles.insert(g.triangles.end(), {a, a + 3, a + 2});
      }
      const float weight = upperRimLidWeight(h, fit, dx);
      for (int k = first; k < static_cast<int>(g.points.size()); ++k)
      {
        g.colours.push_back(dark * (0.9f + 0.2f * jitter(c, 5u)));
        g.lid.push_back(weight);
      }
    }
  }
  g.jaw.assign(g.points.size(), 0.0f);
  return g;
}

void finishLids(const HeadBuilder& h, const EyeFit& fit, int skinVertices, Face& face)
{
  (void)fit;
  const float k = h.p_.size;
  const float e = h.p_.eyeSize;
  const float w = h.eyeHalfWidth_;
  const Eigen::Vector3f lash(0.10f, 0.07f, 0.06f);
  const Eigen::Vector3f crease(0.62f, 0.46f, 0.40f);
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  for (int v = 0; v < skinVertices; ++v)
  {
    const Eigen::Vector3f u = rest.col(v) / k;
    if (u.z() <= 0)
    {
      continue;
    }
    const float dx = std::fabs(u.x()) - h.eyeX_;
    if (std::fabs(dx) > w + 4.0f * e || std::fabs(u.y()) > 14.0f * e)
    {
      continue;
    }
    const float along = std::sqrt(alongEye(h, dx));
    Eigen::Vector3f c = face.skinColours.col(v);
    if (u.y() >= 0)
    {
      // The lash line: dark along the upper margin, to the outer corner, fading at the inner one;
      // the crease a little shadowed.
      const float s = u.y() - h.eyeUp_ * along;
      const float ends = dx < 0 ? smoothstep(w, w - 4.0f * e, -dx) : smoothstep(w + 2.0f * e, w - 1.0f * e, dx);
      c = mixColour(c, crease, 0.25f * gauss(s - 4.4f * e, 1.3f * e, 0.0f, 1.0f) * ends);
      c = mixColour(c, lash, 0.95f * smoothstep(3.4f * e, 1.2f * e, s) * ends);
    }
    else
    {
      // The lower lashes: a lighter line.
      const float s = -u.y() - h.eyeDown_ * along;
      const float ends = smoothstep(w, w - 4.0f * e, std::fabs(dx));
      c = mixColour(c, lash, 0.45f * smoothstep(2.0f * e, 0.6f * e, s) * ends);
    }
    face.skinColours.col(v) = c;
  }
  for (MeshPart& part : face.parts)
  {
    if (part.name == "conjunctiva")
    {
      part.muscles = true; // it keeps behind the lids' skin as the muscles move that
    }
  }
  face.rig.lidsFollowGaze = defaultLidsFollowGaze;
}

} // namespace mien::model::detail
