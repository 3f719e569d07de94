// The default head's finer skin tones (model/generator/SkinTone.h): dark nostrils, the shade
// round the eyes, the folds shaded in, and the measure of a fold they use.

#include "model/generator/SkinTone.h"
#include "model/generator/DefaultFace.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mien::model
{
namespace
{

// The skin vertex nearest (x, y) seen from the front (the front-most of those within 1.5 mm of
// the nearest), so a point on the nose's underside is the nose's, not the lip's behind it.
Eigen::Vector3f frontColour(const Face& face, float x, float y)
{
  const MeshPart& skin = face.parts.at(0);
  std::vector<char> isSkin(static_cast<size_t>(face.mesh.vertexCount()), 0);
  for (int t : skin.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      isSkin[static_cast<size_t>(face.mesh.triangles()(i, t))] = 1;
    }
  }
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  int best = -1;
  float bestDistance = 4.0f;
  for (int v = 0; v < rest.cols(); ++v)
  {
    const float d = std::hypot(rest(0, v) - x, rest(1, v) - y);
    const bool nearer = d < bestDistance - 0.5f;
    const bool asNearAndInFront = d < bestDistance + 0.5f && best >= 0 && rest(2, v) > rest(2, best) + 2.0f;
    if (isSkin[static_cast<size_t>(v)] != 0 && rest(2, v) > 0 && (nearer || asNearAndInFront))
    {
      best = v;
      bestDistance = std::min(bestDistance, d);
    }
  }
  EXPECT_GE(best, 0) << x << ", " << y;
  return best < 0 ? Eigen::Vector3f::Zero() : Eigen::Vector3f(face.skinColours.col(best));
}

float luminance(const Eigen::Vector3f& c)
{
  return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
}

TEST(SkinTone, NostrilsAreDarkInsideAndTheSkinRoundThemIsNot)
{
  const Document doc = defaultDocument({.triangles = 20000});
  const Face& face = doc.face;
  const Eigen::Vector3f tip = frontColour(face, 0, -40);
  const Eigen::Vector3f forehead = frontColour(face, 0, 38);
  for (float side : {-6.5f, 6.5f})
  {
    const Eigen::Vector3f nostril = frontColour(face, side, -47);
    EXPECT_LT(luminance(nostril), 0.5f * luminance(tip)) << side << ": the nostril is dark inside";
  }
  // Off the nose, the upper lip keeps the skin's light: no smudge (a "moustache").
  for (float x : {-12.0f, 0.0f, 12.0f})
  {
    EXPECT_GT(luminance(frontColour(face, x, -57)), 0.9f * luminance(forehead)) << x;
  }
}

TEST(SkinTone, UnderTheEyesTheSkinIsDarkerAndCoolerThanOnTheCheek)
{
  const Document doc = defaultDocument({.triangles = 20000});
  const Face& face = doc.face;
  for (float side : {-1.0f, 1.0f})
  {
    const Eigen::Vector3f under = frontColour(face, 32 * side, -9);
    const Eigen::Vector3f cheek = frontColour(face, 40 * side, -32);
    EXPECT_LT(luminance(under), luminance(cheek) - 0.02f) << side;
    EXPECT_GT(under.z() / under.x(), cheek.z() / cheek.x() + 0.02f) << side << ": bluer";
  }
}

// A sheet with a groove across it, as a grid of `n` by `n` points over 40 mm: the groove is a
// Gaussian dip 2 mm deep and 2 mm wide along y = 0, the ridge the same raised along y = 12.
TriangleMesh groovedSheet(int n)
{
  Eigen::Matrix3Xf p(3, n * n);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const float x = -20.0f + 40.0f * static_cast<float>(i) / static_cast<float>(n - 1);
      const float y = -20.0f + 40.0f * static_cast<float>(j) / static_cast<float>(n - 1);
      const float z = -2.0f * std::exp(-y * y / 4.0f) + 2.0f * std::exp(-(y - 12) * (y - 12) / 4.0f);
      p.col(j * n + i) = Eigen::Vector3f(x, y, z);
    }
  }
  std::vector<int> t;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const int a = j * n + i;
      t.insert(t.end(), {a, a + 1, a + n + 1, a, a + n + 1, a + n});
    }
  }
  return TriangleMesh(p, Eigen::Map<Eigen::Matrix3Xi>(t.data(), 3, static_cast<Eigen::Index>(t.size() / 3)));
}

TEST(SkinTone, TheCavityIsPositiveInAGrooveNegativeOnARidgeAndHardlyDependsOnTheDensity)
{
  std::vector<float> grooveValues;
  for (int n : {41, 81, 161})
  {
    const TriangleMesh sheet = groovedSheet(n);
    const std::vector<float> cavity = detail::restCavity(sheet, 1.5f);
    const int middle = n / 2;
    const auto at = [&](float y) {
      const int j = static_cast<int>(std::lround((y + 20.0f) / 40.0f * static_cast<float>(n - 1)));
      return cavity[static_cast<size_t>(j * n + middle)];
    };
    EXPECT_GT(at(0), 0.2f) << n << ": in the groove";
    EXPECT_LT(at(12), -0.2f) << n << ": on the ridge";
    EXPECT_NEAR(at(-16), 0.0f, 0.05f) << n << ": flat";
    grooveValues.push_back(at(0));
  }
  const auto [low, high] = std::minmax_element(grooveValues.begin(), grooveValues.end());
  EXPECT_LT(*high, 1.6f * *low) << "about the same at every density";
}

} // namespace
} // namespace mien::model
