// `mien analyze --landmarks L.json [--target MESH]`: a sparse target. The default face posed by a
// library expression, its 37 landmarks written as points (as a tracker would give them) or as
// vertex indices on the posed mesh, is analysed back to that expression's values; bad landmark
// files are refused naming the landmark, and nothing is written.

#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/mesh/Landmarks.h"
#include "model/pose/PoseEvaluator.h"
#include "support/RunCommand.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

testing::RunResult run(const std::string& arguments)
{
  return testing::runCommand(std::string(MIEN_EXECUTABLE) + " " + arguments);
}

class AnalyzeLandmarks : public ::testing::Test
{
protected:
  void SetUp() override
  {
    std::string pattern = (fs::temp_directory_path() / "mien-landmarks-XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
    const model::PrimitiveSet set = face_.buildPrimitives();
    model::PoseEvaluator::evaluateReference(face_.face, model::toValues(*face_.library.find("Happiness"), set), happy_);
  }
  void TearDown() override { fs::remove_all(dir_); }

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

  fs::path dir_;
  const model::Document face_ = model::defaultDocument();
  model::PosedFace happy_;
};

TEST_F(AnalyzeLandmarks, TrackedPointsOrIndicesOnAPosedMeshGiveTheExpressionBack)
{
  const fs::path points = dir_ / "happy-points.json";
  model::saveLandmarksFile(posedPoints(), points.string());
  const fs::path out = dir_ / "fitted.mien";
  const testing::RunResult r = run("analyze --landmarks " + points.string() + " --name Tracked -o " + out.string());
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
  ASSERT_EQ(run("export --face-only -e Happiness -o " + mesh.string()).exitCode, 0);
  const fs::path indices = dir_ / "indices.json";
  model::saveLandmarksFile(face_.face.landmarks, indices.string());
  const testing::RunResult onMesh = run("analyze --target " + mesh.string() + " --landmarks " + indices.string());
  ASSERT_EQ(onMesh.exitCode, 0) << onMesh.output;
  EXPECT_NE(onMesh.output.find("indices.json on " + mesh.string()), std::string::npos) << onMesh.output;
  EXPECT_NE(onMesh.output.find("explained   100.00%"), std::string::npos) << onMesh.output;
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
  testing::RunResult r = run("analyze " + project.string() + " --landmarks " + points.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("points.json: landmark left_ear: the face has no landmark of that name"), std::string::npos)
    << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A vertex index with no mesh to find it on.
  const fs::path indices = dir_ / "indices.json";
  model::saveLandmarksFile(face_.face.landmarks, indices.string());
  r = run("analyze --landmarks " + indices.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("a vertex index"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give the mesh with --target"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  // A mask with a sparse target; a file that is not a landmarks file.
  r = run("analyze --landmarks " + points.string() + " --mask jaw");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("--mask"), std::string::npos) << r.output;
  const fs::path broken = dir_ / "broken.json";
  std::FILE* f = std::fopen(broken.string().c_str(), "w");
  std::fputs(R"({"format": "mien-landmarks", "version": 1, "landmarks": {"nose_tip": [0, "up", 0]}})", f);
  std::fclose(f);
  r = run("analyze --landmarks " + broken.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nose_tip"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

} // namespace
} // namespace mien
