// The rig's wrinkles (Rig.h): each moves its vertices along their rest normals by its muscle's
// contraction times their depths, after the muscles and before the tags; the fast evaluator
// matches the plain loop bit for bit with them (in the mesh's order and Morton order, in the
// block pass and the tag passes, when they change between poses); the project file keeps them
// and refuses bad ones by name; renaming or deleting their muscle takes them along.

#include "model/document/RigEdits.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "model/transfer/RigTransfer.h"
#include "support/PoseChecks.h"
#include "support/ProjectErrors.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>

namespace mien::model
{
namespace
{

using Json = nlohmann::ordered_json;
using testing::bitwiseEqual;
using testing::expectSameAsReference;
using testing::projectErrorFor;
using testing::randomPose;
using testing::shuffled;

// A wrinkle on `count` random vertices of the face (a few shared with other wrinkles), grooves
// and bulges, driven by muscle `muscle`.
Wrinkle randomWrinkle(const Face& face, int muscle, int count, std::mt19937& rng)
{
  std::vector<int> all(static_cast<size_t>(face.mesh.vertexCount()));
  std::iota(all.begin(), all.end(), 0);
  std::shuffle(all.begin(), all.end(), rng);
  Wrinkle w;
  w.name = "wrinkle_" + std::to_string(muscle) + "_" + std::to_string(rng() % 1000);
  w.muscle = face.rig.muscles[static_cast<size_t>(muscle)].name;
  w.vertices.assign(all.begin(), all.begin() + count); // in no order
  std::uniform_real_distribution<float> depth(-0.8f, 0.4f);
  for (int i = 0; i < count; ++i)
  {
    w.depths.push_back(depth(rng));
  }
  return w;
}

Face wrinkledFace(int vertices, bool mixed, unsigned seed)
{
  Face face = testing::makeSyntheticFace({.targetVertices = vertices, .mixedKinds = mixed});
  std::mt19937 rng(seed);
  const int muscles = static_cast<int>(face.rig.muscles.size());
  for (int i = 0; i < 6; ++i)
  {
    face.rig.wrinkles.push_back(randomWrinkle(face, static_cast<int>(rng() % muscles), vertices / 8, rng));
  }
  return face;
}

TEST(Wrinkles, MoveTheirVerticesAlongTheRestNormalByTheContractionTimesTheDepth)
{
  Face plain = testing::makeSyntheticFace({.targetVertices = 2000});
  Face face = plain;
  const int muscle = 2;
  Wrinkle w;
  w.name = "groove";
  w.muscle = face.rig.muscles[muscle].name;
  w.vertices = {10, 500, 1200};
  w.depths = {-0.5f, 0.25f, -1.0f};
  face.rig.wrinkles.push_back(w);
  const PrimitiveSet set(face.rig);
  for (const float contraction : {0.0f, -0.7f, 0.6f, 1.5f})
  {
    SCOPED_TRACE(contraction);
    PrimitiveValues values = set.defaults();
    values[muscle] = contraction;
    values[0] = 0.8f; // another muscle, moving the skin too
    PosedFace with;
    PosedFace without;
    PoseEvaluator(face).evaluate(values, with);
    PoseEvaluator(plain).evaluate(values, without);
    const float driven = std::max(contraction, 0.0f);
    for (int v = 0; v < face.mesh.vertexCount(); ++v)
    {
      const auto it = std::find(w.vertices.begin(), w.vertices.end(), v);
      const Eigen::Vector3f expected =
        it == w.vertices.end()
          ? Eigen::Vector3f(without.positions.col(v))
          : Eigen::Vector3f(without.positions.col(v) + driven * w.depths[static_cast<size_t>(it - w.vertices.begin())] *
                                                         face.mesh.restNormals().col(v));
      ASSERT_LT((with.positions.col(v) - expected).norm(), 1e-5f) << "vertex " << v;
    }
    if (driven == 0.0f)
    {
      EXPECT_TRUE(bitwiseEqual(with.positions, without.positions)) << "an undriven wrinkle moves nothing";
    }
    else
    {
      EXPECT_FALSE(bitwiseEqual(with.normals, without.normals)) << "the normals follow the groove";
    }
  }
}

// Wrinkles sharing vertices, on vertices the muscle-hold tag holds back (shares 0, 0.5 and 0.75)
// and on a part the muscles leave alone; in the mesh's order and shuffled (Morton-order blocks),
// in the block pass and, with an eyelid tag listed backwards, the tag passes: the plain loop's
// bits, pose after pose, after the depths are edited in place, and the rest state at the end.
TEST(Wrinkles, TheFastPathMatchesTheReferenceInEveryOrderAndPass)
{
  for (const bool mixed : {false, true})
  {
    for (const bool shuffle : {false, true})
    {
      for (const bool reversedLid : {false, true})
      {
        SCOPED_TRACE(std::string(mixed ? "mixed" : "linear") + (shuffle ? ", Morton order" : ", the arrays' order") +
                     (reversedLid ? ", tag passes" : ", block pass"));
        Face face = wrinkledFace(20000, mixed, 11);
        Tag hold{tagnames::muscleHold, {}, {}};
        for (int v = 0; v < face.mesh.vertexCount(); v += 2)
        {
          hold.vertices.push_back(v);
          hold.weights.push_back(v % 6 == 0 ? 1.0f : (v % 6 == 2 ? 0.5f : 0.25f));
        }
        face.tags.set(hold);
        MeshPart still{"still", {}, std::nullopt, false};
        for (int t = 0; t < face.mesh.triangleCount(); t += 7)
        {
          still.triangles.push_back(t);
        }
        face.parts.push_back(still);
        if (shuffle)
        {
          face = shuffled(face, 9);
        }
        if (reversedLid)
        {
          Tag* lid = face.tags.find(face.rig.leftEyelid.tag);
          ASSERT_NE(lid, nullptr);
          std::reverse(lid->vertices.begin(), lid->vertices.end());
          std::reverse(lid->weights.begin(), lid->weights.end());
        }
        const PrimitiveSet set(face.rig);
        PoseEvaluator evaluator(face);
        std::mt19937 rng(3);
        for (int i = 0; i < 8; ++i)
        {
          SCOPED_TRACE(i);
          expectSameAsReference(face, evaluator, randomPose(set, rng));
        }
        for (Wrinkle& w : face.rig.wrinkles) // the same vertices, new depths
        {
          for (float& d : w.depths)
          {
            d *= -1.5f;
          }
        }
        expectSameAsReference(face, evaluator, randomPose(set, rng));
        PosedFace posed;
        evaluator.evaluate(set.defaults(), posed);
        EXPECT_TRUE(bitwiseEqual(posed.positions, face.mesh.restPositions()));
      }
    }
  }
}

// The evaluator reads the rig afresh: wrinkles added, changed and removed between two poses give
// the plain loop's result for the rig as it is now.
TEST(Wrinkles, EditedBetweenPosesTheyStillMatchTheReference)
{
  Face face = testing::makeSyntheticFace({.targetVertices = 5000});
  const PrimitiveSet set(face.rig);
  PoseEvaluator evaluator(face);
  std::mt19937 rng(8);
  for (int i = 0; i < 8; ++i)
  {
    SCOPED_TRACE(i);
    if (i % 3 == 2)
    {
      face.rig.wrinkles.clear();
    }
    else
    {
      face.rig.wrinkles.push_back(randomWrinkle(face, static_cast<int>(rng() % 18), 300, rng));
    }
    PrimitiveValues values = randomPose(set, rng);
    for (int m = 0; m < 18; ++m)
    {
      values[static_cast<size_t>(m)] = 0.7f; // every wrinkle driven
    }
    expectSameAsReference(face, evaluator, values);
  }
}

TEST(Wrinkles, AWrinkleTheMeshOrRigCannotHaveIsRefusedByBothPaths)
{
  Face face = testing::makeSyntheticFace({.targetVertices = 600});
  const PrimitiveSet set(face.rig);
  const int n = face.mesh.vertexCount();
  const auto message = [&](Wrinkle w) {
    Face bad = face;
    bad.rig.wrinkles = {std::move(w)};
    PosedFace out;
    std::string fast;
    std::string reference;
    try
    {
      PoseEvaluator(bad).evaluate(set.defaults(), out);
    }
    catch (const std::invalid_argument& e)
    {
      fast = e.what();
    }
    try
    {
      PoseEvaluator::evaluateReference(bad, set.defaults(), out);
    }
    catch (const std::invalid_argument& e)
    {
      reference = e.what();
    }
    EXPECT_EQ(fast, reference);
    return fast;
  };
  EXPECT_EQ(message({"w", "Nobody", {1}, {0.5f}}), "wrinkle \"w\": the rig has no muscle \"Nobody\"");
  EXPECT_EQ(message({"w", face.rig.muscles[0].name, {1, 2}, {0.5f}}), "wrinkle \"w\": 1 depths for 2 vertices");
  EXPECT_EQ(message({"w", face.rig.muscles[0].name, {n}, {0.5f}}),
            "wrinkle \"w\" lists vertex " + std::to_string(n) + ", the mesh has " + std::to_string(n));
  EXPECT_EQ(message({"w", face.rig.muscles[0].name, {4, 2, 4}, {0.5f, 0.5f, 0.5f}}),
            "wrinkle \"w\" lists vertex 4 twice");
}

TEST(Wrinkles, TheProjectFileKeepsThemAndRefusesBadOnesByName)
{
  Document doc = testing::makeSyntheticDocument({.targetVertices = 300});
  const std::string plainText = projectToText(doc);
  EXPECT_EQ(Json::parse(plainText)["rig"].count("wrinkles"), 0u) << "a rig without wrinkles is written as before";
  doc.face.rig.wrinkles = {{"forehead", doc.face.rig.muscles[1].name, {3, 7, 11}, {-0.5f, 0.1f, -0.25f}},
                           {"cheek", doc.face.rig.muscles[4].name, {7}, {0.3f}}};
  const std::string text = projectToText(doc);
  const LoadedProject loaded = parseProject(text, "wrinkled.mien", ".");
  EXPECT_EQ(loaded.document.face.rig.wrinkles, doc.face.rig.wrinkles);
  EXPECT_EQ(projectToText(loaded.document), text);

  const Json good = Json::parse(text);
  const auto withWrinkle = [&](const char* field, Json value) {
    Json j = good;
    j["rig"]["wrinkles"][0][field] = std::move(value);
    return projectErrorFor(j.dump());
  };
  const int n = doc.face.mesh.vertexCount();
  EXPECT_EQ(withWrinkle("muscle", "Nobody"), "bad.mien: /rig/wrinkles/0/muscle: no muscle named \"Nobody\"");
  EXPECT_EQ(withWrinkle("vertices", Json::array({3, 7, n})).rfind("bad.mien: /rig/wrinkles/0/vertices/2: expected", 0),
            0u);
  EXPECT_EQ(withWrinkle("vertices", Json::array({3, 7, 3})),
            "bad.mien: /rig/wrinkles/0/vertices/2: vertex 3 is listed twice");
  EXPECT_EQ(withWrinkle("depths", Json::array({1, 2})),
            "bad.mien: /rig/wrinkles/0/depths: expected one depth per vertex (3), got 2");
  EXPECT_EQ(withWrinkle("depths", Json::array({1, "deep", 2})).rfind("bad.mien: /rig/wrinkles/0/depths/1: expected", 0),
            0u);
  EXPECT_EQ(withWrinkle("name", "cheek"), // the second of the two named alike is the one refused
            "bad.mien: /rig/wrinkles/1/name: a second wrinkle named \"cheek\"");
  Json extra = good;
  extra["rig"]["wrinkles"][1]["strength"] = 2;
  EXPECT_NE(projectErrorFor(extra.dump()).find("/rig/wrinkles/1"), std::string::npos);
}

TEST(Wrinkles, RenamingOrDeletingTheirMuscleTakesThemAlong)
{
  Rig rig = testing::makeSyntheticFace({.targetVertices = 300}).rig;
  const std::string first = rig.muscles[0].name;
  const std::string second = rig.muscles[1].name;
  rig.wrinkles = {{"a", first, {1}, {0.5f}}, {"b", second, {2}, {0.5f}}, {"c", first, {3}, {0.5f}}};
  renameMuscle(rig, 0, "Renamed");
  EXPECT_EQ(rig.muscles[0].name, "Renamed");
  EXPECT_EQ(rig.wrinkles[0].muscle, "Renamed");
  EXPECT_EQ(rig.wrinkles[1].muscle, second);
  EXPECT_EQ(rig.wrinkles[2].muscle, "Renamed");
  removeMuscle(rig, 0);
  ASSERT_EQ(rig.wrinkles.size(), 1u);
  EXPECT_EQ(rig.wrinkles[0].name, "b");
  EXPECT_EQ(rig.findMuscle("Renamed"), -1);
}

// The rig transfer reads the wrinkles across where the target's skin can draw them: onto the
// default head's own skin at its default resolution all of them (RigTransfer's moved-and-scaled
// test checks their depths), onto a coarser one (8,000 triangles: edges about 3 times as long)
// none, with a note; a source whose wrinkles do not fit its own mesh is refused by name.
TEST(Wrinkles, TheRigTransferLeavesThemOutOnACoarserSkinAndRefusesBadOnes)
{
  const Face source = defaultDocument().face;
  ASSERT_EQ(source.rig.wrinkles.size(), 16u);
  const Face coarse = defaultDocument({.triangles = 8000}).face;
  Face target = meshOnlyFace(coarse.mesh);
  target.parts = coarse.parts;
  RigTransferReport report;
  const Face rigged = transferRig(source, target, coarse.landmarks, {}, &report);
  EXPECT_TRUE(rigged.rig.wrinkles.empty());
  const bool noted = std::any_of(report.notes.begin(), report.notes.end(), [](const std::string& note) {
    return note.find("wrinkles: 0 of the source's 16") != std::string::npos &&
           note.find("16 left out where the skin's edges are too long") != std::string::npos;
  });
  EXPECT_TRUE(noted) << ::testing::PrintToString(report.notes);

  Face bad = source;
  bad.rig.wrinkles[3].vertices[0] = bad.mesh.vertexCount();
  try
  {
    transferRig(bad, target, coarse.landmarks);
    ADD_FAILURE() << "a wrinkle off the source's mesh was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("the source face's wrinkle \"" + bad.rig.wrinkles[3].name + "\" lists vertex"),
              std::string::npos)
      << e.what();
  }
}

} // namespace
} // namespace mien::model
