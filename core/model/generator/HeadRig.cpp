// The generated head's rig: tags, pivots, eyeballs, skin colours and muscles (see HeadRig.h).
#include "model/generator/HeadRig.h"
#include "model/generator/SkinTone.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace mien::model::detail
{
namespace
{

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
      points.push_back(centre + Eigen::Vector3f(rr * std::sin(polar) * std::cos(around),
                                                rr * std::sin(polar) * std::sin(around), rr * std::cos(polar)));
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

// Smooth value noise in [-1, 1]: a hashed lattice, trilinear with smoothstep weights (no seams,
// no circles), for the skin's slight variation of colour.
float valueNoise(const Eigen::Vector3f& p)
{
  const auto hash = [](int x, int y, int z) {
    unsigned h = static_cast<unsigned>(x) * 73856093u ^ static_cast<unsigned>(y) * 19349663u ^
                 static_cast<unsigned>(z) * 83492791u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return static_cast<float>((h ^ (h >> 16)) & 0xffffu) / 32767.5f - 1.0f;
  };
  const Eigen::Vector3f f = p.array().floor();
  const int x = static_cast<int>(f.x());
  const int y = static_cast<int>(f.y());
  const int z = static_cast<int>(f.z());
  const Eigen::Vector3f t = p - f;
  const Eigen::Vector3f w = t.array() * t.array() * (3.0f - 2.0f * t.array());
  const auto lerp = [](float a, float b, float u) { return a + (b - a) * u; };
  const auto plane = [&](int dz) {
    return lerp(lerp(hash(x, y, z + dz), hash(x + 1, y, z + dz), w.x()),
                lerp(hash(x, y + 1, z + dz), hash(x + 1, y + 1, z + dz), w.x()), w.y());
  };
  return lerp(plane(0), plane(1), w.z());
}

// Colour so the face does not look like grey plastic: skin with a slight variation, a flush
// over the nose, cheeks and ears' height blended into one smooth field (a soft union, so no
// round patches), redder lips with a border, a cooler, darker jaw and chin (beard shadow, kept
// off the upper lip: no moustache), a paler neck, darker brows, short dark hair.
void colourSkin(const HeadBuilder& h, Face& face)
{
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const float k = h.p_.size;
  const Eigen::Vector3f skin(0.85f, 0.69f, 0.60f);
  const Eigen::Vector3f flush(0.84f, 0.55f, 0.49f);
  // Older lips are paler, nearer the skin's colour.
  const Eigen::Vector3f lips =
    Eigen::Vector3f(0.70f, 0.40f, 0.39f) +
    (Eigen::Vector3f(0.76f, 0.52f, 0.48f) - Eigen::Vector3f(0.70f, 0.40f, 0.39f)) * (0.6f * std::max(0.0f, h.p_.age));
  const Eigen::Vector3f jaw(0.74f, 0.62f, 0.56f);
  const Eigen::Vector3f neck(0.87f, 0.71f, 0.60f);
  const Eigen::Vector3f brows = greyedWithAge(Eigen::Vector3f(0.30f, 0.21f, 0.16f), 0.8f * h.p_.age);
  const Eigen::Vector3f hair = greyedWithAge(Eigen::Vector3f(0.22f, 0.16f, 0.12f), h.p_.age);
  const float tipY = -38.0f * h.p_.noseLength;
  const float baseY = -50.0f * h.p_.noseLength;
  face.skinColours.resize(3, rest.cols());
  for (Eigen::Index v = 0; v < rest.cols(); ++v)
  {
    const Eigen::Vector3f u = rest.col(v) / k;
    const float ax = std::fabs(u.x());
    // A little variation: broad patches and finer mottling, in value and in redness.
    const float broad = valueNoise(u / 22.0f + Eigen::Vector3f(3.1f, 7.7f, 1.3f));
    const float fine = valueNoise(u / 7.0f + Eigen::Vector3f(11.3f, 2.9f, 5.1f));
    Eigen::Vector3f c = skin * (1.0f + 0.035f * broad + 0.018f * fine);
    c.x() += 0.012f * fine;
    // Below the face, the neck is paler and less red.
    c = mix(c, neck, 0.7f * smoothstep(h.chinY_ - 5.0f, h.chinY_ - 35.0f, u.y()));
    if (u.z() > 0)
    {
      const float front = smoothstep(0.0f, 40.0f, u.z());
      // Flush: one field over the nose, across the cheeks below the eyes and at the chin, each
      // part soft, joined by 1 - prod(1 - part) so where they meet there is no edge.
      const float nose =
        gauss(u.x(), 10.0f, u.y() - 0.5f * (tipY + baseY), 14.0f) * smoothstep(8.0f, -10.0f, u.y() - tipY - 20.0f);
      const float cheeks = gauss(ax - 38.0f, 19.0f, u.y() + 30.0f, 16.0f);
      const float bridge = gauss(ax - 20.0f, 16.0f, u.y() + 24.0f, 8.0f); // joins nose and cheeks
      const float chin = 0.5f * gauss(u.x(), 16.0f, u.y() - (h.chinY_ + 14.0f), 9.0f);
      const float red = 1.0f - (1.0f - 0.75f * nose) * (1.0f - 0.6f * cheeks) * (1.0f - 0.35f * bridge) * (1.0f - chin);
      c = mix(c, flush, front * red * (0.7f + 0.25f * broad));
      // Jaw and chin a little darker and cooler (beard shadow), from below the mouth corners
      // down and round the jaw's line; nothing above the mouth.
      const float belowMouth = smoothstep(h.mouthY_ - 8.0f, h.mouthY_ - 24.0f, u.y());
      const float jawLine = smoothstep(25.0f, 50.0f, ax) * smoothstep(h.mouthY_ + 15.0f, h.mouthY_ - 15.0f, u.y());
      const float aboveNeck = smoothstep(h.chinY_ - 25.0f, h.chinY_ - 5.0f, u.y());
      c =
        mix(c, jaw, 0.55f * beardShadow(h.p_.masculinity) * std::max(belowMouth * (1.0f - chin), jawLine) * aboveNeck);
      // Lips: the red part, with a border that is soft but there, fading at the corners.
      const float lipFade = smoothstep(h.mouthHalfWidth_ + 3.0f, h.mouthHalfWidth_ - 6.0f, ax);
      // The upper lip's red ends at the vermilion border, so its colour follows the cupid's bow
      // the geometry has (HeadBuilder::vermilionBorder), a sharp edge softened over four millimetres (the grid is not finer: less
      // and the border steps from row to row).
      const float border = h.vermilionBorder(u.x());
      const float upper =
        smoothstep(border + 1.6f, border - 2.4f, u.y()) * smoothstep(h.mouthY_ - 2.0f, h.mouthY_, u.y());
      const float lip = lipFade * std::max(upper, gauss(ax, 60.0f, u.y() - (h.mouthY_ - 5.0f), 4.2f));
      c = mix(c, lips, smoothstep(0.08f, 0.7f, lip) * (0.95f + 0.1f * fine));
      c = toneSkin(h, u, c); // round the eyes, nostrils, beard shadow (SkinTone.h)
      const float browY = 15.0f + 4.0f * gauss(ax - 26.0f, 14.0f, 0.0f, 1.0f);
      const float brow =
        smoothstep(4.6f, 1.6f, std::fabs(u.y() - browY)) * smoothstep(50.0f, 40.0f, ax) * smoothstep(10.0f, 16.0f, ax);
      // Under the brows (their own part, Brows.cpp): a shadow of their colour, so the skin between
      // their sparse rim's strands is not bare.
      c = mix(c, brows, 0.4f * brow);
    }
    // The scalp under the hair (its own part, Hair.cpp): dark from just above the hairline, hidden
    // under the hair's sheet, so no skin shows through where the sheet thins at the hairline.
    const float hairline = hairlineY(std::atan2(u.x(), u.z()));
    c = mix(c, hair * (1.0f + 0.08f * fine), smoothstep(hairline + 2.0f, hairline + 9.0f, u.y()));
    face.skinColours.col(v) = c.cwiseMax(0.0f).cwiseMin(1.0f);
  }
}

// Every linear muscle of the default head ends its radial fall-off with no kink
// (Muscle::endSoftness): where the pull is below a fifth of full it eases to 0. Waters' steep end
// parted the lips where they meet at the mouth's corners on ICT-FaceKit's head, rigged from this
// one (triangles 10 µm apart at rest crossing in Sadness and Anger); the end lies past the
// muscles' heads on this head, where the pull is small already.
constexpr float endSoftness = 0.2f;

struct MuscleSpot
{
  const char* name;
  float headX, headY, tailX, tailY, tailDepth, zone, startFraction;
  float scale = 1.0f;
  float reachBelowHead = 0; // mm past the head the fall-off ends; 0: a quarter of the length
  float edgeSoftness = 0;   // Muscle::edgeSoftness
  float tailSoftness = 0;   // Muscle::tailSoftness
};

// Waters' nine muscles of one side, placed on this head's landmarks (mm at size 1, x towards
// the face's own side). Heads sit in the skin, tails `tailDepth` under it.
constexpr std::array<MuscleSpot, 9> muscleSpots{{
  // The smile drew a crease across the cheek below the cheekbone, towards the ear: near the tail
  // Waters' pull squeezes the wedge of skin inside the cone towards it by the muscle's whole
  // contraction (40% at full smile), beside skin the cone leaves alone. The pull eases in from
  // the tail over 0.7 of the length (the insertion's pull is whole), and over the outer half of
  // the zone; a softer edge (0.7 and up) folds that skin in the open smile (the ease's slope
  // peaks at 4/3 of Waters' inside the band; docs/default-face.md).
  {"Zygomatic_Major", 24, -70, 55, -22, 10, 45, 0.03f, 1.0f, 0.0f, 0.5f, 0.7f},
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

// Jaw: everything below the mouth line in the lower face, fading out at the mouth corners, along
// the jaw towards the ears, and under the chin towards the throat.
void tagJaw(const HeadBuilder& h, const HeadParameters& p, const std::vector<int>& lowerLipVertices, Face& face)
{
  const float k = p.size;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  std::vector<char> isLowerLip(static_cast<size_t>(rest.cols()), 0);
  for (int v : lowerLipVertices)
  {
    isLowerLip[static_cast<size_t>(v)] = 1;
  }
  face.tags.set(weightedTag(tagnames::jaw, rest, [&](int v, const Eigen::Vector3f& q) {
    const Eigen::Vector3f u = q / k;
    const bool seam = std::fabs(u.y() - h.mouthY_) < 1e-3f;
    if ((seam && !isLowerLip[static_cast<size_t>(v)]) || u.y() > h.mouthY_ + 1e-3f)
    {
      return 0.0f;
    }
    // At the lips the whole lower lip goes with the jaw and the corners half way (a real jaw
    // opens the mouth into an oval; a lip held still towards the corners tears it into a V), as
    // wide as the jaw lower down; wide fall-offs so that opening the jaw stretches the skin
    // rather than shearing it.
    const float m = h.mouthHalfWidth_;
    const float down = smoothstep(h.mouthY_, h.mouthY_ - 40.0f, u.y());
    const float outer = 1.25f * m + (44.0f * p.jawWidth + 9.0f - 1.25f * m) * down;
    const float inner = 0.55f * m + (44.0f * p.jawWidth - 16.0f - 0.55f * m) * down;
    const float lateral = smoothstep(outer, inner, std::fabs(u.x()));
    const float front = smoothstep(-35.0f, 55.0f, u.z());
    const float throat = smoothstep(-170.0f, h.chinY_ - 2.0f, u.y());
    return lateral * front * throat;
  }));
  // The jaw turns about the temporomandibular joint and glides forward as it opens; a single
  // rotation standing for both turns about a point lower than the joint (near the ramus's middle,
  // level with the mouth), so the chin goes down more than back (about the joint itself it went as
  // far back as down, into the throat).
  face.rig.jaw = {Eigen::Vector3f(0, jawHingeY, jawHingeZ) * k, Eigen::Vector3f::UnitX(), tagnames::jaw};
}

} // namespace

float upperRimLidWeight(const HeadBuilder& h, const EyeFit& eyes, float dx)
{
  const float closing = std::clamp(closingAngle(h, eyes, dx) / closingAngle(h, eyes, 0.0f), 0.0f, 1.0f);
  // In the last tenth towards each corner the lid stops a little short of the lower rim
  // (19% of its turn at 0.98 of the half-width, 7% at 0.9): there the lower rim rises
  // steeply into the corner, and an upper rim vertex closed right onto it swept its
  // triangles through the lower lid's (Blink crossed itself at the corners on narrower faces
  // and smaller eyes, HeadAtAnExtreme).
  const float t = std::min(1.0f, std::fabs(dx) / h.eyeHalfWidth_);
  const float shortOfCorner = 1.0f - 0.25f * std::pow(t, 12.0f);
  return closing * shortOfCorner;
}

namespace
{

// Upper lids: the skin just above each opening, fading into the brow and towards the corners;
// and the eyeballs under them.
void placeEyes(const HeadBuilder& h, const HeadParameters& p, const EyeFit& eyes, Face& face)
{
  const float k = p.size;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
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
      return smoothstep(2.2f, 1.25f, radius) * upperRimLidWeight(h, eyes, dx);
    }));
    TagRotation lid{centre, Eigen::Vector3f::UnitX(), tagName};
    (side > 0 ? face.rig.leftEyelid : face.rig.rightEyelid) = lid;
    (side > 0 ? face.rig.leftEyeCentre : face.rig.rightEyeCentre) = centre;
    (side > 0 ? face.leftEye : face.rightEye) = eyeball(centre, h.eyeRadius_ * k, 32);
  }
}

// Both sides of each of muscleSpots, heads in the skin, tails under it.
void placeMuscles(const HeadBuilder& h, const HeadParameters& p, Face& face)
{
  const float k = p.size;
  for (const MuscleSpot& spot : muscleSpots)
  {
    for (const float side : {1.0f, -1.0f})
    {
      Muscle m;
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
      m.edgeSoftness = spot.edgeSoftness;
      m.endSoftness = endSoftness;
      m.tailSoftness = spot.tailSoftness;
      m.scale = spot.scale;
      face.rig.muscles.push_back(std::move(m));
    }
  }
}

// The muscles FACS needs that Waters' 18 lack (docs/default-face.md has the table): linear ones
// of one side, placed from this head's landmarks (mm at size 1, x towards the face's own side):
// the mouth (its corners at (mouthHalfWidth, mouthY)), the eye centres (eyeX, 0), the chin and
// the cheekbones. Heads in the skin, tails `tailDepth` under it.
struct FacsSpot
{
  const char* name;
  Eigen::Vector2f head, tail;
  float tailDepth, zone, startFraction;
  float scale = 1.0f;
};

std::vector<FacsSpot> facsSpots(const HeadBuilder& h, const HeadParameters& p)
{
  const float corner = h.mouthHalfWidth_;
  const float mouth = h.mouthY_;
  const float eye = h.eyeX_;
  const float cheekbone = 47.0f * p.faceWidth; // HeadShape's cheekbone bump
  return {
    // AU10: from the infraorbital margin below the pupil to the upper lip between the philtrum
    // and the corner (medial to Waters' Labii_Nasi, which inserts nearer the corner).
    {"Levator_Labii_Superioris", {0.4f * corner, mouth + 7.0f}, {0.75f * eye, -13.0f}, 8, 30, 0.03f},
    // AU16: from the mandible's oblique line, between the symphysis and the mental foramen, to
    // the lower lip's skin: down and a little out.
    {"Depressor_Labii_Inferioris", {0.4f * corner, mouth - 7.0f}, {0.8f * corner, h.chinY_ + 10.0f}, 8, 35, 0.03f},
    // AU17: from the incisive fossa below the lower incisors to the skin of the chin: lifts the
    // chin boss and wrinkles it.
    {"Mentalis", {0.22f * corner, h.chinY_ + 6.0f}, {0.22f * corner, mouth - 15.0f}, 10, 40, 0.03f},
    // AU20: from the fascia over the masseter to the corner: pulls it straight out.
    // Short and nearly in the skin, so it is scaled up to stretch the lips about as far as the
    // zygomaticus major lifts them.
    {"Risorius", {corner + 1.0f, mouth - 1.0f}, {corner + 0.6f * cheekbone, mouth - 4.0f}, 4, 35, 0.03f, 1.6f},
    // AU14: from deep behind the corner (the molars' alveoli, the pterygomandibular raphe) to the
    // modiolus: pulls the corner back into the cheek, the dimple.
    {"Buccinator", {corner + 2.0f, mouth}, {corner + 12.0f, mouth}, 26, 30, 0.03f, 1.5f},
    // AU11: from the zygomatic bone, medial to the zygomaticus major's origin, to the upper lip
    // beside the corner: up and out, deepening the nasolabial fold.
    {"Zygomaticus_Minor", {0.75f * corner, mouth + 5.0f}, {0.88f * cheekbone, -24.0f}, 8, 30, 0.03f},
    // AU13: from the canine fossa below the infraorbital foramen to the corner from above: pulls
    // the corner up, sharply.
    {"Levator_Anguli_Oris", {0.92f * corner, mouth + 3.0f}, {0.85f * corner, mouth + 30.0f}, 14, 30, 0.03f, 1.5f},
    // AU4 (with the corrugator): the procerus, from the nasal bone to the skin between the brows,
    // standing for the depressor supercilii too: pulls the inner brows and the glabella down.
    {"Procerus", {0.35f * eye, 15.0f}, {0.12f * eye, -10.0f}, 5, 40, 0.03f},
  };
}

// A muscle's right-hand partner: the left one reflected across x = 0, so the pair mirror exactly.
Muscle rightPartner(const Muscle& left, const std::string& base)
{
  Muscle right = reflectedAcrossX(left);
  right.name = "Right_" + base;
  right.mirror = left.name;
  right.side = Side::Right;
  return right;
}

void pushPair(Muscle left, const std::string& base, Face& face)
{
  left.name = "Left_" + base;
  left.mirror = "Right_" + base;
  left.side = Side::Left;
  Muscle right = rightPartner(left, base);
  face.rig.muscles.push_back(std::move(left));
  face.rig.muscles.push_back(std::move(right));
}

void placeFacsMuscles(const HeadBuilder& h, const HeadParameters& p, Face& face)
{
  const float k = p.size;
  for (const FacsSpot& spot : facsSpots(h, p))
  {
    Muscle m;
    const Eigen::Vector2f& hd = spot.head;
    const Eigen::Vector2f& tl = spot.tail;
    m.head = Eigen::Vector3f(hd.x(), hd.y(), h.skinZ(hd.x(), hd.y())) * k;
    m.tail = Eigen::Vector3f(tl.x(), tl.y(), h.skinZ(tl.x(), tl.y()) - spot.tailDepth) * k;
    const float length = (m.head - m.tail).norm();
    m.falloffEnd = 1.25f * length;
    m.falloffStart = spot.startFraction * length;
    m.zoneDegrees = spot.zone;
    m.endSoftness = endSoftness;
    m.scale = spot.scale;
    pushPair(std::move(m), spot.name, face);
  }
}

// The sphincters, after every linear muscle: each ring closes on the lips and lids where the
// elevators and depressors left them (docs/default-face.md).
void placeSphincters(const HeadBuilder& h, const HeadParameters& p, const EyeFit& eyes, Face& face)
{
  const float k = p.size;
  const float corner = h.mouthHalfWidth_;
  const float mouth = h.mouthY_;
  const float lipFront = h.skinZ(0.0f, mouth);
  // Orbicularis oris, pars peripheralis: the ring round the mouth in the face's plane, from under
  // the nose to the groove above the chin and out past the corners. It squeezes everything
  // towards the mouth's middle: the mouth narrows (the pucker, the funnel; AU18, AU22, AU23).
  {
    Muscle m;
    m.name = "Orbicularis_Oris";
    m.kind = MuscleKind::Sphincter;
    m.sphincter.centre = Eigen::Vector3f(0.0f, mouth, lipFront) * k;
    m.sphincter.axis = Eigen::Vector3f::UnitX();
    m.sphincter.normal = Eigen::Vector3f::UnitZ();
    m.sphincter.semiAxisX = 1.7f * corner * k;
    m.sphincter.semiAxisY = 22.0f * k;
    m.sphincter.depth = 34.0f * k; // back past the corners, which lie behind the lips' middle
    m.sphincter.profile = SphincterProfile::Cosine;
    face.rig.muscles.push_back(std::move(m));
  }
  // Orbicularis oris, pars marginalis: the part under the lips' red, which presses them together
  // (AU24). Its ellipse is the lips' cross-section (in the mid-sagittal plane, normal along x):
  // it squeezes the lips towards the mouth line and a little back, and nothing across the mouth;
  // its depth is the mouth's half-width, so the pressing fades to none at the corners.
  {
    Muscle m;
    m.name = "Orbicularis_Oris_Marginalis";
    m.kind = MuscleKind::Sphincter;
    m.sphincter.centre = Eigen::Vector3f(0.0f, mouth, lipFront - 3.0f) * k;
    m.sphincter.axis = Eigen::Vector3f::UnitY();
    m.sphincter.normal = Eigen::Vector3f::UnitX();
    m.sphincter.semiAxisX = 14.0f * k; // vertical: the red of both lips and a little skin
    m.sphincter.semiAxisY = 14.0f * k; // front to back
    m.sphincter.depth = 1.05f * corner * k;
    m.sphincter.profile = SphincterProfile::Linear;
    face.rig.muscles.push_back(std::move(m));
  }
  // Orbicularis oculi, pars orbitalis: the ring round each orbit, from the brow to the cheek
  // over the cheekbone. It draws the skin towards the eye: the cheek and the lower lid up, the
  // brow's outer part a little down (AU6, with AU7's narrowed lower lid).
  {
    Muscle m;
    m.kind = MuscleKind::Sphincter;
    const float front = eyes.centreZ + h.eyeRadius_;
    m.sphincter.centre = Eigen::Vector3f(h.eyeX_, 0.0f, front) * k;
    m.sphincter.axis = Eigen::Vector3f::UnitX();
    m.sphincter.normal = Eigen::Vector3f::UnitZ();
    m.sphincter.semiAxisX = 2.0f * h.eyeHalfWidth_ * k;
    m.sphincter.semiAxisY = 2.0f * (h.eyeUp_ + h.eyeDown_) * 1.2f * k;
    m.sphincter.depth = 2.0f * h.eyeRadius_ * k;
    m.sphincter.profile = SphincterProfile::Linear;
    pushPair(std::move(m), "Orbicularis_Oculi", face);
  }
}

} // namespace

void rigHead(const HeadBuilder& h, const HeadParameters& p, const EyeFit& eyes,
             const std::vector<int>& lowerLipVertices, Face& face)
{
  const float k = p.size;
  tagJaw(h, p, lowerLipVertices, face);
  placeEyes(h, p, eyes, face);
  face.rig.neckPivot = Eigen::Vector3f(0, -150.0f, -10.0f) * k;
  // The head turns in full down to below the jaw, the neck twisting below it, the shoulders not
  // at all (they start at y = -168, HeadShape's sections).
  face.rig.neckFade = NeckFade{-118.0f * k, -172.0f * k};
  colourSkin(h, face);
  shadeFolds(h, face); // SkinTone.h
  placeMuscles(h, p, face);
  placeFacsMuscles(h, p, face);
  placeSphincters(h, p, eyes, face);
}

} // namespace mien::model::detail
