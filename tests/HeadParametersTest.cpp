// The default head's named parameters: the text users give them in, the character's effect on
// the proportions, and every parameter at each end of its range generating a valid head (no
// self-intersection at rest or in any library expression), as the issue asks.
#include "model/generator/DefaultFace.h"
#include "model/mesh/MeshChecks.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mien::model
{
namespace
{

std::string errorOf(const std::vector<std::string>& items)
{
  try
  {
    parseHeadParameters(items);
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "(no error)";
}

TEST(HeadParameters, AreReadFromNameValueItems)
{
  const HeadParameters p = parseHeadParameters({"age=0.5, build=-1", "Nose_Length=1.1", "triangles=6000"});
  EXPECT_FLOAT_EQ(p.age, 0.5f);
  EXPECT_FLOAT_EQ(p.build, -1.0f);
  EXPECT_FLOAT_EQ(p.noseLength, 1.1f);
  EXPECT_EQ(p.triangles, 6000);
  EXPECT_FLOAT_EQ(p.masculinity, 0.0f);
  EXPECT_EQ(describeHeadParameters(p), "age=0.5, build=-1, nose_length=1.1, triangles=6000");
  EXPECT_EQ(describeHeadParameters(HeadParameters{}), "");
}

TEST(HeadParameters, BadItemsAreRefusedByName)
{
  EXPECT_NE(errorOf({"wisdom=1"}).find("no parameter 'wisdom' (names: age, build, masculinity"), std::string::npos)
    << errorOf({"wisdom=1"});
  EXPECT_NE(errorOf({"age=2"}).find("'age=2': age is from -1 to 1"), std::string::npos) << errorOf({"age=2"});
  EXPECT_NE(errorOf({"face_width=wide"}).find("'wide' is not a number"), std::string::npos);
  EXPECT_NE(errorOf({"age"}).find("expected NAME=VALUE"), std::string::npos);
  EXPECT_NE(errorOf({"age=nan"}).find("is not a number"), std::string::npos);
  EXPECT_NE(errorOf({"triangles=100"}).find("triangles is a whole number from 2000"), std::string::npos);
  EXPECT_NE(errorOf({"triangles=5000.5"}).find("whole number"), std::string::npos);
}

TEST(HeadParameters, TheDefaultCharacterLeavesTheProportionsAlone)
{
  const HeadParameters p = resolvedHeadParameters(HeadParameters{});
  for (const HeadParameterInfo& info : headParameterTable())
  {
    EXPECT_EQ(p.*info.field, HeadParameters{}.*info.field) << info.name;
  }
}

// Distance between two landmarks of a face at rest.
float between(const Face& face, std::string_view a, std::string_view b)
{
  const Landmark* la = face.landmarks.find(a);
  const Landmark* lb = face.landmarks.find(b);
  EXPECT_TRUE(la && lb && la->vertex >= 0 && lb->vertex >= 0) << a << ", " << b;
  if (!la || !lb || la->vertex < 0 || lb->vertex < 0)
  {
    return 0.0f;
  }
  return (face.mesh.restPositions().col(la->vertex) - face.mesh.restPositions().col(lb->vertex)).norm();
}

float landmarkZ(const Face& face, std::string_view name)
{
  const Landmark* l = face.landmarks.find(name);
  EXPECT_TRUE(l && l->vertex >= 0) << name;
  return l && l->vertex >= 0 ? face.mesh.restPositions()(2, l->vertex) : 0.0f;
}

// The skin's half-width at a height (its widest vertex within 3 mm of it).
float halfWidthAt(const Face& face, float y)
{
  float widest = 0;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  for (Eigen::Index v = 0; v < rest.cols(); ++v)
  {
    if (std::fabs(rest(1, v) - y) < 3.0f)
    {
      widest = std::max(widest, std::fabs(rest(0, v)));
    }
  }
  return widest;
}

// Each end of the character moves the face the way faces differ (FACE.md): the older face's lips
// are thinner and its nose longer; the heavier face's jaw is wider; the masculine-typical face's
// brow ridge stands further out over the eyes and its jaw is wider than the feminine-typical one's.
TEST(HeadParameters, TheCharacterShapesTheFaceAsFacesDiffer)
{
  const auto head = [](HeadParameters p) {
    p.triangles = 8000;
    return generateHead(p);
  };
  const Face young = head({.age = -1.0f});
  const Face old = head({.age = 1.0f});
  // The lower lip stands out less beyond the chin.
  const auto lowerLip = [](const Face& f) { return landmarkZ(f, "lower_lip_outer") - landmarkZ(f, "chin"); };
  EXPECT_LT(lowerLip(old), lowerLip(young) - 1.0f);
  EXPECT_GT(between(old, "nasion", "nose_tip"), 1.08f * between(young, "nasion", "nose_tip"));

  const Face lean = head({.build = -1.0f});
  const Face heavy = head({.build = 1.0f});
  EXPECT_GT(between(heavy, "left_jaw_angle", "right_jaw_angle"),
            1.1f * between(lean, "left_jaw_angle", "right_jaw_angle"));
  EXPECT_GT(halfWidthAt(heavy, -22.0f), 1.05f * halfWidthAt(lean, -22.0f));

  const Face feminine = head({.masculinity = -1.0f});
  const Face masculine = head({.masculinity = 1.0f});
  const auto browOverEye = [](const Face& f) {
    return landmarkZ(f, "left_brow_middle") - landmarkZ(f, "left_upper_lid");
  };
  EXPECT_GT(browOverEye(masculine), browOverEye(feminine) + 1.0f);
  EXPECT_GT(between(masculine, "left_jaw_angle", "right_jaw_angle"),
            1.1f * between(feminine, "left_jaw_angle", "right_jaw_angle"));
  EXPECT_GT(between(masculine, "subnasale", "menton"), 1.08f * between(feminine, "subnasale", "menton"));
}

// One end of one parameter: its name and value.
struct Extreme
{
  const HeadParameterInfo* info;
  bool high;
};

std::vector<Extreme> extremes()
{
  std::vector<Extreme> out;
  for (const HeadParameterInfo& info : headParameterTable())
  {
    out.push_back({&info, false});
    out.push_back({&info, true});
  }
  return out;
}

class HeadAtAnExtreme : public testing::TestWithParam<Extreme>
{
};

// At the default resolution (coarser heads are not held to this: see
// HeadGenerator.NoSelfIntersectionsAtRestOrInAnyLibraryExpression).
TEST_P(HeadAtAnExtreme, IsFreeOfSelfIntersectionsAtRestAndInEveryExpression)
{
  const Extreme& e = GetParam();
  HeadParameters p;
  p.*e.info->field = e.high ? e.info->high : e.info->low;
  const Document doc = defaultDocument(p);
  // The parameter does something: some landmark moved by a millimetre or more.
  const Face reference = generateHead({});
  float moved = 0;
  for (const Landmark& l : doc.face.landmarks.list())
  {
    const Landmark* r = reference.landmarks.find(l.name);
    if (r && r->vertex >= 0 && l.vertex >= 0)
    {
      moved = std::max(
        moved, (doc.face.mesh.restPositions().col(l.vertex) - reference.mesh.restPositions().col(r->vertex)).norm());
    }
  }
  // Or, for what the landmarks do not follow (the hair's length), the mesh changed; an extreme that
  // is the default head's own value (hair_length 0) is the default head.
  const bool isDefault = p.*e.info->field == HeadParameters{}.*e.info->field;
  if (!isDefault && moved <= 1.0f)
  {
    EXPECT_NE(doc.face.mesh.vertexCount(), reference.mesh.vertexCount()) << "the parameter changes nothing";
  }

  const auto rest = selfIntersections(doc.face.mesh.restPositions(), doc.face.mesh.triangles());
  EXPECT_TRUE(rest.empty()) << "rest: " << rest.size() << " pairs, first triangles " << rest.front().first << " and "
                            << rest.front().second;
  // Which part a triangle is in, for the message.
  const auto partOf = [&](int t) {
    for (const MeshPart& part : doc.face.parts)
    {
      if (std::binary_search(part.triangles.begin(), part.triangles.end(), t))
      {
        return part.name;
      }
    }
    return std::string("skin");
  };
  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator evaluator(doc.face);
  PosedFace posed;
  for (const Expression& expression : doc.library.expressions())
  {
    evaluator.evaluate(toValues(expression, set), posed);
    const auto found = selfIntersections(posed.positions, doc.face.mesh.triangles());
    EXPECT_TRUE(found.empty()) << expression.name << ": " << found.size() << " pairs, first triangles "
                               << found.front().first << " (" << partOf(found.front().first) << ") and "
                               << found.front().second << " (" << partOf(found.front().second) << ") at "
                               << posed.positions.col(doc.face.mesh.triangles()(0, found.front().first)).transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryParameter, HeadAtAnExtreme, testing::ValuesIn(extremes()),
                         [](const testing::TestParamInfo<Extreme>& item) {
                           return std::string(item.param.info->name) + (item.param.high ? "_high" : "_low");
                         });

} // namespace
} // namespace mien::model
