#include "model/generator/WrinkleLines.h"

#include "model/base/Smoothstep.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <functional>
#include <string>

namespace mien::model::detail
{
namespace
{

// A groove's share at the point q (mm, the face's x and y) from a straight line a..b: a Gaussian
// of the distance to it (width `sigma`), tapering in over the first and last quarter of its length.
float alongSegment(const Eigen::Vector2f& q, const Eigen::Vector2f& a, const Eigen::Vector2f& b, float sigma)
{
  const Eigen::Vector2f line = b - a;
  const float t = (q - a).dot(line) / line.squaredNorm();
  const float taper = smoothstep(0.0f, 0.25f, t) * smoothstep(1.0f, 0.75f, t);
  if (taper <= 0.0f)
  {
    return 0.0f;
  }
  const float d = (q - a - std::clamp(t, 0.0f, 1.0f) * line).norm();
  return taper * std::exp(-d * d / (sigma * sigma));
}

// One wrinkle of a muscle pair's side: its depth (mm a unit of contraction) at a point of that
// side, x measured towards the side (|x|), y up, at size 1.
using DepthField = std::function<float(float ax, float y)>;

struct WrinkleSpot
{
  const char* name;   // the wrinkle's, after "Left_"/"Right_"
  const char* muscle; // the pair's, after "Left_"/"Right_"
  DepthField depth;
};

std::vector<WrinkleSpot> wrinkleSpots(const HeadBuilder& h)
{
  const HeadParameters& p = h.p_;
  const float eye = h.eyeX_;
  const float outer = h.eyeX_ + h.eyeHalfWidth_; // the eye's outer corner, at y = 0
  const float corner = h.mouthHalfWidth_;
  const float mouth = h.mouthY_;
  // The forehead's lines: four across it, arching over each brow and a little wavy, the second
  // longest (the frontalis's lift carries them up, the upper ones least). Each frontalis belly
  // folds the part it lifts: the partition of unity of three bumps at the bellies' places, so that
  // a brow raise with all three draws whole lines and the inner bellies alone (sadness, fear) the
  // middle of the lines.
  const auto foreheadLines = [](float ax, float y) {
    float lines = 0.0f;
    constexpr std::array<float, 4> heights{24.0f, 31.0f, 38.5f, 46.0f};
    constexpr std::array<float, 4> reach{40.0f, 47.0f, 45.0f, 34.0f};
    for (size_t k = 0; k < heights.size(); ++k)
    {
      const float centre = heights[k] + 2.5f * std::exp(-(ax - 24.0f) * (ax - 24.0f) / 256.0f) +
                           0.5f * std::sin(ax / 7.0f + 1.7f * static_cast<float>(k));
      const float d = y - centre;
      lines += smoothstep(reach[k], reach[k] - 10.0f, ax) * std::exp(-d * d / 3.2f);
    }
    return -0.55f * lines * smoothstep(hairlineY(0.0f) - 6.0f, hairlineY(0.0f) - 12.0f, y);
  };
  const auto belly = [](float ax, float at) { return std::exp(-(ax - at) * (ax - at) / 150.0f); };
  const auto bellyShare = [belly](float ax, float at) {
    return belly(ax, at) / (belly(ax, 7.0f) + belly(ax, 28.0f) + belly(ax, 44.0f));
  };
  return {
    {"Forehead_Lines_Inner", "Frontalis_Inner",
     [=](float ax, float y) { return bellyShare(ax, 7.0f) * foreheadLines(ax, y); }},
    {"Forehead_Lines_Middle", "Frontalis_Major",
     [=](float ax, float y) { return bellyShare(ax, 28.0f) * foreheadLines(ax, y); }},
    {"Forehead_Lines_Outer", "Frontalis_Outer",
     [=](float ax, float y) { return bellyShare(ax, 44.0f) * foreheadLines(ax, y); }},
    // Between the brows (the "elevens"): a vertical groove each side of the midline, spreading a
    // little upwards, where the corrugator gathers the skin.
    {"Glabellar_Line", "Lateral_Corrugator",
     [](float ax, float y) {
       return -1.0f * alongSegment({ax, y}, {4.0f, 3.0f}, {6.5f, 27.0f}, 1.8f);
     }},
    // Across the nose's root, where the procerus draws the glabella down.
    {"Nasal_Root_Line", "Procerus",
     [eye](float ax, float y) {
       return -0.6f * alongSegment({ax, y}, {-0.3f * eye, 4.5f}, {0.3f * eye, 4.5f}, 1.5f);
     }},
    // The nose wrinkled (AU9): two oblique lines down the side of the bridge.
    {"Nose_Lines", "Inner_Labii_Nasi",
     [](float ax, float y) {
       return -0.8f * (alongSegment({ax, y}, {3.0f, -4.0f}, {11.0f, -11.0f}, 1.3f) +
                       alongSegment({ax, y}, {4.0f, -10.0f}, {12.0f, -17.0f}, 1.3f));
     }},
    // The crow's feet: four lines fanning out from beyond the eye's outer corner.
    {"Crows_Feet", "Orbicularis_Oculi",
     [outer](float ax, float y) {
       float lines = 0.0f;
       for (const float degrees : {-32.0f, -10.0f, 10.0f, 28.0f})
       {
         const float a = degrees * 3.14159265f / 180.0f;
         const Eigen::Vector2f dir(std::cos(a), std::sin(a));
         const Eigen::Vector2f from = Eigen::Vector2f(outer, 0.0f) + 5.0f * dir;
         lines += alongSegment({ax, y}, from, from + 12.0f * dir, 1.3f);
       }
       return -2.2f * lines;
     }},
    // The nasolabial fold the smile deepens: the groove from above the nose's wing down and out to
    // beside the mouth's corner (the line the older face's fold takes, HeadShape), and the cheek
    // pushed up full over it.
    {"Nasolabial_Fold", "Zygomatic_Major",
     [&p, corner, mouth](float ax, float y) {
       const Eigen::Vector2f from(19.0f * p.noseWidth, -50.0f * p.noseLength + 9.0f);
       const Eigen::Vector2f to(corner + 10.0f, mouth - 10.0f);
       const Eigen::Vector2f line = to - from;
       const Eigen::Vector2f q(ax, y);
       const float along = (q - from).dot(line) / line.squaredNorm();
       if (along <= 0.0f || along >= 1.0f)
       {
         return 0.0f;
       }
       const Eigen::Vector2f cheekSide = Eigen::Vector2f(-line.y(), line.x()).normalized(); // out and up
       const float across = (q - from - along * line).dot(cheekSide);
       const float fade = std::sin(3.14159265f * along);
       return fade *
              (-1.6f * std::exp(-across * across / 6.0f) + 1.1f * std::exp(-(across - 5.5f) * (across - 5.5f) / 12.0f));
     }},
  };
}

} // namespace

void drawWrinkleLines(const HeadBuilder& h, int skinVertices, Face& face)
{
  const float k = h.p_.size;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  for (const WrinkleSpot& spot : wrinkleSpots(h))
  {
    for (const float side : {1.0f, -1.0f})
    {
      const std::string prefix = side > 0 ? "Left_" : "Right_";
      Wrinkle w;
      w.name = prefix + spot.name;
      w.muscle = prefix + spot.muscle;
      if (face.rig.findMuscle(w.muscle) < 0)
      {
        continue;
      }
      for (int v = 0; v < skinVertices; ++v)
      {
        const Eigen::Vector3f u = rest.col(v) / k;
        // The front of the face, and its own side (the midline's lines are halves that meet).
        if (u.z() <= 0.0f || side * u.x() < -6.0f)
        {
          continue;
        }
        // Across the midline the two sides' wrinkles share the one field, smoothly (the shares
        // add up to 1), so a line over it is whole when both sides contract alike; one side alone
        // draws its own half, fading out across the midline.
        const float depth = spot.depth(std::fabs(u.x()), u.y()) * k;
        const float share = smoothstep(-6.0f, 6.0f, side * u.x());
        if (std::fabs(depth * share) >= 0.005f * k)
        {
          w.vertices.push_back(v);
          w.depths.push_back(depth * share);
        }
      }
      if (!w.vertices.empty())
      {
        face.rig.wrinkles.push_back(std::move(w));
      }
    }
  }
}

} // namespace mien::model::detail
