#include "model/generator/HeadGenerator.h"

#include "model/generator/GridNumbering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <vector>

namespace mien::model
{
namespace
{

constexpr float pi = std::numbers::pi_v<float>;

float smoothstep(float edge0, float edge1, float x)
{
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float gauss(float dx, float sx, float dy, float sy)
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
constexpr std::array<Section, 12> sections{{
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

Section sectionAt(float y)
{
  if (y >= sections.front().y)
  {
    return sections.front();
  }
  if (y <= sections.back().y)
  {
    return sections.back();
  }
  size_t i = 0;
  while (!(y <= sections[i].y && y >= sections[i + 1].y))
  {
    ++i;
  }
  const Section& a = sections[i];
  const Section& b = sections[i + 1];
  const Section& a0 = sections[i == 0 ? 0 : i - 1];
  const Section& b1 = sections[std::min(sections.size() - 1, i + 2)];
  const float t = (a.y - y) / (a.y - b.y);
  const auto cr = [t](float p0, float p1, float p2, float p3) {
    return 0.5f * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t + (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  };
  return {y, cr(a0.halfWidth, a.halfWidth, b.halfWidth, b1.halfWidth), cr(a0.front, a.front, b.front, b1.front),
          cr(a0.back, a.back, b.back, b1.back)};
}

float signedPow(float v, float e)
{
  return std::copysign(std::pow(std::fabs(v), e), v);
}

class HeadBuilder
{
public:
  explicit HeadBuilder(const HeadParameters& p)
    : p_(p)
  {
    eyeX_ = 32.0f * p.eyeSpacing;
    eyeRadius_ = 12.0f * p.eyeSize;
    eyeHalfWidth_ = 14.0f * p.eyeSize;
    eyeUp_ = 5.0f * p.eyeSize;
    eyeDown_ = 4.5f * p.eyeSize;
    mouthY_ = -70.0f;
    mouthHalfWidth_ = 25.0f * std::sqrt(p.jawWidth);
    chinY_ = -70.0f - 44.0f * p.chinLength;
  }

  // Base surface at height y and angle theta (0 faces +z, positive towards +x).
  Eigen::Vector3f base(float y, float theta) const
  {
    float scale = 1.0f;
    float sy = y;
    if (y > sections.front().y)
    {
      // Crown: a dome whose sections shrink as a quarter ellipse up to y = 114.
      const float t = std::min(1.0f, (y - sections.front().y) / 74.0f);
      scale = std::sqrt(std::max(0.0f, 1.0f - t * t));
      sy = sections.front().y;
    }
    Section s = sectionAt(sy);
    const float widthFactor = y < -20 ? (1.0f + (p_.jawWidth - 1.0f) * smoothstep(-20, -90, y)) * p_.faceWidth : p_.faceWidth;
    const float hw = s.halfWidth * scale * (y < 40 ? widthFactor : 1.0f);
    const float c = std::cos(theta);
    const float sn = std::sin(theta);
    // Superellipse: the front a little flatter than an ellipse.
    const float e = c > 0 ? 0.86f : 0.92f;
    const float x = hw * signedPow(sn, e);
    const float z = (c > 0 ? s.front : s.back) * scale * signedPow(c, e);
    return {x, y, z};
  }

  // Offsets of the features, along +z, as a function of the base position (front only).
  float feature(float x, float y, float z) const
  {
    if (z <= 0)
    {
      return 0;
    }
    const float ax = std::fabs(x);
    const float front = smoothstep(10.0f, 45.0f, z);
    float d = 0;
    // Brow ridge and forehead.
    d += 5.0f * gauss(ax - 28.0f, 22.0f, y - 16.0f, 7.0f);
    d += 2.0f * gauss(x, 14.0f, y - 14.0f, 8.0f); // glabella
    // Eye sockets.
    d -= 11.0f * p_.eyeSize * gauss(ax - eyeX_, 17.0f, y - 0.5f, 11.0f);
    // Cheekbones and cheeks.
    d += 6.0f * gauss(ax - 47.0f * p_.faceWidth, 15.0f, y + 20.0f, 12.0f);
    d += 3.0f * gauss(ax - 35.0f, 14.0f, y + 42.0f, 14.0f);
    // Nose: a ridge growing from the bridge to the tip, then the base.
    const float L = p_.noseLength;
    const float tipY = -38.0f * L;
    const float baseY = -50.0f * L;
    float ridge = 0;
    if (y < 8.0f && y > baseY - 6.0f)
    {
      const float along = std::clamp((8.0f - y) / (8.0f - tipY), 0.0f, 1.2f);
      const float height = (5.0f + 17.0f * along * along) * L * smoothstep(baseY - 6.0f, tipY + 2.0f, y);
      const float width = (5.5f + 5.5f * along) * p_.noseWidth;
      ridge = height * gauss(x, width, 0.0f, 1.0f);
    }
    d += ridge;
    d += 6.0f * L * gauss(x, 8.0f * p_.noseWidth, y - tipY, 6.0f);                              // tip
    d += 6.5f * gauss(ax - 15.0f * p_.noseWidth, 5.5f * p_.noseWidth, y - (baseY + 5.0f), 5.5f); // wings
    // Lips: upper and lower, a philtrum above, a groove below, and the chin.
    const float F = p_.lipFullness;
    const float lipFade = smoothstep(mouthHalfWidth_ + 6.0f, mouthHalfWidth_ - 10.0f, ax);
    d += 7.0f * F * lipFade * gauss(x, 30.0f, y - (mouthY_ + 4.0f), 4.0f);
    d += 8.0f * F * lipFade * gauss(x, 26.0f, y - (mouthY_ - 5.5f), 4.8f);
    d -= 2.5f * gauss(x, 60.0f, y - mouthY_, 1.2f) * lipFade; // the line between the lips
    d += 2.5f * gauss(x, 16.0f, y - (mouthY_ + 13.0f), 6.0f);
    d -= 1.2f * gauss(x, 2.5f, y - (mouthY_ + 12.0f), 5.0f); // philtrum groove
    d -= 3.0f * gauss(x, 18.0f, y - (mouthY_ - 17.0f), 4.5f);
    d += 8.0f * gauss(x, 17.0f, y - (chinY_ + 12.0f), 10.0f);
    return d * front;
  }

  Eigen::Vector3f surface(float y, float theta) const
  {
    Eigen::Vector3f b = base(y, theta);
    b.z() += feature(b.x(), b.y(), b.z());
    return b;
  }

  // Front skin height at (x, y), by bisection on the angle.
  float skinZ(float x, float y) const
  {
    float lo = 0.0f;
    float hi = pi / 2;
    const float target = std::fabs(x);
    for (int i = 0; i < 40; ++i)
    {
      const float mid = 0.5f * (lo + hi);
      (base(y, mid).x() < target ? lo : hi) = mid;
    }
    return surface(y, std::copysign(0.5f * (lo + hi), x)).z();
  }

  const HeadParameters& p_;
  float eyeX_, eyeRadius_, eyeHalfWidth_, eyeUp_, eyeDown_, mouthY_, mouthHalfWidth_, chinY_;
};


struct EyeFit
{
  float centreZ;    // eye centres at (±eyeX, 0, centreZ)
  float wrapX;      // the spheroid's half-length along x
  float wrapUpper;  // its radius above the eye (upper lid) and below (lower lid)
  float wrapLower;
};

float wrapRadius(const EyeFit& fit, float dy)
{
  const float t = smoothstep(-2.0f, 2.0f, dy);
  return fit.wrapLower + (fit.wrapUpper - fit.wrapLower) * t;
}

// Elliptic radius of (dx, dy) in the almond: 1 on the rim.
float almondRadius(const HeadBuilder& h, float dx, float dy)
{
  const float hh = dy > 0 ? h.eyeUp_ : h.eyeDown_;
  return std::sqrt((dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_) + (dy / hh) * (dy / hh));
}

// The point of the almond (rim) nearest to (dx, dy): on its upper half-ellipse or its lower one.
Eigen::Vector2f nearestOnAlmond(const HeadBuilder& h, float dx, float dy)
{
  Eigen::Vector2f best(h.eyeHalfWidth_, 0.0f);
  float bestDistance = std::numeric_limits<float>::max();
  for (const float hh : {h.eyeUp_, -h.eyeDown_})
  {
    // (a cos t, hh sin t), t in [0, pi]: coarse samples, then a local refinement.
    const auto at = [&](float t) { return Eigen::Vector2f(h.eyeHalfWidth_ * std::cos(t), hh * std::sin(t)); };
    const auto distance = [&](float t) { return (at(t) - Eigen::Vector2f(dx, dy)).squaredNorm(); };
    constexpr int samples = 256;
    float t0 = 0;
    for (int i = 0; i <= samples; ++i)
    {
      const float t = pi * static_cast<float>(i) / samples;
      if (distance(t) < distance(t0))
      {
        t0 = t;
      }
    }
    float lo = std::max(0.0f, t0 - pi / samples);
    float hi = std::min(pi, t0 + pi / samples);
    for (int i = 0; i < 40; ++i)
    {
      const float m1 = lo + (hi - lo) / 3;
      const float m2 = hi - (hi - lo) / 3;
      if (distance(m1) < distance(m2))
      {
        hi = m2;
      }
      else
      {
        lo = m1;
      }
    }
    const float t = 0.5f * (lo + hi);
    if (distance(t) < bestDistance)
    {
      bestDistance = distance(t);
      best = at(t);
    }
  }
  return best;
}

EyeFit fitEyes(const HeadBuilder& h, std::vector<Eigen::Vector3f>& points, const std::vector<int>& kept,
               const std::vector<int>& cut)
{
  EyeFit fit;
  fit.wrapUpper = h.eyeRadius_ + 1.8f * h.p_.eyeSize;
  fit.wrapLower = h.eyeRadius_ + 1.0f * h.p_.eyeSize;
  fit.wrapX = h.eyeHalfWidth_ + 3.0f * h.p_.eyeSize;
  const float rimTop = h.skinZ(h.eyeX_, h.eyeUp_);
  fit.centreZ = rimTop - fit.wrapUpper * std::sqrt(1.0f - (h.eyeUp_ / fit.wrapUpper) * (h.eyeUp_ / fit.wrapUpper));
  std::vector<char> onCut(points.size(), 0);
  std::vector<char> onKept(points.size(), 0);
  for (int v : cut)
  {
    onCut[static_cast<size_t>(v)] = 1;
  }
  for (int v : kept)
  {
    onKept[static_cast<size_t>(v)] = 1;
  }
  for (size_t v = 0; v < points.size(); ++v)
  {
    Eigen::Vector3f& p = points[v];
    if (p.z() <= 0)
    {
      continue;
    }
    const float side = p.x() > 0 ? 1.0f : -1.0f;
    float dx = std::fabs(p.x()) - h.eyeX_;
    float dy = p.y();
    float q = almondRadius(h, dx, dy);
    if (onCut[v] && onKept[v] && q > 1e-3f)
    {
      // Onto the rim: to the nearest point of the almond, which moves rim vertices across the
      // rim in the middle and towards the corner near it, continuously, so that the rim's
      // vertices keep their order along it (a switch between projections made neighbours cross).
      const Eigen::Vector2f rim = nearestOnAlmond(h, dx, dy);
      dx = rim.x();
      dy = rim.y();
      q = 1.0f;
      p.x() = side * (h.eyeX_ + dx);
      p.y() = dy;
    }
    const float w = smoothstep(1.9f, 1.0f, q);
    if (w <= 0)
    {
      continue;
    }
    const float b = wrapRadius(fit, dy);
    const float inside = 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b);
    const float wrapped = fit.centreZ + b * std::sqrt(std::max(0.0f, inside));
    p.z() += w * (wrapped - p.z());
  }
  return fit;
}

// The angle (about x through the eye centre) from the upper rim down to the lower rim at dx
// along the eye: what the upper lid turns through to close there. Zero at the corners.
float closingAngle(const HeadBuilder& h, const EyeFit& fit, float dx)
{
  const float along = 1.0f - (dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_);
  if (along <= 0)
  {
    return 0;
  }
  const auto angle = [&](float dy) {
    const float b = wrapRadius(fit, dy);
    const float dz = b * std::sqrt(std::max(0.0f, 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b)));
    return std::atan2(dy, dz);
  };
  return angle(h.eyeUp_ * std::sqrt(along)) - angle(-h.eyeDown_ * std::sqrt(along));
}

Tag weightedTag(const char* name, const Eigen::Matrix3Xf& rest, auto weightOf)
{
  Tag tag;
  tag.name = name;
  for (int v = 0; v < rest.cols(); ++v)
  {
    const float w = std::clamp(weightOf(v, Eigen::Vector3f(rest.col(v))), 0.0f, 1.0f);
    if (w > 1e-3f)
    {
      tag.vertices.push_back(v);
      tag.weights.push_back(w);
    }
  }
  return tag;
}

TriangleMesh eyeball(const Eigen::Vector3f& centre, float radius, int segments)
{
  const int rings = segments / 2;
  std::vector<Eigen::Vector3f> points;
  // Poles on the z axis, so the iris (around +z) gets even rings.
  points.push_back(centre + Eigen::Vector3f(0, 0, radius));
  for (int r = 1; r < rings; ++r)
  {
    const float polar = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s < segments; ++s)
    {
      const float around = 2 * pi * static_cast<float>(s) / static_cast<float>(segments);
      // The cornea bulges a little in front of the sphere.
      const float bulge = polar < 0.5f ? 0.9f * std::cos(polar / 0.5f * pi / 2) : 0.0f;
      const float rr = radius + bulge;
      points.push_back(centre + Eigen::Vector3f(rr * std::sin(polar) * std::cos(around), rr * std::sin(polar) * std::sin(around),
                                                rr * std::cos(polar)));
    }
  }
  points.push_back(centre - Eigen::Vector3f(0, 0, radius));
  const int last = static_cast<int>(points.size()) - 1;
  const auto ring = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<int> t;
  for (int s = 0; s < segments; ++s)
  {
    t.insert(t.end(), {0, ring(1, s), ring(1, s + 1)});
    t.insert(t.end(), {last, ring(rings - 1, s + 1), ring(rings - 1, s)});
    for (int r = 1; r + 1 < rings; ++r)
    {
      t.insert(t.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
      t.insert(t.end(), {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
    }
  }
  Eigen::Matrix3Xf p(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    p.col(static_cast<Eigen::Index>(i)) = points[i];
  }
  return TriangleMesh(std::move(p), Eigen::Map<Eigen::Matrix3Xi>(t.data(), 3, static_cast<Eigen::Index>(t.size() / 3)));
}

Eigen::Vector3f mix(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float t)
{
  return a + (b - a) * std::clamp(t, 0.0f, 1.0f);
}

// Colour so the face does not look like grey plastic: skin, redder lips, darker brows, a touch
// of colour in the cheeks, short dark hair.
void colourSkin(const HeadBuilder& h, Face& face)
{
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const float k = h.p_.size;
  const Eigen::Vector3f skin(0.87f, 0.69f, 0.58f);
  const Eigen::Vector3f lips(0.72f, 0.40f, 0.39f);
  const Eigen::Vector3f cheeks(0.90f, 0.60f, 0.53f);
  const Eigen::Vector3f brows(0.30f, 0.21f, 0.16f);
  const Eigen::Vector3f hair(0.22f, 0.16f, 0.12f);
  face.skinColours.resize(3, rest.cols());
  for (Eigen::Index v = 0; v < rest.cols(); ++v)
  {
    const Eigen::Vector3f u = rest.col(v) / k;
    const float ax = std::fabs(u.x());
    Eigen::Vector3f c = skin;
    if (u.z() > 0)
    {
      const float lipFade = smoothstep(h.mouthHalfWidth_ + 3.0f, h.mouthHalfWidth_ - 6.0f, ax);
      const float lip = lipFade * std::max(gauss(ax, 60.0f, u.y() - (h.mouthY_ + 3.5f), 3.2f),
                                           gauss(ax, 60.0f, u.y() - (h.mouthY_ - 5.0f), 4.2f));
      c = mix(c, cheeks, 0.45f * gauss(ax - 44.0f, 14.0f, u.y() + 28.0f, 12.0f));
      c = mix(c, lips, 1.3f * lip);
      const float browY = 15.0f + 4.0f * gauss(ax - 26.0f, 14.0f, 0.0f, 1.0f);
      const float brow = smoothstep(4.6f, 1.6f, std::fabs(u.y() - browY)) * smoothstep(50.0f, 40.0f, ax) *
                         smoothstep(10.0f, 16.0f, ax);
      c = mix(c, brows, 0.85f * brow);
    }
    // Hair: above a hairline that is high at the forehead and drops towards the nape.
    const float theta = std::atan2(u.x(), u.z());
    const float hairline = 62.0f - 90.0f * (1.0f - std::cos(theta)) / 2.0f - 20.0f * std::pow(std::fabs(std::sin(theta)), 3.0f);
    c = mix(c, hair, smoothstep(hairline - 6.0f, hairline + 5.0f, u.y()));
    face.skinColours.col(v) = c;
  }
}

struct MuscleSpot
{
  const char* name;
  float headX, headY, tailX, tailY, tailDepth, zone, startFraction;
  float scale = 1.0f;
  float reachBelowHead = 0; // mm past the head the fall-off ends; 0: a quarter of the length
};

// Waters' nine muscles of one side, placed on this head's landmarks (mm at size 1, x towards
// the face's own side). Heads sit in the skin, tails `tailDepth` under it.
constexpr std::array<MuscleSpot, 9> muscleSpots{{
  {"Zygomatic_Major", 24, -70, 55, -22, 10, 45, 0.03f},
  {"Angular_Depressor", 24, -72, 34, -104, 22, 55, 0.08f},
  // The frontalis rises from the scalp (the galea), above the hairline: a tail on the forehead
  // gathered the skin around it into ridges. Its fall-off ends as far below the brow as when the
  // tails were on the forehead, so it does not pull the upper lids off the eyeballs, and its
  // scale keeps the brow's lift per unit of contraction (Waters' displacement grows with the
  // distance from the tail and falls with R): the library's values lift the brows as tuned.
  {"Frontalis_Inner", 7, 14, 6, 72, 6, 35, 0.03f, 0.92f, 9.0f},
  {"Frontalis_Major", 28, 16, 28, 74, 6, 50, 0.03f, 0.97f, 9.5f},
  {"Frontalis_Outer", 42, 16, 42, 66, 6, 45, 0.03f, 0.77f, 7.5f},
  {"Labii_Nasi", 17, -60, 22, -22, 8, 35, 0.03f},
  {"Inner_Labii_Nasi", 13, -44, 9, -8, 6, 35, 0.03f},
  {"Lateral_Corrugator", 16, 20, 2, 8, 6, 45, 0.15f},
  {"Secondary_Frontalis", 8, 6, 13, 28, 4, 45, 0.03f},
}};

void rigHead(const HeadBuilder& h, const HeadParameters& p, const EyeFit& eyes,
             const std::vector<int>& lowerLipVertices, Face& face)
{
  const float k = p.size;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  std::vector<char> isLowerLip(static_cast<size_t>(rest.cols()), 0);
  for (int v : lowerLipVertices)
  {
    isLowerLip[static_cast<size_t>(v)] = 1;
  }
  // Jaw: everything below the mouth line in the lower face, fading out at the mouth corners, along
  // the jaw towards the ears, and under the chin towards the throat.
  face.tags.set(weightedTag(tagnames::jaw, rest, [&](int v, const Eigen::Vector3f& q) {
    const Eigen::Vector3f u = q / k;
    const bool seam = std::fabs(u.y() - h.mouthY_) < 1e-3f;
    if ((seam && !isLowerLip[static_cast<size_t>(v)]) || u.y() > h.mouthY_ + 1e-3f)
    {
      return 0.0f;
    }
    // Narrow at the lips (the corners stay put), as wide as the jaw lower down; wide fall-offs
    // so that opening the jaw stretches the skin rather than shearing it.
    const float reach = h.mouthHalfWidth_ * 0.72f + (44.0f * p.jawWidth - h.mouthHalfWidth_ * 0.72f) * smoothstep(h.mouthY_, h.mouthY_ - 40.0f, u.y());
    const float lateral = smoothstep(reach + 9.0f, reach - 16.0f, std::fabs(u.x()));
    const float front = smoothstep(-35.0f, 55.0f, u.z());
    const float throat = smoothstep(-170.0f, h.chinY_ - 2.0f, u.y());
    return lateral * front * throat;
  }));
  face.rig.jaw = {Eigen::Vector3f(0, -38.0f, 10.0f) * k, Eigen::Vector3f::UnitX(), tagnames::jaw};

  // Upper lids: the skin just above each opening, fading into the brow and towards the corners.
  for (const float side : {1.0f, -1.0f})
  {
    const Eigen::Vector3f centre(side * h.eyeX_ * k, 0.0f, eyes.centreZ * k);
    const char* tagName = side > 0 ? tagnames::leftEyelid : tagnames::rightEyelid;
    face.tags.set(weightedTag(tagName, rest, [&](int, const Eigen::Vector3f& q) {
      const Eigen::Vector3f u = q / k;
      if (u.z() <= 0 || u.x() * side <= 0 || u.y() < -0.5f)
      {
        return 0.0f;
      }
      const float dx = std::fabs(u.x()) - h.eyeX_;
      const float radius = almondRadius(h, dx, u.y());
      // Along the eye the lid turns in proportion to the opening it closes there, so that the
      // whole rim reaches the lower one together and none of it passes through the lower lid
      // near the corners, where the opening narrows to nothing.
      // Weight 1 in the middle, so the eyelid primitive is the middle's rotation: the lid closes
      // at 41.5 degrees, the library's Blink (the opening and the eyeball's wrap scale together,
      // so that angle is the same for every parameter set).
      const float closing = std::clamp(closingAngle(h, eyes, dx) / closingAngle(h, eyes, 0.0f), 0.0f, 1.0f);
      return smoothstep(2.2f, 1.25f, radius) * closing;
    }));
    TagRotation lid{centre, Eigen::Vector3f::UnitX(), tagName};
    (side > 0 ? face.rig.leftEyelid : face.rig.rightEyelid) = lid;
    (side > 0 ? face.rig.leftEyeCentre : face.rig.rightEyeCentre) = centre;
    (side > 0 ? face.leftEye : face.rightEye) = eyeball(centre, h.eyeRadius_ * k, 32);
  }
  face.rig.neckPivot = Eigen::Vector3f(0, -150.0f, -10.0f) * k;
  colourSkin(h, face);

  for (const MuscleSpot& spot : muscleSpots)
  {
    for (const float side : {1.0f, -1.0f})
    {
      LinearMuscle m;
      const bool left = side > 0;
      m.name = std::string(left ? "Left_" : "Right_") + spot.name;
      m.mirror = std::string(left ? "Right_" : "Left_") + spot.name;
      m.side = left ? Side::Left : Side::Right;
      const float hx = side * spot.headX * (spot.headX == 24 ? h.mouthHalfWidth_ / 24.0f : p.faceWidth);
      const float tx = side * spot.tailX * p.faceWidth;
      m.head = Eigen::Vector3f(hx, spot.headY, h.skinZ(hx, spot.headY)) * k;
      m.tail = Eigen::Vector3f(tx, spot.tailY, h.skinZ(tx, spot.tailY) - spot.tailDepth) * k;
      const float length = (m.head - m.tail).norm();
      m.falloffEnd = spot.reachBelowHead > 0 ? length + spot.reachBelowHead * k : 1.25f * length;
      m.falloffStart = spot.startFraction * length;
      m.zoneDegrees = spot.zone;
      m.scale = spot.scale;
      face.rig.muscles.push_back(std::move(m));
    }
  }
}

} // namespace

Face generateHead(const HeadParameters& parameters)
{
  const HeadBuilder h(parameters);
  // Rows from crown to neck and columns around: about `triangles` triangles in all.
  const int budget = std::max(500, parameters.triangles);
  const int rows = std::max(12, static_cast<int>(std::sqrt(budget / 2.0 * 0.66)));
  const int columns = std::max(16, budget / (2 * rows));
  // Heights: the crown's rows are spaced along its arc, the rest evenly; one row lies exactly on
  // the mouth line (the seam).
  std::vector<float> ys;
  const float crownArc = 74.0f * pi / 2;
  const float lower = 40.0f - sections.back().y;
  // Rows are spread by a density that is higher over the face (brow to chin) than elsewhere.
  const auto heightAt = [&](float s) { return s < crownArc ? 40.0f + 74.0f * std::cos(s / 74.0f) : 40.0f - (s - crownArc); };
  const auto density = [&](float s) {
    const float y = heightAt(s);
    return 1.0f + 1.6f * smoothstep(45.0f, 25.0f, y) * smoothstep(-135.0f, -115.0f, y);
  };
  std::vector<float> cumulative{0.0f};
  constexpr int samples = 4000;
  const float ds = (crownArc + lower) / samples;
  for (int i = 0; i < samples; ++i)
  {
    cumulative.push_back(cumulative.back() + density((static_cast<float>(i) + 0.5f) * ds) * ds);
  }
  for (int r = 1; r <= rows; ++r)
  {
    const float target = cumulative.back() * static_cast<float>(r) / static_cast<float>(rows + 1);
    const size_t i = static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    const float s0 = static_cast<float>(i - 1) * ds;
    const float f = (target - cumulative[i - 1]) / std::max(1e-6f, cumulative[i] - cumulative[i - 1]);
    ys.push_back(heightAt(s0 + f * ds));
  }
  int mouthRow = 0;
  for (int r = 0; r < rows; ++r)
  {
    if (std::fabs(ys[static_cast<size_t>(r)] - h.mouthY_) < std::fabs(ys[static_cast<size_t>(mouthRow)] - h.mouthY_))
    {
      mouthRow = r;
    }
  }
  ys[static_cast<size_t>(mouthRow)] = h.mouthY_;

  std::vector<Eigen::Vector3f> points;
  // Grid vertices are numbered tile by tile, so that the pose evaluator streams through them.
  const std::vector<int> gridIndex = tiledGridNumbering(rows, columns, 16, 1);
  const auto grid = [&](int r, int c) { return gridIndex[static_cast<size_t>(r * columns + ((c % columns) + columns) % columns)]; };
  points.resize(static_cast<size_t>(1 + rows * columns));
  points[0] = Eigen::Vector3f(0.0f, 114.0f, 0.0f);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      // Denser at the front: theta = 2π (u - a sin(2πu) / 2π), u in [-1/2, 1/2).
      const float u = static_cast<float>(c) / static_cast<float>(columns) - (c * 2 >= columns ? 1.0f : 0.0f);
      const float theta = 2 * pi * u - 0.55f * std::sin(2 * pi * u);
      points[static_cast<size_t>(grid(r, c))] = h.surface(ys[static_cast<size_t>(r)], theta);
    }
  }
  points.emplace_back(0.0f, sections.back().y - 4.0f, -8.0f);
  const int bottom = static_cast<int>(points.size()) - 1;

  // The mouth seam: the lower lip gets its own copies of the seam's inner vertices.
  std::map<int, int> lowerLip;
  for (int c = 0; c < columns; ++c)
  {
    const Eigen::Vector3f& p = points[static_cast<size_t>(grid(mouthRow, c))];
    if (p.z() > 0 && std::fabs(p.x()) < h.mouthHalfWidth_)
    {
      lowerLip[grid(mouthRow, c)] = static_cast<int>(points.size());
      points.push_back(p);
    }
  }
  const auto below = [&](int v) {
    const auto it = lowerLip.find(v);
    return it == lowerLip.end() ? v : it->second;
  };

  // Eye openings: faces whose centre falls inside either almond are cut.
  const auto insideEye = [&](const Eigen::Vector3f& p) {
    if (p.z() <= 0)
    {
      return false;
    }
    const float dx = std::fabs(p.x()) - h.eyeX_;
    const float dy = p.y();
    const float hh = dy > 0 ? h.eyeUp_ : h.eyeDown_;
    return (dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_) + (dy / hh) * (dy / hh) < 1.0f;
  };
  // Eye openings: grid cells whose centre falls inside an almond are cut. Per row the cut cells
  // of one eye form a run; runs of neighbouring rows are made to overlap by a column, so that the
  // opening is a single hole with no vertex where two parts of it touch.
  std::vector<char> cutCell(static_cast<size_t>(rows * columns), 0);
  for (const float side : {1.0f, -1.0f})
  {
    std::vector<std::pair<int, int>> runs(static_cast<size_t>(rows), {-1, -1});
    for (int r = 0; r + 1 < rows; ++r)
    {
      for (int c = 0; c < columns; ++c)
      {
        const Eigen::Vector3f centre = (points[static_cast<size_t>(grid(r, c))] + points[static_cast<size_t>(grid(r, c + 1))] +
                                        points[static_cast<size_t>(grid(r + 1, c))] + points[static_cast<size_t>(grid(r + 1, c + 1))]) / 4.0f;
        if (centre.x() * side > 0 && insideEye(centre))
        {
          auto& run = runs[static_cast<size_t>(r)];
          run.first = run.first < 0 ? c : std::min(run.first, c);
          run.second = std::max(run.second, c);
        }
      }
    }
    for (int r = 0; r + 1 < rows; ++r)
    {
      auto& a = runs[static_cast<size_t>(r)];
      auto& b = runs[static_cast<size_t>(r + 1)];
      if (a.first >= 0 && b.first >= 0)
      {
        if (a.second < b.first)
        {
          b.first = a.second;
        }
        else if (b.second < a.first)
        {
          a.first = b.second;
        }
      }
    }
    for (int r = 0; r + 1 < rows; ++r)
    {
      const auto& run = runs[static_cast<size_t>(r)];
      for (int c = run.first; run.first >= 0 && c <= run.second; ++c)
      {
        cutCell[static_cast<size_t>(r * columns + c)] = 1;
      }
    }
  }
  std::vector<int> tris;
  std::vector<int> cut;
  const auto add = [&](int a, int b, int c) { tris.insert(tris.end(), {a, b, c}); };
  for (int c = 0; c < columns; ++c)
  {
    add(0, grid(0, c), grid(0, c + 1));
    add(bottom, grid(rows - 1, c + 1), grid(rows - 1, c));
  }
  for (int r = 0; r + 1 < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      int a = grid(r, c), b = grid(r, c + 1), d = grid(r + 1, c), e = grid(r + 1, c + 1);
      if (r == mouthRow)
      {
        a = below(a);
        b = below(b);
      }
      // Outward winding seen from outside: columns run towards +x at the front.
      if (cutCell[static_cast<size_t>(r * columns + c)])
      {
        cut.insert(cut.end(), {a, d, e, a, e, b});
        continue;
      }
      add(a, d, e);
      add(a, e, b);
    }
  }

  // The eye openings' rims: snapped onto the almond, and the skin around wrapped onto a spheroid
  // about the eye centre (long axis x), which the lids keep to as they rotate about x.
  const EyeFit eyes = fitEyes(h, points, tris, cut);
  Face face;
  Eigen::Matrix3Xf rest(3, static_cast<Eigen::Index>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    rest.col(static_cast<Eigen::Index>(i)) = points[i] * parameters.size;
  }
  // Drop vertices the eye cut left unused, keeping the others' order.
  std::vector<int> used(points.size(), 0);
  for (int v : tris)
  {
    used[static_cast<size_t>(v)] = 1;
  }
  std::vector<int> remap(points.size(), -1);
  int kept = 0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (used[i])
    {
      rest.col(kept) = rest.col(static_cast<Eigen::Index>(i));
      remap[i] = kept++;
    }
  }
  rest.conservativeResize(3, kept);
  for (int& v : tris)
  {
    v = remap[static_cast<size_t>(v)];
  }
  face.mesh = TriangleMesh(std::move(rest), Eigen::Map<Eigen::Matrix3Xi>(tris.data(), 3, static_cast<Eigen::Index>(tris.size() / 3)));
  // The lower lip's copies, by their new index.
  std::vector<int> lowerLipVertices;
  for (const auto& [upper, lowerCopy] : lowerLip)
  {
    if (remap[static_cast<size_t>(lowerCopy)] >= 0)
    {
      lowerLipVertices.push_back(remap[static_cast<size_t>(lowerCopy)]);
    }
  }
  rigHead(h, parameters, eyes, lowerLipVertices, face);
  return face;
}

} // namespace mien::model
