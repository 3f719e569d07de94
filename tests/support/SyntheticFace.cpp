#include "support/SyntheticFace.h"

#include "model/generator/GridNumbering.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace mien::testing
{
namespace
{

constexpr float pi = std::numbers::pi_v<float>;
const Eigen::Vector3f headRadii(7.5f, 10.0f, 9.0f);

// A point on the head's surface: longitude 0 faces +z, positive towards +x (the face's left);
// latitude 0 at the equator, positive up. Angles in degrees.
Eigen::Vector3f surface(float lonDegrees, float latDegrees, float depth = 1.0f)
{
  const float lon = lonDegrees * pi / 180.0f;
  const float lat = latDegrees * pi / 180.0f;
  return depth * Eigen::Vector3f(headRadii.x() * std::cos(lat) * std::sin(lon), headRadii.y() * std::sin(lat),
                                 headRadii.z() * std::cos(lat) * std::cos(lon));
}

struct MuscleSpec
{
  const char* name;
  float headLon, headLat, tailLon, tailLat, start, end, zone;
};

// Waters' nine muscles on the left side, roughly where they sit on a face.
constexpr MuscleSpec watersLayout[] = {
  {"Zygomatic_Major", 18, -22, 42, -2, 0.1f, 4.8f, 45},    {"Angular_Depressor", 18, -24, 26, -45, 0.3f, 4.5f, 65},
  {"Frontalis_Inner", 4, 22, 4, 42, 0.1f, 3.6f, 35},       {"Frontalis_Major", 14, 24, 16, 44, 0.2f, 3.8f, 35},
  {"Frontalis_Outer", 26, 22, 30, 42, 0.3f, 3.8f, 35},     {"Labi_Nasi", 8, -12, 14, 4, 0.2f, 3.2f, 40},
  {"Inner_Labi_Nasi", 4, -12, 6, 2, 0.2f, 3.0f, 40},       {"Lateral_Corigator", 6, 18, 16, 22, 0.2f, 3.0f, 40},
  {"Secondary_Frontalis", 20, 20, 22, 34, 0.2f, 3.6f, 35},
};

model::Tag weightedTag(const Eigen::Matrix3Xf& rest, const char* name, auto weightOf)
{
  model::Tag tag;
  tag.name = name;
  for (int v = 0; v < rest.cols(); ++v)
  {
    const float w = weightOf(Eigen::Vector3f(rest.col(v)));
    if (w > 0.0f)
    {
      tag.vertices.push_back(v);
      tag.weights.push_back(std::min(1.0f, w));
    }
  }
  return tag;
}

float smoothstep(float edge0, float edge1, float x)
{
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// The synthetic head (radii 7.5, 10, 9, facing +z) with a sphincter round the mouth, a sheet on
// the forehead among the linear muscles, and a mirrored pair of sphincters round the eyes last:
// every kind, in an order that interleaves them.
void addOtherKinds(std::vector<model::Muscle>& muscles)
{
  using model::MuscleKind;
  using model::Side;
  using model::SphincterProfile;
  model::Muscle mouth;
  mouth.name = "Orbicularis_Oris";
  mouth.kind = MuscleKind::Sphincter;
  mouth.sphincter = {{0, -4.5f, 8}, {1, 0, 0}, {0, -0.3f, 1}, 2.5f, 1.2f, 1.5f, SphincterProfile::Linear};
  model::Muscle brow;
  brow.name = "Frontalis";
  brow.kind = MuscleKind::Sheet;
  brow.sheet = {{0, 7.7f, 5.8f}, {0, -1, 0.4f}, {0, 0.6f, 1}, 6, 4, 2.5f, 1.5f, 2};
  model::Muscle leftEye;
  leftEye.name = "Left_Orbicularis_Oculi";
  leftEye.side = Side::Left;
  leftEye.mirror = "Right_Orbicularis_Oculi";
  leftEye.kind = MuscleKind::Sphincter;
  leftEye.sphincter = {{2.3f, 1.4f, 8.5f}, {1, 0.1f, 0}, {0.3f, 0.1f, 1}, 1.8f, 1.2f, 1.5f, SphincterProfile::Cosine};
  model::Muscle rightEye = leftEye;
  rightEye.name = "Right_Orbicularis_Oculi";
  rightEye.side = Side::Right;
  rightEye.mirror = leftEye.name;
  rightEye.sphincter.centre.x() = -2.3f;
  rightEye.sphincter.axis.x() = -1;
  rightEye.sphincter.normal.x() = -0.3f;
  muscles.insert(muscles.begin() + 1, mouth);
  muscles.insert(muscles.begin() + 4, brow);
  muscles.push_back(leftEye);
  muscles.push_back(rightEye);
}

} // namespace

model::TriangleMesh makeEllipsoid(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii, int rings, int segments)
{
  // Vertices are numbered tile by tile, as a mesh optimised for locality would be; triangles
  // follow the same tiles.
  constexpr int tile = 16;
  const int n = 2 + rings * segments;
  const std::vector<int> index = model::tiledGridNumbering(rings, segments, tile, 1);
  const auto ring = [&](int r, int s) { return index[static_cast<size_t>(r * segments + (s % segments))]; };
  Eigen::Matrix3Xf p(3, n);
  p.col(0) = centre + Eigen::Vector3f(0, radii.y(), 0);
  for (int r = 0; r < rings; ++r)
  {
    const float lat = pi / 2 - pi * static_cast<float>(r + 1) / static_cast<float>(rings + 1);
    for (int s = 0; s < segments; ++s)
    {
      const float lon = 2 * pi * static_cast<float>(s) / static_cast<float>(segments);
      p.col(ring(r, s)) = centre + Eigen::Vector3f(radii.x() * std::cos(lat) * std::sin(lon), radii.y() * std::sin(lat),
                                                   radii.z() * std::cos(lat) * std::cos(lon));
    }
  }
  p.col(n - 1) = centre - Eigen::Vector3f(0, radii.y(), 0);
  std::vector<int> idx;
  for (int s = 0; s < segments; ++s)
  {
    idx.insert(idx.end(), {0, ring(0, s), ring(0, s + 1)});
  }
  for (int tr = 0; tr + 1 < rings; tr += tile)
  {
    for (int ts = 0; ts < segments; ts += tile)
    {
      for (int r = tr; r < std::min(rings - 1, tr + tile); ++r)
      {
        for (int s = ts; s < std::min(segments, ts + tile); ++s)
        {
          idx.insert(idx.end(), {ring(r, s), ring(r + 1, s), ring(r + 1, s + 1)});
          idx.insert(idx.end(), {ring(r, s), ring(r + 1, s + 1), ring(r, s + 1)});
        }
      }
    }
  }
  for (int s = 0; s < segments; ++s)
  {
    idx.insert(idx.end(), {n - 1, ring(rings - 1, s + 1), ring(rings - 1, s)});
  }
  Eigen::Matrix3Xi t = Eigen::Map<Eigen::Matrix3Xi>(idx.data(), 3, static_cast<Eigen::Index>(idx.size() / 3));
  return model::TriangleMesh(std::move(p), std::move(t));
}

model::Face makeSyntheticFace(const SyntheticFaceOptions& options)
{
  model::Face face;
  // rings * segments ~ target, with segments ~ 2 * rings.
  const int rings = std::max(3, static_cast<int>(std::sqrt(options.targetVertices / 2.0)));
  const int segments = std::max(6, options.targetVertices / rings);
  face.mesh = makeEllipsoid(Eigen::Vector3f::Zero(), headRadii, rings, segments);

  for (int pair = 0; pair < options.musclePairs; ++pair)
  {
    // Beyond Waters' nine, extra pairs are spread deterministically over the face.
    const MuscleSpec& base = watersLayout[pair % 9];
    const float shift = static_cast<float>(pair / 9) * 5.0f;
    for (const model::Side side : {model::Side::Left, model::Side::Right})
    {
      const float sign = side == model::Side::Left ? 1.0f : -1.0f;
      model::LinearMuscle m;
      // Built with append: GCC 12 warns falsely (-Wrestrict, bug 105329) on chained "+".
      std::string stem(base.name);
      if (pair >= 9)
      {
        stem.append("_").append(std::to_string(pair / 9));
      }
      m.name = std::string(side == model::Side::Left ? "Left_" : "Right_").append(stem);
      m.mirror = std::string(side == model::Side::Left ? "Right_" : "Left_").append(stem);
      m.side = side;
      m.head = surface(sign * (base.headLon + shift), base.headLat - shift);
      m.tail = surface(sign * (base.tailLon + shift), base.tailLat - shift, 0.92f);
      m.falloffStart = base.start;
      m.falloffEnd = base.end;
      m.zoneDegrees = base.zone;
      face.rig.muscles.push_back(std::move(m));
    }
  }
  if (options.mixedKinds && face.rig.muscles.size() >= 4)
  {
    addOtherKinds(face.rig.muscles);
  }

  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  face.tags.set(weightedTag(rest, model::tagnames::jaw, [](const Eigen::Vector3f& p) {
    return p.z() > 0.0f ? smoothstep(-3.0f, -5.0f, p.y()) * smoothstep(0.0f, 3.0f, p.z()) : 0.0f;
  }));
  face.rig.jaw = {Eigen::Vector3f(0, -1.0f, -2.0f), Eigen::Vector3f::UnitX(), model::tagnames::jaw};

  const Eigen::Vector3f leftEye = surface(18, 8, 0.82f);
  const Eigen::Vector3f rightEye(-leftEye.x(), leftEye.y(), leftEye.z());
  face.rig.leftEyeCentre = leftEye;
  face.rig.rightEyeCentre = rightEye;
  const auto lidWeight = [](const Eigen::Vector3f& eye) {
    return [eye](const Eigen::Vector3f& p) {
      const float d = (p - eye).norm();
      return p.y() > eye.y() && p.z() > eye.z() ? smoothstep(2.6f, 1.6f, d) : 0.0f;
    };
  };
  face.tags.set(weightedTag(rest, model::tagnames::leftEyelid, lidWeight(leftEye)));
  face.tags.set(weightedTag(rest, model::tagnames::rightEyelid, lidWeight(rightEye)));
  face.rig.leftEyelid = {leftEye, Eigen::Vector3f::UnitX(), model::tagnames::leftEyelid};
  face.rig.rightEyelid = {rightEye, Eigen::Vector3f::UnitX(), model::tagnames::rightEyelid};

  const int e = options.eyeSegments;
  face.leftEye = makeEllipsoid(leftEye, Eigen::Vector3f::Constant(1.2f), e / 2, e);
  face.rightEye = makeEllipsoid(rightEye, Eigen::Vector3f::Constant(1.2f), e / 2, e);
  face.rig.neckPivot = Eigen::Vector3f(0, -8.0f, -1.0f);
  return face;
}

model::Document makeSyntheticDocument(const SyntheticFaceOptions& options)
{
  model::Document doc;
  doc.face = makeSyntheticFace(options);
  model::Expression smile;
  smile.name = "Smile";
  smile.description = "Both zygomatic majors";
  smile.tags = {"positive"};
  smile.values = {{"Left_Zygomatic_Major", 1.1f}, {"Right_Zygomatic_Major", 1.0f}, {"jaw", 3.0f}};
  doc.library.add(smile);
  model::Expression frown;
  frown.name = "Frown";
  frown.values = {{"Left_Angular_Depressor", 0.7f},
                  {"Right_Angular_Depressor", 0.6f},
                  {"Left_Lateral_Corigator", 1.4f},
                  {"Right_Lateral_Corigator", 1.3f}};
  doc.library.add(frown);
  model::Expression sneer;
  sneer.name = "Sneer left";
  sneer.values = {{"Left_Labi_Nasi", 1.5f}, {"head_y", 10.0f}, {"left_eye_y", -5.0f}};
  doc.library.add(sneer);

  model::Clip talk;
  talk.name = "Talk";
  talk.fps = 24;
  model::Curve jaw;
  jaw.insertKey({0.0, 0.0, model::Interpolation::Bezier, model::HandleType::AutoClamped, 0, 0});
  jaw.insertKey({0.25, 12.0, model::Interpolation::Bezier, model::HandleType::AutoClamped, 0, 0});
  jaw.insertKey({0.5, 2.0, model::Interpolation::Linear, model::HandleType::AutoClamped, 0, 0});
  jaw.insertKey({1.0, 0.0, model::Interpolation::Constant, model::HandleType::AutoClamped, 0, 0});
  talk.curves["jaw"] = jaw;
  doc.clips.push_back(talk);
  return doc;
}

} // namespace mien::testing
