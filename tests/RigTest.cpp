// Jaw and eyelid tags, eye and head rotations, against values worked out by hand.

#include "model/pose/PoseEvaluator.h"
#include "support/TestMeshes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace mien::model
{
namespace
{

using testing::meshFromPoints;

void expectNear(const Eigen::Vector3f& actual, const Eigen::Vector3f& expected, float tolerance = 1e-5f)
{
  EXPECT_LT((actual - expected).norm(), tolerance)
    << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// Four skin points; a jaw tag over the first three with weights 1, 0.5 and 0; eyelid tags on
// the fourth; an eyeball of three points in front of the left eye centre.
Face smallFace()
{
  Face face;
  face.mesh = meshFromPoints({{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 2, 1}});
  face.tags.set({tagnames::jaw, {0, 1, 2}, {1.0f, 0.5f, 0.0f}});
  face.tags.set({tagnames::leftEyelid, {3}, {1.0f}});
  face.tags.set({tagnames::rightEyelid, {}, {}});
  face.rig.jaw = {Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), tagnames::jaw};
  face.rig.leftEyeCentre = Eigen::Vector3f(1, 2, 0);
  face.rig.leftEyelid = {face.rig.leftEyeCentre, Eigen::Vector3f::UnitX(), tagnames::leftEyelid};
  face.rig.rightEyelid = {Eigen::Vector3f(-1, 2, 0), Eigen::Vector3f::UnitX(), tagnames::rightEyelid};
  face.rig.neckPivot = Eigen::Vector3f(0, -1, 0);
  Eigen::Matrix3Xf eye(3, 3);
  eye << 1, 1.1f, 1, 2, 2, 2.1f, 1, 1, 1;
  face.leftEye = TriangleMesh(eye, Eigen::Matrix3Xi(Eigen::Vector3i(0, 1, 2)));
  return face;
}

PosedFace pose(const Face& face, std::initializer_list<std::pair<const char*, float>> settings)
{
  const PrimitiveSet set(face.rig);
  PrimitiveValues values = set.defaults();
  for (const auto& [name, value] : settings)
  {
    values[static_cast<size_t>(*set.find(name))] = value;
  }
  PosedFace posed;
  PoseEvaluator(face).evaluate(values, posed);
  return posed;
}

TEST(Rig, TwentySevenPrimitivesForWatersEighteenMuscles)
{
  Rig rig;
  for (int i = 0; i < 18; ++i)
  {
    rig.muscles.push_back(
      {"M" + std::to_string(i), {0, 0, 1}, {0, 0, 0}, 0, 1, 45, 1, Side::Centre, "", MuscleKind::Linear, {}, {}});
  }
  const PrimitiveSet set(rig);
  EXPECT_EQ(set.size(), 27);
  EXPECT_EQ(set[0].name, "M0");
  EXPECT_EQ(set[18].name, "jaw");
  EXPECT_EQ(set[26].name, "head_y");
  EXPECT_EQ(set[18].unit, "degrees");
  EXPECT_EQ(set[0].unit, "contraction");
}

TEST(Rig, JawRotatesEachTaggedVertexByItsWeight)
{
  const PosedFace posed = pose(smallFace(), {{"jaw", 90.0f}});
  // About +x by 90°: (0, 0, 1) -> (0, -1, 0). Weight 0.5: 45°, (0, 0, 2) -> (0, -√2, √2).
  expectNear(posed.positions.col(0), {0, -1, 0});
  expectNear(posed.positions.col(1), {0, -std::sqrt(2.0f), std::sqrt(2.0f)});
  expectNear(posed.positions.col(2), {0, 0, 3}, 0.0f + 1e-7f); // weight 0
  expectNear(posed.positions.col(3), {1, 2, 1}, 1e-7f);        // not in the jaw tag
}

TEST(Rig, EyelidRotatesAboutTheEyeCentre)
{
  const PosedFace posed = pose(smallFace(), {{"left_eyelid", 90.0f}});
  // (1, 2, 1) about the centre (1, 2, 0), axis +x, 90°: offset (0, 0, 1) -> (0, -1, 0).
  expectNear(posed.positions.col(3), {1, 1, 0});
  expectNear(posed.positions.col(0), {0, 0, 1}, 1e-7f);
}

TEST(Rig, EyesRotateAboutTheirCentresYThenX)
{
  // left_eye_y 90: about +y, (0, 0, 1) -> (1, 0, 0): the front of the eye turns to +x.
  PosedFace posed = pose(smallFace(), {{"left_eye_y", 90.0f}});
  expectNear(posed.leftEyePositions.col(0), Eigen::Vector3f(1, 2, 0) + Eigen::Vector3f(1, 0, 0));
  // left_eye_x 90: about +x, (0, 0, 1) -> (0, -1, 0): it looks down.
  posed = pose(smallFace(), {{"left_eye_x", 90.0f}});
  expectNear(posed.leftEyePositions.col(0), Eigen::Vector3f(1, 1, 0));
  // The skin does not move with the eye.
  expectNear(posed.positions.col(0), {0, 0, 1}, 1e-7f);
}

TEST(Rig, HeadRotatesEverythingAboutTheNeckLast)
{
  // head_y 90 about the neck pivot (0, -1, 0): (0, 0, 1) -> (1, 0, 0).
  PosedFace posed = pose(smallFace(), {{"head_y", 90.0f}});
  expectNear(posed.positions.col(0), {1, 0, 0});
  expectNear(posed.leftEyePositions.col(0), {1, 2, -1}); // (1, 3, 1) from the pivot -> (1, 3, -1)
  // Last: the jaw opens first (vertex 0 to (0, -1, 0)), then the head turns it: (0, -1, 0) stays.
  posed = pose(smallFace(), {{"jaw", 90.0f}, {"head_x", 90.0f}});
  // jaw: (0, 0, 1) -> (0, -1, 0); head about +x at (0, -1, 0): offset (0, 0, 0) stays.
  expectNear(posed.positions.col(0), {0, -1, 0});
  // vertex 2 (weight 0): (0, 0, 3) offset (0, 1, 3) -> (0, -3, 1) -> (0, -4, 1).
  expectNear(posed.positions.col(2), {0, -4, 1});
}

TEST(Rig, HeadRotationTurnsTheNormalsToo)
{
  const Face face = smallFace();
  const PosedFace rest = pose(face, {});
  const PosedFace turned = pose(face, {{"head_y", 90.0f}});
  const Eigen::Matrix3f r =
    Eigen::AngleAxisf(std::numbers::pi_v<float> / 2, Eigen::Vector3f::UnitY()).toRotationMatrix();
  for (int v = 0; v < face.mesh.vertexCount(); ++v)
  {
    expectNear(turned.normals.col(v), r * rest.normals.col(v));
  }
}

TEST(Rig, MissingTagOrZeroAngleMovesNothing)
{
  Face face = smallFace();
  face.tags.remove(tagnames::jaw);
  const PosedFace posed = pose(face, {{"jaw", 30.0f}});
  EXPECT_EQ(posed.positions, face.mesh.restPositions());
  EXPECT_EQ(pose(smallFace(), {}).positions, smallFace().mesh.restPositions());
}

// The one definition of where each primitive's value sits agrees with the primitives' names, for
// any number of muscles (the evaluation, the renderer and the files all read values through it).
TEST(Rig, ThePrimitiveLayoutAgreesWithThePrimitivesNames)
{
  const std::pair<PrimitiveKind, const char*> fixed[] = {{PrimitiveKind::Jaw, primnames::jaw},
                                                         {PrimitiveKind::LeftEyelid, primnames::leftEyelid},
                                                         {PrimitiveKind::RightEyelid, primnames::rightEyelid},
                                                         {PrimitiveKind::LeftEyeX, primnames::leftEyeX},
                                                         {PrimitiveKind::LeftEyeY, primnames::leftEyeY},
                                                         {PrimitiveKind::RightEyeX, primnames::rightEyeX},
                                                         {PrimitiveKind::RightEyeY, primnames::rightEyeY},
                                                         {PrimitiveKind::HeadX, primnames::headX},
                                                         {PrimitiveKind::HeadY, primnames::headY}};
  constexpr std::array<MuscleKind, 3> allKinds{MuscleKind::Linear, MuscleKind::Sphincter, MuscleKind::Sheet};
  for (const int muscles : {0, 1, 3, 18, 40})
  {
    Rig rig;
    for (int m = 0; m < muscles; ++m)
    {
      Muscle muscle;
      muscle.name = "M" + std::to_string(m);
      muscle.kind = allKinds[static_cast<size_t>(m) % allKinds.size()]; // each kind is one primitive alike
      rig.muscles.push_back(muscle);
    }
    const PrimitiveSet set(rig);
    const PrimitiveLayout& layout = set.layout();
    ASSERT_EQ(layout.size(), set.size()) << muscles << " muscles";
    EXPECT_EQ(layout.muscleCount(), muscles);
    for (int m = 0; m < muscles; ++m)
    {
      EXPECT_EQ(set[layout.ofMuscle(m)].name, rig.muscles[static_cast<size_t>(m)].name);
      EXPECT_EQ(set[layout.ofMuscle(m)].muscle, m);
      EXPECT_EQ(set[layout.ofMuscle(m)].kind, PrimitiveKind::Muscle);
      EXPECT_EQ(set[layout.ofMuscle(m)].unit, "contraction");
      EXPECT_EQ(set[layout.ofMuscle(m)].usualMax,
                rig.muscles[static_cast<size_t>(m)].kind == MuscleKind::Linear ? 2 : 1);
    }
    for (const auto& [kind, name] : fixed)
    {
      EXPECT_EQ(layout.of(kind), *set.find(name)) << name << " with " << muscles << " muscles";
      EXPECT_EQ(set[layout.of(kind)].kind, kind);
      EXPECT_EQ(set.indexOf(kind), layout.of(kind));
    }
  }
}

// The pivots are one list: each names one point of the rig, left and right mirror each other.
TEST(Rig, PivotsNameTheRigsPointsAndMirrorLeftAndRight)
{
  Rig rig;
  for (size_t i = 0; i < allPivots.size(); ++i)
  {
    rig.pivot(allPivots[i]) = Eigen::Vector3f(static_cast<float>(i), 0, 0);
  }
  EXPECT_EQ(rig.jaw.pivot.x(), 0.0f);
  EXPECT_EQ(rig.jaw.axis.x(), 1.0f);
  EXPECT_EQ(rig.leftEyelid.pivot.x(), 2.0f);
  EXPECT_EQ(rig.rightEyelid.pivot.x(), 3.0f);
  EXPECT_EQ(rig.leftEyeCentre.x(), 4.0f);
  EXPECT_EQ(rig.rightEyeCentre.x(), 5.0f);
  EXPECT_EQ(rig.neckPivot.x(), 6.0f);
  EXPECT_EQ(mirroredPivot(Pivot::LeftEyelid), Pivot::RightEyelid);
  EXPECT_EQ(mirroredPivot(Pivot::RightEyeCentre), Pivot::LeftEyeCentre);
  EXPECT_EQ(mirroredPivot(Pivot::JawHinge), Pivot::JawHinge);
  EXPECT_EQ(mirroredPivot(Pivot::Neck), Pivot::Neck);
  EXPECT_FALSE(isPoint(Pivot::JawAxis));
  EXPECT_TRUE(isPoint(Pivot::Neck));
  EXPECT_STREQ(pivotName(Pivot::LeftEyelid), "left eyelid pivot");
}

} // namespace
} // namespace mien::model
