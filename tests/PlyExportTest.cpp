// The PLY exporter, read back through the project's own PLY importer: positions bit for bit,
// triangles equal, in the face's vertex order with the eyeballs after it.

#include "builtins/Builtins.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

class PlyExport : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("mien-ply-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    registerBuiltins(registry_);
    const model::PrimitiveSet primitives = doc_.buildPrimitives();
    model::PoseEvaluator(doc_.face).evaluate(model::toValues(*doc_.library.find("Happiness"), primitives), posed_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes through the registry (chosen by extension), reads back the same way.
  ImportResult roundTrip(const std::string& name, const OptionText& options)
  {
    const fs::path path = dir_ / name;
    const Exporter& exporter = registry_.exporterFor(path);
    EXPECT_EQ(exporter.name(), "ply-mesh");
    writeWith(exporter, doc_, posed_, path, options);
    const Importer& importer = registry_.importerFor(path);
    EXPECT_EQ(importer.name(), "ply-mesh");
    return readWith(importer, path);
  }

  static model::Document& shared()
  {
    static model::Document doc = model::defaultDocument();
    return doc;
  }

  fs::path dir_;
  Registry registry_;
  model::Document doc_ = shared();
  model::PosedFace posed_;
};

// The face's then the eyes' posed positions, and their triangles over the joined vertices.
void expectFaceThenEyes(const ImportResult& r, const model::Face& face, const model::PosedFace& posed)
{
  const model::TriangleMesh& mesh = r.document.face.mesh;
  const Eigen::Index skin = face.mesh.vertexCount();
  const Eigen::Index left = face.leftEye.vertexCount();
  const Eigen::Index right = face.rightEye.vertexCount();
  ASSERT_EQ(mesh.vertexCount(), skin + left + right);
  EXPECT_EQ(Eigen::Matrix3Xf(mesh.restPositions().leftCols(skin)), posed.positions); // every bit
  EXPECT_EQ(Eigen::Matrix3Xf(mesh.restPositions().middleCols(skin, left)), posed.leftEyePositions);
  EXPECT_EQ(Eigen::Matrix3Xf(mesh.restPositions().rightCols(right)), posed.rightEyePositions);
  const Eigen::Index t0 = face.mesh.triangleCount();
  const Eigen::Index t1 = face.leftEye.triangleCount();
  ASSERT_EQ(mesh.triangleCount(), t0 + t1 + face.rightEye.triangleCount());
  EXPECT_EQ(Eigen::Matrix3Xi(mesh.triangles().leftCols(t0)), face.mesh.triangles());
  EXPECT_EQ(Eigen::Matrix3Xi(mesh.triangles().middleCols(t0, t1)),
            Eigen::Matrix3Xi(face.leftEye.triangles().array() + static_cast<int>(skin)));
  EXPECT_EQ(Eigen::Matrix3Xi(mesh.triangles().rightCols(face.rightEye.triangleCount())),
            Eigen::Matrix3Xi(face.rightEye.triangles().array() + static_cast<int>(skin + left)));
}

TEST_F(PlyExport, BinaryByDefaultReadsBackBitExactWithTheEyesAfterTheFace)
{
  const ImportResult r = roundTrip("happy.ply", {});
  expectFaceThenEyes(r, doc_.face, posed_);
  std::ifstream in(dir_ / "happy.ply", std::ios::binary);
  std::string header(400, '\0');
  in.read(header.data(), static_cast<std::streamsize>(header.size()));
  header.resize(header.find("end_header\n"));
  EXPECT_NE(header.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_EQ(header.find("property float nx"), std::string::npos);
  // The generated head has skin colours; the eyeballs, which have none, are white.
  ASSERT_EQ(doc_.face.skinColours.cols(), doc_.face.mesh.vertexCount());
  EXPECT_NE(header.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"), std::string::npos);
  const Eigen::Matrix3Xf& colours = r.document.face.skinColours;
  ASSERT_EQ(colours.cols(), r.document.face.mesh.vertexCount());
  EXPECT_EQ(colours.col(colours.cols() - 1), Eigen::Vector3f::Ones());
}

TEST_F(PlyExport, AsciiWithNormalsReadsBackBitExact)
{
  const ImportResult r = roundTrip("happy.ply", {{"ascii", "true"}, {"normals", "true"}});
  expectFaceThenEyes(r, doc_.face, posed_);
  std::ifstream in(dir_ / "happy.ply");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  EXPECT_NE(text.find("property float nx\nproperty float ny\nproperty float nz\n"), std::string::npos);
}

TEST_F(PlyExport, SkinColoursAsBytesAndTheFaceAlone)
{
  const Eigen::Index n = doc_.face.mesh.vertexCount();
  doc_.face.skinColours.resize(3, n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    doc_.face.skinColours.col(v) = Eigen::Vector3f(static_cast<float>(v % 256) / 255.0f, 0.5f, 1.0f);
  }
  for (const char* ascii : {"false", "true"})
  {
    const ImportResult r = roundTrip("coloured.ply", {{"eyes", "false"}, {"ascii", ascii}});
    const model::Face& back = r.document.face;
    ASSERT_EQ(back.mesh.vertexCount(), n) << "eyes=false leaves the eyeballs out";
    EXPECT_EQ(back.mesh.restPositions(), posed_.positions);
    EXPECT_EQ(back.mesh.triangles(), doc_.face.mesh.triangles());
    ASSERT_EQ(back.skinColours.cols(), n);
    EXPECT_EQ(back.skinColours(0, 7), static_cast<float>(7 / 255.0));
    EXPECT_EQ(back.skinColours(1, 7), static_cast<float>(128 / 255.0)); // 0.5 rounds to 128
    EXPECT_EQ(back.skinColours(2, 7), 1.0f);
  }
}

TEST_F(PlyExport, AFailedWriteLeavesNoFileAndNamesIt)
{
  const fs::path path = dir_ / "missing" / "face.ply";
  try
  {
    writeWith(registry_.exporterFor(path), doc_, posed_, path);
    FAIL() << "wrote into a folder that does not exist";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

} // namespace
} // namespace mien::plugin
