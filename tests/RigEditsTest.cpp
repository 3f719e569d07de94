// Rig edits the workstation makes (mirror, follow partner, rename everywhere, tag painting) and
// the random-mode generator.

#include "model/document/RigEdits.h"
#include "model/animation/RandomExpression.h"
#include "model/generator/DefaultFace.h"
#include "model/rig/MuscleKernels.h"

#include <gtest/gtest.h>

#include <set>

namespace
{

using namespace mien;
using namespace mien::model;

TEST(RigEdits, MirroredNamesSwapSides)
{
  EXPECT_EQ(mirroredMuscleName("Left_Zygomatic_Major", Side::Left), "Right_Zygomatic_Major");
  EXPECT_EQ(mirroredMuscleName("right_brow", Side::Right), "left_brow");
  EXPECT_EQ(mirroredMuscleName("Buccinator", Side::Left), "Right_Buccinator");
}

TEST(RigEdits, MirrorCreatesThePartnerOnceThenUpdatesIt)
{
  Rig rig;
  Muscle m;
  m.name = "Left_Test";
  m.side = Side::Left;
  m.head = {0.3f, 0.1f, 0.9f};
  m.tail = {0.5f, 0.4f, 0.2f};
  m.zoneDegrees = 33;
  rig.muscles.push_back(m);
  const int partner = mirrorMuscle(rig, 0);
  ASSERT_EQ(partner, 1);
  ASSERT_EQ(rig.muscles.size(), 2u);
  EXPECT_EQ(rig.muscles[1].name, "Right_Test");
  EXPECT_EQ(rig.muscles[1].side, Side::Right);
  EXPECT_EQ(rig.muscles[1].head, Eigen::Vector3f(-0.3f, 0.1f, 0.9f));
  EXPECT_EQ(rig.muscles[1].tail, Eigen::Vector3f(-0.5f, 0.4f, 0.2f));
  EXPECT_EQ(rig.muscles[0].mirror, "Right_Test");
  EXPECT_EQ(rig.muscles[1].mirror, "Left_Test");
  rig.muscles[0].head.y() = 0.2f;
  EXPECT_EQ(mirrorMuscle(rig, 0), 1);
  EXPECT_EQ(rig.muscles.size(), 2u) << "the second mirror updates, it does not add";
  EXPECT_FLOAT_EQ(rig.muscles[1].head.y(), 0.2f);
  rig.muscles[0].tail.z() = 0.0f;
  rig.muscles[0].falloffEnd = 0.7f;
  followPartner(rig, 0);
  EXPECT_FLOAT_EQ(rig.muscles[1].tail.z(), 0.0f);
  EXPECT_FLOAT_EQ(rig.muscles[1].falloffEnd, 0.7f);
}

// A left sphincter (orbicularis oculi) and a left sheet (half a frontalis), tilted so that no
// axis of theirs lies in a plane of symmetry.
Muscle leftSphincter()
{
  Muscle m;
  m.name = "Left_Orbicularis_Oculi";
  m.side = Side::Left;
  m.kind = MuscleKind::Sphincter;
  m.sphincter = {{0.3f, 0.4f, 0.8f}, {1, 0.2f, -0.1f}, {0.2f, 0.1f, 1}, 0.25f, 0.15f, 0.2f, SphincterProfile::Cosine};
  return m;
}

Muscle leftSheet()
{
  Muscle m;
  m.name = "Left_Frontalis";
  m.side = Side::Left;
  m.kind = MuscleKind::Sheet;
  m.sheet = {{0.2f, 0.9f, 0.7f}, {0.1f, -1, 0.2f}, {0.3f, 0.2f, 1}, 0.4f, 0.5f, 0.3f, 0.2f, 0.1f};
  return m;
}

Eigen::Vector3f reflected(const Eigen::Vector3f& p)
{
  return {-p.x(), p.y(), p.z()};
}

// Mirroring reflects only the shape of the muscle's kind: the other kinds' shapes are not in the
// project file, so a mirrored muscle must equal itself saved and loaded (it did not while a linear
// muscle's unused sphincter axis turned to -x).
TEST(RigEdits, MirroringReflectsOnlyTheShapeOfTheMusclesKind)
{
  Muscle linear;
  linear.name = "Left_Test";
  linear.side = Side::Left;
  linear.head = {3, 2, 1};
  linear.tail = {4, 1, 0};
  const Muscle partner = mirroredMuscle(linear);
  EXPECT_EQ(partner.head, Eigen::Vector3f(-3, 2, 1));
  EXPECT_EQ(partner.sphincter, SphincterShape{});
  EXPECT_EQ(partner.sheet, SheetShape{});
  for (const Muscle& m : {leftSphincter(), leftSheet()})
  {
    const Muscle p = mirroredMuscle(m);
    EXPECT_EQ(p.head, m.head);
    EXPECT_EQ(p.tail, m.tail);
    if (m.kind == MuscleKind::Sphincter)
    {
      EXPECT_EQ(p.sheet, m.sheet);
    }
    else
    {
      EXPECT_EQ(p.sphincter, m.sphincter);
    }
  }
}

// The mirrored muscle moves the mirrored skin to the mirrored place, bit for bit: a grid of
// points over each shape, some moved and some not.
TEST(RigEdits, MirroredSphinctersAndSheetsMoveTheMirroredSkinExactly)
{
  for (const Muscle& muscle : {leftSphincter(), leftSheet()})
  {
    const Muscle partner = mirroredMuscle(muscle);
    EXPECT_EQ(partner.kind, muscle.kind);
    EXPECT_EQ(partner.side, Side::Right);
    EXPECT_EQ(partner.name, muscle.kind == MuscleKind::Sphincter ? "Right_Orbicularis_Oculi" : "Right_Frontalis");
    const AnyMuscleKernel kernel = muscleKernel(muscle, 0.8f);
    const AnyMuscleKernel mirrored = muscleKernel(partner, 0.8f);
    int movedCount = 0;
    for (float x = 0.0f; x <= 0.6f; x += 0.05f)
    {
      for (float y = 0.2f; y <= 1.2f; y += 0.05f)
      {
        for (const float z : {0.6f, 0.75f, 0.8f, 0.9f})
        {
          Eigen::Vector3f p(x, y, z);
          Eigen::Vector3f q = reflected(p);
          const bool moved = displace(kernel, p.data());
          EXPECT_EQ(displace(mirrored, q.data()), moved);
          EXPECT_EQ(q, reflected(p)) << muscleKindName(muscle.kind) << " at " << x << ", " << y << ", " << z;
          movedCount += moved ? 1 : 0;
        }
      }
    }
    EXPECT_GT(movedCount, 20) << muscleKindName(muscle.kind) << ": the grid must reach into the shape";
  }
}

TEST(RigEdits, MirrorAndFollowCarryTheKindAndTheReflectedShape)
{
  Rig rig;
  rig.muscles = {leftSphincter(), leftSheet()};
  ASSERT_EQ(mirrorMuscle(rig, 0), 2);
  ASSERT_EQ(mirrorMuscle(rig, 1), 3);
  const Muscle& oculi = rig.muscles[2];
  EXPECT_EQ(oculi.kind, MuscleKind::Sphincter);
  EXPECT_EQ(oculi.sphincter.centre, Eigen::Vector3f(-0.3f, 0.4f, 0.8f));
  EXPECT_EQ(oculi.sphincter.axis, Eigen::Vector3f(-1, 0.2f, -0.1f));
  EXPECT_EQ(oculi.sphincter.normal, Eigen::Vector3f(-0.2f, 0.1f, 1));
  EXPECT_EQ(oculi.sphincter.semiAxisX, 0.25f);
  EXPECT_EQ(oculi.sphincter.profile, SphincterProfile::Cosine);
  EXPECT_EQ(rig.muscles[3].sheet.origin, Eigen::Vector3f(-0.2f, 0.9f, 0.7f));
  EXPECT_EQ(rig.muscles[3].sheet.fibre, Eigen::Vector3f(-0.1f, -1, 0.2f));
  EXPECT_EQ(rig.muscles[3].sheet.falloffAcross, 0.1f);

  rig.muscles[1].sheet.width = 0.6f;
  rig.muscles[1].sheet.origin.x() = 0.25f;
  followPartner(rig, 1);
  EXPECT_EQ(rig.muscles[3].sheet.width, 0.6f);
  EXPECT_EQ(rig.muscles[3].sheet.origin.x(), -0.25f);
  EXPECT_EQ(rig.muscles[3].name, "Right_Frontalis");
  EXPECT_EQ(rig.muscles[3].mirror, "Left_Frontalis");
  EXPECT_EQ(rig.muscles[3].side, Side::Right);
}

TEST(RigEdits, RenameReachesExpressionsCurvesAndPose)
{
  ExpressionLibrary library;
  library.add(Expression{"Smile", {}, {}, {{"A", 1.0f}, {"B", 0.5f}}});
  std::vector<Clip> clips{Clip{"Talk", 30.0, {{"A", Curve{}}}}};
  Expression pose{"", {}, {}, {{"A", 0.25f}}};
  renameReferences("A", "C", library, clips, pose);
  EXPECT_EQ(library.find("Smile")->values.count("A"), 0u);
  EXPECT_FLOAT_EQ(library.find("Smile")->values.at("C"), 1.0f);
  EXPECT_EQ(clips[0].curves.count("C"), 1u);
  EXPECT_FLOAT_EQ(pose.values.at("C"), 0.25f);
  // A name already used somewhere is refused and nothing changes.
  const ExpressionLibrary before = library;
  EXPECT_THROW(renameReferences("C", "B", library, clips, pose), std::invalid_argument);
  EXPECT_EQ(library, before);
  EXPECT_EQ(clips[0].curves.count("C"), 1u);
}

TEST(RigEdits, PaintingRaisesAndErasingLowersWeights)
{
  TagSet tags;
  paintTag(tags, "cheek", {1, 2, 3}, {1.0f, 0.5f, 0.0f}, false);
  const Tag* cheek = tags.find("cheek");
  ASSERT_NE(cheek, nullptr);
  EXPECT_EQ(cheek->vertices, (std::vector<int>{1, 2}));
  EXPECT_FLOAT_EQ(cheek->weights[1], 0.5f);
  paintTag(tags, "cheek", {2}, {0.5f}, false);
  EXPECT_FLOAT_EQ(tags.find("cheek")->weights[1], 0.75f) << "rises towards 1 by the strength";
  paintTag(tags, "cheek", {1}, {1.0f}, true);
  EXPECT_EQ(tags.find("cheek")->vertices, (std::vector<int>{2})) << "erased to 0 leaves the tag";
  // Smoothing pulls a lone weight towards its untagged neighbours.
  std::vector<std::vector<int>> neighbours(4);
  neighbours[2] = {1, 3};
  smoothTag(tags, "cheek", neighbours);
  EXPECT_NEAR(tags.find("cheek")->weights[0], 0.25f, 1e-6);
}

TEST(RandomExpression, SeededPlausibleAndInRange)
{
  const Document document = defaultDocument();
  const PrimitiveSet primitives = document.buildPrimitives();
  // The most muscles any two of the library's expressions use between them.
  int mostInTwo = 0;
  for (const Expression& e : document.library.expressions())
  {
    for (const Expression& f : document.library.expressions())
    {
      std::set<std::string> used;
      for (const Expression* x : {&e, &f})
      {
        for (const auto& [name, value] : x->values)
        {
          const auto i = primitives.find(name);
          if (i && *i < primitives.layout().muscleCount() && value > 0.05f)
          {
            used.insert(name);
          }
        }
      }
      mostInTwo = std::max(mostInTwo, static_cast<int>(used.size()));
    }
  }
  RandomExpressionGenerator a(7);
  RandomExpressionGenerator b(7);
  RandomExpressionGenerator c(8);
  bool differs = false;
  for (int i = 0; i < 50; ++i)
  {
    const Expression ea = a.next(document.library, primitives);
    const Expression eb = b.next(document.library, primitives);
    const Expression ec = c.next(document.library, primitives);
    EXPECT_EQ(ea, eb) << "the same seed gives the same sequence";
    differs = differs || !(ea.values == ec.values);
    const PrimitiveValues v = toValues(ea, primitives);
    int active = 0;
    for (int p = 0; p < primitives.size(); ++p)
    {
      const PrimitiveInfo& info = primitives[p];
      EXPECT_GE(v[static_cast<size_t>(p)], std::min(info.usualMin, info.usualMax) - 1e-5f) << info.name;
      EXPECT_LE(v[static_cast<size_t>(p)], std::max(info.usualMin, info.usualMax) + 1e-5f) << info.name;
      active += p < primitives.layout().muscleCount() && v[static_cast<size_t>(p)] > 0.05f ? 1 : 0;
    }
    // Plausible: the eyes look the same way.
    EXPECT_FLOAT_EQ(v[static_cast<size_t>(*primitives.find("left_eye_x"))],
                    v[static_cast<size_t>(*primitives.find("right_eye_x"))]);
    // A face is never every muscle at once: no more than the two library expressions it mixes.
    EXPECT_LE(active, mostInTwo);
    EXPECT_LT(active, primitives.layout().muscleCount());
  }
  EXPECT_TRUE(differs);
}

} // namespace
