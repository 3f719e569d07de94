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

// The soft edge (Muscle::edgeSoftness) on a cone of 60°: cos Ω = 0.5, so the angular term
// a = 1 - cos α / cos Ω runs from -1 on the axis to 0 at the edge, and softness 0.5 eases it
// over a in (-0.5, 0]: a² (a + 1) (-4). Points at d = 2 (radial factor 1), k = 1, so the vertex
// ends at (1 + a') b: its distance from the tail is 2 (1 + a').
LinearMuscle softMuscle(float softness)
{
  LinearMuscle m = zMuscle();
  m.zoneDegrees = 60;
  m.falloffStart = 5;
  m.falloffEnd = 10;
  m.edgeSoftness = softness;
  return m;
}

Eigen::Vector3f atCosine(float cosAlpha)
{
  return 2.0f * Eigen::Vector3f(std::sqrt(1.0f - cosAlpha * cosAlpha), 0, cosAlpha);
}

TEST(Muscle, ASoftEdgeEasesThePullInFromTheZonesEdge)
{
  // cos α = 0.625: a = 1 - 1.25 = -0.25; eased: 0.0625 × 0.75 × (-4) = -0.1875 -> d = 1.625
  // (Waters' hard edge: -0.25 -> d = 1.5).
  const Eigen::Vector3f p = atCosine(0.625f);
  EXPECT_NEAR(displaced(softMuscle(0.5f), 1.0f, p).norm(), 1.625f, 1e-5f);
  EXPECT_NEAR(displaced(softMuscle(0.0f), 1.0f, p).norm(), 1.5f, 1e-5f);
  // The direction stays the pull towards the tail.
  EXPECT_NEAR(displaced(softMuscle(0.5f), 1.0f, p).normalized().dot(p.normalized()), 1.0f, 1e-6f);
  // cos α = 0.55: a = -0.1, eased 0.01 × 0.9 × (-4) = -0.036 -> d = 1.928 (a tenth of the way in,
  // a third of Waters' pull: the slope at the edge is 0).
  EXPECT_NEAR(displaced(softMuscle(0.5f), 1.0f, atCosine(0.55f)).norm(), 1.928f, 1e-5f);
  // Past the band (cos α = 0.9, a = -0.8) and on the axis (a = -1) the pull is Waters'.
  for (const float c : {0.9f, 1.0f})
  {
    EXPECT_EQ(displaced(softMuscle(0.5f), 1.0f, atCosine(c)), displaced(softMuscle(0.0f), 1.0f, atCosine(c))) << c;
  }
  // At the band's inner end the two meet (a = -0.5: 0.25 × 0.5 × (-4) = -0.5) -> d = 1.
  EXPECT_NEAR(displaced(softMuscle(0.5f), 1.0f, atCosine(0.75f)).norm(), 1.0f, 1e-5f);
  EXPECT_NEAR(displaced(softMuscle(0.5f), 1.0f, atCosine(0.7501f)).norm(),
              displaced(softMuscle(0.0f), 1.0f, atCosine(0.7501f)).norm(), 1e-3f);
}

TEST(Muscle, AWhollySoftZoneKeepsTheAxisPullAndOutsideTheZoneNothingMoves)
{
  // Softness 1: the band is the whole zone, a² (a + 2) (-1): -1 on the axis as Waters'; at
  // cos α = 0.625 (a = -0.25): 0.0625 × 1.75 × (-1) = -0.109375 -> d = 1.78125.
  EXPECT_NEAR(displaced(softMuscle(1.0f), 1.0f, atCosine(1.0f)).norm(), 0.0f, 1e-6f);
  EXPECT_NEAR(displaced(softMuscle(1.0f), 1.0f, atCosine(0.625f)).norm(), 1.78125f, 1e-5f);
  // Negative contraction pushes as much the other way.
  EXPECT_NEAR(displaced(softMuscle(1.0f), -1.0f, atCosine(0.625f)).norm(), 2.21875f, 1e-5f);
  // Outside the cone, and at its very edge, nothing moves; zero contraction moves nothing.
  for (const float c : {0.45f, 0.5f})
  {
    EXPECT_EQ(displaced(softMuscle(1.0f), 1.0f, atCosine(c)), atCosine(c)) << c;
  }
  EXPECT_EQ(displaced(softMuscle(1.0f), 0.0f, atCosine(0.625f)), atCosine(0.625f));
  // A softness out of [0, 1] (only a reader could refuse it) is held to it, never a NaN.
  EXPECT_EQ(displaced(softMuscle(7.0f), 1.0f, atCosine(0.625f)), displaced(softMuscle(1.0f), 1.0f, atCosine(0.625f)));
  EXPECT_EQ(displaced(softMuscle(-1.0f), 1.0f, atCosine(0.625f)), displaced(softMuscle(0.0f), 1.0f, atCosine(0.625f)));
}

// The soft end (Muscle::endSoftness) on zMuscle's axis, k = 1: the angular term is
// A = 1 - 1 / cos 30° = -0.1547005 and the radial one r = cos(π/2 (d - 2) / 4); a vertex at d
// ends at d (1 + A R), R the eased r: r² (2ρ - r) / ρ² where r < ρ, else r.
LinearMuscle softEnded(float softness)
{
  LinearMuscle m = zMuscle();
  m.endSoftness = softness;
  return m;
}

float movedTo(float softness, float contraction, float d)
{
  return displaced(softEnded(softness), contraction, {0, 0, d}).z();
}

TEST(Muscle, ASoftEndEasesTheFalloffToItsEndWithNoKink)
{
  // d = 2 + 4 × 5/6: r = cos(5π/12) = 0.2588190 < ρ = 0.5, R = 0.0669873 × 0.7411810 × 4 =
  // 0.1985988 -> d (1 - 0.0307234) = 5.1694755 (Waters': R = r -> 5.1197896).
  const float d = 2.0f + 4.0f * 5.0f / 6.0f;
  EXPECT_NEAR(movedTo(0.5f, 1.0f, d), 5.1694752f, 2e-5f);
  EXPECT_NEAR(movedTo(0.0f, 1.0f, d), 5.1197896f, 2e-5f);
  // Softness 1 eases the whole band: d = 2 + 4 × 2/3, r = 0.5, R = 0.25 × 1.5 = 0.375 ->
  // d (1 - 0.0580127) = 4.3959408 (Waters': 4.3056989).
  EXPECT_NEAR(movedTo(1.0f, 1.0f, 2.0f + 4.0f * 2.0f / 3.0f), 4.3959408f, 2e-5f);
  EXPECT_NEAR(movedTo(0.0f, 1.0f, 2.0f + 4.0f * 2.0f / 3.0f), 4.3056989f, 2e-5f);
  // Where r is at least ρ, and before the fall-off starts (r = 1), the pull is Waters' bit for bit.
  for (const float at : {1.0f, 2.5f, 4.0f, 2.0f + 4.0f * 2.0f / 3.0f})
  {
    EXPECT_EQ(movedTo(0.5f, 1.0f, at), movedTo(0.0f, 1.0f, at)) << at;
  }
  EXPECT_EQ(movedTo(1.0f, 1.0f, 1.0f), movedTo(0.0f, 1.0f, 1.0f));
  // Near the end the eased pull falls with slope 0: at r = 0.01 it is r (2ρ - r) / ρ² = 3.96% of
  // Waters', which falls to the end with its steepest slope.
  const float nearEnd = 2.0f + 4.0f * (1.0f - 2.0f / std::numbers::pi_v<float> * std::asin(0.01f));
  const float waters = nearEnd - movedTo(0.0f, 1.0f, nearEnd);
  const float eased = nearEnd - movedTo(0.5f, 1.0f, nearEnd);
  EXPECT_NEAR(eased / waters, 0.0396f, 1e-3f);
  // At the end and past it nothing moves; a push (negative contraction) eases the same.
  for (const float at : {6.0f, 6.5f})
  {
    EXPECT_EQ(movedTo(0.5f, 1.0f, at), at) << at;
  }
  EXPECT_NEAR(movedTo(0.5f, -1.0f, d), d + (d - 5.1694752f), 2e-5f);
  // A softness out of [0, 1] (only a reader could refuse it) is held to it, never a NaN.
  EXPECT_EQ(movedTo(3.0f, 1.0f, d), movedTo(1.0f, 1.0f, d));
  EXPECT_EQ(movedTo(-1.0f, 1.0f, d), movedTo(0.0f, 1.0f, d));
}

// The soft tail (Muscle::tailSoftness) on zMuscle's axis, k = 1, softness 0.5 of its length 10:
// closer to the tail than 5 the radial term is multiplied by q² (3 - 2q), q = d / 5.
float tailEased(float softness, float d)
{
  LinearMuscle m = zMuscle();
  m.tailSoftness = softness;
  return displaced(m, 1.0f, {0, 0, d}).z();
}

TEST(Muscle, ASoftTailEasesThePullInFromTheTail)
{
  // d = 1 (before the fall-off starts, R = 1): q = 0.2, ease 0.04 × 2.6 = 0.104 -> 1 - 0.1547005 ×
  // 0.104 = 0.9839111 (Waters': 0.8452995).
  EXPECT_NEAR(tailEased(0.5f, 1.0f), 0.9839111f, 1e-6f);
  EXPECT_NEAR(tailEased(0.0f, 1.0f), 0.8452995f, 1e-6f);
  // d = 2.5: R = cos(π/16) = 0.9807853, q = 0.5, ease 0.5 -> 2.5 (1 - 0.1547005 × 0.4903926) =
  // 2.3103400 (Waters': 2.1206800).
  EXPECT_NEAR(tailEased(0.5f, 2.5f), 2.3103400f, 1e-5f);
  EXPECT_NEAR(tailEased(0.0f, 2.5f), 2.1206800f, 1e-5f);
  // From half the length on, and at the tail itself, the pull is Waters' bit for bit.
  for (const float d : {0.0f, 5.0f, 5.5f})
  {
    EXPECT_EQ(tailEased(0.5f, d), tailEased(0.0f, d)) << d;
  }
  // A softness out of [0, 1] is held to it, never a NaN.
  EXPECT_EQ(tailEased(4.0f, 2.5f), tailEased(1.0f, 2.5f));
  EXPECT_EQ(tailEased(-2.0f, 2.5f), tailEased(0.0f, 2.5f));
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
