// Waters' linear muscle against values worked out by hand.

#include "model/pose/PoseEvaluator.h"
#include "support/TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mien::model
{
namespace
{

constexpr float cos30 = 0.8660254f;

// Tail at the origin, head 10 up the z axis, zone 30°, fall-off from 2 to 6.
LinearMuscle zMuscle()
{
  LinearMuscle m;
  m.name = "Test";
  m.tail = Eigen::Vector3f::Zero();
  m.head = Eigen::Vector3f(0, 0, 10);
  m.zoneDegrees = 30;
  m.falloffStart = 2;
  m.falloffEnd = 6;
  return m;
}

Eigen::Vector3f displaced(const LinearMuscle& m, float k, Eigen::Vector3f p)
{
  MuscleKernel(m, k).displace(p.data());
  return p;
}

TEST(Muscle, OnTheAxisInsideFalloffStartMovesByTheAngleFactorOnly)
{
  // cosα = 1, A = k (1 - 1/cos30) = 0.5 × (1 - 1.1547005) = -0.0773503, R = 1.
  const Eigen::Vector3f p = displaced(zMuscle(), 0.5f, {0, 0, 1});
  EXPECT_FLOAT_EQ(p.x(), 0.0f);
  EXPECT_FLOAT_EQ(p.y(), 0.0f);
  EXPECT_NEAR(p.z(), 1.0f - 0.0773503f, 1e-6f);
}

TEST(Muscle, InsideTheFalloffTheRadialFactorIsACosine)
{
  // d = 4: R = cos(π/2 × (4 - 2)/(6 - 2)) = cos(π/4) = 0.7071068; A·R = -0.0546949; b = (0,0,4).
  const Eigen::Vector3f p = displaced(zMuscle(), 0.5f, {0, 0, 4});
  EXPECT_NEAR(p.z(), 4.0f - 4.0f * 0.0546949f, 1e-5f);
}

TEST(Muscle, JustInsideTheZoneMovesALittleJustOutsideNotAtAll)
{
  const float in = 29.0f * std::numbers::pi_v<float> / 180.0f;
  const Eigen::Vector3f inside(std::sin(in), 0, std::cos(in));
  // A = 0.5 × (1 - cos29°/cos30°) = 0.5 × (1 - 0.8746197/0.8660254) = -0.0049619; R = 1 (d = 1).
  const Eigen::Vector3f moved = displaced(zMuscle(), 0.5f, inside);
  EXPECT_NEAR((moved - inside * (1.0f - 0.0049619f)).norm(), 0.0f, 1e-6f);

  const float out = 31.0f * std::numbers::pi_v<float> / 180.0f;
  const Eigen::Vector3f outside(std::sin(out), 0, std::cos(out));
  EXPECT_EQ(displaced(zMuscle(), 0.5f, outside), outside);
}

TEST(Muscle, BeyondTheFalloffEndBehindTheTailAndAtTheTailNothingMoves)
{
  const LinearMuscle m = zMuscle();
  for (const Eigen::Vector3f& p :
       {Eigen::Vector3f(0, 0, 6.5f), Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(3, 0, 0)})
  {
    EXPECT_EQ(displaced(m, 0.5f, p), p) << p.transpose();
  }
  // At exactly the end, R = cos(π/2) ≈ 0: the vertex may move, but by nothing visible.
  EXPECT_NEAR(displaced(m, 0.5f, {0, 0, 6}).z(), 6.0f, 1e-5f);
}

TEST(Muscle, ScaleMultipliesTheContractionAndZeroMovesNothing)
{
  LinearMuscle scaled = zMuscle();
  scaled.scale = 2.0f;
  EXPECT_EQ(displaced(scaled, 0.25f, {0, 0.3f, 3}), displaced(zMuscle(), 0.5f, {0, 0.3f, 3}));
  const Eigen::Vector3f p(0, 0.3f, 3);
  EXPECT_EQ(displaced(zMuscle(), 0.0f, p), p);
}

TEST(Muscle, ContractionPullsTowardsTheTailAndNegativePushesAway)
{
  EXPECT_LT(displaced(zMuscle(), 1.0f, {0, 0, 3}).z(), 3.0f);
  EXPECT_GT(displaced(zMuscle(), -1.0f, {0, 0, 3}).z(), 3.0f);
}

// Two muscles reaching the same vertex: the second acts on where the first left it.
Face twoMuscleFace(bool swapped)
{
  Face face;
  face.mesh = testing::meshFromPoints({{0.5f, 0, 3}});
  LinearMuscle a = zMuscle();
  a.name = "A";
  LinearMuscle b = zMuscle();
  b.name = "B";
  b.tail = Eigen::Vector3f(1, 0, 0);
  b.head = Eigen::Vector3f(1, 0, 8);
  b.zoneDegrees = 40;
  face.rig.muscles = swapped ? std::vector{b, a} : std::vector{a, b};
  return face;
}

TEST(Muscle, MusclesActInSequenceNotAdditively)
{
  const Face face = twoMuscleFace(false);
  PrimitiveValues values = PrimitiveSet(face.rig).defaults();
  values[0] = 1.5f;
  values[1] = 1.5f;
  PosedFace posed;
  PoseEvaluator(face).evaluate(values, posed);

  const Eigen::Vector3f p0(0.5f, 0, 3);
  const Eigen::Vector3f afterA = displaced(face.rig.muscles[0], 1.5f, p0);
  const Eigen::Vector3f sequential = displaced(face.rig.muscles[1], 1.5f, afterA);
  EXPECT_EQ(Eigen::Vector3f(posed.positions.col(0)), sequential);

  const Eigen::Vector3f additive = p0 + (afterA - p0) + (displaced(face.rig.muscles[1], 1.5f, p0) - p0);
  EXPECT_GT((sequential - additive).norm(), 1e-3f) << "the model would be additive";

  // And so the order of the muscles matters.
  const Face swapped = twoMuscleFace(true);
  PosedFace other;
  PoseEvaluator(swapped).evaluate(values, other);
  EXPECT_GT((Eigen::Vector3f(other.positions.col(0)) - sequential).norm(), 1e-4f);
}

} // namespace
} // namespace mien::model
