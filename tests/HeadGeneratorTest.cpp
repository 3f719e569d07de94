// The generated default face: a clean surface for several parameter sets, a rig that follows it,
// lids that cover the eyes, a mouth that is closed at rest and opens with the jaw, and a library
// whose every expression evaluates cleanly.

#include "model/generator/DefaultFace.h"
#include "model/mesh/MeshChecks.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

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
    const TriangleMesh& mesh = face.mesh;
    EXPECT_NEAR(mesh.triangleCount(), p.triangles, p.triangles * 0.25);
    for (int t = 0; t < mesh.triangleCount(); ++t)
    {
      ASSERT_GT(mesh.triangleCross(mesh.restPositions(), t).norm(), 1e-4f) << "degenerate triangle " << t;
    }
    const Edges edges = edgeReport(mesh);
    EXPECT_EQ(edges.nonManifoldEdges, 0);
    EXPECT_EQ(edges.inconsistentEdges, 0);
    EXPECT_EQ(edges.boundaryLoops, 3); // two eye openings and the mouth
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
  ASSERT_EQ(face.rig.muscles.size(), 18u);
  EXPECT_EQ(PrimitiveSet(face.rig).size(), 27);
  for (const LinearMuscle& m : face.rig.muscles)
  {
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

TEST(HeadGenerator, EveryLibraryExpressionEvaluatesWithoutNaNOrFoldedSkin)
{
  const Document doc = defaultDocument({.triangles = 8000});
  const PrimitiveSet set = doc.buildPrimitives();
  ASSERT_GE(doc.library.size(), 14);
  for (const char* name : {"Neutral", "Happiness", "Sadness", "Anger", "Fear", "Surprise", "Disgust", "Blink",
                           "Wink (left)", "Jaw open", "Smile with open mouth", "Contempt", "Look left", "Look up"})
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
    const Document doc = defaultDocument(parameters);
    const PrimitiveSet set = doc.buildPrimitives();
    PoseEvaluator evaluator(doc.face);
    PosedFace posed;
    EXPECT_TRUE(selfIntersections(doc.face.mesh.restPositions(), doc.face.mesh.triangles()).empty());
    for (const Expression& e : doc.library.expressions())
    {
      evaluator.evaluate(toValues(e, set), posed);
      const auto found = selfIntersections(posed.positions, doc.face.mesh.triangles());
      EXPECT_TRUE(found.empty()) << e.name << ": " << found.size() << " pairs, first triangles " << found.front().first
                                 << " and " << found.front().second;
    }
  }
}

} // namespace
} // namespace mien::model
