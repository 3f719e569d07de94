// The `mien` program as a user runs it: info and export, and their errors.

#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/HeadGenerator.h"
#include "model/mesh/Landmarks.h"
#include "model/pose/PoseEvaluator.h"
#include "support/RunCommand.h"
#include "support/SyntheticFace.h"
#include "support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace mien
{
namespace
{

namespace fs = std::filesystem;

using testing::RunResult;

class Cli : public ::testing::Test
{
protected:
  void SetUp() override
  {
    document_ = testing::makeSyntheticDocument({.targetVertices = 400, .musclePairs = 9, .eyeSegments = 8});
    project_ = dir_ / "face.mien";
    model::saveProject(document_, project_);
  }

  testing::TemporaryFolder folder_{"mien-cli"};
  const fs::path dir_ = folder_.path();
  fs::path project_;
  model::Document document_;
};

TEST_F(Cli, InfoPrintsTheCounts)
{
  const RunResult r = testing::runMien("info " + project_.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto has = [&](const std::string& line) { return r.output.find(line) != std::string::npos; };
  EXPECT_TRUE(has("vertices     " + std::to_string(document_.face.mesh.vertexCount()) + "\n")) << r.output;
  EXPECT_TRUE(has("triangles    " + std::to_string(document_.face.mesh.triangleCount()) + "\n"));
  EXPECT_TRUE(has("muscles      18\n"));
  EXPECT_TRUE(has("primitives   27\n"));
  EXPECT_TRUE(has("expressions  3\n"));
  EXPECT_TRUE(has("clips        1\n"));
  EXPECT_TRUE(has("morph targets 0\n"));
  EXPECT_FALSE(has("wrinkles")) << "a face without wrinkles does not list them";
  EXPECT_TRUE(has("tags         3 (jaw "));
}

// --muscles lists every muscle in the rig's order with its kind, side, partner, a linear one's
// soft edge and end, and its primitive.
TEST_F(Cli, InfoListsTheMusclesWithTheirKindSideAndPrimitive)
{
  model::Muscle mouth;
  mouth.name = "Orbicularis_Oris";
  mouth.kind = model::MuscleKind::Sphincter;
  model::Muscle brow;
  brow.name = "Frontalis";
  brow.kind = model::MuscleKind::Sheet;
  document_.face.rig.muscles.push_back(mouth);
  document_.face.rig.muscles.push_back(brow);
  document_.face.rig.muscles[1].edgeSoftness = 0.5f;
  document_.face.rig.muscles[1].endSoftness = 0.2f;
  document_.face.rig.muscles[0].edgeSoftness = document_.face.rig.muscles[0].endSoftness = 0.0f;
  const fs::path project = dir_ / "kinds.mien";
  model::saveProject(document_, project);
  const RunResult r = testing::runMien("info " + project.string() + " --muscles");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto has = [&](const std::string& line) { return r.output.find(line) != std::string::npos; };
  const model::Muscle& first = document_.face.rig.muscles[0];
  char expected[256];
  std::snprintf(expected, sizeof expected, "  %-30s %-10s %-7s %-32s %-27s 0 %s\n", first.name.c_str(), "linear",
                model::sideName(first.side), first.mirror.c_str(), "-", first.name.c_str());
  EXPECT_TRUE(has(expected)) << r.output;
  const model::Muscle& second = document_.face.rig.muscles[1];
  std::snprintf(expected, sizeof expected, "  %-30s %-10s %-7s %-32s %-27s 1 %s\n", second.name.c_str(), "linear",
                model::sideName(second.side), second.mirror.c_str(), "edge 0.5  end 0.2  tail 0   ",
                second.name.c_str());
  EXPECT_TRUE(has(expected)) << r.output;
  std::snprintf(expected, sizeof expected, "  %-30s %-10s %-7s %-32s %-27s 18 %s\n", "Orbicularis_Oris", "sphincter",
                "centre", "-", "-", "Orbicularis_Oris");
  EXPECT_TRUE(has(expected)) << r.output;
  std::snprintf(expected, sizeof expected, "  %-30s %-10s %-7s %-32s %-27s 19 %s\n", "Frontalis", "sheet", "centre",
                "-", "-", "Frontalis");
  EXPECT_TRUE(has(expected)) << r.output;
  EXPECT_TRUE(has("muscles      20\n"));
  EXPECT_FALSE(testing::runMien("info " + project.string()).output.find("sphincter") != std::string::npos)
    << "the list is only shown when asked for";
}

TEST_F(Cli, ExportWritesThePosedFaceExactlyInItsOwnVertexOrder)
{
  const fs::path out = dir_ / "smile.obj";
  const RunResult r =
    testing::runMien("export " + project_.string() + " --expression Smile --set jaw=8 --face-only -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::TriangleMesh exported = model::readObjMesh(out);

  const model::PrimitiveSet set = document_.buildPrimitives();
  model::PrimitiveValues values = model::toValues(*document_.library.find("Smile"), set);
  values[static_cast<size_t>(*set.find("jaw"))] = 8.0f;
  model::PosedFace posed;
  model::PoseEvaluator(document_.face).evaluate(values, posed);
  EXPECT_EQ(exported.restPositions(), posed.positions); // every float exactly
  EXPECT_EQ(exported.triangles(), document_.face.mesh.triangles());
}

TEST_F(Cli, ExportEvaluatesAClipAtATimeAndAppendsTheEyes)
{
  const fs::path out = dir_ / "talk.obj";
  const RunResult r = testing::runMien("export " + project_.string() + " --clip Talk --time 0.25 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::TriangleMesh exported = model::readObjMesh(out);
  const int skin = document_.face.mesh.vertexCount();
  EXPECT_EQ(exported.vertexCount(),
            skin + document_.face.leftEye.vertexCount() + document_.face.rightEye.vertexCount());
  const model::PrimitiveSet set = document_.buildPrimitives();
  model::PosedFace posed;
  model::PoseEvaluator(document_.face).evaluate(document_.clips[0].evaluate(0.25, set, set.defaults()), posed);
  EXPECT_EQ(Eigen::Matrix3Xf(exported.restPositions().leftCols(skin)), posed.positions);
}

TEST_F(Cli, ErrorsGoToStderrWithANonZeroExit)
{
  const std::string out = (dir_ / "x.obj").string();
  RunResult r = testing::runMien("export " + project_.string() + " --expression Nope -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("mien: no expression named \"Nope\" (the library has: Smile, Frown, Sneer left)"),
            std::string::npos)
    << r.output;
  r = testing::runMien("export " + project_.string() + " --set jaww=3 -o " + out);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--set: no primitive named \"jaww\""), std::string::npos) << r.output;
  r = testing::runMien("export " + project_.string() + " --set jaw=wide -o " + out);
  EXPECT_NE(r.output.find("--set jaw: expected a number, got \"wide\""), std::string::npos) << r.output;
  r = testing::runMien("info " + (dir_ / "missing.mien").string());
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("missing.mien: cannot open"), std::string::npos) << r.output;
  r = testing::runMien("export " + project_.string() + " --clip Talk -o " + out);
  EXPECT_NE(r.exitCode, 0) << "--clip needs --time";
  EXPECT_FALSE(fs::exists(out));
}

// glTF and PLY through the command line; a bad exporter option is refused with what it takes.
TEST_F(Cli, ExportWritesGlbAndPlyAndRefusesABadClipTargets)
{
  const fs::path glb = dir_ / "out.glb";
  RunResult r = testing::runMien("export -o " + glb.string() + " --write-option clip_targets=bogus");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("mien: gltf: option 'clip_targets': 'bogus' is not one of: frames (every sampled frame a "
                          "morph target), none (no animations)\n"),
            std::string::npos)
    << r.output;
  EXPECT_FALSE(fs::exists(glb));

  r = testing::runMien("export " + project_.string() + " -o " + glb.string() + " --write-option fps=10");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto head = [](const fs::path& path, size_t n) {
    std::string bytes(n, '\0');
    std::FILE* f = std::fopen(path.c_str(), "rb");
    bytes.resize(f != nullptr ? std::fread(bytes.data(), 1, n, f) : 0);
    if (f != nullptr)
    {
      std::fclose(f);
    }
    return bytes;
  };
  EXPECT_EQ(head(glb, 4), "glTF");

  const fs::path ply = dir_ / "out.ply";
  r = testing::runMien("export " + project_.string() + " --expression Smile --face-only --write-option ascii=true -o " +
                       ply.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(head(ply, 64).rfind("ply\nformat ascii 1.0\n", 0), 0u);

  r = testing::runMien("plugins");
  EXPECT_NE(r.output.find("  gltf: .gltf, .glb\n      --write-option eyes=true  (bool) "), std::string::npos)
    << r.output;
  EXPECT_NE(r.output.find("      --write-option clip_targets=frames  (string) How clips become animations"),
            std::string::npos);
}

TEST_F(Cli, HelpForEachCommand)
{
  for (const char* command : {"--help", "info --help", "export --help"})
  {
    const RunResult r = testing::runMien(command);
    EXPECT_EQ(r.exitCode, 0) << command;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << command << ":\n" << r.output;
  }
}

} // namespace
} // namespace mien

namespace mien
{
namespace
{

// Bad render options are refused before any window is opened (so this needs no X server).
TEST_F(Cli, RenderRefusesBadOptionsClearly)
{
  const std::string base = "render " + project_.string() + " -o " + (dir_ / "x.png").string();
  RunResult r = testing::runMien(base + " --display cartoon");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--display expects smooth, flat, wireframe, wireframe-xray, points or comic, got "
                          "\"cartoon\""),
            std::string::npos)
    << r.output;
  r = testing::runMien(base + " --normals-every -3");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("--normals-every expects 0 (automatic) or a stride of 1 or more, got -3"), std::string::npos)
    << r.output;
  r = testing::runMien(base + " --camera behind");
  EXPECT_NE(r.output.find("--camera expects front, left, right, three-quarter or top, got \"behind\""),
            std::string::npos)
    << r.output;
  r = testing::runMien(base + " --size 10x10");
  EXPECT_NE(r.output.find("--size expects WIDTHxHEIGHT between 16 and 8192, got \"10x10\""), std::string::npos)
    << r.output;
  r = testing::runMien(base + " --show muscles,wrinkles");
  EXPECT_NE(r.output.find("got \"wrinkles\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

} // namespace
} // namespace mien

namespace mien
{
namespace
{

// Files go to the importer that scores best, or the one named with --importer.
TEST_F(Cli, ImportersAreChosenByScoreOrByName)
{
  const std::filesystem::path obj = dir_ / "quad.obj";
  std::FILE* f = std::fopen(obj.c_str(), "w");
  std::fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", f);
  std::fclose(f);
  RunResult r = testing::runMien("info " + obj.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("vertices     4\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a mesh only: no muscles, tags or eyes yet"), std::string::npos) << r.output;
  r = testing::runMien("info " + obj.string() + " --importer mien-project");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.output.find("quad.obj: not valid JSON"), std::string::npos) << r.output;
  r = testing::runMien("info " + obj.string() + " --importer nope");
  EXPECT_NE(r.output.find("no importer named \"nope\""), std::string::npos) << r.output;
  r = testing::runMien("plugins");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("mien-builtins 0.1.0  (built-in)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ply-mesh, off-mesh, stl-mesh, assimp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  assimp: .3d, .3ds,"), std::string::npos) << r.output;
}

// A PLY mesh through the command line, and a project's morph targets counted by `info`.
TEST_F(Cli, InfoReadsPlyAndCountsMorphTargets)
{
  const std::filesystem::path ply = dir_ / "quad.ply";
  std::FILE* f = std::fopen(ply.c_str(), "w");
  std::fputs("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
             "4 0 1 2 3\n",
             f);
  std::fclose(f);
  RunResult r = testing::runMien("info " + ply.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("triangles    2\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("morph targets 0\n"), std::string::npos) << r.output;

  model::Document withTargets = document_;
  const Eigen::Index n = withTargets.face.mesh.vertexCount();
  withTargets.face.morphTargets = {{"smile", Eigen::Matrix3Xf::Constant(3, n, 0.5f)},
                                   {"frown", Eigen::Matrix3Xf::Zero(3, n)}};
  const fs::path project = dir_ / "targets.mien";
  model::saveProject(withTargets, project);
  r = testing::runMien("info " + project.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("morph targets 2\n"), std::string::npos) << r.output;
}

TEST_F(Cli, InfoCountsTheDefaultFacesWrinkles)
{
  const RunResult r = testing::runMien("info");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("  wrinkles     16\n"), std::string::npos) << r.output;
}

} // namespace
} // namespace mien

namespace mien
{
namespace
{

TEST_F(Cli, ImportCheckSaysWhichImporterReadsTheFileAndWhatCameIn)
{
  const std::string tile = std::string(MIEN_SOURCE_DIR) + "/tests/data/textured/tile.obj";
  const RunResult r = testing::runMien("import-check " + tile);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto has = [&](const std::string& text) { return r.output.find(text) != std::string::npos; };
  EXPECT_TRUE(has("  scores: obj-mesh=50\n")) << r.output;
  EXPECT_TRUE(has("  importer: obj-mesh (best score)\n"));
  EXPECT_TRUE(has("  read: 81 vertices, 128 triangles, 2 parts, UVs, texture ")) << r.output;
  EXPECT_TRUE(has("  part paint: 64 triangles, colour 0.2 0.35 0.8\n"));
  EXPECT_TRUE(has("  warnings: 1\n"));

  const RunResult missing = testing::runMien("import-check " + (dir_ / "nothing.obj").string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("nothing.obj: cannot open: no such file or directory"), std::string::npos)
    << missing.output;
}

// A GLB of the tile, its image embedded: import-check shows that the image's bytes arrived.
TEST_F(Cli, ImportCheckShowsAnEmbeddedTextureAndTheAnimations)
{
  const std::string tile = std::string(MIEN_SOURCE_DIR) + "/tests/data/textured/tile.obj";
  const fs::path glb = dir_ / "tile.glb";
  RunResult r = testing::runMien("export " + tile + " -o " + glb.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = testing::runMien("import-check " + glb.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find(", UVs, embedded texture (image/png, 164 bytes), "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("animation \""), std::string::npos) << "no clips, no animations";
}

TEST_F(Cli, ExportPicksTheExporterByExtensionAndChecksItsOptions)
{
  const fs::path out = dir_ / "posed.obj";
  RunResult r = testing::runMien("export " + project_.string() +
                                 " --write-option normals=true --write-option eyes=false -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::ObjContents back = model::parseObj(model::readInputFile(out, 1 << 28), out.string());
  EXPECT_EQ(back.mesh.vertexCount(), document_.face.mesh.vertexCount()); // no eyes
  r = testing::runMien("export " + project_.string() + " --write-option normals=maybe -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("mien: obj-mesh: option 'normals': 'maybe' is not true or false"), std::string::npos)
    << r.output;
  r = testing::runMien("export " + project_.string() + " --write-option colour=red -o " + out.string());
  EXPECT_NE(r.output.find("mien: obj-mesh: no option 'colour' (its options: normals, eyes)"), std::string::npos)
    << r.output;
  r = testing::runMien("export " + project_.string() + " --write-option normals -o " + out.string());
  EXPECT_NE(r.output.find("option 'normals': expected NAME=VALUE"), std::string::npos) << r.output;
  r = testing::runMien("export " + project_.string() + " -o " + (dir_ / "posed.xyz").string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("posed.xyz"), std::string::npos) << r.output;
  // The project exporter writes the whole document, which loads back as it was.
  r = testing::runMien("export " + project_.string() + " -o " + (dir_ / "copy.mien").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(model::loadProject(dir_ / "copy.mien").document, document_);
}

TEST_F(Cli, MorphTargetsOfAnImportedFaceShowOverItsPose)
{
  // The default face's library as morph targets in a GLB, then one of them exported posed.
  const fs::path glb = dir_ / "face.glb";
  RunResult r = testing::runMien("export -o " + glb.string() + " --write-option clip_targets=none");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path morphed = dir_ / "morphed.obj";
  r = testing::runMien("export " + glb.string() + " --morph Happiness=1 -o " + morphed.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path muscles = dir_ / "muscles.obj";
  r = testing::runMien("export --expression Happiness --face-only -o " + muscles.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::TriangleMesh a = model::readObjMesh(morphed);
  const model::TriangleMesh b = model::readObjMesh(muscles);
  ASSERT_GE(a.vertexCount(), b.vertexCount());
  EXPECT_LT((a.restPositions().leftCols(b.vertexCount()) - b.restPositions()).cwiseAbs().maxCoeff(), 1e-4f);

  r = testing::runMien("export " + glb.string() + " --morph Glee -o " + morphed.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("mien: --morph: no morph target \"Glee\" (the face has: Neutral, Happiness,"),
            std::string::npos)
    << r.output;
  r = testing::runMien("export " + glb.string() + " --morph Happiness=lots -o " + morphed.string());
  EXPECT_NE(r.output.find("--morph expects NAME or NAME=WEIGHT, got \"Happiness=lots\""), std::string::npos)
    << r.output;
}

TEST_F(Cli, PluginsListEachFormatsOptions)
{
  const RunResult r = testing::runMien("plugins");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("      --write-option normals=false  (bool) Also write the posed vertex normals (vn)\n"),
            std::string::npos)
    << r.output;
}

// `mien import-clip`: a take through the vocabulary layers into a project's clips, saved atomically.
std::string fileBytes(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path takesDir = fs::path(MIEN_SOURCE_DIR) / "tests" / "data" / "takes";

TEST_F(Cli, ImportClipAddsATakeToTheDefaultFace)
{
  const fs::path out = dir_ / "smile.mien";
  const RunResult r =
    testing::runMien("import-clip " + (takesDir / "livelink-smile.csv").string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("live-link-face, 45 frames at 30 fps, 1.47 s\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("clip \"livelink-smile\": 8 curves"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tolerance 0.5% of each primitive's usual range)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": AU6+12+26+43\n"), std::string::npos) << r.output;
  const model::LoadedProject loaded = model::loadProject(out);
  const model::Clip* clip = loaded.document.findClip("livelink-smile");
  ASSERT_NE(clip, nullptr);
  EXPECT_EQ(clip->fps, 30);
  EXPECT_NEAR(clip->endTime(), 44.0 / 30, 1e-9);
  EXPECT_NEAR(clip->curves.at("Left_Zygomatic_Major").evaluate(22.0 / 30), 0.9 * 1.3, 0.01);
  EXPECT_NE(loaded.document.findClip("Talk"), nullptr); // the default face's own clips stay
}

// A project with its own ARKit layer (a weight edited in the workstation) imports through it.
TEST_F(Cli, ImportClipReadsThroughTheProjectsOwnLayer)
{
  model::Document doc = model::defaultDocument();
  doc.vocabularies = model::VocabularyOverrides{}.with("arkit", "mouthSmileLeft", {{"Left_Zygomatic_Major", 0.5f}});
  const fs::path own = dir_ / "own.mien";
  model::saveProject(doc, own);
  const fs::path out = dir_ / "own-smile.mien";
  const RunResult r = testing::runMien("import-clip " + own.string() + " " +
                                       (takesDir / "livelink-smile.csv").string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::LoadedProject loaded = model::loadProject(out);
  EXPECT_EQ(loaded.document.vocabularies, doc.vocabularies) << "the layer is kept in the saved project";
  const model::Clip& clip = *loaded.document.findClip("livelink-smile");
  EXPECT_NEAR(clip.curves.at("Left_Zygomatic_Major").evaluate(22.0 / 30), 0.9 * 0.5, 0.01) << "the project's weight";
  EXPECT_NEAR(clip.curves.at("Right_Zygomatic_Major").evaluate(22.0 / 30), 0.9 * 1.3, 0.01) << "the built-in one";
}

TEST_F(Cli, ImportClipIntoAProjectWithFewerMusclesWarnsAndImports)
{
  const fs::path out = dir_ / "lips.mien";
  const RunResult r =
    testing::runMien("import-clip " + project_.string() + " " + (takesDir / "rhubarb-sentence.json").string() + " -o " +
                     out.string() + " --name Sentence --read-option fps=24");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("warning: the face lacks"), std::string::npos) << r.output;
  const model::LoadedProject loaded = model::loadProject(out);
  ASSERT_NE(loaded.document.findClip("Sentence"), nullptr);
  EXPECT_EQ(loaded.document.findClip("Sentence")->fps, 24);
  EXPECT_EQ(loaded.document.clips.size(), document_.clips.size() + 1);
}

TEST_F(Cli, ImportClipOfABadTakeChangesNothing)
{
  const fs::path out = dir_ / "kept.mien";
  ASSERT_EQ(
    testing::runMien("import-clip " + (takesDir / "openface-smile.csv").string() + " -o " + out.string()).exitCode, 0);
  const std::string before = fileBytes(out);
  std::string take = fileBytes(takesDir / "openface-smile.csv");
  take.replace(take.find(", 0.27,"), 7, ", high,");
  const fs::path bad = dir_ / "bad.csv";
  std::ofstream(bad) << take;
  RunResult r = testing::runMien("import-clip " + out.string() + " " + bad.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.output, "mien: " + bad.string() + ":3: column 24 (AU06_r): expected a number, got \"high\"\n");
  EXPECT_EQ(fileBytes(out), before);
  // The same name again is refused unless replaced.
  r = testing::runMien("import-clip " + out.string() + " " + (takesDir / "openface-smile.csv").string() + " -o " +
                       out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("already has a clip named \"openface-smile\""), std::string::npos) << r.output;
  EXPECT_EQ(fileBytes(out), before);
  r = testing::runMien("import-clip " + out.string() + " " + (takesDir / "openface-smile.csv").string() + " -o " +
                       out.string() + " --replace --tolerance 0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("replaced in"), std::string::npos) << r.output;
  EXPECT_EQ(model::loadProject(out).document.findClip("openface-smile")->curves.at("Left_Zygomatic_Major").size(), 30u);
  // An option the importer does not declare is refused before anything is read.
  r = testing::runMien("import-clip " + (takesDir / "openface-smile.csv").string() + " -o " +
                       (dir_ / "x.mien").string() + " --read-option speed=2");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_FALSE(fs::exists(dir_ / "x.mien"));
}

TEST_F(Cli, ExportClipWritesALiveLinkTakeThatImportsBack)
{
  const fs::path csv = dir_ / "talk.csv";
  RunResult r = testing::runMien("export-clip --clip Talk -o " + csv.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output, "clip \"Talk\" written to " + csv.string() + " (live-link-face)\n");
  const std::string text = fileBytes(csv);
  EXPECT_EQ(text.rfind("Timecode,BlendShapeCount,EyeBlinkLeft,", 0), 0u);
  EXPECT_NE(text.find("\n00:00:01:00.000,61,"), std::string::npos); // frame 30 of a 30 fps clip
  r = testing::runMien("import-clip " + csv.string() + " -o " + (dir_ / "back.mien").string() + " --tolerance 0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("31 frames at 30 fps, 1.00 s"), std::string::npos) << r.output;
  r = testing::runMien("export-clip --clip Blink -o " + (dir_ / "blink.au.csv").string());
  EXPECT_EQ(r.output, "clip \"Blink\" written to " + (dir_ / "blink.au.csv").string() + " (au-csv)\n");
  EXPECT_EQ(fileBytes(dir_ / "blink.au.csv").rfind("frame, face_id, timestamp, confidence, success,", 0), 0u);
  r = testing::runMien("export-clip --clip Nothing -o " + csv.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.output, "mien: no clip named \"Nothing\" (the document has: Talk, Blink)\n");
}

// `mien analyze`: an expression exported as a posed mesh and analysed back lands in the library
// as an expression that poses the face the same way; a target of another mesh writes nothing.
TEST_F(Cli, AnalyzeFindsAnExportedExpressionAgainAndKeepsIt)
{
  const model::Expression& expression = document_.library.expressions().front();
  const fs::path target = dir_ / "target.obj";
  const RunResult exported = testing::runMien("export " + project_.string() + " --face-only -e \"" + expression.name +
                                              "\" -o " + target.string());
  ASSERT_EQ(exported.exitCode, 0) << exported.output;
  const fs::path out = dir_ / "fitted.mien";
  const fs::path report = dir_ / "fit.csv";
  const RunResult r = testing::runMien("analyze " + project_.string() + " --target " + target.string() +
                                       " --name Fitted -o " + out.string() + " --report " + report.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("explained   100.00%"), std::string::npos) << r.output;
  const model::Document fitted = model::loadProject(out).document;
  const model::Expression* kept = fitted.library.find("Fitted");
  ASSERT_NE(kept, nullptr);
  const model::PrimitiveSet set(fitted.face.rig);
  model::PosedFace want;
  model::PosedFace got;
  model::PoseEvaluator::evaluateReference(fitted.face, model::toValues(expression, set), want);
  model::PoseEvaluator::evaluateReference(fitted.face, model::toValues(*kept, set), got);
  const Eigen::Matrix3Xf& rest = fitted.face.mesh.restPositions();
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  EXPECT_LT((got.positions - want.positions).colwise().norm().maxCoeff(), 1e-3f * size);
  ASSERT_TRUE(fs::exists(report));
  EXPECT_EQ(model::readFile(report, 1 << 20).rfind("shape,rms,max,explained", 0), 0u);
}

TEST_F(Cli, AnalyzeRefusesATargetOfAnotherMeshAndWritesNothing)
{
  const fs::path target = dir_ / "triangle.obj";
  std::FILE* f = std::fopen(target.string().c_str(), "w");
  std::fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", f);
  std::fclose(f);
  const fs::path out = dir_ / "never.mien";
  const RunResult r =
    testing::runMien("analyze " + project_.string() + " --target " + target.string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.output.find("triangle.obj: 3 vertices; the face has"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  const RunResult mask =
    testing::runMien("analyze " + project_.string() + " --target " + target.string() + " --mask nose");
  EXPECT_EQ(mask.exitCode, 1);
  EXPECT_NE(mask.output.find("--mask nose: no tag or part of that name"), std::string::npos) << mask.output;
}

TEST_F(Cli, AnalyzeTurnsANumberedSequenceIntoAClip)
{
  ASSERT_FALSE(document_.clips.empty());
  const model::Clip& take = document_.clips.front();
  const fs::path frames = dir_ / "frames";
  fs::create_directories(frames);
  for (int f = 0; f < 6; ++f) // numbered so that name order is not frame order: 10 after 2
  {
    const double t = take.startTime() + (take.endTime() - take.startTime()) * f / 5.0;
    const RunResult exported = testing::runMien("export " + project_.string() + " --face-only --clip \"" + take.name +
                                                "\" --time " + std::to_string(t) + " -o " +
                                                (frames / ("f" + std::to_string(f == 5 ? 10 : f) + ".obj")).string());
    ASSERT_EQ(exported.exitCode, 0) << exported.output;
  }
  const fs::path out = dir_ / "take.mien";
  const RunResult r = testing::runMien("analyze " + project_.string() + " --sequence " + frames.string() +
                                       " --name Fitted --fps 5 --key-tolerance 0 -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("6 frames at 5 fps (f0.obj first, f10.obj last)"), std::string::npos) << r.output;
  const model::Document fitted = model::loadProject(out).document;
  const auto clip =
    std::find_if(fitted.clips.begin(), fitted.clips.end(), [](const model::Clip& c) { return c.name == "Fitted"; });
  ASSERT_NE(clip, fitted.clips.end());
  EXPECT_EQ(clip->fps, 5.0);
  EXPECT_DOUBLE_EQ(clip->endTime(), 1.0); // 6 frames at 5 fps: 0 to 1 s
  // Every curve of the take is found again.
  for (const auto& [primitive, curve] : take.curves)
  {
    EXPECT_EQ(clip->curves.count(primitive), 1u) << primitive;
  }
}

TEST_F(Cli, AnalyzeTurnsAShapeSetIntoExpressions)
{
  // The test face's library written as glTF morph targets (a shape set as engines and Blender
  // take it), then each shape analysed back into an expression of its name.
  const fs::path shapes = dir_ / "shapes.glb";
  const RunResult exported = testing::runMien("export " + project_.string() + " -o " + shapes.string());
  ASSERT_EQ(exported.exitCode, 0) << exported.output;
  const fs::path out = dir_ / "shapes.mien";
  const RunResult r =
    testing::runMien("analyze " + project_.string() + " --shapes " + shapes.string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const model::Expression& e : document_.library.expressions())
  {
    EXPECT_NE(r.output.find(e.name + " "), std::string::npos) << e.name << " in the table:\n" << r.output;
  }
  const model::Document fitted = model::loadProject(out).document;
  EXPECT_GE(fitted.library.size(), document_.library.size());
  const RunResult none = testing::runMien("analyze " + project_.string() + " --morph-targets");
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.output.find("no morph targets to analyse"), std::string::npos) << none.output;
}

TEST_F(Cli, RigCarriesTheDefaultRigOntoAMeshByItsLandmarksAndRefusesWithoutThem)
{
  // The default head's skin as a plain OBJ: a mesh Mien does not know by its topology.
  const fs::path mesh = dir_ / "head.obj";
  ASSERT_EQ(testing::runMien("export -o " + mesh.string()).exitCode, 0);
  const fs::path out = dir_ / "rigged.mien";
  const RunResult without = testing::runMien("rig " + mesh.string() + " -o " + out.string());
  EXPECT_EQ(without.exitCode, 1);
  EXPECT_NE(without.output.find("is not a topology Mien knows"), std::string::npos) << without.output;
  EXPECT_NE(without.output.find("--landmarks"), std::string::npos) << without.output;
  EXPECT_FALSE(fs::exists(out));
  // Its landmarks, one of them missing: refused by name, nothing written.
  const model::Document head = model::defaultDocument();
  model::Landmarks landmarks = head.face.landmarks;
  landmarks.remove("chin");
  const fs::path partial = dir_ / "partial.json";
  model::saveLandmarksFile(landmarks, partial.string());
  const RunResult missing =
    testing::runMien("rig " + mesh.string() + " --landmarks " + partial.string() + " -o " + out.string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("landmark chin is missing"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(out));
  // All of them: the mesh gets the rig, the library and the clips.
  const fs::path full = dir_ / "full.json";
  model::saveLandmarksFile(head.face.landmarks, full.string());
  const RunResult r =
    testing::runMien("rig " + mesh.string() + " --landmarks " + full.string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("rig: 38 muscles, 3 tags, 16 expressions"), std::string::npos) << r.output;
  const model::Document rigged = model::loadProject(out).document;
  EXPECT_EQ(rigged.face.rig.muscles.size(), head.face.rig.muscles.size());
  EXPECT_EQ(rigged.face.landmarks, head.face.landmarks);
  EXPECT_EQ(rigged.library.expressions().size(), head.library.expressions().size());
}

TEST_F(Cli, ConformFitsTheDefaultHeadToAScanAndRefusesAMissingLandmark)
{
  // A person's head we make ourselves, as a plain OBJ scan, and its landmarks on the scan's vertices.
  const model::Face person =
    model::generateHead({.faceWidth = 1.15f, .chinLength = 1.1f, .noseLength = 0.85f, .triangles = 6000});
  const fs::path scan = dir_ / "scan.obj";
  {
    std::ofstream obj(scan);
    const Eigen::Matrix3Xf& x = person.mesh.restPositions();
    for (Eigen::Index v = 0; v < x.cols(); ++v)
    {
      obj << "v " << 10.0f * x(0, v) << ' ' << 10.0f * x(1, v) << ' ' << 10.0f * x(2, v) << '\n';
    }
    const Eigen::Matrix3Xi& t = person.mesh.triangles();
    for (Eigen::Index i = 0; i < t.cols(); ++i)
    {
      obj << "f " << t(0, i) + 1 << ' ' << t(1, i) + 1 << ' ' << t(2, i) + 1 << '\n';
    }
  }
  const fs::path out = dir_ / "conformed.mien";
  model::Landmarks landmarks = person.landmarks;
  landmarks.remove("left_eye_outer");
  const fs::path partial = dir_ / "partial.json";
  model::saveLandmarksFile(landmarks, partial.string());
  const RunResult missing =
    testing::runMien("conform --landmarks " + partial.string() + " --scan " + scan.string() + " -o " + out.string());
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("landmark left_eye_outer is missing"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("nothing was written"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(out));
  const fs::path full = dir_ / "full.json";
  model::saveLandmarksFile(person.landmarks, full.string());
  const RunResult r =
    testing::runMien("conform --landmarks " + full.string() + " --scan " + scan.string() + " -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("distance to the scan RMS"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("landmark nose_tip: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rig: 38 muscles"), std::string::npos) << r.output;
  const model::Document head = model::defaultDocument();
  const model::Document conformed = model::loadProject(out).document;
  EXPECT_EQ(conformed.face.mesh.triangles(), head.face.mesh.triangles());
  EXPECT_EQ(conformed.face.landmarks, head.face.landmarks);
  EXPECT_EQ(conformed.library.expressions().size(), head.library.expressions().size());
}

// --head shapes the built-in face: the head exported is the one the generator makes with those
// parameters, vertex for vertex; a bad item or --head with a FILE is refused by name, nothing written.
TEST_F(Cli, HeadParametersShapeTheBuiltInFace)
{
  const fs::path out = dir_ / "old.obj";
  const RunResult r =
    testing::runMien("export --head age=1,build=0.5 --head triangles=4000 --face-only -o " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const model::Face expected = model::generateHead({.age = 1.0f, .build = 0.5f, .triangles = 4000});
  const model::TriangleMesh exported = model::readObjMesh(out);
  ASSERT_EQ(exported.vertexCount(), expected.mesh.vertexCount());
  EXPECT_LT((exported.restPositions() - expected.mesh.restPositions()).cwiseAbs().maxCoeff(), 1e-3f);

  const fs::path bad = dir_ / "bad.obj";
  const RunResult unknown = testing::runMien("export --head wisdom=1 -o " + bad.string());
  EXPECT_NE(unknown.exitCode, 0);
  EXPECT_NE(unknown.output.find("no parameter 'wisdom'"), std::string::npos) << unknown.output;
  const RunResult range = testing::runMien("info --head masculinity=3");
  EXPECT_NE(range.exitCode, 0);
  EXPECT_NE(range.output.find("masculinity is from -1 to 1"), std::string::npos) << range.output;
  const RunResult withFile = testing::runMien("export " + project_.string() + " --head age=1 -o " + bad.string());
  EXPECT_NE(withFile.exitCode, 0);
  EXPECT_NE(withFile.output.find("--head shapes the built-in face"), std::string::npos) << withFile.output;
  EXPECT_FALSE(fs::exists(bad));
  EXPECT_NE(testing::runMien("render --help").output.find("masculinity (-1..1)"), std::string::npos);
}

} // namespace
} // namespace mien
