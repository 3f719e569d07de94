// The generated default face: a clean surface for several parameter sets, a rig that follows it,
// lids that cover the eyes, a mouth that is closed at rest and opens with the jaw, and a library
// whose every expression evaluates cleanly.

#include "model/generator/DefaultFace.h"
#include "model/mesh/MeshChecks.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

namespace mien::model
{
namespace
{

struct Edges
{
  int boundaryEdges = 0;
  int boundaryLoops = 0;
  int nonManifoldEdges = 0;
  int inconsistentEdges = 0; // an interior edge used twice in the same direction
};

Edges edgeReport(const TriangleMesh& mesh)
{
  std::map<std::pair<int, int>, int> directed;
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++directed[{mesh.triangles()(c, t), mesh.triangles()((c + 1) % 3, t)}];
    }
  }
  Edges report;
  std::map<int, int> next; // boundary: from -> to
  for (const auto& [edge, count] : directed)
  {
    const auto reverse = directed.find({edge.second, edge.first});
    const int back = reverse == directed.end() ? 0 : reverse->second;
    if (count > 1)
    {
      ++report.inconsistentEdges;
    }
    if (count + back > 2)
    {
      ++report.nonManifoldEdges;
    }
    if (back == 0)
    {
      ++report.boundaryEdges;
      next[edge.first] = edge.second;
    }
  }
  std::set<int> visited;
  for (const auto& [start, unused] : next)
  {
    if (visited.count(start))
    {
      continue;
    }
    ++report.boundaryLoops;
    for (int v = start; !visited.count(v) && next.count(v); v = next[v])
    {
      visited.insert(v);
    }
  }
  return report;
}

// The skin's vertices come first, the mouth's parts' after them: how many are the skin's.
int skinVertexCount(const Face& face)
{
  const MeshPart& skin = face.parts.at(0);
  int count = 0;
  for (int t : skin.triangles)
  {
    count = std::max(count, face.mesh.triangles().col(t).maxCoeff() + 1);
  }
  return count;
}

// The mesh of one part's triangles (over all the face's vertices).
TriangleMesh partMesh(const Face& face, const std::string& name)
{
  for (const MeshPart& part : face.parts)
  {
    if (part.name != name)
    {
      continue;
    }
    Eigen::Matrix3Xi tris(3, static_cast<Eigen::Index>(part.triangles.size()));
    for (size_t i = 0; i < part.triangles.size(); ++i)
    {
      tris.col(static_cast<Eigen::Index>(i)) = face.mesh.triangles().col(part.triangles[i]);
    }
    return TriangleMesh(face.mesh.restPositions(), std::move(tris));
  }
  ADD_FAILURE() << "no part " << name;
  return {};
}

std::vector<HeadParameters> parameterSets()
{
  HeadParameters wide;
  wide.faceWidth = 1.15f;
  wide.jawWidth = 1.2f;
  wide.noseWidth = 1.3f;
  wide.lipFullness = 1.4f;
  wide.triangles = 6000;
  HeadParameters narrow;
  narrow.size = 0.9f;
  narrow.faceWidth = 0.9f;
  narrow.jawWidth = 0.85f;
  narrow.chinLength = 1.2f;
  narrow.noseLength = 1.2f;
  narrow.eyeSpacing = 0.92f;
  narrow.eyeSize = 0.9f;
  narrow.triangles = 4000;
  HeadParameters coarse;
  coarse.triangles = 2000;
  return {HeadParameters{}, wide, narrow, coarse};
}

TEST(HeadGenerator, IsACleanSurfaceWithOnlyTheEyeAndMouthOpenings)
{
  for (const HeadParameters& p : parameterSets())
  {
    SCOPED_TRACE(p.triangles);
    const Face face = generateHead(p);
    ASSERT_FALSE(face.parts.empty());
    ASSERT_EQ(face.parts[0].name, "skin");
    const TriangleMesh mesh = partMesh(face, "skin");
    // The budget is the skin's; the mouth's parts come on top of it.
    EXPECT_NEAR(mesh.triangleCount(), p.triangles, p.triangles * 0.25);
    for (int t = 0; t < face.mesh.triangleCount(); ++t)
    {
      ASSERT_GT(face.mesh.triangleCross(face.mesh.restPositions(), t).norm(), 1e-4f) << "degenerate triangle " << t;
    }
    const Edges edges = edgeReport(mesh);
    EXPECT_EQ(edges.nonManifoldEdges, 0);
    EXPECT_EQ(edges.inconsistentEdges, 0);
    EXPECT_EQ(edges.boundaryLoops, 3); // two eye openings and the mouth
    // The teeth, gums, tongue and ears are closed; the mouth's lining is open towards the lips, the
    // hair at the hairline, each brow round its rim, the eyes' lining at each eye.
    for (const auto& [name, loops] :
         {std::pair{"teeth", 0}, std::pair{"gums", 0}, std::pair{"tongue", 0}, std::pair{"mouth", 1},
          std::pair{"ears", 0}, std::pair{"hair", 1}, std::pair{"brows", 2}, std::pair{"conjunctiva", 2},
          std::pair{"lashes", -1}}) // the lashes: one open ribbon each, however many
    {
      SCOPED_TRACE(name);
      const Edges part = edgeReport(partMesh(face, name));
      EXPECT_EQ(part.nonManifoldEdges, 0);
      EXPECT_EQ(part.inconsistentEdges, 0);
      if (loops >= 0)
      {
        EXPECT_EQ(part.boundaryLoops, loops);
      }
    }
  }
}

TEST(HeadGenerator, NormalsPointOutwards)
{
  const Face face = generateHead({.triangles = 6000});
  const Eigen::Matrix3Xf& p = face.mesh.restPositions();
  Eigen::Index tip = 0;
  p.row(2).maxCoeff(&tip); // the nose tip
  EXPECT_GT(face.mesh.restNormals()(2, tip), 0.7f);
  Eigen::Index crown = 0;
  p.row(1).maxCoeff(&crown);
  EXPECT_GT(face.mesh.restNormals()(1, crown), 0.9f);
  Eigen::Index back = 0;
  p.row(2).minCoeff(&back);
  EXPECT_LT(face.mesh.restNormals()(2, back), -0.7f);
}

TEST(HeadGenerator, IsDeterministic)
{
  EXPECT_EQ(generateHead({.triangles = 3000}), generateHead({.triangles = 3000}));
}

TEST(HeadGenerator, RigFollowsTheFace)
{
  const Face face = generateHead({.triangles = 8000});
  // Waters' 18, the 16 linear muscles FACS adds (8 pairs), the mouth's 2 sphincters and the eyes' 2.
  ASSERT_EQ(face.rig.muscles.size(), 38u);
  EXPECT_EQ(PrimitiveSet(face.rig).size(), 47);
  for (const LinearMuscle& m : face.rig.muscles)
  {
    if (m.kind != MuscleKind::Linear)
    {
      continue;
    }
    // Heads in the skin: within a couple of millimetres of a skin vertex.
    const float nearest = (face.mesh.restPositions().colwise() - m.head).colwise().norm().minCoeff();
    EXPECT_LT(nearest, 4.0f) << m.name;
    EXPECT_EQ(face.rig.findMuscle(m.mirror) >= 0, true) << m.name;
    EXPECT_GT(m.falloffEnd, (m.head - m.tail).norm()) << m.name << " cannot reach its own insertion";
  }
  for (const char* name : {tagnames::jaw, tagnames::leftEyelid, tagnames::rightEyelid})
  {
    const Tag* tag = face.tags.find(name);
    ASSERT_NE(tag, nullptr) << name;
    EXPECT_GE(tag->vertices.size(), 10u) << name;
    const float full = *std::max_element(tag->weights.begin(), tag->weights.end());
    // Fully rotated somewhere (the eyelids' weight peaks between two vertices of the rim).
    EXPECT_NEAR(full, 1.0f, 1e-3f) << name;
    EXPECT_TRUE(std::any_of(tag->weights.begin(), tag->weights.end(), [](float w) { return w < 0.5f; }))
      << name << " has no fall-off";
  }
  EXPECT_GT(face.rig.leftEyeCentre.x(), 0.0f); // the face's left is +x
}

// Where the skin lies along the view direction (-z) at (x, y), searching the triangles; NaN if none.
float skinHeightAt(const TriangleMesh& mesh, const Eigen::Matrix3Xf& positions, float x, float y, float below)
{
  float best = std::nanf("");
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const Eigen::Vector3f a = positions.col(mesh.triangles()(0, t));
    const Eigen::Vector3f b = positions.col(mesh.triangles()(1, t));
    const Eigen::Vector3f c = positions.col(mesh.triangles()(2, t));
    if (std::max({a.z(), b.z(), c.z()}) < below)
    {
      continue;
    }
    const float d = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
    if (std::fabs(d) < 1e-9f)
    {
      continue;
    }
    const float l1 = ((b.y() - c.y()) * (x - c.x()) + (c.x() - b.x()) * (y - c.y())) / d;
    const float l2 = ((c.y() - a.y()) * (x - c.x()) + (a.x() - c.x()) * (y - c.y())) / d;
    const float l3 = 1 - l1 - l2;
    if (l1 >= 0 && l2 >= 0 && l3 >= 0)
    {
      const float z = l1 * a.z() + l2 * b.z() + l3 * c.z();
      best = std::isnan(best) ? z : std::max(best, z);
    }
  }
  return best;
}

// Eyeball vertices that a viewer in front would see (no skin in front of them).
int visibleEyeVertices(const Face& face, const PosedFace& posed)
{
  int visible = 0;
  const Eigen::Vector3f centre = face.rig.leftEyeCentre;
  for (int v = 0; v < face.leftEye.vertexCount(); ++v)
  {
    const Eigen::Vector3f p = posed.leftEyePositions.col(v);
    if (p.z() < centre.z() + 4.0f)
    {
      continue; // the back of the eyeball is inside the head anyway
    }
    const float skin = skinHeightAt(face.mesh, posed.positions, p.x(), p.y(), centre.z());
    visible += (std::isnan(skin) || skin < p.z()) ? 1 : 0;
  }
  return visible;
}

TEST(HeadGenerator, ClosedLidsCoverTheEyeballs)
{
  const Document doc = defaultDocument({.triangles = 12000});
  const PrimitiveSet set = doc.buildPrimitives();
  PosedFace open;
  PoseEvaluator(doc.face).evaluate(set.defaults(), open);
  EXPECT_GT(visibleEyeVertices(doc.face, open), 20) << "at rest the eye should show";
  PosedFace closed;
  PoseEvaluator(doc.face).evaluate(toValues(*doc.library.find("Blink"), set), closed);
  EXPECT_EQ(visibleEyeVertices(doc.face, closed), 0);
}

// The two copies of each mouth seam vertex: same rest position, front of the face.
std::vector<std::pair<int, int>> seamPairs(const TriangleMesh& mesh)
{
  std::map<std::array<float, 3>, int> seen;
  std::vector<std::pair<int, int>> pairs;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const auto p = mesh.restPositions().col(v);
    const std::array<float, 3> key{p.x(), p.y(), p.z()};
    const auto [it, fresh] = seen.emplace(key, v);
    if (!fresh && p.z() > 0)
    {
      pairs.emplace_back(it->second, v);
    }
  }
  return pairs;
}

TEST(HeadGenerator, MouthIsClosedAtRestAndOpensWithTheJaw)
{
  const Document doc = defaultDocument({.triangles = 8000});
  const auto pairs = seamPairs(doc.face.mesh);
  ASSERT_GE(pairs.size(), 5u);
  const PrimitiveSet set = doc.buildPrimitives();
  PosedFace posed;
  PoseEvaluator evaluator(doc.face);
  evaluator.evaluate(toValues(*doc.library.find("Neutral"), set), posed);
  for (const auto& [a, b] : pairs)
  {
    EXPECT_LT((posed.positions.col(a) - posed.positions.col(b)).norm(), 0.05f);
  }
  PrimitiveValues open = set.defaults();
  open[static_cast<size_t>(*set.find("jaw"))] = 20;
  evaluator.evaluate(open, posed);
  float widest = 0;
  for (const auto& [a, b] : pairs)
  {
    widest = std::max(widest, (posed.positions.col(a) - posed.positions.col(b)).norm());
  }
  EXPECT_GT(widest, 15.0f);
}

// The vertices of a part, ascending.
std::vector<int> partVertices(const Face& face, const std::string& name)
{
  std::set<int> vertices;
  for (const MeshPart& part : face.parts)
  {
    for (int t : part.name == name ? part.triangles : std::vector<int>{})
    {
      for (int c = 0; c < 3; ++c)
      {
        vertices.insert(face.mesh.triangles()(c, t));
      }
    }
  }
  return {vertices.begin(), vertices.end()};
}

// Inside the mouth: teeth, gums, a tongue and the mouth's lining (the ears, the hair, the brows and
// the eyes' lining after them), behind the lips at rest, seen through them when the jaw opens; the muscles do not move them (the smile's cones and the mouth's
// rings reach behind the lips), the jaw carries the lower teeth and the tongue, the upper teeth stay
// with the skull.
TEST(HeadGenerator, TheMouthHoldsTeethGumsATongueAndALiningThatOnlyTheJawMoves)
{
  const Document doc = defaultDocument({.triangles = 8000});
  const Face& face = doc.face;
  ASSERT_EQ(face.parts.size(), 10u);
  const std::array<std::string, 10> names{"skin", "teeth", "gums",  "tongue",      "mouth",
                                          "ears", "hair",  "brows", "conjunctiva", "lashes"};
  for (size_t i = 0; i < names.size(); ++i)
  {
    EXPECT_EQ(face.parts[i].name, names[i]);
    // The brows, the eyes' lining and the lashes (Lids.cpp) go with the skin; the mouth's parts only
    // with the jaw.
    EXPECT_EQ(face.parts[i].muscles, i == 0 || names[i] == "brows" || names[i] == "conjunctiva" || names[i] == "lashes")
      << names[i];
    EXPECT_EQ(face.parts[i].colour.has_value(), i > 0) << names[i]; // the skin has its vertex colours
  }
  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator evaluator(face);
  PosedFace posed;
  for (const char* name : {"Happiness", "Disgust", "Anger", "Pucker", "Lips pressed", "Sadness"})
  {
    SCOPED_TRACE(name);
    // The expression's muscles alone (not its jaw, lids or head).
    PrimitiveValues values = toValues(*doc.library.find(name), set);
    for (size_t i = face.rig.muscles.size(); i < values.size(); ++i)
    {
      values[i] = set.defaults()[i];
    }
    evaluator.evaluate(values, posed);
    for (const char* part : {"teeth", "gums", "tongue", "mouth", "ears", "hair"})
    {
      for (int v : partVertices(face, part))
      {
        ASSERT_EQ(posed.positions.col(v), face.mesh.restPositions().col(v)) << part << " " << v;
      }
    }
  }

  const Tag& jaw = *face.tags.find(tagnames::jaw);
  std::map<int, float> jawWeight;
  for (size_t i = 0; i < jaw.vertices.size(); ++i)
  {
    jawWeight[jaw.vertices[i]] = jaw.weights[i];
  }
  evaluator.evaluate(toValues(*doc.library.find("Jaw open"), set), posed);
  int upper = 0;
  float lowestDrop = 0;
  for (int v : partVertices(face, "teeth"))
  {
    const Eigen::Vector3f moved = posed.positions.col(v) - face.mesh.restPositions().col(v);
    const float w = jawWeight.count(v) ? jawWeight[v] : 0.0f;
    EXPECT_TRUE(w == 0.0f || w == 1.0f) << "a tooth is rigid, on the skull or on the jaw";
    if (w == 0.0f)
    {
      ++upper;
      EXPECT_EQ(moved.norm(), 0.0f);
    }
    else
    {
      lowestDrop = std::max(lowestDrop, -moved.y());
    }
  }
  EXPECT_GT(upper, 100);
  EXPECT_GT(lowestDrop, 10.0f) << "the lower teeth go down with the chin";
  for (int v : partVertices(face, "tongue"))
  {
    EXPECT_EQ(jawWeight.count(v) ? jawWeight[v] : 0.0f, 1.0f);
  }

  // Behind the lips at rest (some skin in front of every part vertex); the teeth and the tongue
  // show through the open mouth.
  const TriangleMesh skinMesh = partMesh(face, "skin");
  const auto hiddenBySkin = [&](const Eigen::Matrix3Xf& positions, int v) {
    const Eigen::Vector3f p = positions.col(v);
    const float z = skinHeightAt(skinMesh, positions, p.x(), p.y(), p.z());
    return !std::isnan(z) && z > p.z();
  };
  for (const char* name : {"teeth", "gums", "tongue", "mouth"})
  {
    const std::vector<int> vertices = partVertices(face, name);
    for (size_t i = 0; i < vertices.size(); i += 5)
    {
      EXPECT_TRUE(hiddenBySkin(face.mesh.restPositions(), vertices[i]))
        << name << " vertex " << vertices[i] << " shows at rest";
    }
  }
  for (const char* name : {"teeth", "tongue"})
  {
    int shown = 0;
    for (int v : partVertices(face, name))
    {
      shown += hiddenBySkin(posed.positions, v) ? 0 : 1;
    }
    EXPECT_GT(shown, 10) << name << " cannot be seen in the open mouth";
  }
}

TEST(HeadGenerator, EveryLibraryExpressionEvaluatesWithoutNaNOrFoldedSkin)
{
  const Document doc = defaultDocument({.triangles = 8000});
  const PrimitiveSet set = doc.buildPrimitives();
  ASSERT_GE(doc.library.size(), 16);
  for (const char* name :
       {"Neutral", "Happiness", "Sadness", "Anger", "Fear", "Surprise", "Disgust", "Blink", "Wink (left)", "Jaw open",
        "Smile with open mouth", "Contempt", "Look left", "Look up", "Pucker", "Lips pressed"})
  {
    ASSERT_NE(doc.library.find(name), nullptr) << name;
  }
  PoseEvaluator evaluator(doc.face);
  PosedFace posed;
  for (const Expression& e : doc.library.expressions())
  {
    SCOPED_TRACE(e.name);
    evaluator.evaluate(toValues(e, set), posed);
    ASSERT_TRUE(posed.positions.allFinite());
    ASSERT_TRUE(posed.normals.allFinite());
    // No triangle turns over (a fold is where self-intersection starts). Known exception: at
    // the corners of a closing eye the rim vertex next to the (pinned) corner crosses below it,
    // so a sliver or two per eye may flip there; anywhere else nothing may.
    int folded = 0;
    int cornerFolds = 0;
    for (int t = 0; t < doc.face.mesh.triangleCount(); ++t)
    {
      const Eigen::Vector3f before = doc.face.mesh.restTriangleCrosses().col(t);
      const Eigen::Vector3f after = doc.face.mesh.triangleCross(posed.positions, t);
      if (before.dot(after) >= 0)
      {
        continue;
      }
      const Eigen::Vector3f p = doc.face.mesh.restPositions().col(doc.face.mesh.triangles()(0, t));
      const Eigen::Vector3f eye = p.x() > 0 ? doc.face.rig.leftEyeCentre : doc.face.rig.rightEyeCentre;
      const float dx = std::fabs(std::fabs(p.x()) - std::fabs(eye.x()));
      const bool atCorner = dx > 11.0f && dx < 16.0f && std::fabs(p.y() - eye.y()) < 7.0f;
      (atCorner ? cornerFolds : folded) += 1;
    }
    EXPECT_EQ(folded, 0);
    EXPECT_LE(cornerFolds, 4);
  }
}

} // namespace
} // namespace mien::model

namespace mien::model
{
namespace
{

TEST(MeshChecks, FindsTrianglesThatPassThroughEachOtherAndNotNeighbours)
{
  // Two triangles crossing like a plus sign, a third far away, a fourth sharing a vertex.
  Eigen::Matrix3Xf p(3, 10);
  p << 0, 2, 0, 1, 1, 1, 10, 11, 10, -1,    //
    0, 0, 2, 0.5f, 0.5f, -1, 10, 10, 11, 1, //
    0, 0, 0, -1, 1, 0, 0, 0, 0, 1;
  Eigen::Matrix3Xi t(3, 4);
  t << 0, 3, 6, 0, //
    1, 4, 7, 2,    //
    2, 5, 8, 9;
  const auto found = selfIntersections(p, t);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], std::make_pair(0, 1));
}

// hair_length 1: a bob. At the sides and the back the hair hangs to about the jaw's height, over
// the ears; in front it keeps to the hairline (the face is clear); its underside makes it a closed
// shell (the inside shows between the face and the hair), with no edge out of place.
TEST(HeadGenerator, ALongerCutHangsToTheJawOverTheEarsAndLeavesTheFaceClear)
{
  HeadParameters p;
  p.hairLength = 1.0f;
  const Face face = generateHead(p);
  const Face shortCut = generateHead({});
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  // The hair's lowest point between two angles from the front (degrees, either side).
  const auto lowestHair = [](const Face& f, float from, float to) {
    float lowest = 1e9f;
    for (int v : partVertices(f, "hair"))
    {
      const Eigen::Vector3f q = f.mesh.restPositions().col(v);
      const float degrees = std::atan2(std::fabs(q.x()), q.z()) * 180.0f / std::numbers::pi_v<float>;
      if (degrees >= from && degrees < to)
      {
        lowest = std::min(lowest, q.y());
      }
    }
    return lowest;
  };
  const float lowestAtTheSides = lowestHair(face, 80.0f, 140.0f);
  const float lowestInFront = lowestHair(face, 0.0f, 30.0f);
  const float lowestShort = lowestHair(shortCut, 80.0f, 140.0f);
  float earsLowest = 1e9f;
  for (int v : partVertices(face, "ears"))
  {
    earsLowest = std::min(earsLowest, rest(1, v));
  }
  const float mouth = rest(1, face.landmarks.find("left_mouth_corner")->vertex);
  EXPECT_LT(lowestAtTheSides, mouth - 10.0f) << "the sides hang past the mouth's height";
  EXPECT_LT(lowestAtTheSides, earsLowest - 20.0f) << "and past the ears";
  EXPECT_GT(lowestInFront, rest(1, face.landmarks.find("left_eye_outer")->vertex) + 20.0f)
    << "the forehead's hairline stays where it was";
  EXPECT_LT(lowestAtTheSides, lowestShort - 30.0f);

  const Edges hair = edgeReport(partMesh(face, "hair"));
  EXPECT_EQ(hair.nonManifoldEdges, 0);
  EXPECT_EQ(hair.inconsistentEdges, 0);
  EXPECT_EQ(hair.boundaryLoops, 0) << "a closed shell";
  EXPECT_TRUE(selfIntersections(rest, face.mesh.triangles()).empty()) << "clear of the skin and the ears";
}

// The hair is its own part, carried by the skull: Surprise raises the brows (the frontalis) by
// millimetres and leaves the hairline where it was, and the forehead's skin, which the frontalis
// draws up under the hair's edge, stays under it (the intersection test below checks that for
// every expression).
TEST(HeadGenerator, SurpriseRaisesTheBrowsButNotTheHairline)
{
  const Document doc = defaultDocument(HeadParameters{});
  const Face& face = doc.face;
  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator evaluator(face);
  PosedFace posed;
  evaluator.evaluate(toValues(*doc.library.find("Surprise"), set), posed);
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  std::set<int> hair;
  for (const MeshPart& part : face.parts)
  {
    if (part.name == "hair")
    {
      EXPECT_FALSE(part.muscles);
      for (int t : part.triangles)
      {
        for (int c = 0; c < 3; ++c)
        {
          hair.insert(face.mesh.triangles()(c, t));
        }
      }
    }
  }
  ASSERT_GT(hair.size(), 100u);
  float hairMoved = 0;
  float lowest = 1e9f;
  for (int v : hair)
  {
    hairMoved = std::max(hairMoved, (posed.positions.col(v) - rest.col(v)).norm());
    lowest = std::min(lowest, rest(1, v));
  }
  EXPECT_LT(hairMoved, 0.05f) << "the hairline stays";
  EXPECT_LT(lowest, 0.0f) << "the hair reaches down the back of the head";
  // The brows' skin, above the eyes: up by millimetres.
  const int skin = skinVertexCount(face);
  float browLift = 0;
  for (int v = 0; v < skin; ++v)
  {
    const Eigen::Vector3f p = rest.col(v);
    if (p.z() > 40.0f && std::fabs(std::fabs(p.x()) - 28.0f) < 6.0f && std::fabs(p.y() - 17.0f) < 3.0f)
    {
      browLift = std::max(browLift, posed.positions(1, v) - p.y());
    }
  }
  EXPECT_GT(browLift, 3.0f);
  // The brows (their own part, which the muscles move) go up with the skin under them.
  const auto found =
    std::find_if(face.parts.begin(), face.parts.end(), [](const MeshPart& p) { return p.name == "brows"; });
  ASSERT_NE(found, face.parts.end());
  const MeshPart& brows = *found;
  EXPECT_TRUE(brows.muscles);
  float browsLift = 1e9f;
  for (int t : brows.triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int v = face.mesh.triangles()(c, t);
      if (std::fabs(std::fabs(rest(0, v)) - 28.0f) < 4.0f)
      {
        browsLift = std::min(browsLift, posed.positions(1, v) - rest(1, v));
      }
    }
  }
  EXPECT_GT(browsLift, 0.5f * browLift);
}

// The default head is free of self-intersections at rest and in every expression of its
// library, on several parameter sets (triangle against triangle, not only folds), at the
// default resolution and at the benchmarks' 200k. Coarser heads are not held to this: at 8000
// triangles Blink still has 1-2 pairs at an eye corner, where one triangle spans the corner and
// the last upper rim vertex closes below the corner vertex next to it.
TEST(HeadGenerator, NoSelfIntersectionsAtRestOrInAnyLibraryExpression)
{
  for (const HeadParameters& parameters :
       {HeadParameters{}, HeadParameters{.faceWidth = 1.1f, .jawWidth = 1.1f},
        HeadParameters{.noseLength = 1.2f, .lipFullness = 1.3f, .eyeSize = 1.1f}, HeadParameters{.triangles = 200000}})
  {
    SCOPED_TRACE(testing::Message() << parameters.triangles << " triangles, face width " << parameters.faceWidth
                                    << ", nose length " << parameters.noseLength);
    const Document doc = defaultDocument(parameters);
    const PrimitiveSet set = doc.buildPrimitives();
    PoseEvaluator evaluator(doc.face);
    PosedFace posed;
    // Which part a triangle is in, for the message.
    const auto partOf = [&](int t) {
      for (const MeshPart& part : doc.face.parts)
      {
        if (std::binary_search(part.triangles.begin(), part.triangles.end(), t))
        {
          return part.name;
        }
      }
      return std::string("?");
    };
    const auto rest = selfIntersections(doc.face.mesh.restPositions(), doc.face.mesh.triangles());
    EXPECT_TRUE(rest.empty())
      << "rest: " << rest.size() << " pairs, first in " << partOf(rest.front().first) << " and "
      << partOf(rest.front().second) << " at "
      << doc.face.mesh.restPositions().col(doc.face.mesh.triangles()(0, rest.front().first)).transpose();
    for (const Expression& e : doc.library.expressions())
    {
      evaluator.evaluate(toValues(e, set), posed);
      const auto found = selfIntersections(posed.positions, doc.face.mesh.triangles());
      EXPECT_TRUE(found.empty()) << e.name << ": " << found.size() << " pairs, first triangles " << found.front().first
                                 << " (" << partOf(found.front().first) << ") and " << found.front().second << " ("
                                 << partOf(found.front().second) << ")";
    }
  }
}

} // namespace
} // namespace mien::model

// The muscles the default face gained beyond Waters' 18 (docs/default-face.md): their kind, side
// and order, their mirroring, and that each moves the skin where its action unit says.
namespace mien::model
{
namespace
{

struct Expected
{
  const char* name;
  MuscleKind kind;
  Side side;
};

TEST(DefaultFaceMuscles, ExistWithTheirKindAndSideLinearBeforeSphincters)
{
  const Face face = generateHead({.triangles = 4000});
  const std::vector<std::pair<std::string, Expected>> table{
    {"Left_Levator_Labii_Superioris", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Levator_Labii_Superioris", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Depressor_Labii_Inferioris", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Depressor_Labii_Inferioris", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Mentalis", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Mentalis", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Risorius", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Risorius", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Buccinator", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Buccinator", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Zygomaticus_Minor", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Zygomaticus_Minor", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Levator_Anguli_Oris", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Levator_Anguli_Oris", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Left_Procerus", {nullptr, MuscleKind::Linear, Side::Left}},
    {"Right_Procerus", {nullptr, MuscleKind::Linear, Side::Right}},
    {"Orbicularis_Oris", {nullptr, MuscleKind::Sphincter, Side::Centre}},
    {"Orbicularis_Oris_Marginalis", {nullptr, MuscleKind::Sphincter, Side::Centre}},
    {"Left_Orbicularis_Oculi", {nullptr, MuscleKind::Sphincter, Side::Left}},
    {"Right_Orbicularis_Oculi", {nullptr, MuscleKind::Sphincter, Side::Right}},
  };
  const PrimitiveSet set(face.rig);
  for (const auto& [name, want] : table)
  {
    SCOPED_TRACE(name);
    const int i = face.rig.findMuscle(name);
    ASSERT_GE(i, 18) << "after Waters' 18, which keep their places";
    const Muscle& m = face.rig.muscles[static_cast<size_t>(i)];
    EXPECT_EQ(m.kind, want.kind);
    EXPECT_EQ(m.side, want.side);
    EXPECT_FALSE(shapeFault(m).has_value());
    EXPECT_TRUE(set.find(name).has_value()) << "one primitive, named by the muscle";
    if (want.side == Side::Centre)
    {
      EXPECT_TRUE(m.mirror.empty());
      EXPECT_EQ(m.sphincter.centre.x(), 0.0f) << "a centre muscle lies on the midline";
    }
    else
    {
      EXPECT_EQ(face.rig.muscles[static_cast<size_t>(face.rig.findMuscle(m.mirror))].mirror, name);
      // The face's left is +x.
      const float x = m.kind == MuscleKind::Linear ? m.head.x() : m.sphincter.centre.x();
      EXPECT_EQ(x > 0, want.side == Side::Left);
    }
  }
  // Every linear muscle acts before every sphincter: the rings close on the lips and lids where
  // the linear muscles left them.
  bool sphincterSeen = false;
  for (const Muscle& m : face.rig.muscles)
  {
    sphincterSeen = sphincterSeen || m.kind == MuscleKind::Sphincter;
    EXPECT_FALSE(sphincterSeen && m.kind == MuscleKind::Linear) << m.name << " comes after a sphincter";
  }
}

TEST(DefaultFaceMuscles, EachPairMirrorsExactlyAcrossTheMidline)
{
  for (const HeadParameters& p : {HeadParameters{.triangles = 2000},
                                  HeadParameters{.size = 0.9f, .faceWidth = 1.1f, .jawWidth = 1.2f, .triangles = 2000}})
  {
    const Face face = generateHead(p);
    for (size_t i = 18; i < face.rig.muscles.size(); ++i)
    {
      const Muscle& m = face.rig.muscles[i];
      if (m.side != Side::Left)
      {
        continue;
      }
      SCOPED_TRACE(m.name);
      const int partner = face.rig.findMuscle(m.mirror);
      ASSERT_GE(partner, 0);
      Muscle reflected = reflectedAcrossX(m);
      const Muscle& right = face.rig.muscles[static_cast<size_t>(partner)];
      reflected.name = right.name;
      reflected.side = right.side;
      reflected.mirror = right.mirror;
      EXPECT_EQ(reflected, right);
    }
  }
}

// The skin vertex on the front (z > 0) nearest (x, y), across the view: -1 if none within 4 mm.
// Only the skin's (the first part's): the teeth behind the lips are not what a muscle moves.
int frontVertexNear(const Face& face, float x, float y)
{
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  int best = -1;
  float bestDistance = 4.0f;
  for (int v = 0; v < skinVertexCount(face); ++v)
  {
    const float d = std::hypot(rest(0, v) - x, rest(1, v) - y);
    if (rest(2, v) > 0 && d < bestDistance)
    {
      best = v;
      bestDistance = d;
    }
  }
  return best;
}

PosedFace posedWith(const Face& face, std::initializer_list<std::pair<const char*, float>> values)
{
  const PrimitiveSet set(face.rig);
  PrimitiveValues v = set.defaults();
  for (const auto& [name, value] : values)
  {
    const auto i = set.find(name);
    EXPECT_TRUE(i.has_value()) << name;
    if (i)
    {
      v[static_cast<size_t>(*i)] = value;
    }
  }
  PosedFace posed;
  PoseEvaluator(face).evaluate(v, posed);
  return posed;
}

// The mouth seam's vertices (both copies of each): the mouth's corners are its ends.
std::vector<int> mouthLine(const Face& face)
{
  std::vector<int> line;
  for (const auto& [a, b] : seamPairs(face.mesh))
  {
    line.insert(line.end(), {a, b});
  }
  return line;
}

float mouthWidth(const Face& face, const Eigen::Matrix3Xf& positions)
{
  float lo = 1e9f;
  float hi = -1e9f;
  for (int v : mouthLine(face))
  {
    lo = std::min(lo, positions(0, v));
    hi = std::max(hi, positions(0, v));
  }
  return hi - lo;
}

int leftCorner(const Face& face)
{
  int corner = -1;
  for (int v : mouthLine(face))
  {
    if (corner < 0 || face.mesh.restPositions()(0, v) > face.mesh.restPositions()(0, corner))
    {
      corner = v;
    }
  }
  return corner;
}

TEST(DefaultFaceMuscles, OrbicularisOculiRaisesTheCheekAndTheLowerLidAndNarrowsTheEye)
{
  const Face face = generateHead({.triangles = 12000});
  const Eigen::Vector3f eye = face.rig.leftEyeCentre;
  const int cheek = frontVertexNear(face, eye.x(), -14.0f);
  const int rightCheek = frontVertexNear(face, -eye.x(), -14.0f);
  // The lower and upper rims of the left opening, below and above the eye's middle (the skin's,
  // not the eyes' lining behind them).
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  int lower = -1;
  int upper = -1;
  const int skin = skinVertexCount(face);
  for (int v = 0; v < skin; ++v)
  {
    if (std::fabs(rest(0, v) - eye.x()) > 1.5f || rest(2, v) < eye.z() + 5.0f)
    {
      continue;
    }
    if (rest(1, v) < 0 && (lower < 0 || rest(1, v) > rest(1, lower)))
    {
      lower = v;
    }
    if (rest(1, v) > 0 && (upper < 0 || rest(1, v) < rest(1, upper)))
    {
      upper = v;
    }
  }
  ASSERT_GE(cheek, 0);
  ASSERT_GE(lower, 0);
  ASSERT_GE(upper, 0);
  const PosedFace posed = posedWith(face, {{"Left_Orbicularis_Oculi", 0.4f}});
  const Eigen::Matrix3Xf moved = posed.positions - rest;
  EXPECT_GT(moved(1, cheek), 1.0f) << "the cheek below the eye rises";
  EXPECT_GT(moved(1, lower), 0.4f) << "the lower lid rises";
  const float opening = rest(1, upper) - rest(1, lower);
  const float narrowed = posed.positions(1, upper) - posed.positions(1, lower);
  EXPECT_LT(narrowed, 0.85f * opening) << "the eye narrows";
  EXPECT_GT(narrowed, 0.2f * opening) << "but does not close at a smile's contraction";
  EXPECT_EQ(moved.col(rightCheek).norm(), 0.0f) << "the left ring does not reach the right eye";
}

TEST(DefaultFaceMuscles, TheMirroredPartnerMovesTheMirroredSkin)
{
  const Face face = generateHead({.triangles = 12000});
  const Eigen::Vector3f eye = face.rig.leftEyeCentre;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  for (const auto& [muscle, x, y] :
       {std::tuple{"Orbicularis_Oculi", eye.x(), -14.0f}, std::tuple{"Levator_Labii_Superioris", 10.0f, -63.0f},
        std::tuple{"Risorius", 24.0f, -71.0f}})
  {
    SCOPED_TRACE(muscle);
    const int left = frontVertexNear(face, x, y);
    const int right = frontVertexNear(face, -rest(0, left), rest(1, left));
    ASSERT_GE(right, 0);
    ASSERT_LT((rest.col(right) - Eigen::Vector3f(-rest(0, left), rest(1, left), rest(2, left))).norm(), 1e-3f)
      << "the skin is symmetric here";
    const Eigen::Vector3f l =
      posedWith(face, {{(std::string("Left_") + muscle).c_str(), 0.8f}}).positions.col(left) - rest.col(left);
    const Eigen::Vector3f r =
      posedWith(face, {{(std::string("Right_") + muscle).c_str(), 0.8f}}).positions.col(right) - rest.col(right);
    EXPECT_GT(l.norm(), 0.3f);
    EXPECT_NEAR(l.x(), -r.x(), 1e-4f);
    EXPECT_NEAR(l.y(), r.y(), 1e-4f);
    EXPECT_NEAR(l.z(), r.z(), 1e-4f);
  }
}

TEST(DefaultFaceMuscles, TheMouthsSphinctersNarrowTheMouthOrPressTheLips)
{
  const Face face = generateHead({.triangles = 12000});
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const float width = mouthWidth(face, rest);
  ASSERT_GT(width, 40.0f);
  const int upperLip = frontVertexNear(face, 0.0f, -65.0f);
  const int lowerLip = frontVertexNear(face, 0.0f, -75.0f);
  {
    const PosedFace pucker = posedWith(face, {{"Orbicularis_Oris", 0.6f}});
    EXPECT_LT(mouthWidth(face, pucker.positions), 0.8f * width) << "the ring narrows the mouth";
    EXPECT_LT(pucker.positions(1, upperLip), rest(1, upperLip));
    EXPECT_GT(pucker.positions(1, lowerLip), rest(1, lowerLip));
  }
  {
    const PosedFace pressed = posedWith(face, {{"Orbicularis_Oris_Marginalis", 0.8f}});
    EXPECT_NEAR(mouthWidth(face, pressed.positions), width, 0.05f) << "pressing does not narrow the mouth";
    EXPECT_LT(pressed.positions(1, upperLip), rest(1, upperLip) - 0.8f) << "the upper lip presses down";
    EXPECT_GT(pressed.positions(1, lowerLip), rest(1, lowerLip) + 0.8f) << "the lower lip presses up";
    for (const auto& [a, b] : seamPairs(face.mesh))
    {
      EXPECT_LT((pressed.positions.col(a) - pressed.positions.col(b)).norm(), 1e-5f) << "the mouth stays closed";
    }
  }
}

// Each linear muscle FACS adds moves a point of the skin its way at contraction 1 (left side; the
// right is its mirror, tested above): (muscle, x, y at size 1, the direction, the least move in mm).
TEST(DefaultFaceMuscles, EachLinearMuscleMovesTheSkinItsActionUnitMoves)
{
  const Face face = generateHead({.triangles = 12000});
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const int corner = leftCorner(face);
  const Eigen::Vector2f c = rest.col(corner).head<2>();
  const Eigen::Vector3f up = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f out = Eigen::Vector3f::UnitX(); // towards the face's left
  const Eigen::Vector3f back = -Eigen::Vector3f::UnitZ();
  for (const auto& [muscle, x, y, direction, least] : {
         std::tuple{"Left_Levator_Labii_Superioris", 10.0f, -63.0f, up, 1.5f}, // AU10: the upper lip up
         std::tuple{"Left_Depressor_Labii_Inferioris", 10.0f, -77.0f, Eigen::Vector3f(-up), 1.0f}, // AU16
         std::tuple{"Left_Mentalis", 5.5f, -108.0f, up, 1.0f},                                     // AU17: chin up
         std::tuple{"Left_Risorius", c.x(), c.y(), out, 1.5f},                                     // AU20
         std::tuple{"Left_Buccinator", c.x(), c.y(), back, 0.5f},                                  // AU14
         std::tuple{"Left_Zygomaticus_Minor", 19.0f, -65.0f, up, 1.0f},                            // AU11
         std::tuple{"Left_Levator_Anguli_Oris", c.x(), c.y(), up, 1.0f},                           // AU13
         std::tuple{"Left_Procerus", 11.0f, 15.0f, Eigen::Vector3f(-up), 1.0f},                    // AU4
       })
  {
    SCOPED_TRACE(muscle);
    const int v = frontVertexNear(face, x, y);
    ASSERT_GE(v, 0);
    const Eigen::Vector3f moved = posedWith(face, {{muscle, 1.0f}}).positions.col(v) - rest.col(v);
    EXPECT_GT(moved.dot(direction), least) << "moved by " << moved.transpose();
    // The left muscle leaves the right side alone, but for the mentalis and the procerus, which
    // lie beside the midline and reach across it a little.
    if (x < 8.0f)
    {
      continue;
    }
    const int mirrored = frontVertexNear(face, -rest(0, v), rest(1, v));
    ASSERT_GE(mirrored, 0);
    EXPECT_LT((posedWith(face, {{muscle, 1.0f}}).positions.col(mirrored) - rest.col(mirrored)).norm(),
              0.3f * moved.norm());
  }
}

TEST(DefaultFaceMuscles, TheLibraryUsesThemWhereTheExpressionCallsForThem)
{
  const Document doc = defaultDocument({.triangles = 2000});
  const auto value = [&](const char* expression, const char* primitive) {
    const Expression* e = doc.library.find(expression);
    EXPECT_NE(e, nullptr) << expression;
    const auto it = e ? e->values.find(primitive) : decltype(e->values.end()){};
    return e && it != e->values.end() ? it->second : 0.0f;
  };
  // A Duchenne smile: the cheek raise (AU6) with the lip corners (AU12).
  EXPECT_GT(value("Happiness", "Left_Orbicularis_Oculi"), 0.0f);
  EXPECT_EQ(value("Happiness", "Left_Orbicularis_Oculi"), value("Happiness", "Right_Orbicularis_Oculi"));
  EXPECT_GT(value("Happiness", "Left_Zygomatic_Major"), 0.0f);
  // Anger presses the lips (AU24) and lowers the brows (AU4).
  EXPECT_GT(value("Anger", "Orbicularis_Oris_Marginalis"), 0.0f);
  EXPECT_GT(value("Anger", "Left_Procerus"), 0.0f);
  // Disgust: the upper lip raised (AU10) and the nose wrinkled (AU9).
  EXPECT_GT(value("Disgust", "Left_Levator_Labii_Superioris"), 0.0f);
  EXPECT_GT(value("Disgust", "Left_Inner_Labii_Nasi"), 0.0f);
  EXPECT_GT(value("Pucker", "Orbicularis_Oris"), 0.0f);
  EXPECT_GT(value("Lips pressed", "Orbicularis_Oris_Marginalis"), 0.0f);
}

// Jaw open drops the chin (more down than back: the jaw's pivot stands for its turn and its forward
// glide); Contempt moves one mouth corner, not the nose or the chin sideways.
TEST(HeadGenerator, JawOpenDropsTheChinAndContemptMovesOnlyTheCorner)
{
  const Document doc = defaultDocument({.triangles = 8000});
  const Face& face = doc.face;
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  const PrimitiveSet set = doc.buildPrimitives();
  PoseEvaluator evaluator(face);
  PosedFace posed;
  // The front-most skin vertex on the midline at a height.
  const auto midline = [&](float y) {
    int best = -1;
    for (int v = 0; v < skinVertexCount(face); ++v)
    {
      if (std::fabs(rest(0, v)) < 1.5f && std::fabs(rest(1, v) - y) < 2.0f && (best < 0 || rest(2, v) > rest(2, best)))
      {
        best = v;
      }
    }
    return best;
  };
  const int chin = midline(-105.0f);
  ASSERT_GE(chin, 0);
  evaluator.evaluate(toValues(*doc.library.find("Jaw open"), set), posed);
  const Eigen::Vector3f drop = posed.positions.col(chin) - rest.col(chin);
  EXPECT_LT(drop.y(), -20.0f);
  EXPECT_GT(-drop.y(), -drop.z() * 1.2f) << "the chin goes back into the throat";

  evaluator.evaluate(toValues(*doc.library.find("Contempt"), set), posed);
  Eigen::Index tip = 0;
  rest.row(2).maxCoeff(&tip);
  for (const int v : {static_cast<int>(tip), chin})
  {
    EXPECT_LT(std::fabs(posed.positions(0, v) - rest(0, v)), 1.0f) << "vertex " << v << " moves sideways";
  }
  const int corner = leftCorner(face);
  EXPECT_GT((posed.positions.col(corner) - rest.col(corner)).norm(), 3.0f);
}

} // namespace
} // namespace mien::model

namespace mien::model
{
namespace
{

// The skin's colour at the front vertex nearest (x, y) (mm at size 1).
Eigen::Vector3f skinColourNear(const Face& face, float x, float y)
{
  const int v = frontVertexNear(face, x, y);
  EXPECT_GE(v, 0) << x << ", " << y;
  return v < 0 ? Eigen::Vector3f::Zero() : Eigen::Vector3f(face.skinColours.col(v));
}

// How red, whatever how light: the share of red that green lacks.
float redness(const Eigen::Vector3f& c)
{
  return (c.x() - c.y()) / std::max(c.x(), 1e-6f);
}

float luminance(const Eigen::Vector3f& c)
{
  return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
}

TEST(HeadGenerator, SkinColoursVaryLikeSkinNotLikePaint)
{
  const Document doc = defaultDocument({.triangles = 20000});
  const Face& face = doc.face;
  ASSERT_EQ(face.skinColours.cols(), face.mesh.vertexCount());
  const Eigen::Vector3f forehead = skinColourNear(face, 0, 38);
  const Eigen::Vector3f lips = skinColourNear(face, 0, -75);
  const Eigen::Vector3f noseTip = skinColourNear(face, 0, -40);
  const Eigen::Vector3f cheek = skinColourNear(face, 38, -30);
  const Eigen::Vector3f underNose = skinColourNear(face, 0, -57);
  const Eigen::Vector3f jaw = skinColourNear(face, 42, -98);
  EXPECT_GT(redness(lips), redness(forehead) + 0.12f) << "red lips";
  EXPECT_GT(redness(noseTip), redness(forehead) + 0.03f) << "a flushed nose";
  EXPECT_GT(redness(cheek), redness(forehead) + 0.03f) << "flushed cheeks";
  // Between nose and cheek the flush does not fall back to the forehead's: one field, not two
  // pasted-on circles.
  for (float x = 0; x <= 38; x += 4)
  {
    EXPECT_GT(redness(skinColourNear(face, x, -32)), redness(forehead) + 0.01f) << x;
  }
  // Under the nose, no dark smudge (a "moustache"): as light as the forehead, less red than the lips.
  EXPECT_GT(luminance(underNose), 0.93f * luminance(forehead));
  EXPECT_LT(redness(underNose), redness(lips) - 0.08f);
  // The jaw a little darker and cooler than the rest of the skin.
  EXPECT_LT(luminance(jaw), luminance(forehead) - 0.02f);
  EXPECT_GT(jaw.z() / jaw.x(), forehead.z() / forehead.x() + 0.02f);
  // Some variation over the forehead, but smooth: neighbours differ little.
  std::vector<float> values;
  for (float x = -30; x <= 30; x += 3)
  {
    values.push_back(luminance(skinColourNear(face, x, 38)));
  }
  const auto [low, high] = std::minmax_element(values.begin(), values.end());
  EXPECT_GT(*high - *low, 0.005f) << "not one flat colour";
  for (size_t i = 1; i < values.size(); ++i)
  {
    EXPECT_LT(std::fabs(values[i] - values[i - 1]), 0.02f) << "smooth, not speckled";
  }
}

} // namespace
} // namespace mien::model
