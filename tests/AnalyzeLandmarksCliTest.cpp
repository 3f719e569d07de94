// `mien analyze --landmarks L.json [--target MESH]` and `--points P.csv`: sparse targets. The
// default face posed by a library expression, its 37 landmarks written as points (as a tracker
// would give them) or as vertex indices on the posed mesh, or some of its vertices written as
// points, is analysed back to that expression's values; a folder of such frames becomes a clip;
// bad files are refused naming the landmark or the line, and nothing is written.

#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/mesh/Landmarks.h"
#include "model/pose/PoseEvaluator.h"
#include "support/RunCommand.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

class AnalyzeLandmarks : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const model::PrimitiveSet set = face_.buildPrimitives();
    model::PoseEvaluator::evaluateReference(face_.face, model::toValues(*face_.library.find("Happiness"), set), happy_);
  }

  // The face's landmarks where Happiness puts them, as points.
  model::Landmarks posedPoints() const
  {
    model::Landmarks points;
    for (const model::Landmark& l : face_.face.landmarks.list())
    {
      points.set({l.name, -1, happy_.positions.col(l.vertex)});
    }
    return points;
  }

  // Every 50th vertex of the skin where `posed` puts it, as a points file.
  void writePoints(const fs::path& path, const model::PosedFace& posed) const
  {
    std::ofstream out(path);
    out << "vertex,x,y,z\n";
    for (int v = 0; v < face_.face.mesh.vertexCount(); v += 50)
    {
      const Eigen::Vector3f p = posed.positions.col(v);
      out << v << "," << p.x() << "," << p.y() << "," << p.z() << "\n";
    }
  }

  testing::TemporaryFolder folder_{"mien-landmarks"};
  const fs::path dir_ = folder_.path();
  const model::Document face_ = model::defaultDocument();
  model::PosedFace happy_;
};

TEST_F(AnalyzeLandmarks, TrackedPointsOrIndicesOnAPosedMeshGiveTheExpressionBack)
{
  const fs::path points = dir_ / "happy-points.json";
  model::saveLandmarksFile(posedPoints(), points.string());
  const fs::path out = dir_ / "fitted.mien";
  const testing::RunResult r =
    testing::runMien("analyze --landmarks " + points.string() + " --name Tracked -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(37 landmarks)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("explained   100.00%"), std::string::npos) << r.output;
  // The fitted expression poses the landmarks where Happiness does (within 1e-4 of the head's size).
  const model::Document fitted = model::loadProject(out).document;
  const model::Expression* kept = fitted.library.find("Tracked");
  ASSERT_NE(kept, nullptr);
  model::PosedFace got;
  model::PoseEvaluator::evaluateReference(fitted.face, model::toValues(*kept, fitted.buildPrimitives()), got);
  const Eigen::Matrix3Xf& rest = fitted.face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  for (const model::Landmark& l : fitted.face.landmarks.list())
  {
    EXPECT_LT((got.positions.col(l.vertex) - happy_.positions.col(l.vertex)).norm(), 1e-4f * size) << l.name;
  }

  // The same landmarks as vertex indices on the posed mesh (a scanned expression).
  const fs::path mesh = dir_ / "happy.obj";
  ASSERT_EQ(testing::runMien("export --face-only -e Happiness -o " + mesh.string()).exitCode, 0);
  const fs::path indices = dir_ / "indices.json";
  model::saveLandmarksFile(face_.face.landmarks, indices.string());
  const testing::RunResult onMesh =
    testing::runMien("analyze --target " + mesh.string() + " --landmarks " + indices.string());
  ASSERT_EQ(onMesh.exitCode, 0) << onMesh.output;
  EXPECT_NE(onMesh.output.find("indices.json on " + mesh.string()), std::string::npos) << onMesh.output;
  EXPECT_NE(onMesh.output.find("explained   100.00%"), std::string::npos) << onMesh.output;
}

TEST_F(AnalyzeLandmarks, AMaskMayBeAPartOfTheFace)
{
  const fs::path mesh = dir_ / "happy.obj";
  ASSERT_EQ(testing::runMien("export --face-only -e Happiness -o " + mesh.string()).exitCode, 0);
  // The skin alone (not the mouth's parts, ears, hair or lids' lining) still gives Happiness.
  const testing::RunResult skin = testing::runMien("analyze --target " + mesh.string() + " --mask skin");
  ASSERT_EQ(skin.exitCode, 0) << skin.output;
  EXPECT_NE(skin.output.find("explained   100.00%"), std::string::npos) << skin.output;
  const testing::RunResult nose = testing::runMien("analyze --target " + mesh.string() + " --mask nose");
  EXPECT_EQ(nose.exitCode, 1);
  EXPECT_NE(nose.output.find("--mask nose: no tag or part of that name (the face's tags: jaw, left_eyelid, "
                             "right_eyelid; its parts: skin, teeth"),
            std::string::npos)
    << nose.output;
}

TEST_F(AnalyzeLandmarks, BadLandmarkTargetsAreRefusedNamingTheLandmarkAndWriteNothing)
{
  const fs::path out = dir_ / "never.mien";
  // A name the face has no landmark for: the landmark file reader refuses names outside the set,
  // so the face here is one rigged with fewer landmarks (the default face's without its ears).
  model::Document fewer = face_;
  fewer.face.landmarks.remove("left_ear");
  const fs::path project = dir_ / "fewer.mien";
  model::saveProject(fewer, project);
  const fs::path points = dir_ / "points.json";
  model::saveLandmarksFile(posedPoints(), points.string());
  testing::RunResult r =
    testing::runMien("analyze " + project.string() + " --landmarks " + points.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("points.json: landmark left_ear: the face has no landmark of that name"), std::string::npos)
    << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A vertex index with no mesh to find it on.
  const fs::path indices = dir_ / "indices.json";
  model::saveLandmarksFile(face_.face.landmarks, indices.string());
  r = testing::runMien("analyze --landmarks " + indices.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("a vertex index"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give the mesh with --target"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A mask with a sparse target; a file that is not a landmarks file.
  r = testing::runMien("analyze --landmarks " + points.string() + " --mask jaw");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--mask"), std::string::npos) << r.output;
  const fs::path broken = dir_ / "broken.json";
  std::FILE* f = std::fopen(broken.string().c_str(), "w");
  std::fputs(R"({"format": "mien-landmarks", "version": 1, "landmarks": {"nose_tip": [0, "up", 0]}})", f);
  std::fclose(f);
  r = testing::runMien("analyze --landmarks " + broken.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nose_tip"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(AnalyzeLandmarks, VertexPointsGiveTheExpressionBack)
{
  const fs::path points = dir_ / "happy.csv";
  writePoints(points, happy_);
  const fs::path out = dir_ / "fitted.mien";
  const testing::RunResult r =
    testing::runMien("analyze --points " + points.string() + " --name Tracked -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const int count = (face_.face.mesh.vertexCount() + 49) / 50;
  EXPECT_NE(r.output.find("(" + std::to_string(count) + " vertices)"), std::string::npos) << r.output;
  const model::Document fitted = model::loadProject(out).document;
  const model::Expression* kept = fitted.library.find("Tracked");
  ASSERT_NE(kept, nullptr);
  model::PosedFace got;
  model::PoseEvaluator::evaluateReference(fitted.face, model::toValues(*kept, fitted.buildPrimitives()), got);
  const Eigen::Matrix3Xf& rest = fitted.face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  // The whole face, not only the points given, is posed as Happiness poses it.
  EXPECT_LT((got.positions - happy_.positions).colwise().norm().maxCoeff(), 1e-3f * size);
}

TEST_F(AnalyzeLandmarks, AFolderOfTrackedFramesBecomesAClip)
{
  // Five frames of a smile rising, as a tracker's landmark points and (the last two) vertex points.
  const model::PrimitiveSet set = face_.buildPrimitives();
  const model::PrimitiveValues happy = model::toValues(*face_.library.find("Happiness"), set);
  const model::PrimitiveValues rest = set.defaults();
  const fs::path frames = dir_ / "take";
  fs::create_directory(frames);
  std::vector<model::PosedFace> want(5);
  for (int f = 0; f < 5; ++f)
  {
    model::PrimitiveValues values = rest;
    for (size_t i = 0; i < values.size(); ++i)
    {
      values[i] = rest[i] + 0.25f * static_cast<float>(f) * (happy[i] - rest[i]);
    }
    model::PoseEvaluator::evaluateReference(face_.face, values, want[static_cast<size_t>(f)]);
    if (f < 3)
    {
      model::Landmarks points;
      for (const model::Landmark& l : face_.face.landmarks.list())
      {
        points.set({l.name, -1, want[static_cast<size_t>(f)].positions.col(l.vertex)});
      }
      model::saveLandmarksFile(points, (frames / ("frame_" + std::to_string(f + 1) + ".json")).string());
    }
    else
    {
      writePoints(frames / ("frame_" + std::to_string(f + 1) + ".csv"), want[static_cast<size_t>(f)]);
    }
  }
  const fs::path out = dir_ / "clip.mien";
  const testing::RunResult r =
    testing::runMien("analyze --sequence " + frames.string() + " --fps 10 --name Tracked -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("5 frames at 10 fps (frame_1.json first, frame_5.csv last)"), std::string::npos) << r.output;
  const model::Document fitted = model::loadProject(out).document;
  const auto clip =
    std::find_if(fitted.clips.begin(), fitted.clips.end(), [](const model::Clip& c) { return c.name == "Tracked"; });
  ASSERT_NE(clip, fitted.clips.end());
  const Eigen::Matrix3Xf& restPositions = fitted.face.mesh.restPositions();
  const float size = (restPositions.rowwise().maxCoeff() - restPositions.rowwise().minCoeff()).norm();
  for (int f = 0; f < 5; ++f)
  {
    model::PosedFace got;
    model::PoseEvaluator::evaluateReference(fitted.face, clip->evaluate(f / 10.0, set, rest), got);
    // The landmarks (what every frame gives) are where the smile put them.
    for (const model::Landmark& l : fitted.face.landmarks.list())
    {
      EXPECT_LT((got.positions.col(l.vertex) - want[static_cast<size_t>(f)].positions.col(l.vertex)).norm(),
                2e-3f * size)
        << "frame " << f + 1 << ", " << l.name;
    }
  }
}

TEST_F(AnalyzeLandmarks, BadPointsFilesAreRefusedByLineAndWriteNothing)
{
  const fs::path out = dir_ / "never.mien";
  const auto refused = [&](const std::string& text, const std::string& expected) {
    const fs::path file = dir_ / "bad.csv";
    std::ofstream(file) << text;
    const testing::RunResult r = testing::runMien("analyze --points " + file.string() + " -o " + out.string());
    EXPECT_EQ(r.exitCode, 1) << text;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << text;
  };
  const std::string n = std::to_string(face_.face.mesh.vertexCount());
  refused("vertex,x,y,z\n0,1,2,3\n" + n + ",1,2,3\n", "bad.csv:3: vertex " + n + ": the face has vertices 0 to " +
                                                        std::to_string(face_.face.mesh.vertexCount() - 1));
  refused("5 1 2 3\n5 1 2 3\n", "bad.csv:2: vertex 5 is given twice");
  refused("5 1 up 3\n", "bad.csv:1:");
  refused("5 1 2 3 4\n", "bad.csv:1: expected four columns");
  refused("5 1 2 nan\n", "bad.csv:1:");
  refused("# nothing\n", "bad.csv: no points");
  refused("x 1 2 3\nvertex 1 2 3\n", "bad.csv:2: expected a vertex index");
}

} // namespace
} // namespace mien
