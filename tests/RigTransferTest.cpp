// Landmarks (the set, the file, the checks), the default head's own, the warp, the closest-point
// search, the known topologies and the rig transfer (model/transfer/RigTransfer.h).

#include "model/transfer/RigTransfer.h"
#include "model/base/FileFormatError.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/HeadGenerator.h"
#include "model/generator/KnownTopologies.h"
#include "model/mesh/Landmarks.h"
#include "model/mesh/MeshChecks.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/pose/PoseEvaluator.h"
#include "model/transfer/SpaceWarp.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <set>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;

const Face& defaultHead()
{
  static const Face face = generateHead({.triangles = 8000});
  return face;
}

float sizeOf(const Eigen::Matrix3Xf& x)
{
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

TEST(Landmarks, TheSetIsDefinedOnceWithMirrorsThatPairUp)
{
  const auto all = landmarkDefinitions();
  ASSERT_EQ(all.size(), 37u);
  std::set<std::string_view> names;
  for (const LandmarkDefinition& d : all)
  {
    EXPECT_TRUE(names.insert(d.name).second) << d.name;
    EXPECT_FALSE(d.description.empty()) << d.name;
    const LandmarkDefinition* mirror = findLandmarkDefinition(d.mirror);
    ASSERT_NE(mirror, nullptr) << d.name;
    EXPECT_EQ(mirror->mirror, d.name);
    EXPECT_EQ(mirror->optional, d.optional);
    EXPECT_EQ(d.name.starts_with("left_"), mirror->name.starts_with("right_")) << d.name;
  }
  EXPECT_EQ(findLandmarkDefinition("nose"), nullptr);
  Landmarks l;
  EXPECT_THROW(l.set({"nose", 1, {}}), std::invalid_argument);
  l.set({"chin", 3, {}});
  l.set({"crown", 1, {}});
  ASSERT_EQ(l.size(), 2);
  EXPECT_EQ(l.list()[0].name, "crown"); // in the definitions' order, whatever the order of setting
  l.set({"chin", 4, {}});
  EXPECT_EQ(l.find("chin")->vertex, 4);
}

TEST(Landmarks, TheFileRoundTripsAndRefusesBadValuesByName)
{
  Landmarks l;
  l.set({"nose_tip", 12, {}});
  l.set({"chin", -1, Eigen::Vector3f(0.1f, -2.5f, 3.0f)});
  const LandmarkFile back = readLandmarksJson(landmarksToJson(l), "l.json", 100);
  EXPECT_EQ(back.landmarks, l);
  const auto refused = [](const std::string& text, const std::string& expected) {
    try
    {
      readLandmarksJson(text, "l.json", 100);
      ADD_FAILURE() << "accepted " << text;
    }
    catch (const FileFormatError& e)
    {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  const std::string head = R"({"format": "mien-landmarks", "version": 1, "landmarks": )";
  refused(head + R"({"nose_tipp": 3}})", "l.json: /landmarks/nose_tipp: not a landmark's name");
  refused(head + R"({"nose_tip": 100}})", "/landmarks/nose_tip");
  refused(head + R"({"nose_tip": -2}})", "/landmarks/nose_tip");
  refused(head + R"({"nose_tip": [1, 2]}})", "/landmarks/nose_tip");
  refused(head + R"({"nose_tip": "x"}})", "/landmarks/nose_tip: expected a vertex index in [0, 100) or [x, y, z]");
  refused(head + R"({"nose_tip": 3, "nose_tip": 4}})", "the key \"nose_tip\" appears twice");
  refused(R"({"format": "mien", "version": 1, "landmarks": {}})", "/format");
  refused(head + R"({}, "extra": 1})", "extra");
}

TEST(Landmarks, UnusableSetsAreRefusedNamingTheLandmark)
{
  const Face& face = defaultHead();
  ASSERT_FALSE(landmarkFault(face.landmarks, face.mesh, "head").has_value());
  Landmarks missing = face.landmarks;
  missing.remove("left_mouth_corner");
  EXPECT_NE(landmarkFault(missing, face.mesh, "head")->find("landmark left_mouth_corner is missing"),
            std::string::npos);
  Landmarks optional = face.landmarks;
  optional.remove("left_ear");
  EXPECT_FALSE(landmarkFault(optional, face.mesh, "head").has_value()); // ears are optional
  Landmarks twice = face.landmarks;
  twice.set({"chin", twice.find("nose_tip")->vertex, {}});
  EXPECT_NE(landmarkFault(twice, face.mesh, "head")->find("nose_tip and chin are at the same vertex"),
            std::string::npos);
  Landmarks off = face.landmarks;
  off.set({"chin", -1, Eigen::Vector3f(0, 0, 1e4f)});
  EXPECT_NE(landmarkFault(off, face.mesh, "head")->find("landmark chin is"), std::string::npos);
  Landmarks beyond = face.landmarks;
  beyond.set({"chin", face.mesh.vertexCount(), {}});
  EXPECT_NE(landmarkFault(beyond, face.mesh, "head")->find("landmark chin is vertex"), std::string::npos);
  // All on one line: every landmark a point along x.
  Landmarks line;
  float t = 0;
  for (const LandmarkDefinition& d : landmarkDefinitions())
  {
    line.set({std::string(d.name), -1, Eigen::Vector3f(t += 1.0f, 0, 0)});
  }
  const auto lineFault = landmarkFault(line, face.mesh, "head");
  ASSERT_TRUE(lineFault.has_value());
  EXPECT_NE(lineFault->find("one line"), std::string::npos) << *lineFault;
}

TEST(Landmarks, TheDefaultHeadPlacesItsOwnWhereTheirDescriptionsSay)
{
  const Face& face = defaultHead();
  const Eigen::Matrix3Xf& x = face.mesh.restPositions();
  ASSERT_EQ(face.landmarks.size(), 37);
  const auto at = [&](const char* name) { return landmarkPosition(*face.landmarks.find(name), x); };
  // The pairs mirror each other across x = 0; the midline ones are on it.
  for (const LandmarkDefinition& d : landmarkDefinitions())
  {
    const Eigen::Vector3f p = at(std::string(d.name).c_str());
    const Eigen::Vector3f q = at(std::string(d.mirror).c_str());
    EXPECT_LT((p - Eigen::Vector3f(-q.x(), q.y(), q.z())).norm(), 1.0f) << d.name;
    if (d.name.starts_with("left_"))
    {
      EXPECT_GT(p.x(), 5.0f) << d.name << " is on the subject's left, +x";
    }
  }
  EXPECT_GT(at("nose_tip").z(), at("nasion").z() + 15.0f);
  EXPECT_GT(at("nasion").y(), at("nose_tip").y());
  EXPECT_GT(at("glabella").y(), at("nasion").y());
  EXPECT_GT(at("forehead").y(), at("glabella").y());
  EXPECT_GT(at("crown").y(), at("forehead").y());
  EXPECT_GT(at("subnasale").y(), at("upper_lip_outer").y());
  EXPECT_GT(at("upper_lip_outer").y(), at("lower_lip_outer").y());
  EXPECT_GT(at("lower_lip_outer").y(), at("chin").y());
  EXPECT_GT(at("chin").y(), at("menton").y());
  EXPECT_GT(at("menton").y(), at("neck").y());
  EXPECT_NEAR(at("left_mouth_corner").y(), at("upper_lip_inner").y(), 1e-3f);
  EXPECT_GT(at("left_eye_outer").x(), at("left_eye_inner").x() + 15.0f);
  EXPECT_GT(at("left_upper_lid").y(), at("left_lower_lid").y());
  EXPECT_GT(at("left_brow_middle").y(), at("left_upper_lid").y() + 5.0f);
  EXPECT_GT(at("left_ear").x(), at("left_cheekbone").x() + 10.0f);
  EXPECT_LT(at("left_ear").z(), at("left_jaw_angle").z());
  // The menton is under the chin, not down the throat.
  EXPECT_LT(at("chin").y() - at("menton").y(), 30.0f);
}

TEST(SurfaceLocator, FindsTheClosestPointAsABruteForceSearchDoes)
{
  const Face& face = defaultHead();
  const SurfaceLocator locator(face.mesh.restPositions(), face.mesh.triangles());
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(-150.0f, 150.0f);
  for (int i = 0; i < 40; ++i)
  {
    const Eigen::Vector3f p(u(random), u(random), u(random));
    float best = 3.4e38f;
    for (int t = 0; t < face.mesh.triangleCount(); ++t)
    {
      Eigen::Vector3f bary;
      const auto tri = face.mesh.triangles().col(t);
      const Eigen::Vector3f q =
        closestPointOnTriangle(p, face.mesh.restPositions().col(tri[0]), face.mesh.restPositions().col(tri[1]),
                               face.mesh.restPositions().col(tri[2]), bary);
      best = std::min(best, (q - p).norm());
    }
    const SurfacePoint found = locator.closest(p);
    ASSERT_GE(found.triangle, 0);
    EXPECT_NEAR(found.distance, best, 1e-3f);
    EXPECT_NEAR(found.barycentric.sum(), 1.0f, 1e-5f);
    EXPECT_EQ(locator.closest(p, 0.5f * best).triangle, -1); // nothing that near
  }
}

TEST(SpaceWarp, RecoversASimilarityAndPassesThroughItsControlPoints)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Eigen::Matrix3Xf from(3, 30);
  for (Eigen::Index i = 0; i < from.cols(); ++i)
  {
    from.col(i) = Eigen::Vector3f(u(random), u(random), u(random)) * 80.0f;
  }
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.4f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3f t(5, -7, 11);
  Eigen::Matrix3Xf to = ((0.1f * r) * from).colwise() + t;
  const SpaceWarp similarity = SpaceWarp::similarity(from, to);
  EXPECT_NEAR(similarity.similarityScale(), 0.1, 1e-5);
  const Eigen::Vector3f probe(10, 20, -30);
  EXPECT_LT((similarity(probe) - (0.1f * r * probe + t)).norm(), 1e-4f);
  // Bend the targets; the spline passes through every one and its derivative is the derivative.
  for (Eigen::Index i = 0; i < to.cols(); ++i)
  {
    to.col(i) += Eigen::Vector3f(0.3f * std::sin(from(0, i) * 0.05f), 0, 0.2f * std::cos(from(1, i) * 0.04f));
  }
  const SpaceWarp spline = similarity.withSpline(from, to, std::vector<float>(30, 0.0f));
  for (Eigen::Index i = 0; i < to.cols(); ++i)
  {
    EXPECT_LT((spline(from.col(i)) - to.col(i)).norm(), 1e-4f) << i;
  }
  const Eigen::Matrix3f j = spline.jacobian(probe);
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3f h = Eigen::Vector3f::Unit(k) * 0.01f;
    const Eigen::Vector3f fd = (spline(probe + h) - spline(probe - h)) / 0.02f;
    EXPECT_LT((fd - j.col(k)).norm(), 1e-3f) << k;
  }
  EXPECT_NEAR(spline.localScale(probe), 0.1f, 0.02f);
}

// Every point of the rig, relative to the head's size.
float rigDistance(const Face& a, const Face& b)
{
  float worst = 0.0f;
  const auto d = [&](const Eigen::Vector3f& p, const Eigen::Vector3f& q) { worst = std::max(worst, (p - q).norm()); };
  for (size_t i = 0; i < a.rig.muscles.size(); ++i)
  {
    const Muscle& m = a.rig.muscles[i];
    const Muscle& n = b.rig.muscles[i];
    d(m.head, n.head);
    d(m.tail, n.tail);
    worst = std::max({worst, std::fabs(m.falloffStart - n.falloffStart), std::fabs(m.falloffEnd - n.falloffEnd)});
    d(m.sphincter.centre, n.sphincter.centre);
    worst = std::max({worst, std::fabs(m.sphincter.semiAxisX - n.sphincter.semiAxisX),
                      std::fabs(m.sphincter.semiAxisY - n.sphincter.semiAxisY)});
    d(m.sheet.origin, n.sheet.origin);
  }
  for (const Pivot p : allPivots)
  {
    d(a.rig.pivot(p), b.rig.pivot(p));
  }
  return worst / sizeOf(a.mesh.restPositions());
}

TEST(RigTransfer, AFaceTransferredOntoItselfGetsItsOwnRigBack)
{
  const Face& face = defaultHead();
  Face target = meshOnlyFace(face.mesh);
  target.parts = face.parts; // its teeth, gums, tongue and lining, by name
  RigTransferReport report;
  const Face rigged = transferRig(face, target, face.landmarks, {}, &report);
  EXPECT_LT(report.landmarkMax / sizeOf(face.mesh.restPositions()), 1e-5f);
  ASSERT_EQ(rigged.rig.muscles.size(), face.rig.muscles.size());
  EXPECT_LT(rigDistance(face, rigged), 1e-4f);
  for (size_t i = 0; i < face.rig.muscles.size(); ++i)
  {
    EXPECT_NEAR(rigged.rig.muscles[i].zoneDegrees, face.rig.muscles[i].zoneDegrees, 1e-4f);
  }
  ASSERT_EQ(rigged.tags.tags().size(), face.tags.tags().size());
  for (const Tag& tag : face.tags.tags())
  {
    const Tag* carried = rigged.tags.find(tag.name);
    ASSERT_NE(carried, nullptr) << tag.name;
    std::vector<float> a(static_cast<size_t>(face.mesh.vertexCount()), 0.0f), b = a;
    for (size_t i = 0; i < tag.vertices.size(); ++i)
    {
      a[static_cast<size_t>(tag.vertices[i])] = tag.weights[i];
    }
    for (size_t i = 0; i < carried->vertices.size(); ++i)
    {
      b[static_cast<size_t>(carried->vertices[i])] = carried->weights[i];
    }
    // The skin's weights come back; the parts inside the mouth go by the rule for inner parts
    // (the lower row of teeth and what lies below the mouth line with the jaw), not by reading.
    std::vector<char> inner(a.size(), 0);
    for (const MeshPart& part : face.parts)
    {
      if (isInnerPartName(part.name))
      {
        for (const int t : part.triangles)
        {
          for (int k = 0; k < 3; ++k)
          {
            inner[static_cast<size_t>(face.mesh.triangles()(k, t))] = 1;
          }
        }
      }
    }
    float worst = 0.0f;
    for (size_t v = 0; v < a.size(); ++v)
    {
      if (!inner[v])
      {
        worst = std::max(worst, std::fabs(a[v] - b[v]));
      }
    }
    EXPECT_LT(worst, 1e-4f) << tag.name;
  }
  EXPECT_EQ(rigged.landmarks, face.landmarks);
  EXPECT_EQ(rigged.leftEye.vertexCount(), face.leftEye.vertexCount());
}

TEST(RigTransfer, AMovedAndScaledHeadGetsTheRigMovedAndScaledAndItsLidsClose)
{
  const Face& face = defaultHead();
  // The same head in centimetres, turned and moved: what a user's file might be.
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Eigen::Vector3f t(2, -3, 4);
  const auto move = [&](const Eigen::Vector3f& p) { return Eigen::Vector3f(0.1f * (r * p) + t); };
  Eigen::Matrix3Xf moved = face.mesh.restPositions();
  for (Eigen::Index v = 0; v < moved.cols(); ++v)
  {
    moved.col(v) = move(moved.col(v));
  }
  Face target = meshOnlyFace(TriangleMesh(moved, face.mesh.triangles()));
  target.parts = face.parts;
  const Face rigged = transferRig(face, target, face.landmarks);
  const float size = sizeOf(moved);
  float worst = 0.0f;
  for (size_t i = 0; i < face.rig.muscles.size(); ++i)
  {
    const Muscle& m = face.rig.muscles[i];
    const Muscle& n = rigged.rig.muscles[i];
    if (m.kind == MuscleKind::Linear)
    {
      worst = std::max(worst, (n.tail - move(m.tail)).norm());
      worst = std::max(worst, (n.head - move(m.head)).norm());
      EXPECT_NEAR(n.falloffEnd, 0.1f * m.falloffEnd, 1e-3f * m.falloffEnd) << m.name;
    }
    else if (m.kind == MuscleKind::Sphincter)
    {
      worst = std::max(worst, (n.sphincter.centre - move(m.sphincter.centre)).norm());
      EXPECT_NEAR(n.sphincter.semiAxisX, 0.1f * m.sphincter.semiAxisX, 1e-3f * m.sphincter.semiAxisX) << m.name;
      EXPECT_NEAR(n.sphincter.depth, 0.1f * m.sphincter.depth, 1e-3f * m.sphincter.depth) << m.name;
    }
  }
  EXPECT_LT(worst / size, 1e-4f);
  EXPECT_LT((rigged.rig.jaw.axis - r * face.rig.jaw.axis).norm(), 1e-4f);
  EXPECT_LT((rigged.rig.leftEyeCentre - move(face.rig.leftEyeCentre)).norm() / size, 1e-4f);
  // The wrinkles read across onto the same skin, their depths in centimetres (the poses below
  // match only if they are).
  ASSERT_EQ(rigged.rig.wrinkles.size(), face.rig.wrinkles.size());
  ASSERT_FALSE(face.rig.wrinkles.empty());
  for (size_t i = 0; i < face.rig.wrinkles.size(); ++i)
  {
    const Wrinkle& from = face.rig.wrinkles[i];
    const Wrinkle& to = rigged.rig.wrinkles[i];
    EXPECT_EQ(to.muscle, from.muscle);
    EXPECT_NEAR(*std::min_element(to.depths.begin(), to.depths.end()),
                0.1f * *std::min_element(from.depths.begin(), from.depths.end()), 1e-3f)
      << from.name;
  }
  // The posed rigged head is the posed source, moved: Happiness and Blink act the same.
  const Document source = defaultDocument({.triangles = 8000});
  const PrimitiveSet primitives(rigged.rig);
  for (const char* name : {"Happiness", "Blink"})
  {
    const Expression* e = source.library.find(name);
    ASSERT_NE(e, nullptr) << name;
    const PrimitiveValues values = toValues(*e, primitives);
    PosedFace a, b;
    PoseEvaluator::evaluateReference(face, values, a);
    PoseEvaluator::evaluateReference(rigged, values, b);
    float off = 0.0f;
    Eigen::Index worstVertex = 0;
    // The skin (the parts inside the mouth go by the inner parts' rule: RigTransfer.h).
    std::vector<char> inner(static_cast<size_t>(a.positions.cols()), 0);
    for (const MeshPart& part : face.parts)
    {
      for (const int triangle : part.triangles)
      {
        for (int k = 0; k < 3; ++k)
        {
          inner[static_cast<size_t>(face.mesh.triangles()(k, triangle))] = isInnerPartName(part.name) ? 1 : 0;
        }
      }
    }
    for (Eigen::Index v = 0; v < a.positions.cols(); ++v)
    {
      if (inner[static_cast<size_t>(v)])
      {
        continue;
      }
      const float distance = (b.positions.col(v) - move(a.positions.col(v))).norm();
      if (distance > off)
      {
        off = distance;
        worstVertex = v;
      }
    }
    SCOPED_TRACE("worst at rest position " + std::to_string(face.mesh.restPositions()(0, worstVertex)) + ", " +
                 std::to_string(face.mesh.restPositions()(1, worstVertex)) + ", " +
                 std::to_string(face.mesh.restPositions()(2, worstVertex)));
    EXPECT_LT(off / size, 2e-4f) << name;
  }
}

// A face mask has nothing behind its lips. Asked to (`carryMouth`), the transfer carries the
// source's teeth, gums, tongue and mouth lining in through the warp, after the target's own
// vertices; the jaw takes the lower teeth and the tongue, the upper teeth stay. Not asked, the
// mesh is the target's and a note says how.
TEST(RigTransfer, AFaceWithNoMouthPartsGetsTheSourcesWhenAsked)
{
  const Face& face = defaultHead();
  const MeshPart& skinPart = face.parts.front();
  ASSERT_EQ(skinPart.name, "skin");
  Eigen::Matrix3Xi skinTriangles(3, static_cast<Eigen::Index>(skinPart.triangles.size()));
  for (size_t i = 0; i < skinPart.triangles.size(); ++i)
  {
    skinTriangles.col(static_cast<Eigen::Index>(i)) = face.mesh.triangles().col(skinPart.triangles[i]);
  }
  const int skinVertices = skinTriangles.maxCoeff() + 1; // the generator puts the parts' vertices after
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.2f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const auto move = [&](const Eigen::Vector3f& p) { return Eigen::Vector3f(0.1f * (r * p)); };
  Eigen::Matrix3Xf moved(3, skinVertices);
  for (int v = 0; v < skinVertices; ++v)
  {
    moved.col(v) = move(face.mesh.restPositions().col(v));
  }
  const Face target = meshOnlyFace(TriangleMesh(moved, skinTriangles));

  RigTransferReport plainReport;
  const Face plain = transferRig(face, target, face.landmarks, {}, &plainReport);
  EXPECT_EQ(plain.mesh.vertexCount(), skinVertices);
  EXPECT_TRUE(std::any_of(plainReport.notes.begin(), plainReport.notes.end(),
                          [](const std::string& note) { return note.find("--mouth") != std::string::npos; }));

  RigTransferOptions options;
  options.carryMouth = true;
  const Face rigged = transferRig(face, target, face.landmarks, options);
  ASSERT_GT(rigged.mesh.vertexCount(), skinVertices);
  EXPECT_EQ(rigged.mesh.restPositions().leftCols(skinVertices), moved) << "the target's own vertices are as given";
  std::vector<std::string> names;
  for (const MeshPart& part : rigged.parts)
  {
    names.push_back(part.name);
    EXPECT_EQ(part.muscles, part.name == "skin") << part.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"skin", "teeth", "gums", "tongue", "mouth"}));
  EXPECT_EQ(rigged.parts.front().triangles.size(), skinPart.triangles.size());
  // Where the warp (nearly this similarity) puts them: the source's parts, moved.
  const float size = sizeOf(moved);
  const Eigen::Matrix3Xf& x = rigged.mesh.restPositions();
  const auto vertexOf = [&](const std::string& part, bool lowest) {
    int best = -1;
    for (const MeshPart& p : rigged.parts)
    {
      for (int t : p.name == part ? p.triangles : std::vector<int>{})
      {
        for (int c = 0; c < 3; ++c)
        {
          const int v = rigged.mesh.triangles()(c, t);
          if (best < 0 || (lowest ? x(1, v) < x(1, best) : x(1, v) > x(1, best)))
          {
            best = v;
          }
        }
      }
    }
    return best;
  };
  const int chin = vertexOf("teeth", true), crown = vertexOf("teeth", false);
  ASSERT_GE(chin, skinVertices);
  EXPECT_GT(x(1, crown) - x(1, chin), 0.02f * size) << "upper and lower teeth";
  // Inside the head at rest: no carried triangle crosses the skin.
  EXPECT_TRUE(selfIntersections(x, rigged.mesh.triangles()).empty());
  // The jaw opens the mouth: the lowest tooth goes down, the highest stays.
  const PrimitiveSet set(rigged.rig);
  PrimitiveValues open = set.defaults();
  open[static_cast<size_t>(*set.find("jaw"))] = 15.0f;
  PosedFace posed;
  PoseEvaluator(rigged).evaluate(open, posed);
  EXPECT_LT(posed.positions(1, chin), x(1, chin) - 0.01f * size);
  EXPECT_EQ(posed.positions.col(crown), x.col(crown));
}

TEST(RigTransfer, RefusesUnusableLandmarksNamingThem)
{
  const Face& face = defaultHead();
  Landmarks missing = face.landmarks;
  missing.remove("nose_tip");
  try
  {
    transferRig(face, meshOnlyFace(face.mesh), missing);
    FAIL() << "accepted landmarks without a nose tip";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("the target's landmarks: landmark nose_tip is missing"), std::string::npos)
      << e.what();
  }
}

TEST(RigTransfer, InnerPartsAreToldByName)
{
  for (const char* inner : {"M_Teeth", "M_GumsTongue", "M_ScleraLeft", "M_EyeLashes", "lacrimal", "Mouth socket"})
  {
    EXPECT_TRUE(isInnerPartName(inner)) << inner;
  }
  for (const char* outer : {"M_Face", "M_BackHead", "skin", "head"})
  {
    EXPECT_FALSE(isInnerPartName(outer)) << outer;
  }
}

TEST(KnownTopologies, TheirFilesReadAndAMeshOfOtherShapeIsNotTakenForThem)
{
  const auto& known = knownTopologies();
  ASSERT_EQ(known.size(), 2u);
  for (const LandmarkFile& file : known)
  {
    ASSERT_TRUE(file.topology.has_value());
    EXPECT_GE(file.landmarks.size(), 33) << file.topology->name;
  }
  // A mesh with MediaPipe's counts but not its shape: points on a line of triangles.
  Eigen::Matrix3Xf x(3, 468);
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    x.col(v) = Eigen::Vector3f(static_cast<float>(v), static_cast<float>(v % 7), static_cast<float>(v % 3));
  }
  Eigen::Matrix3Xi t(3, 898);
  for (Eigen::Index i = 0; i < t.cols(); ++i)
  {
    t.col(i) = Eigen::Vector3i(static_cast<int>(i % 466), static_cast<int>(i % 466) + 1, static_cast<int>(i % 466) + 2);
  }
  std::string why;
  EXPECT_FALSE(recogniseTopology(TriangleMesh(x, t), &why).has_value());
  EXPECT_NE(why.find("has the counts of MediaPipe canonical face but not its shape"), std::string::npos) << why;
}

TEST(KnownTopologies, TheRealMeshesAreRecognisedAndRigged)
{
  const fs::path data = fs::path(MIEN_SHARED_DATA);
  const fs::path ict = data / "ict-facekit" / "generic_neutral_mesh.obj";
  const fs::path mediapipe = data / "mediapipe" / "canonical_face_model.obj";
  if (!fs::exists(ict) || !fs::exists(mediapipe))
  {
    GTEST_SKIP() << "ICT-FaceKit's and MediaPipe's meshes are not beside the checkout (" << data << ")";
  }
  for (const fs::path& file : {ict, mediapipe})
  {
    const Face target = meshOnlyFace(readObj(file));
    const auto known = recogniseTopology(target.mesh);
    ASSERT_TRUE(known.has_value()) << file;
    EXPECT_FALSE(landmarkFault(known->landmarks, target.mesh, file.string()).has_value());
    RigTransferReport report;
    const Face rigged = transferRig(defaultHead(), target, known->landmarks, {}, &report);
    const float size = sizeOf(target.mesh.restPositions());
    EXPECT_LT(report.landmarkRms / size, 0.01f) << file;
    EXPECT_EQ(rigged.rig.muscles.size(), defaultHead().rig.muscles.size());
    // The rig is symmetric where both heads are: the jaw tag weighs the two sides alike.
    const Tag* jaw = rigged.tags.find("jaw");
    ASSERT_NE(jaw, nullptr);
    double left = 0, right = 0;
    float middle = 0;
    for (size_t i = 0; i < jaw->vertices.size(); ++i)
    {
      const float x = target.mesh.restPositions()(0, jaw->vertices[i]);
      if (x > 1e-4f * size)
      {
        left += jaw->weights[i];
      }
      else if (x < -1e-4f * size)
      {
        right += jaw->weights[i];
      }
      else
      {
        middle += jaw->weights[i];
      } // the midline counts for neither
    }
    EXPECT_NEAR(left / right, 1.0, 0.1) << file;
    EXPECT_GT(left + right + middle, 10.0) << file;
  }
}

} // namespace
} // namespace mien::model
