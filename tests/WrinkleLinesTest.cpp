// The default head's wrinkles (WrinkleLines.cpp): each where that fold is on a face, both sides
// mirroring each other, on the skin only, driven by the muscle that folds it; in the expressions
// that use those muscles the skin is drawn in along the lines (and nowhere at rest).

#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace mien::model
{
namespace
{

const Wrinkle& wrinkleNamed(const Rig& rig, const std::string& name)
{
  for (const Wrinkle& w : rig.wrinkles)
  {
    if (w.name == name)
    {
      return w;
    }
  }
  throw std::invalid_argument("no wrinkle " + name);
}

// The rest position of the wrinkle's deepest groove point.
Eigen::Vector3f deepest(const Face& face, const Wrinkle& w)
{
  const auto it = std::min_element(w.depths.begin(), w.depths.end());
  return face.mesh.restPositions().col(w.vertices[static_cast<size_t>(it - w.depths.begin())]);
}

TEST(WrinkleLines, EachFoldLiesWhereAFacesDoesAndTheSidesMirror)
{
  const Face face = defaultDocument().face;
  const Rig& rig = face.rig;
  ASSERT_EQ(rig.wrinkles.size(), 16u);
  const MeshPart& skin = face.parts.at(0);
  int skinVertices = 0;
  for (int t : skin.triangles)
  {
    skinVertices = std::max(skinVertices, face.mesh.triangles().col(t).maxCoeff() + 1);
  }
  for (const Wrinkle& w : rig.wrinkles)
  {
    SCOPED_TRACE(w.name);
    EXPECT_GE(rig.findMuscle(w.muscle), 0);
    EXPECT_EQ(w.name.substr(0, w.name.find('_')), w.muscle.substr(0, w.muscle.find('_'))) << "its own side's muscle";
    EXPECT_GT(w.vertices.size(), 10u);
    for (size_t k = 0; k < w.vertices.size(); ++k)
    {
      EXPECT_LT(w.vertices[k], skinVertices) << "on the skin";
      EXPECT_GT(face.mesh.restPositions()(2, w.vertices[k]), 0.0f) << "on the face";
      EXPECT_LT(std::fabs(w.depths[k]), 2.5f);
    }
    // The right side's is the left's mirrored: the same count and the same deepest point, x negated.
    if (w.name.rfind("Left_", 0) == 0)
    {
      const Wrinkle& right = wrinkleNamed(rig, "Right_" + w.name.substr(5));
      EXPECT_EQ(right.vertices.size(), w.vertices.size());
      const Eigen::Vector3f l = deepest(face, w);
      const Eigen::Vector3f r = deepest(face, right);
      EXPECT_LT((Eigen::Vector3f(-r.x(), r.y(), r.z()) - l).norm(), 0.1f);
    }
  }
  // Where each lies (the left side's deepest point, mm; the eye's centre at (32, 0), its outer
  // corner at x = 46, the mouth's corner at (25, -70), the brows over y = 14 to 22, the hairline 63).
  const auto at = [&](const char* name) { return deepest(face, wrinkleNamed(rig, name)); };
  EXPECT_GT(at("Left_Forehead_Lines_Middle").y(), 22.0f);
  EXPECT_LT(at("Left_Forehead_Lines_Middle").y(), 55.0f);
  EXPECT_LT(std::fabs(at("Left_Glabellar_Line").x()), 9.0f);
  EXPECT_GT(at("Left_Glabellar_Line").y(), 3.0f);
  EXPECT_LT(std::fabs(at("Left_Nasal_Root_Line").y() - 4.5f), 2.5f);
  EXPECT_GT(at("Left_Crows_Feet").x(), 48.0f);
  EXPECT_LT(std::fabs(at("Left_Crows_Feet").y()), 10.0f);
  const Eigen::Vector3f fold = at("Left_Nasolabial_Fold");
  EXPECT_GT(fold.x(), 18.0f); // beside the nose's wing ...
  EXPECT_LT(fold.x(), 36.0f); // ... to beside the mouth's corner
  EXPECT_LT(fold.y(), -40.0f);
  EXPECT_GT(fold.y(), -82.0f);
}

// In each expression the lines its muscles fold are drawn in: their deepest points lie deeper
// (along the rest normal) than without the wrinkles, by the contraction times the depth; at rest
// nothing moves.
TEST(WrinkleLines, TheExpressionsDrawInTheLinesTheirMusclesFold)
{
  const Document doc = defaultDocument();
  Face plain = doc.face;
  plain.rig.wrinkles.clear();
  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator withLines(doc.face);
  PoseEvaluator withoutLines(plain);
  const std::map<std::string, std::vector<std::string>> folds{
    {"Happiness", {"Left_Nasolabial_Fold", "Right_Nasolabial_Fold", "Left_Crows_Feet"}},
    {"Surprise", {"Left_Forehead_Lines_Middle", "Right_Forehead_Lines_Inner"}},
    {"Sadness", {"Left_Forehead_Lines_Inner"}},
    {"Anger", {"Left_Glabellar_Line", "Right_Nasal_Root_Line"}},
    {"Disgust", {"Left_Nose_Lines", "Right_Glabellar_Line"}},
    {"Neutral", {}}};
  for (const auto& [expression, lines] : folds)
  {
    SCOPED_TRACE(expression);
    PosedFace a;
    PosedFace b;
    const PrimitiveValues values = toValues(*doc.library.find(expression), set);
    withLines.evaluate(values, a);
    withoutLines.evaluate(values, b);
    for (const std::string& name : lines)
    {
      const Wrinkle& w = wrinkleNamed(doc.face.rig, name);
      const auto it = std::min_element(w.depths.begin(), w.depths.end());
      const int v = w.vertices[static_cast<size_t>(it - w.depths.begin())];
      const float in = (b.positions.col(v) - a.positions.col(v)).dot(doc.face.mesh.restNormals().col(v));
      EXPECT_GT(in, 0.25f) << name << ": drawn in by " << in << " mm";
    }
    if (lines.empty())
    {
      EXPECT_EQ((a.positions - b.positions).cwiseAbs().maxCoeff(), 0.0f) << "nothing folds at rest";
    }
  }
}

} // namespace
} // namespace mien::model
