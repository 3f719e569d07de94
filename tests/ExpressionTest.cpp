// Compound expressions and the library: values by name, blend, mirror, and library edits.

#include "model/animation/Expression.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

namespace mien::model
{
namespace
{

PrimitiveSet syntheticPrimitives()
{
  static const Face face = testing::makeSyntheticFace({.targetVertices = 200});
  return PrimitiveSet(face.rig);
}

TEST(Expression, ValuesByNameSurviveReorderingAndUnknownNamesAreReported)
{
  const PrimitiveSet set = syntheticPrimitives();
  Expression e;
  e.name = "Test";
  e.values = {{"jaw", 12.0f}, {"Right_Zygomatic_Major", 0.7f}, {"Ghost_Muscle", 1.0f}};
  std::vector<std::string> unknown;
  const PrimitiveValues values = toValues(e, set, &unknown);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("jaw"))], 12.0f);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("Right_Zygomatic_Major"))], 0.7f);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("Left_Zygomatic_Major"))], 0.0f);
  EXPECT_EQ(unknown, std::vector<std::string>{"Ghost_Muscle"});

  const Expression back = fromValues("Back", values, set);
  EXPECT_EQ(back.values.size(), 2u); // only what differs from the defaults
  EXPECT_FLOAT_EQ(back.values.at("jaw"), 12.0f);
}

TEST(Expression, ValuesBeyondTheUsualRangeAreKept)
{
  const PrimitiveSet set = syntheticPrimitives();
  Expression e;
  e.values = {{"Left_Frontalis_Outer", 2.6f}, {"jaw", -5.0f}};
  const PrimitiveValues values = toValues(e, set);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("Left_Frontalis_Outer"))], 2.6f);
  EXPECT_FLOAT_EQ(values[static_cast<size_t>(*set.find("jaw"))], -5.0f);
}

TEST(Expression, BlendIsAWeightedSumTimesIntensity)
{
  Expression a;
  a.values = {{"jaw", 10.0f}, {"Left_Zygomatic_Major", 1.0f}};
  Expression b;
  b.values = {{"jaw", 20.0f}, {"Right_Zygomatic_Major", 0.5f}};
  const Expression mix = blend("Mix", {{&a, 0.25f}, {&b, 0.75f}}, 0.5f);
  EXPECT_EQ(mix.name, "Mix");
  EXPECT_FLOAT_EQ(mix.values.at("jaw"), 0.5f * (2.5f + 15.0f));
  EXPECT_FLOAT_EQ(mix.values.at("Left_Zygomatic_Major"), 0.5f * 0.25f);
  EXPECT_FLOAT_EQ(mix.values.at("Right_Zygomatic_Major"), 0.5f * 0.375f);
}

TEST(Expression, MirrorSwapsSidesByTheRigsPairingAndFlipsYaw)
{
  const PrimitiveSet set = syntheticPrimitives();
  Expression e;
  e.name = "Sneer left";
  e.description = "kept";
  e.values = {{"Left_Labi_Nasi", 1.5f}, {"left_eyelid", 20.0f}, {"left_eye_y", -5.0f}, {"left_eye_x", 3.0f},
              {"head_y", 10.0f},        {"head_x", 4.0f},       {"jaw", 6.0f},         {"Unknown", 2.0f}};
  const Expression m = mirrored(e, set, "Sneer right");
  EXPECT_EQ(m.name, "Sneer right");
  EXPECT_EQ(m.description, "kept");
  const std::map<std::string, float> expected{
    {"Right_Labi_Nasi", 1.5f}, {"right_eyelid", 20.0f}, {"right_eye_y", 5.0f}, {"right_eye_x", 3.0f},
    {"head_y", -10.0f},        {"head_x", 4.0f},        {"jaw", 6.0f},         {"Unknown", 2.0f}};
  EXPECT_EQ(m.values, expected);
  EXPECT_EQ(mirrored(m, set, e.name).values, e.values); // mirroring twice gives the original
}

TEST(ExpressionLibrary, EditsKeepNamesUniqueAndFailWithoutChangingAnything)
{
  ExpressionLibrary library;
  library.add({"Smile", "", {}, {{"jaw", 2.0f}}});
  library.add({"Frown", "", {}, {}});
  const ExpressionLibrary before = library;
  EXPECT_THROW(library.add({"Smile", "", {}, {}}), std::invalid_argument);
  EXPECT_THROW(library.add({"", "", {}, {}}), std::invalid_argument);
  EXPECT_THROW(library.rename("Smile", "Frown"), std::invalid_argument);
  EXPECT_THROW(library.rename("Nope", "X"), std::invalid_argument);
  EXPECT_THROW(library.remove("Nope"), std::invalid_argument);
  EXPECT_EQ(library, before);

  library.rename("Smile", "Grin");
  EXPECT_EQ(library.indexOf("Grin"), 0);
  EXPECT_EQ(library.duplicate("Grin"), "Grin copy");
  EXPECT_EQ(library.duplicate("Grin"), "Grin copy 2");
  EXPECT_EQ(library.indexOf("Grin copy 2"), 1); // a duplicate goes right after its original
  EXPECT_FLOAT_EQ(library.find("Grin copy")->values.at("jaw"), 2.0f);
  library.remove("Grin");
  EXPECT_EQ(library.size(), 3);
  EXPECT_EQ(library.find("Grin"), nullptr);
}

} // namespace
} // namespace mien::model
