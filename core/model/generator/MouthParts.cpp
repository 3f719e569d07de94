// The inside of the mouth: teeth, gums, tongue and the mouth's lining (see MouthParts.h).
#include "model/generator/MouthParts.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mien::model::detail
{
namespace
{

float signedPower(float v, float e)
{
  return std::copysign(std::pow(std::fabs(v), e), v);
}

// A dental arch seen from above: a polyline in (x, z) from the midline (s = 0) back along the
// face's left, by arc length s; the right is its mirror image.
class Arch
{
public:
  static constexpr float step = 0.25f;

  // The upper arch: a quarter ellipse from the incisors (0, front) to the first molars
  // (halfWidth, front - depth), then straight back.
  Arch(float front, float halfWidth, float depth)
  {
    std::vector<Eigen::Vector2f> fine;
    for (int i = 0; i <= 2000; ++i)
    {
      const float phi = pi / 2 * static_cast<float>(i) / 2000.0f;
      fine.emplace_back(halfWidth * std::sin(phi), front - depth * (1.0f - std::cos(phi)));
    }
    for (int i = 1; i <= 200; ++i)
    {
      fine.emplace_back(halfWidth, front - depth - 0.2f * static_cast<float>(i));
    }
    resample(fine);
  }

  // The lower arch: `upper` moved inwards (towards the tongue) by offset(s) at its arc length s.
  template <typename Offset>
  Arch(const Arch& upper, Offset offset)
  {
    std::vector<Eigen::Vector2f> fine;
    for (size_t i = 0; i < upper.points_.size(); ++i)
    {
      const float s = step * static_cast<float>(i);
      fine.push_back(upper.points_[i] - offset(s) * upper.outward(s));
    }
    resample(fine);
  }

  // (x, z) at arc length s (negative s: the right side, mirrored).
  Eigen::Vector2f at(float s) const
  {
    const float a = std::fabs(s) / step;
    const size_t i = std::min(points_.size() - 2, static_cast<size_t>(a));
    const float f = std::min(1.0f, a - static_cast<float>(i));
    Eigen::Vector2f p = points_[i] + f * (points_[i + 1] - points_[i]);
    p.x() = std::copysign(p.x(), s);
    return p;
  }
  // The unit direction of increasing s, in (x, z).
  Eigen::Vector2f tangent(float s) const
  {
    Eigen::Vector2f t = at(s + 0.5f * step) - at(s - 0.5f * step);
    return t.normalized();
  }
  // Away from the tongue, towards the lips and cheeks.
  Eigen::Vector2f outward(float s) const
  {
    const Eigen::Vector2f t = tangent(s);
    return Eigen::Vector2f(-t.y(), t.x());
  }

private:
  void resample(const std::vector<Eigen::Vector2f>& fine)
  {
    points_.clear();
    points_.push_back(fine.front());
    float travelled = 0.0f;
    float next = step;
    for (size_t i = 1; i < fine.size(); ++i)
    {
      const float segment = (fine[i] - fine[i - 1]).norm();
      while (segment > 0 && travelled + segment >= next)
      {
        points_.push_back(fine[i - 1] + (next - travelled) / segment * (fine[i] - fine[i - 1]));
        next += step;
      }
      travelled += segment;
    }
  }

  std::vector<Eigen::Vector2f> points_;
};

struct ToothSize
{
  float width;     // along the arch
  float thickness; // across it, lips to tongue
  float chisel;    // how much thinner the biting edge is (incisors)
};

// From the midline back: central and lateral incisor, canine, two premolars, two molars.
constexpr std::array<ToothSize, 7> upperTeeth{{
  {8.5f, 7.0f, 0.6f},
  {6.6f, 6.0f, 0.55f},
  {7.6f, 8.0f, 0.35f},
  {7.0f, 8.6f, 0.0f},
  {6.6f, 8.6f, 0.0f},
  {9.8f, 10.0f, 0.0f},
  {9.0f, 9.6f, 0.0f},
}};
constexpr std::array<ToothSize, 7> lowerTeeth{{
  {5.4f, 6.0f, 0.6f},
  {5.9f, 6.0f, 0.55f},
  {6.9f, 7.4f, 0.35f},
  {7.0f, 7.8f, 0.0f},
  {7.0f, 8.0f, 0.0f},
  {10.8f, 9.6f, 0.0f},
  {10.2f, 9.4f, 0.0f},
}};

// The levels (mm, y) the dentition is built from, below the mouth line.
struct Levels
{
  float upperGum;      // the upper crowns' roots, the upper gum's lower edge above them
  float upperIncisal;  // the upper incisors' edges
  float upperOcclusal; // the upper canines', premolars' and molars' lowest points
  float lowerIncisal;  // the lower incisors' edges (above the upper's: the overbite)
  float lowerOcclusal; // the lower canines', premolars' and molars' highest points
  float lowerGum;      // the lower crowns' roots
};

Levels levels(const HeadBuilder& h)
{
  const float m = h.mouthY_;
  return {m + 7.5f, m - 3.5f, m - 2.3f, m - 1.5f, m - 2.9f, m - 11.0f};
}

// One tooth: a rounded box (superellipsoid) centred on the arch at `s`, its width along the arch,
// its crown from `root` to `tip` (y), thinner towards the biting edge by `chisel` and towards the
// tongue (so neighbours on the curve do not meet behind), its colour darker further back.
void addTooth(PartGeometry& g, const Arch& arch, float s, const ToothSize& size, float scale, float root, float tip,
              float front, int around, int rings)
{
  const Eigen::Vector2f c = arch.at(s);
  const Eigen::Vector2f along = arch.tangent(s);
  const Eigen::Vector2f out = arch.outward(s);
  const float halfWidth = 0.5f * size.width * scale;
  const float halfThickness = 0.5f * size.thickness * scale;
  const float mid = 0.5f * (root + tip);
  const float halfHeight = 0.5f * std::fabs(root - tip);
  const float up = root > tip ? 1.0f : -1.0f; // from the tip towards the root
  const int firstPoint = static_cast<int>(g.points.size());
  addClosed(g, rings, around, [&](float v, float u) {
    // v from the tip (0) to the root (1).
    const float polar = pi * (v - 0.5f);
    const float ring = signedPower(std::cos(polar), 0.55f);
    const float height = signedPower(std::sin(polar), 0.55f);
    const float towardsTip = 0.5f * (1.0f - height); // 1 at the tip
    const float a = 2 * pi * u;
    float x = halfWidth * ring * signedPower(std::cos(a), 0.6f);
    float n = halfThickness * ring * signedPower(std::sin(a), 0.6f);
    n *= 1.0f - size.chisel * towardsTip * towardsTip;
    if (n < 0)
    {
      x *= 1.0f + 0.35f * n / halfThickness; // narrower on the tongue's side
    }
    x *= 1.0f - 0.12f * (1.0f - towardsTip) * (1.0f - towardsTip); // the neck at the gum
    const Eigen::Vector2f p = c + x * along + n * out;
    return Eigen::Vector3f(p.x(), mid + up * halfHeight * height, p.y());
  });
  const float back = std::clamp((front - c.y()) / 40.0f, 0.0f, 1.0f);
  for (size_t i = static_cast<size_t>(firstPoint); i < g.points.size(); ++i)
  {
    g.colours.push_back(g.colour * (1.0f - 0.55f * back));
  }
}

// A row of teeth on each side of the midline.
void addDentition(PartGeometry& g, const Arch& arch, const std::array<ToothSize, 7>& teeth, float scale, float root,
                  float incisal, float occlusal, float front, float jaw, int around, int rings)
{
  const float gap = 0.6f * scale;
  for (const float side : {1.0f, -1.0f})
  {
    float s = 0.5f * gap;
    for (size_t t = 0; t < teeth.size(); ++t)
    {
      const float tip = t < 2 ? incisal : occlusal;
      const float width = teeth[t].width * scale;
      addTooth(g, arch, side * (s + 0.5f * width), teeth[t], scale, root, tip, front, around, rings);
      s += width + gap;
    }
  }
  g.jaw.resize(g.points.size(), jaw);
}

// The length along the arch that a row of teeth covers, from the midline to the back of the last.
float dentitionLength(const std::array<ToothSize, 7>& teeth, float scale)
{
  float s = 0;
  for (const ToothSize& t : teeth)
  {
    s += (t.width + 0.6f) * scale;
  }
  return s;
}

// The gum over one row's roots: a flattened tube along the arch, across the midline from the
// back of one side's last tooth to the other's, its edge (`edge`, y) just past the crowns' roots
// and reaching `span` further `away` from them (+1: up, the upper gum; -1: down, the lower).
void addGum(PartGeometry& g, const Arch& arch, float length, float edge, float away, float span, float halfThickness,
            float growth, float front, float jaw, int rings, int around)
{
  const int firstPoint = static_cast<int>(g.points.size());
  addClosed(g, rings, around, [&](float v, float u) {
    const float s = length * (2.0f * v - 1.0f);
    // Rounded off at both ends, behind the last molars.
    const float end = std::clamp((length - std::fabs(s)) / 4.0f, 0.0f, 1.0f);
    const float shrink = std::sqrt(end * (2.0f - end));
    const float thickness = (halfThickness + growth * std::clamp(std::fabs(s) / length, 0.0f, 1.0f)) * shrink;
    const float a = 2 * pi * u;
    // A superellipse, flat towards the teeth so it stays clear of the crowns.
    const float across = thickness * signedPower(std::cos(a), 0.45f);
    const float vertical = 0.5f * span * (1.0f + signedPower(std::sin(a), 0.3f)) * shrink;
    const Eigen::Vector2f p = arch.at(s) + across * arch.outward(s);
    return Eigen::Vector3f(p.x(), edge + away * vertical, p.y());
  });
  for (size_t i = static_cast<size_t>(firstPoint); i < g.points.size(); ++i)
  {
    const float back = std::clamp((front - g.points[i].z()) / 40.0f, 0.0f, 1.0f);
    g.colours.push_back(g.colour * (1.0f - 0.5f * back));
  }
  g.jaw.resize(g.points.size(), jaw);
}

} // namespace

std::vector<PartGeometry> mouthParts(const HeadBuilder& h, int triangles)
{
  // Sized with the mouth, and no wider than the cheeks allow (59.7: the default head's half-width
  // at the mouth line).
  const float scale = std::min(h.mouthHalfWidth_ / 25.0f, h.base(h.mouthY_, pi / 2).x() / 59.7f);
  const Levels y = levels(h);
  // The upper incisors' middle, 9.5 behind the lips' meeting line.
  const float front = h.skinZ(0.0f, h.mouthY_) - 9.5f;
  const Arch upper(front, 22.0f * scale, 33.0f * scale);
  // The lower arch inside the upper one at the front (the lower incisors behind the upper's, which
  // overlap them from above), nearly under it at the molars (which meet from above and below).
  const Arch lower(upper, [scale](float s) { return (7.5f - 5.0f * smoothstep(16.0f, 30.0f, s / scale)) * scale; });
  const bool fine = triangles >= 20000;
  const int around = fine ? 14 : 10;
  const int rings = fine ? 10 : 7;

  PartGeometry teeth{"teeth", Eigen::Vector3f(0.93f, 0.90f, 0.82f), {}, {}, {}, {}};
  addDentition(teeth, upper, upperTeeth, scale, y.upperGum, y.upperIncisal, y.upperOcclusal, front, 0.0f, around,
               rings);
  addDentition(teeth, lower, lowerTeeth, scale, y.lowerGum, y.lowerIncisal, y.lowerOcclusal, front, 1.0f, around,
               rings);

  PartGeometry gums{"gums", Eigen::Vector3f(0.80f, 0.44f, 0.45f), {}, {}, {}, {}};
  const int gumRings = fine ? 72 : 48;
  addGum(gums, upper, dentitionLength(upperTeeth, scale) + 1.0f, y.upperGum + 0.3f, 1.0f, 7.0f, 4.6f * scale,
         1.8f * scale, front, 0.0f, gumRings, around);
  addGum(gums, lower, dentitionLength(lowerTeeth, scale) + 1.0f, y.lowerGum - 0.3f, -1.0f, 4.5f, 3.6f * scale,
         1.0f * scale, front, 1.0f, gumRings, around);

  // The tongue on the floor of the mouth, inside the lower arch, its tip behind the lower
  // incisors, a little below the teeth's meeting line; flatter on top, with a groove down the
  // middle, narrower at the tip.
  PartGeometry tongue{"tongue", Eigen::Vector3f(0.74f, 0.36f, 0.38f), {}, {}, {}, {}};
  {
    const float length = 24.0f * scale;
    const float tip = lower.at(0.0f).y() - 8.0f * scale;
    const float centreZ = tip - length;
    const float halfWidth = 15.0f * scale;
    const float top = y.lowerOcclusal - 2.0f;
    const float halfHeight = 5.5f;
    const float centreY = top - halfHeight;
    addClosed(tongue, fine ? 16 : 12, fine ? 24 : 16, [&](float v, float u) {
      // v from the tip (0) to the root (1); u round the cross-section.
      const float polar = pi * v;
      const float ring = signedPower(std::sin(polar), 0.7f);
      const float along = std::cos(polar); // 1 at the tip
      const float a = 2 * pi * u;
      const float width = halfWidth * (0.78f - 0.22f * along) * ring * signedPower(std::cos(a), 0.7f);
      float height = halfHeight * ring * signedPower(std::sin(a), std::sin(a) > 0 ? 0.55f : 0.8f);
      if (height > 0)
      {
        height -= 0.9f * gauss(width, 3.0f, 0.0f, 1.0f) * ring;
      }
      return Eigen::Vector3f(width, centreY + height - 1.5f * along * along * along, centreZ + length * along);
    });
    for (const Eigen::Vector3f& p : tongue.points)
    {
      const float back = std::clamp((tip - p.z()) / (2.0f * length), 0.0f, 1.0f);
      tongue.colours.push_back(tongue.colour * (1.0f - 0.6f * back));
    }
    tongue.jaw.assign(tongue.points.size(), 1.0f);
  }

  // The mouth's lining: a rounded bowl open towards the lips (its rim narrower, well inside the
  // cheeks), round the teeth, gums and tongue; its upper half on the skull, its lower on the jaw,
  // between them it stretches. Seen from in front, through the parted lips: wound inwards.
  PartGeometry mouth{"mouth", Eigen::Vector3f(0.24f, 0.07f, 0.07f), {}, {}, {}, {}};
  {
    const float rimZ = front - 15.0f * scale;
    const float depth = 80.0f * scale;
    const float halfWidth = 38.0f * scale;
    const float halfHeight = 30.0f;
    const float centreY = h.mouthY_ - 1.0f;
    const float hingeZ = jawHingeZ;
    const int mouthRings = fine ? 16 : 12;
    const int mouthAround = fine ? 40 : 28;
    mouth.points.emplace_back(0.0f, centreY, rimZ - depth);
    for (int r = 1; r <= mouthRings; ++r)
    {
      const float f = static_cast<float>(r) / static_cast<float>(mouthRings);
      const float t = pi / 2 * f;
      const float pinch = 1.0f - 0.2f * smoothstep(0.6f, 1.0f, f);
      for (int a = 0; a < mouthAround; ++a)
      {
        const float angle = 2 * pi * static_cast<float>(a) / static_cast<float>(mouthAround);
        const float up = std::sin(t) * signedPower(std::sin(angle), 0.6f);
        // The lower half's rim further back: the skin over the chin's sides comes in when the
        // depressors pull the corners down.
        const float back = 12.0f * scale * std::max(0.0f, -up) * f * f;
        mouth.points.emplace_back(halfWidth * pinch * std::sin(t) * signedPower(std::cos(angle), 0.6f),
                                  centreY + halfHeight * up, rimZ - depth * std::cos(t) - back);
      }
    }
    const auto ring = [&](int r, int a) { return 1 + (r - 1) * mouthAround + (a % mouthAround); };
    for (int a = 0; a < mouthAround; ++a)
    {
      mouth.triangles.insert(mouth.triangles.end(), {0, ring(1, a), ring(1, a + 1)});
      for (int r = 1; r < mouthRings; ++r)
      {
        mouth.triangles.insert(mouth.triangles.end(), {ring(r, a), ring(r + 1, a), ring(r + 1, a + 1)});
        mouth.triangles.insert(mouth.triangles.end(), {ring(r, a), ring(r + 1, a + 1), ring(r, a + 1)});
      }
    }
    for (const Eigen::Vector3f& p : mouth.points)
    {
      const float back = std::clamp((rimZ - p.z()) / depth, 0.0f, 1.0f);
      mouth.colours.push_back(mouth.colour * (1.0f - 0.8f * back));
      // None behind the jaw's hinge (there the jaw's turn would lift the floor into the roof).
      mouth.jaw.push_back(smoothstep(y.upperOcclusal + 6.0f, y.lowerOcclusal - 10.0f, p.y()) *
                          smoothstep(hingeZ - 10.0f, hingeZ + 20.0f, p.z()));
    }
  }
  return {std::move(teeth), std::move(gums), std::move(tongue), std::move(mouth)};
}

void finishMouthParts(const std::vector<PartGeometry>& parts, int skinVertices, int skinTriangles, Face& face)
{
  // Only the jaw's and the eyelids' tags hold the parts' vertices, with the parts' weights.
  for (Tag& tag : face.tags.tags())
  {
    size_t kept = 0;
    for (size_t i = 0; i < tag.vertices.size(); ++i)
    {
      if (tag.vertices[i] < skinVertices)
      {
        tag.vertices[kept] = tag.vertices[i];
        tag.weights[kept] = tag.weights[i];
        ++kept;
      }
    }
    tag.vertices.resize(kept);
    tag.weights.resize(kept);
  }
  Tag* jaw = face.tags.find(tagnames::jaw);
  Tag* leftLid = face.tags.find(tagnames::leftEyelid);
  Tag* rightLid = face.tags.find(tagnames::rightEyelid);
  MeshPart skin{"skin", {}, std::nullopt};
  skin.triangles.resize(static_cast<size_t>(skinTriangles));
  for (int t = 0; t < skinTriangles; ++t)
  {
    skin.triangles[static_cast<size_t>(t)] = t;
  }
  face.parts.push_back(std::move(skin));
  int vertex = skinVertices;
  int triangle = skinTriangles;
  for (const PartGeometry& g : parts)
  {
    MeshPart part{g.name, {}, g.colour, g.muscles};
    for (size_t i = 0; i < g.points.size(); ++i, ++vertex)
    {
      face.skinColours.col(vertex) = g.colours[i];
      if (jaw != nullptr && g.jaw[i] > 1e-3f)
      {
        jaw->vertices.push_back(vertex);
        jaw->weights.push_back(std::min(1.0f, g.jaw[i]));
      }
      Tag* lid = g.points[i].x() > 0 ? leftLid : rightLid; // the left eye is on +x
      if (lid != nullptr && !g.lid.empty() && g.lid[i] > 1e-3f)
      {
        lid->vertices.push_back(vertex);
        lid->weights.push_back(std::min(1.0f, g.lid[i]));
      }
    }
    for (size_t t = 0; t < g.triangles.size() / 3; ++t)
    {
      part.triangles.push_back(triangle++);
    }
    face.parts.push_back(std::move(part));
  }
}

} // namespace mien::model::detail
