// Expression analysis (model/analysis/ExpressionFit.h): the library's expressions analysed back
// from their poses, shapes posed by values the fit is not told (with noise and a smooth warp), a
// shape the rig cannot make, sparse points, masks, and targets that do not fit the face.
#include "model/analysis/ExpressionFit.h"
#include "model/analysis/RigidDerivatives.h"
#include "model/analysis/SequenceClip.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

namespace
{

using namespace mien::model;

// The default face at a resolution that keeps the suite quick (the benchmark fits the full one).
const Document& smallFace()
{
  static const Document document = [] {
    HeadParameters parameters;
    parameters.triangles = 6000;
    return defaultDocument(parameters);
  }();
  return document;
}

Eigen::Matrix3Xf posedBy(const Face& face, const PrimitiveValues& values)
{
  PosedFace posed;
  PoseEvaluator::evaluateReference(face, values, posed);
  return posed.positions;
}

float sizeOf(const Face& face)
{
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  return (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
}

TEST(ExpressionFit, EveryLibraryExpressionIsAnalysedBackToItsPose)
{
  const Face& face = smallFace().face;
  const PrimitiveSet primitives(face.rig);
  const float size = sizeOf(face);
  for (const Expression& expression : smallFace().library.expressions())
  {
    const PrimitiveValues values = toValues(expression, primitives);
    FitTarget target;
    target.positions = posedBy(face, values);
    const FitResult fit = fitExpression(face, target);
    // The pose matches within a thousandth of the head's size, even where values differ.
    EXPECT_LT(fit.max, 1e-3f * size) << expression.name << ": rms " << fit.rms << ", max " << fit.max;
    // Values, where the points tell them apart: within 2% of the usual range.
    for (int i = 0; i < primitives.size(); ++i)
    {
      const std::string& name = primitives[i].name;
      const bool confused = std::any_of(fit.confusable.begin(), fit.confusable.end(),
                                        [&](const FitConfusion& c) { return c.first == name || c.second == name; });
      const bool unreached = std::find(fit.unreached.begin(), fit.unreached.end(), name) != fit.unreached.end();
      // Where the lids follow the gaze, the eye's pitch is held (unreached) and its lid's value
      // carries the pitch's share.
      float expected = values[static_cast<size_t>(i)];
      for (const auto& [lid, eye] : {std::pair{"left_eyelid", "left_eye_x"}, std::pair{"right_eyelid", "right_eye_x"}})
      {
        if (name == lid)
        {
          expected += face.rig.lidsFollowGaze * values[static_cast<size_t>(*primitives.find(eye))];
        }
      }
      if (!confused && !unreached)
      {
        EXPECT_NEAR(fit.values[static_cast<size_t>(i)], expected,
                    0.02f * (primitives[i].usualMax - primitives[i].usualMin))
          << expression.name << ": " << name;
      }
    }
    if (fit.targetRms > 0)
    {
      EXPECT_GT(fit.explained, 0.999f) << expression.name;
    }
    const Eigen::Matrix3Xf again = posedBy(face, fit.values);
    EXPECT_LT((again - target.positions).colwise().norm().maxCoeff(), 1e-3f * size) << expression.name;
  }
}

TEST(ExpressionFit, ValuesTheFitIsNotToldAreFoundWhereTheyAreIdentifiable)
{
  const Face& face = smallFace().face;
  const PrimitiveSet primitives(face.rig);
  PrimitiveValues values = primitives.defaults();
  const auto set = [&](const char* name, float value) { values[static_cast<size_t>(*primitives.find(name))] = value; };
  set("Left_Zygomatic_Major", 0.7f);
  set("Right_Zygomatic_Major", 0.4f);
  set("jaw", 8.0f);
  set("left_eyelid", 0.3f);
  FitTarget target;
  target.positions = posedBy(face, values);
  const FitResult fit = fitExpression(face, target);
  const auto fitted = [&](const char* name) { return fit.values[static_cast<size_t>(*primitives.find(name))]; };
  EXPECT_NEAR(fitted("Left_Zygomatic_Major"), 0.7f, 0.05f);
  EXPECT_NEAR(fitted("Right_Zygomatic_Major"), 0.4f, 0.05f);
  EXPECT_NEAR(fitted("jaw"), 8.0f, 0.2f);
  EXPECT_NEAR(fitted("left_eyelid"), 0.3f, 0.05f);
  EXPECT_LT(fit.rms, 1e-4f * fit.size);
  // The gaze moves no skin: left at rest and said so.
  EXPECT_NE(std::find(fit.unreached.begin(), fit.unreached.end(), "left_eye_x"), fit.unreached.end());
}

TEST(ExpressionFit, NoiseAndASmoothWarpStillGiveTheValues)
{
  const Face& face = smallFace().face;
  const PrimitiveSet primitives(face.rig);
  PrimitiveValues values = primitives.defaults();
  values[static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"))] = 0.6f;
  values[static_cast<size_t>(*primitives.find("Right_Zygomatic_Major"))] = 0.6f;
  FitTarget target;
  target.positions = posedBy(face, values);
  const float size = sizeOf(face);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 2e-4f * size);
  for (Eigen::Index i = 0; i < target.positions.cols(); ++i)
  {
    const Eigen::Vector3f p = target.positions.col(i);
    // A smooth warp: a slight swell of the whole head, more at the top.
    const float swell = 1e-3f * std::sin(p.y() / size * 3.0f);
    target.positions.col(i) += swell * p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  }
  const FitResult fit = fitExpression(face, target);
  EXPECT_NEAR(fit.values[static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"))], 0.6f, 0.08f);
  EXPECT_NEAR(fit.values[static_cast<size_t>(*primitives.find("Right_Zygomatic_Major"))], 0.6f, 0.08f);
  EXPECT_GT(fit.explained, 0.5f);
}

TEST(ExpressionFit, AShapeTheRigCannotMakeExplainsLittleAndStaysCalm)
{
  // A cheek puff: the cheeks pushed straight out, which no muscle of the rig does.
  const Face& face = smallFace().face;
  FitTarget target;
  target.positions = face.mesh.restPositions();
  // The puff's size from the face's (6.4 times the eyes' spacing: the head's diagonal before it
  // had a bust, which made the bounding box no measure of a cheek).
  const float size = 6.4f * (face.rig.leftEyeCentre - face.rig.rightEyeCentre).norm();
  const Eigen::Vector3f left = face.rig.leftEyeCentre + Eigen::Vector3f(0.02f, -0.12f, 0.0f) * size;
  for (const Eigen::Vector3f& cheek : {left, Eigen::Vector3f(-left.x(), left.y(), left.z())})
  {
    for (Eigen::Index i = 0; i < target.positions.cols(); ++i)
    {
      const float d = (target.positions.col(i) - cheek).norm() / (0.08f * size);
      if (d < 1.0f)
      {
        const float out = 0.03f * size * 0.5f * (1.0f + std::cos(3.14159265f * d));
        target.positions(0, i) += (cheek.x() > 0 ? 1.0f : -1.0f) * out;
      }
    }
  }
  const FitResult fit = fitExpression(face, target);
  EXPECT_LT(fit.explained, 0.5f);
  // Within the usual ranges: no wild pose.
  const PrimitiveSet primitives(face.rig);
  for (int i = 0; i < primitives.size(); ++i)
  {
    EXPECT_GE(fit.values[static_cast<size_t>(i)], primitives[i].usualMin) << primitives[i].name;
    EXPECT_LE(fit.values[static_cast<size_t>(i)], primitives[i].usualMax) << primitives[i].name;
  }
  ASSERT_FALSE(fit.regions.empty());
  EXPECT_EQ(fit.regions.front().name, "cheeks") << "the worst region is where the puff is";
}

TEST(ExpressionFit, SparsePointsAndAMaskFitOnlyWhatTheyHold)
{
  const Face& face = smallFace().face;
  const PrimitiveSet primitives(face.rig);
  PrimitiveValues values = primitives.defaults();
  values[static_cast<size_t>(*primitives.find("jaw"))] = 10.0f;
  const Eigen::Matrix3Xf posed = posedBy(face, values);
  // Every 7th vertex, as a tracker's points.
  FitTarget sparse;
  for (int v = 0; v < face.mesh.vertexCount(); v += 7)
  {
    sparse.vertices.push_back(v);
  }
  sparse.positions.resize(3, static_cast<Eigen::Index>(sparse.vertices.size()));
  for (size_t i = 0; i < sparse.vertices.size(); ++i)
  {
    sparse.positions.col(static_cast<Eigen::Index>(i)) = posed.col(sparse.vertices[i]);
  }
  FitOptions jawOnly;
  jawOnly.free = {"jaw", "Left_Zygomatic_Major"};
  const FitResult fit = fitExpression(face, sparse, jawOnly);
  EXPECT_NEAR(fit.values[static_cast<size_t>(*primitives.find("jaw"))], 10.0f, 0.1f);
  EXPECT_NEAR(fit.values[static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"))], 0.0f, 0.02f);
}

TEST(ExpressionFit, TargetsThatDoNotFitTheFaceAreRefusedByName)
{
  const Face& face = smallFace().face;
  const auto refusal = [&](const FitTarget& target, const FitOptions& options = {}) -> std::string {
    try
    {
      fitExpression(face, target, options);
    }
    catch (const std::invalid_argument& e)
    {
      return e.what();
    }
    return "(accepted)";
  };
  FitTarget wrongCount;
  wrongCount.positions = Eigen::Matrix3Xf::Zero(3, 10);
  EXPECT_NE(refusal(wrongCount).find("the target has 10 vertices"), std::string::npos) << refusal(wrongCount);
  FitTarget nan;
  nan.positions = face.mesh.restPositions();
  nan.positions(1, 5) = std::nanf("");
  EXPECT_NE(refusal(nan).find("target point 5"), std::string::npos);
  FitTarget outOfRange;
  outOfRange.vertices = {face.mesh.vertexCount()};
  outOfRange.positions = Eigen::Matrix3Xf::Zero(3, 1);
  EXPECT_NE(refusal(outOfRange).find("is not one of the face's"), std::string::npos);
  FitTarget whole;
  whole.positions = face.mesh.restPositions();
  FitOptions empty;
  empty.weights.assign(static_cast<size_t>(face.mesh.vertexCount()), 0.0f);
  EXPECT_NE(refusal(whole, empty).find("the mask is empty"), std::string::npos);
  FitOptions unknown;
  unknown.free = {"Left_Nose_Wiggler"};
  EXPECT_NE(refusal(whole, unknown).find("Left_Nose_Wiggler"), std::string::npos);
}

} // namespace

namespace
{

// A take of 30 frames (a smile rising and the jaw opening), fitted frame by frame: every frame's
// pose matches, and warm starts with a reused Jacobian cost a fraction of fitting each alone.
TEST(ExpressionFit, ASequenceIsFittedFrameByFrameFromTheFrameBefore)
{
  using namespace mien::model;
  const Face& face = smallFace().face;
  const PrimitiveSet primitives(face.rig);
  std::vector<FitTarget> frames;
  std::vector<PrimitiveValues> truth;
  for (int f = 0; f < 30; ++f)
  {
    PrimitiveValues values = primitives.defaults();
    const float t = static_cast<float>(f) / 29.0f;
    values[static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"))] = 1.2f * t;
    values[static_cast<size_t>(*primitives.find("Right_Zygomatic_Major"))] = 1.2f * t;
    values[static_cast<size_t>(*primitives.find("jaw"))] = 12.0f * t * t;
    truth.push_back(values);
    frames.push_back({posedBy(face, values), {}});
  }
  int seen = 0;
  const std::vector<FitResult> fits = fitSequence(face, frames, {}, 1e-4f, [&](int frame) {
    EXPECT_EQ(frame, seen++);
    return true;
  });
  ASSERT_EQ(fits.size(), frames.size());
  const float size = sizeOf(face);
  int evaluations = 0;
  for (size_t f = 0; f < fits.size(); ++f)
  {
    EXPECT_LT(fits[f].max, 1e-3f * size) << "frame " << f;
    EXPECT_NEAR(fits[f].values[static_cast<size_t>(*primitives.find("jaw"))],
                truth[f][static_cast<size_t>(*primitives.find("jaw"))], 0.3f)
      << "frame " << f;
    evaluations += fits[f].evaluations;
  }
  const int alone = fitExpression(face, frames[15]).evaluations;
  EXPECT_LT(evaluations, 30 * alone / 3) << "warm starts and a reused Jacobian: " << evaluations << " poses against "
                                         << alone << " for one frame alone";
  // Stopped by the caller after frame 4.
  const std::vector<FitResult> stopped = fitSequence(face, frames, {}, 0.0f, [](int frame) { return frame < 4; });
  ASSERT_EQ(stopped.size(), 5u);
  EXPECT_TRUE(stopped.back().cancelled);
}

} // namespace

namespace
{

TEST(SequenceClip, KeysEveryFrameOrOnlyWhereTheLineNeedsThem)
{
  using namespace mien::model;
  const PrimitiveSet primitives(smallFace().face.rig);
  const size_t jaw = static_cast<size_t>(*primitives.find("jaw"));
  const size_t smile = static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"));
  std::vector<PrimitiveValues> frames;
  for (int f = 0; f < 60; ++f)
  {
    PrimitiveValues values = primitives.defaults();
    values[jaw] = 0.5f * static_cast<float>(f); // a straight ramp
    values[smile] = static_cast<float>(0.8 * std::sin(f / 10.0));
    frames.push_back(values);
  }
  const Clip every = clipFromFrames("take", frames, primitives, 30.0);
  EXPECT_EQ(every.fps, 30.0);
  EXPECT_EQ(every.curves.size(), 2u) << "only the primitives that move";
  EXPECT_EQ(every.curves.at("jaw").keys().size(), 60u);
  const Clip reduced = clipFromFrames("take", frames, primitives, 30.0, 0.005);
  EXPECT_EQ(reduced.curves.at("jaw").keys().size(), 2u) << "a straight line needs its ends only";
  const size_t smileKeys = reduced.curves.at("Left_Zygomatic_Major").keys().size();
  EXPECT_GT(smileKeys, 4u);
  EXPECT_LT(smileKeys, 30u);
  for (size_t f = 0; f < frames.size(); ++f) // within the tolerance of the range (2) at every frame
  {
    const PrimitiveValues at = reduced.evaluate(static_cast<double>(f) / 30.0, primitives, primitives.defaults());
    EXPECT_NEAR(at[smile], frames[f][smile], 0.005 * 2 + 1e-6) << "frame " << f;
    EXPECT_NEAR(at[jaw], frames[f][jaw], 1e-4) << "frame " << f;
  }
  EXPECT_THROW(clipFromFrames("none", {}, primitives, 30.0), std::invalid_argument);
  EXPECT_THROW(clipFromFrames("take", frames, primitives, 0.0), std::invalid_argument);
}

} // namespace

// The rigid primitives' derivatives (jaw, lids, head turn), worked out analytically, against
// central differences of the whole pose, at a pose where all of them and the muscles act.
TEST(RigidDerivatives, MatchCentralDifferencesOfThePose)
{
  const Document doc = defaultDocument();
  const Face& face = doc.face;
  const PrimitiveSet set = doc.buildPrimitives();
  const PrimitiveLayout layout(face.rig);
  PrimitiveValues values = toValues(*doc.library.find("Happiness"), set);
  values[static_cast<size_t>(layout.of(PrimitiveKind::Jaw))] = 9.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::LeftEyelid))] = 14.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::RightEyelid))] = -6.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::HeadX))] = 8.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::HeadY))] = -12.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::LeftEyeX))] = -10.0f; // the lids follow the gaze
  ASSERT_NE(face.rig.lidsFollowGaze, 0.0f);
  ASSERT_TRUE(face.rig.neckFade); // the head's turn fades down the neck: some points below are in it
  // Points on every hinge's tag and elsewhere.
  std::vector<int> points;
  for (const TagRotation* hinge : {&face.rig.jaw, &face.rig.leftEyelid, &face.rig.rightEyelid})
  {
    const Tag* tag = face.tags.find(hinge->tag);
    ASSERT_NE(tag, nullptr);
    for (size_t i = 0; i < tag->vertices.size(); i += 7)
    {
      points.push_back(tag->vertices[i]);
    }
  }
  for (int v = 0; v < face.mesh.vertexCount(); v += 97)
  {
    points.push_back(v);
  }
  const auto inTheNeck = std::count_if(points.begin(), points.end(), [&](int v) {
    const float w = headTurnWeight(face.rig.neckFade, face.mesh.restPositions().col(v));
    return w > 0.05f && w < 0.95f;
  });
  EXPECT_GT(inTheNeck, 5);
  PosedFace pose;
  PoseEvaluator::evaluateReference(face, musclesOnly(face, values), pose);
  Eigen::Matrix3Xd replayed;
  const std::vector<Eigen::Matrix3Xd> d = rigidDerivatives(face, values, pose.positions, points, &replayed);
  ASSERT_EQ(d.size(), std::size(rigidKinds));

  PosedFace full;
  PoseEvaluator::evaluateReference(face, values, full);
  for (size_t i = 0; i < points.size(); ++i) // the replayed turns are the pose's
  {
    EXPECT_LT((replayed.col(static_cast<Eigen::Index>(i)) - full.positions.col(points[i]).cast<double>()).norm(), 1e-3)
      << "vertex " << points[i];
  }
  const float h = 0.25f; // degrees
  for (size_t k = 0; k < std::size(rigidKinds); ++k)
  {
    PrimitiveValues up = values, down = values;
    up[static_cast<size_t>(layout.of(rigidKinds[k]))] += h;
    down[static_cast<size_t>(layout.of(rigidKinds[k]))] -= h;
    PosedFace a, b;
    PoseEvaluator::evaluateReference(face, up, a);
    PoseEvaluator::evaluateReference(face, down, b);
    double largest = 0, worst = 0;
    for (size_t i = 0; i < points.size(); ++i)
    {
      const Eigen::Vector3d difference =
        (a.positions.col(points[i]) - b.positions.col(points[i])).cast<double>() / (2 * h);
      largest = std::max(largest, difference.norm());
      worst = std::max(worst, (difference - d[k].col(static_cast<Eigen::Index>(i))).norm());
    }
    EXPECT_GT(largest, 0.1) << "primitive kind " << static_cast<int>(rigidKinds[k]) << " moves the points";
    EXPECT_LT(worst, 2e-3 * largest) << "primitive kind " << static_cast<int>(rigidKinds[k]);
  }
}
