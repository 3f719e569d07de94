// The fast evaluator against the plain reference loop: bit-for-bit equal, whatever the pose, the
// vertex order or what was evaluated before.

#include "model/pose/PoseEvaluator.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/CostSplit.h"
#include "model/pose/Simd.h"
#include "support/PoseChecks.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <numeric>
#include <random>
#include <string>

namespace mien::model
{
namespace
{

using testing::bitwiseEqual;
using testing::expectSameAsReference;
using testing::randomPose;
using testing::shuffled;

// The muscles contracted at random (0.2 to 1), everything else at its default: the tags turn nothing.
PrimitiveValues randomContractions(const Face& face, const PrimitiveSet& set, std::mt19937& rng)
{
  PrimitiveValues values = set.defaults();
  for (int m = 0; m < static_cast<int>(face.rig.muscles.size()); ++m)
  {
    values[static_cast<size_t>(m)] = std::uniform_real_distribution<float>(0.2f, 1.0f)(rng);
  }
  return values;
}

class PoseEvaluatorMatchesReference : public ::testing::TestWithParam<std::tuple<int, bool>>
{
};

TEST_P(PoseEvaluatorMatchesReference, OverARandomSequenceOfPoses)
{
  const auto [vertices, shuffle] = GetParam();
  testing::SyntheticFaceOptions options;
  options.targetVertices = vertices;
  const Face original = testing::makeSyntheticFace(options);
  const Face face = shuffle ? shuffled(original, 7) : original;
  const PrimitiveSet set(face.rig);
  PoseEvaluator evaluator(face);
  std::mt19937 rng(1234);
  for (int i = 0; i < 25; ++i)
  {
    SCOPED_TRACE(i);
    expectSameAsReference(face, evaluator, randomPose(set, rng));
  }
  // Back to neutral after all that: exactly the rest state.
  PosedFace posed;
  evaluator.evaluate(set.defaults(), posed);
  EXPECT_TRUE(bitwiseEqual(posed.positions, face.mesh.restPositions()));
  EXPECT_TRUE(bitwiseEqual(posed.normals, face.mesh.restNormals()));
}

INSTANTIATE_TEST_SUITE_P(Sizes, PoseEvaluatorMatchesReference,
                         ::testing::Values(std::tuple{600, false}, std::tuple{20000, false}, std::tuple{20000, true}));

// A part the muscles leave alone (the default head's teeth and tongue): its vertices stay at rest
// in every pose that moves no tag, the rest of the skin moves as it would without the part's flag,
// and the fast path matches the plain loop bit for bit, in the mesh's order and in Morton order.
TEST(PoseEvaluator, MuscleFreePartsStayPutAndMatchTheReference)
{
  const Face plain = testing::makeSyntheticFace({.targetVertices = 6000});
  for (const bool shuffle : {false, true})
  {
    SCOPED_TRACE(shuffle);
    Face face = shuffle ? shuffled(plain, 3) : plain;
    MeshPart rigid{"rigid", {}, std::nullopt, false};
    for (int t = 0; t < face.mesh.triangleCount(); t += 3)
    {
      rigid.triangles.push_back(t);
    }
    face.parts = {rigid};
    const std::vector<int> free = muscleFreeVertices(face);
    ASSERT_GT(free.size(), 100u);
    const Face withoutFlag = [&] {
      Face f = face;
      f.parts[0].muscles = true;
      return f;
    }();
    const PrimitiveSet set(face.rig);
    PoseEvaluator evaluator(face);
    PoseEvaluator unflagged(withoutFlag);
    std::mt19937 rng(99);
    for (int i = 0; i < 8; ++i)
    {
      SCOPED_TRACE(i);
      const PrimitiveValues values = randomContractions(face, set, rng);
      expectSameAsReference(face, evaluator, values);
      PosedFace posed;
      PosedFace moved;
      evaluator.evaluate(values, posed);
      unflagged.evaluate(values, moved);
      int movedFree = 0;
      for (int v : free)
      {
        EXPECT_EQ(posed.positions.col(v), face.mesh.restPositions().col(v));
        movedFree += moved.positions.col(v) != face.mesh.restPositions().col(v) ? 1 : 0;
      }
      EXPECT_GT(movedFree, 0) << "the muscles reach the part when it is not flagged";
      std::vector<char> isFree(static_cast<size_t>(face.mesh.vertexCount()), 0);
      for (int v : free)
      {
        isFree[static_cast<size_t>(v)] = 1;
      }
      for (int v = 0; v < face.mesh.vertexCount(); ++v)
      {
        if (isFree[static_cast<size_t>(v)] == 0)
        {
          ASSERT_EQ(posed.positions.col(v), moved.positions.col(v)) << v;
        }
      }
    }
  }
}

// The muscle-hold tag: a vertex of weight w keeps 1 − w of what the muscles move it (1: none), the
// rest of the skin moves as without the tag, the fast path matches the plain loop bit for bit in
// both block orders, and a tag painted between two poses is read by the same evaluator.
TEST(PoseEvaluator, TheMuscleHoldTagScalesWhatTheMusclesMoveAndMatchesTheReference)
{
  const Face plain = testing::makeSyntheticFace({.targetVertices = 6000});
  for (const bool shuffle : {false, true})
  {
    SCOPED_TRACE(shuffle);
    const Face free = shuffle ? shuffled(plain, 5) : plain;
    Face face = free;
    Tag hold{tagnames::muscleHold, {}, {}};
    for (int v = 0; v < face.mesh.vertexCount(); v += 2)
    {
      hold.vertices.push_back(v);
      hold.weights.push_back(v % 6 == 0 ? 1.0f : v % 6 == 2 ? 0.5f : 0.25f);
    }
    face.tags.set(hold);
    const PrimitiveSet set(face.rig);
    PoseEvaluator evaluator(face);
    PoseEvaluator unheld(free);
    std::mt19937 rng(41);
    int halfMoved = 0;
    for (int i = 0; i < 6; ++i)
    {
      SCOPED_TRACE(i);
      const PrimitiveValues values = randomContractions(face, set, rng); // the tags turn nothing
      expectSameAsReference(face, evaluator, values);
      PosedFace posed;
      PosedFace moved;
      evaluator.evaluate(values, posed);
      unheld.evaluate(values, moved);
      for (int v = 0; v < face.mesh.vertexCount(); ++v)
      {
        const Eigen::Vector3f rest = face.mesh.restPositions().col(v);
        const Eigen::Vector3f full = moved.positions.col(v) - rest;
        const Eigen::Vector3f kept = posed.positions.col(v) - rest;
        const float share = v % 2 != 0 ? 1.0f : v % 6 == 0 ? 0.0f : v % 6 == 2 ? 0.5f : 0.75f;
        ASSERT_LE((kept - share * full).norm(), 1e-5f * (1.0f + full.norm())) << v;
        halfMoved += share == 0.5f && full.norm() > 1e-3f ? 1 : 0;
      }
    }
    EXPECT_GT(halfMoved, 50) << "the muscles reach the half-held vertices";

    // Painted again: the same evaluator reads the new weights.
    face.tags.find(tagnames::muscleHold)->weights.assign(hold.vertices.size(), 1.0f);
    PrimitiveValues values = set.defaults();
    std::fill(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(face.rig.muscles.size()), 0.9f);
    expectSameAsReference(face, evaluator, values);
    PosedFace posed;
    evaluator.evaluate(values, posed);
    for (const int v : hold.vertices)
    {
      ASSERT_EQ(posed.positions.col(v), face.mesh.restPositions().col(v)) << v;
    }
    face.tags.remove(tagnames::muscleHold);
    PosedFace without;
    PosedFace reference;
    evaluator.evaluate(values, without);
    unheld.evaluate(values, reference);
    EXPECT_EQ(without.positions, reference.positions) << "the tag taken away, the muscles move everything";
  }
}

// Muscles of unusual shape take the vectorised kernel's side roads: no fall-off band (start at
// or past the end), a tail on a vertex of the skin (d = 0 there), a muscle of no length, and
// contractions far outside the usual range. Each must still match the plain loop bit for bit.
TEST(PoseEvaluator, UnusualMusclesMatchTheReferenceToo) // soft edges among them
{
  Face face = testing::makeSyntheticFace({.targetVertices = 6000});
  ASSERT_GE(face.rig.muscles.size(), 9u);
  face.rig.muscles[0].falloffStart = face.rig.muscles[0].falloffEnd;                     // no band
  face.rig.muscles[1].falloffStart = 2.0f * face.rig.muscles[1].falloffEnd;              // start past the end
  face.rig.muscles[2].tail = face.mesh.restPositions().col(face.mesh.vertexCount() / 2); // on a vertex
  face.rig.muscles[3].head = face.rig.muscles[3].tail;                                   // no length: moves nothing
  face.rig.muscles[4].edgeSoftness = 0.5f;                                               // soft edges
  face.rig.muscles[5].edgeSoftness = 1.0f;
  face.rig.muscles[6].edgeSoftness = 0.02f;
  face.rig.muscles[5].endSoftness = 0.2f; // soft ends, with and without a soft edge
  face.rig.muscles[7].endSoftness = 1.0f;
  face.rig.muscles[0].endSoftness = 0.5f;  // no band: the radial term is 1
  face.rig.muscles[0].tailSoftness = 0.3f; // soft tails, with and without a band or soft ends
  face.rig.muscles[5].tailSoftness = 1.0f;
  face.rig.muscles[8].tailSoftness = 0.6f;
  face.rig.muscles[2].tailSoftness = 0.5f; // its tail on a vertex: d = 0 there
  const PrimitiveSet set(face.rig);
  PoseEvaluator evaluator(face);
  std::mt19937 rng(5);
  for (int i = 0; i < 10; ++i)
  {
    SCOPED_TRACE(i);
    PrimitiveValues values = randomPose(set, rng);
    for (size_t m = 0; m < face.rig.muscles.size(); ++m)
    {
      values[m] *= (i % 2 == 0) ? 4.0f : -3.0f;
    }
    expectSameAsReference(face, evaluator, values);
  }
}

// The synthetic head with every kind of muscle interleaved (support/SyntheticFace.h).
Face mixedFace(int vertices)
{
  return testing::makeSyntheticFace({.targetVertices = vertices, .mixedKinds = true});
}

// The new kinds run their scalar kernel inside the evaluator's block loop (the linear ones their
// four lanes): the result is the plain loop's, bit for bit, on one thread or several, in the
// mesh's own order or Morton order, and the new kinds do move the skin.
TEST(PoseEvaluator, AMixedRigMatchesTheReferenceAtEveryThreadCount)
{
  const Face original = mixedFace(20000);
  const PrimitiveSet set(original.rig);
  for (const std::string name : {"Orbicularis_Oris", "Frontalis", "Left_Orbicularis_Oculi"})
  {
    PrimitiveValues values = set.defaults();
    values[static_cast<size_t>(*set.find(name))] = 0.7f;
    PosedFace posed;
    PoseEvaluator::evaluateReference(original, values, posed);
    const long moved = ((posed.positions - original.mesh.restPositions()).colwise().norm().array() > 1e-4f).count();
    EXPECT_GT(moved, 20) << name << " must move some skin, or this test proves nothing";
  }
  for (const bool shuffle : {false, true})
  {
    const Face face = shuffle ? shuffled(original, 3) : original;
    for (const int threads : {1, 2, 4})
    {
      SCOPED_TRACE(::testing::Message() << threads << " threads" << (shuffle ? ", shuffled" : ""));
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
      PoseEvaluator evaluator(face);
      std::mt19937 rng(99 + static_cast<unsigned>(threads));
      for (int i = 0; i < 8; ++i)
      {
        SCOPED_TRACE(i);
        PrimitiveValues values = randomPose(set, rng);
        if (i % 4 == 3) // far outside the usual range, both ways
        {
          for (int m = 0; m < static_cast<int>(face.rig.muscles.size()); ++m)
          {
            values[static_cast<size_t>(m)] *= (i == 3) ? 3.0f : -2.0f;
          }
        }
        expectSameAsReference(face, evaluator, values);
      }
    }
  }
}

// The runs the threads take (CostSplit.h): about equal cost each, every item in exactly one.
TEST(CostSplit, RunsOfAboutEqualCostCoverEveryItemOnce)
{
  std::vector<int> bounds;
  detail::splitByCost(std::vector<float>(10, 1.0f), 2, bounds);
  EXPECT_EQ(bounds, (std::vector<int>{0, 5, 10}));
  detail::splitByCost({9, 1, 1, 1, 1, 1, 1, 1, 1, 1}, 2, bounds); // the heavy first item alone
  EXPECT_EQ(bounds, (std::vector<int>{0, 1, 10}));
  detail::splitByCost({1, 1, 1, 1, 1, 1, 1, 1, 1, 9}, 2, bounds);
  EXPECT_EQ(bounds, (std::vector<int>{0, 9, 10}));
  detail::splitByCost({0, 0, 0}, 2, bounds); // nothing cost anything: still every item once
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), 3);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));
  detail::splitByCost({1, 1}, 4, bounds); // more runs than items: some are empty
  EXPECT_EQ(bounds.size(), 5u);
  EXPECT_EQ(bounds.front(), 0);
  EXPECT_EQ(bounds.back(), 2);
  EXPECT_TRUE(std::is_sorted(bounds.begin(), bounds.end()));

  for (const int slots : {1, 2, 3, 4})
  {
    tbb::task_arena arena(slots);
    std::vector<int> seen(37, 0);
    std::vector<float> costs(37);
    std::iota(costs.begin(), costs.end(), 0.0f);
    arena.execute([&] {
      detail::forEachRunByCost(costs, bounds, [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i != r.end(); ++i)
        {
          ++seen[static_cast<size_t>(i)];
        }
      });
    });
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 37) << slots << " slots";
  }
}

// Evaluated in arenas of 1, 3 and 4 threads (a few runs a thread, cut by the last pose's costs),
// pose after pose, the fast path still gives the plain loop's bits.
TEST(PoseEvaluator, RunsSplitByTheLastPosesCostMatchTheReferenceInArenasOfAnySize)
{
  const Face face = mixedFace(20000);
  const PrimitiveSet set(face.rig);
  for (const int slots : {1, 3, 4})
  {
    SCOPED_TRACE(::testing::Message() << slots << " slots");
    tbb::task_arena arena(slots);
    PoseEvaluator evaluator(face);
    std::mt19937 rng(7 + static_cast<unsigned>(slots));
    for (int i = 0; i < 6; ++i)
    {
      SCOPED_TRACE(i);
      const PrimitiveValues values = i % 2 == 0 ? randomPose(set, rng) : set.defaults();
      arena.execute([&] { expectSameAsReference(face, evaluator, values); });
    }
  }
}

// The lanes' width is chosen at run time (AVX2 where the processor has it, SSE otherwise): each
// width, and SSE forced on a processor with AVX2, gives the plain loop's bits for every kind of
// muscle, unusual shapes and extreme contractions included, in the mesh's order and Morton order.
TEST(PoseEvaluator, EveryVectorWidthMatchesTheReference)
{
  const SimdLevel chosen = simdLevel();
  if (avx2Supported() && std::getenv("MIEN_SIMD") == nullptr)
  {
    EXPECT_EQ(chosen, SimdLevel::Avx2) << "AVX2 is there but not chosen";
  }
  Face unusual = mixedFace(12000);
  unusual.rig.muscles[0].falloffStart = unusual.rig.muscles[0].falloffEnd;                        // no band
  unusual.rig.muscles[2].tail = unusual.mesh.restPositions().col(unusual.mesh.vertexCount() / 3); // on a vertex
  const float softnesses[] = {0.5f, 1.0f, 0.05f};
  for (size_t m = 3, soft = 0; m < unusual.rig.muscles.size(); m += 2) // soft edges on linear ones
  {
    if (unusual.rig.muscles[m].kind == MuscleKind::Linear)
    {
      unusual.rig.muscles[m].edgeSoftness = softnesses[soft++ % 3];
    }
    Muscle& ended = unusual.rig.muscles[m - 1 + (m / 2) % 2]; // soft ends, some with soft edges
    if (ended.kind == MuscleKind::Linear)
    {
      ended.endSoftness = softnesses[(m / 2) % 3];
      ended.tailSoftness = softnesses[(m / 3) % 3];
    }
  }
  const Face faces[] = {mixedFace(20000), shuffled(mixedFace(20000), 11), unusual};
  std::vector<SimdLevel> levels{SimdLevel::Sse};
  if (avx2Supported())
  {
    levels.push_back(SimdLevel::Avx2);
  }
  for (const SimdLevel level : levels)
  {
    ASSERT_TRUE(setSimdLevel(level));
    SCOPED_TRACE(simdLevelName(level));
    for (const Face& face : faces)
    {
      const PrimitiveSet set(face.rig);
      PoseEvaluator evaluator(face);
      std::mt19937 rng(2024);
      for (int i = 0; i < 6; ++i)
      {
        SCOPED_TRACE(i);
        PrimitiveValues values = randomPose(set, rng);
        if (i >= 4)
        {
          for (int m = 0; m < static_cast<int>(face.rig.muscles.size()); ++m)
          {
            values[static_cast<size_t>(m)] *= (i == 4) ? 4.0f : -3.0f;
          }
        }
        expectSameAsReference(face, evaluator, values);
      }
    }
  }
  setSimdLevel(chosen);
  EXPECT_EQ(setSimdLevel(SimdLevel::Avx2), avx2Supported());
  setSimdLevel(chosen);
}

// The tags' eight-lane turn (AVX2) skips entries of weight 0 and takes runs of eight consecutive
// vertices as one load: a jaw with every fifth weight 0, a lid listed backwards (no runs) and a
// tag turned far (its angles beyond the shared sine's polynomial range) all give the plain loop's
// bits, at every width.
TEST(PoseEvaluator, TagsWithZeroWeightsUnsortedVerticesAndLargeAnglesMatchTheReference)
{
  Face face = mixedFace(20000);
  Tag* jaw = face.tags.find(face.rig.jaw.tag);
  Tag* lid = face.tags.find(face.rig.leftEyelid.tag);
  ASSERT_NE(jaw, nullptr);
  ASSERT_NE(lid, nullptr);
  for (size_t i = 0; i < jaw->weights.size(); i += 5)
  {
    jaw->weights[i] = 0.0f;
  }
  std::reverse(lid->vertices.begin(), lid->vertices.end());
  std::reverse(lid->weights.begin(), lid->weights.end());
  const PrimitiveSet set(face.rig);
  const PrimitiveLayout layout(face.rig);
  const SimdLevel chosen = simdLevel();
  std::vector<SimdLevel> levels{SimdLevel::Sse};
  if (avx2Supported())
  {
    levels.push_back(SimdLevel::Avx2);
  }
  for (const SimdLevel level : levels)
  {
    ASSERT_TRUE(setSimdLevel(level));
    SCOPED_TRACE(simdLevelName(level));
    PoseEvaluator evaluator(face);
    for (const float degrees : {12.0f, -35.0f, 20000.0f})
    {
      SCOPED_TRACE(degrees);
      PrimitiveValues values = set.defaults();
      values[static_cast<size_t>(layout.of(PrimitiveKind::Jaw))] = degrees;
      values[static_cast<size_t>(layout.of(PrimitiveKind::LeftEyelid))] = degrees;
      values[static_cast<size_t>(layout.of(PrimitiveKind::HeadX))] = 5.0f;
      expectSameAsReference(face, evaluator, values);
    }
  }
  setSimdLevel(chosen);
}

// The evaluator turns the jaw and lids in its block pass when every turning tag lists its
// vertices in order, and in passes of their own otherwise; a tag edited between two poses moves
// it from one way to the other and back, and each pose still gives the plain loop's bits (what
// one way moved, the other puts back).
TEST(PoseEvaluator, SwitchingBetweenTheBlockPassAndTheTagPassesMatchesTheReference)
{
  Face face = mixedFace(20000);
  const PrimitiveSet set(face.rig);
  PoseEvaluator evaluator(face);
  std::mt19937 rng(5);
  Tag* lid = face.tags.find(face.rig.leftEyelid.tag);
  ASSERT_NE(lid, nullptr);
  for (int i = 0; i < 6; ++i)
  {
    SCOPED_TRACE(i);
    if (i % 2 == 1) // out of order: the tag passes
    {
      std::reverse(lid->vertices.begin(), lid->vertices.end());
      std::reverse(lid->weights.begin(), lid->weights.end());
    }
    PrimitiveValues values = randomPose(set, rng);
    values[static_cast<size_t>(PrimitiveLayout(face.rig).of(PrimitiveKind::LeftEyelid))] = 30.0f;
    expectSameAsReference(face, evaluator, values);
    if (i % 2 == 1)
    {
      std::reverse(lid->vertices.begin(), lid->vertices.end());
      std::reverse(lid->weights.begin(), lid->weights.end());
    }
  }
}

TEST(PoseEvaluator, AnEvaluationDoesNotDependOnThePreviousOne)
{
  const Face face = testing::makeSyntheticFace({.targetVertices = 8000});
  const PrimitiveSet set(face.rig);
  std::mt19937 rng(99);
  const PrimitiveValues a = randomPose(set, rng);
  const PrimitiveValues b = randomPose(set, rng);
  PosedFace fresh;
  PoseEvaluator(face).evaluate(a, fresh);
  PoseEvaluator evaluator(face);
  PosedFace posed;
  evaluator.evaluate(b, posed);
  evaluator.evaluate(a, posed);
  EXPECT_TRUE(bitwiseEqual(posed.positions, fresh.positions));
  EXPECT_TRUE(bitwiseEqual(posed.normals, fresh.normals));
}

TEST(PoseEvaluator, NormalsAreUnitAndPointOutOfTheHead)
{
  const Face face = testing::makeSyntheticFace({.targetVertices = 3000});
  const PrimitiveSet set(face.rig);
  PrimitiveValues values = set.defaults();
  for (int i = 0; i < set.layout().muscleCount(); ++i)
  {
    values[static_cast<size_t>(i)] = 0.8f;
  }
  PosedFace posed;
  PoseEvaluator(face).evaluate(values, posed);
  for (int v = 0; v < face.mesh.vertexCount(); ++v)
  {
    ASSERT_NEAR(posed.normals.col(v).norm(), 1.0f, 1e-5f);
    // The synthetic head is an ellipsoid around the origin: outward means along the position.
    ASSERT_GT(posed.normals.col(v).dot(posed.positions.col(v)), 0.0f) << "vertex " << v;
  }
}

TEST(PoseEvaluator, MusclesMoveTheSkinTheyReachOnly)
{
  const Face face = testing::makeSyntheticFace({.targetVertices = 3000});
  const PrimitiveSet set(face.rig);
  PrimitiveValues values = set.defaults();
  const int zygomatic = *set.find("Left_Zygomatic_Major");
  values[static_cast<size_t>(zygomatic)] = 1.0f;
  PosedFace posed;
  PoseEvaluator(face).evaluate(values, posed);
  const Muscle& m = face.rig.muscles[static_cast<size_t>(zygomatic)];
  int moved = 0;
  for (int v = 0; v < face.mesh.vertexCount(); ++v)
  {
    const bool changed = posed.positions.col(v) != face.mesh.restPositions().col(v);
    moved += changed ? 1 : 0;
    if (changed)
    {
      ASSERT_LE((face.mesh.restPositions().col(v) - m.tail).norm(), m.falloffEnd * 1.0001f);
    }
  }
  EXPECT_GT(moved, 5);
}

TEST(PoseEvaluator, RejectsAPoseOfTheWrongSize)
{
  const Face face = testing::makeSyntheticFace({.targetVertices = 500});
  PosedFace posed;
  EXPECT_THROW(PoseEvaluator(face).evaluate(PrimitiveValues(3, 0.0f), posed), std::invalid_argument);
}

// The default face has what the synthetic one lacks (sphincters acting after the linear muscles,
// large jaw and lid tags): one primitive stepped after another, as the expression fit does, must
// still give what a fresh evaluator gives.
TEST(PoseEvaluator, TheDefaultFaceDoesNotDependOnThePreviousPoseEither)
{
  HeadParameters parameters;
  parameters.triangles = 6000;
  const Document document = defaultDocument(parameters);
  const Face& face = document.face;
  const PrimitiveSet set(face.rig);
  const PrimitiveValues anger = toValues(*document.library.find("Anger"), set);
  PosedFace fresh;
  PoseEvaluator(face).evaluate(anger, fresh);
  PoseEvaluator evaluator(face);
  PosedFace posed;
  for (int i = 0; i < set.size(); ++i)
  {
    PrimitiveValues stepped = anger;
    stepped[static_cast<size_t>(i)] += 0.01f * (set[i].usualMax - set[i].usualMin);
    evaluator.evaluate(stepped, posed);
    evaluator.evaluate(anger, posed);
    ASSERT_TRUE(bitwiseEqual(posed.positions, fresh.positions)) << "after a step of " << set[i].name;
  }
}

// The default head's turn fades down its neck (Rig::neckFade): the shoulders stay where they are,
// the top of the head turns as a rigid turn would take it, the neck between by part of it; the
// fast path and the reference loop agree bit for bit, and a face without a fade turns rigidly.
TEST(PoseEvaluator, TheHeadsTurnFadesDownTheNeckAndTheShouldersStayStill)
{
  const Document document = defaultDocument({.triangles = 6000});
  const Face& face = document.face;
  ASSERT_TRUE(face.rig.neckFade);
  const PrimitiveSet set(face.rig);
  const PrimitiveLayout layout(face.rig);
  PrimitiveValues values = set.defaults();
  values[static_cast<size_t>(layout.of(PrimitiveKind::HeadX))] = -10.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::HeadY))] = 25.0f;
  PoseEvaluator evaluator(face);
  expectSameAsReference(face, evaluator, values);
  PosedFace posed;
  evaluator.evaluate(values, posed);
  const Eigen::Matrix3f r = (Eigen::AngleAxisf(25.0f * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitY()) *
                             Eigen::AngleAxisf(-10.0f * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitX()))
                              .toRotationMatrix();
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const Eigen::Vector3f& n = face.rig.neckPivot;
  int shoulders = 0, top = 0, band = 0;
  for (Eigen::Index v = 0; v < rest.cols(); ++v)
  {
    const float y = rest(1, v);
    const Eigen::Vector3f rigid = n + r * (rest.col(v) - n);
    const float moved = (posed.positions.col(v) - rest.col(v)).norm();
    if (y < face.rig.neckFade->bottom)
    {
      ++shoulders;
      ASSERT_LT(moved, 1e-3f) << "vertex " << v << " at y " << y;
    }
    else if (y > face.rig.neckFade->top)
    {
      ++top;
      ASSERT_LT((posed.positions.col(v) - rigid).norm(), 1e-3f) << "vertex " << v << " at y " << y;
    }
    else if (y < 0.5f * (face.rig.neckFade->top + face.rig.neckFade->bottom) && (rigid - rest.col(v)).norm() > 1.0f)
    {
      ++band; // the lower half of the band: some of the turn, not all of it
      EXPECT_LT(moved, 0.7f * (rigid - rest.col(v)).norm()) << "vertex " << v;
    }
    ASSERT_NEAR(posed.normals.col(v).norm(), 1.0f, 1e-4f);
  }
  EXPECT_GT(shoulders, 100);
  EXPECT_GT(top, 1000);
  EXPECT_GT(band, 20);
  // The eyes turn with the head, in full.
  const Eigen::Vector3f eye = n + r * (face.leftEye.restPositions().col(0) - n);
  EXPECT_LT((posed.leftEyePositions.col(0) - eye).norm(), 1e-3f);

  // Without the fade the whole mesh turns rigidly.
  Face rigidFace = face;
  rigidFace.rig.neckFade.reset();
  PoseEvaluator rigidEvaluator(rigidFace);
  expectSameAsReference(rigidFace, rigidEvaluator, values);
  rigidEvaluator.evaluate(values, posed);
  for (Eigen::Index v = 0; v < rest.cols(); v += 13)
  {
    ASSERT_LT((posed.positions.col(v) - (n + r * (rest.col(v) - n))).norm(), 1e-3f);
  }
}

} // namespace
} // namespace mien::model
