// The glTF exporter, read back through Assimp (a reader that is not ours, and that Mien imports
// glTF with): the rest skin, the expressions and every clip frame as morph targets holding the
// evaluated poses, the clips as weight animations, textures, parts and the failures.

#include "builtins/Builtins.h"
#include "gltf/MorphPlan.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/MorphTargets.h"
#include "model/pose/PoseEvaluator.h"
#include "support/SyntheticFace.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

fs::path testFolder()
{
  const fs::path dir = fs::temp_directory_path() / ("mien-gltf-" + std::to_string(::getpid()) + "-" +
                                                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  return dir;
}

const model::Document& defaultDoc()
{
  static const model::Document doc = model::defaultDocument();
  return doc;
}

// The mesh of that name, or the first primitive of it: Assimp names a glTF mesh of several
// primitives (the default face's skin, teeth, gums, tongue and mouth) "name-0", "name-1", ...
const aiMesh* meshNamed(const aiScene& scene, const std::string& name)
{
  for (unsigned i = 0; i < scene.mNumMeshes; ++i)
  {
    if (name == scene.mMeshes[i]->mName.C_Str() || name + "-0" == scene.mMeshes[i]->mName.C_Str())
    {
      return scene.mMeshes[i];
    }
  }
  return nullptr;
}

// Assimp's target positions are absolute (base + delta): the largest difference of
// (target - base) from `delta`, the pose's displacement.
float largestDeltaError(const aiMesh& mesh, const aiAnimMesh& target, const Eigen::Matrix3Xf& delta)
{
  float worst = 0;
  for (unsigned v = 0; v < mesh.mNumVertices; ++v)
  {
    const aiVector3D d = target.mVertices[v] - mesh.mVertices[v];
    const Eigen::Vector3f expected = delta.col(v);
    worst = std::max({worst, std::abs(d.x - expected.x()), std::abs(d.y - expected.y()), std::abs(d.z - expected.z())});
  }
  return worst;
}

Eigen::Matrix3Xf poseDelta(const model::Face& face, const model::PrimitiveValues& values)
{
  model::PosedFace posed;
  model::PoseEvaluator(face).evaluate(values, posed);
  return posed.positions - face.mesh.restPositions();
}

class GltfRoundTrip : public ::testing::TestWithParam<const char*>
{
protected:
  void SetUp() override
  {
    dir_ = testFolder();
    registerBuiltins(registry_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  const aiScene* exportAndRead(const model::Document& doc, const OptionText& options = {})
  {
    path_ = dir_ / (std::string("face") + GetParam());
    const Exporter& exporter = registry_.exporterFor(path_);
    EXPECT_EQ(exporter.name(), "gltf");
    writeWith(exporter, doc, model::PosedFace{}, path_, options);
    const aiScene* scene = importer_.ReadFile(path_.string(), aiProcess_ValidateDataStructure);
    EXPECT_NE(scene, nullptr) << importer_.GetErrorString();
    return scene;
  }

  fs::path dir_;
  fs::path path_;
  Registry registry_;
  Assimp::Importer importer_;
};

TEST_P(GltfRoundTrip, ExpressionsAndClipFramesAreMorphTargetsAndClipsAnimateTheirWeights)
{
  const model::Document& doc = defaultDoc();
  const aiScene* scene = exportAndRead(doc);
  ASSERT_NE(scene, nullptr);
  const aiMesh* skin = meshNamed(*scene, "face");
  ASSERT_NE(skin, nullptr);
  ASSERT_EQ(skin->mNumVertices, static_cast<unsigned>(doc.face.mesh.vertexCount()));
  ASSERT_TRUE(skin->HasNormals());

  // Targets: the expressions in library order, then every frame of every clip.
  std::vector<std::string> names;
  for (const model::Expression& e : doc.library.expressions())
  {
    names.push_back(e.name);
  }
  for (const model::Clip& clip : doc.clips)
  {
    const gltf::FrameRange frames = gltf::clipFrames(clip, clip.fps);
    for (long long f = frames.first; f <= frames.last; ++f)
    {
      names.push_back(clip.name + "@" + std::to_string(f));
    }
  }
  EXPECT_EQ(names.size(), doc.library.size() + 31u + 9u) << "Talk: frames 0..30, Blink: 0..8 (0.25 s is frame 7.5)";
  ASSERT_EQ(skin->mNumAnimMeshes, names.size());
  for (unsigned i = 0; i < skin->mNumAnimMeshes; ++i)
  {
    EXPECT_EQ(skin->mAnimMeshes[i]->mName.C_Str(), names[i]) << "target " << i;
  }

  // An expression's target holds its evaluated pose; a frame's target the clip's pose then.
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const int happiness = doc.library.indexOf("Happiness");
  ASSERT_GE(happiness, 0);
  const Eigen::Matrix3Xf happy = poseDelta(doc.face, model::toValues(doc.library.expressions()[happiness], primitives));
  ASSERT_GT(happy.cwiseAbs().maxCoeff(), 0.01f) << "the expression moves the face";
  EXPECT_LE(largestDeltaError(*skin, *skin->mAnimMeshes[happiness], happy), 1e-5f);
  const int talk6 = doc.library.size() + 6;
  const Eigen::Matrix3Xf talk = poseDelta(doc.face, doc.clips[0].evaluate(0.2, primitives, primitives.defaults()));
  EXPECT_LE(largestDeltaError(*skin, *skin->mAnimMeshes[talk6], talk), 1e-5f);

  // The eyes carry the same targets, so gaze moves them.
  const aiMesh* leftEye = meshNamed(*scene, "left_eye");
  ASSERT_NE(leftEye, nullptr);
  EXPECT_EQ(leftEye->mNumVertices, static_cast<unsigned>(doc.face.leftEye.vertexCount()));
  EXPECT_EQ(leftEye->mNumAnimMeshes, names.size());
  ASSERT_EQ(doc.face.skinColours.cols(), doc.face.mesh.vertexCount());
  EXPECT_TRUE(skin->HasVertexColors(0));
  ASSERT_TRUE(leftEye->HasVertexColors(0)) << "white, so that joining the meshes keeps the skin's colours";
  const aiColor4D eyeColour = leftEye->mColors[0][0]; // Assimp 5.2 leaves alpha 0 for RGB colours
  EXPECT_EQ(Eigen::Vector3f(eyeColour.r, eyeColour.g, eyeColour.b), Eigen::Vector3f::Ones());
  ASSERT_NE(meshNamed(*scene, "right_eye"), nullptr);

  // One animation per clip; Talk's key at frame 6 (200 ms) weighs its frame's target 1, others 0.
  ASSERT_EQ(scene->mNumAnimations, doc.clips.size());
  for (unsigned a = 0; a < scene->mNumAnimations; ++a)
  {
    EXPECT_EQ(scene->mAnimations[a]->mName.C_Str(), doc.clips[a].name);
    EXPECT_GE(scene->mAnimations[a]->mNumMorphMeshChannels, 1u);
  }
  const aiAnimation& animation = *scene->mAnimations[0];
  const aiMeshMorphAnim* channel = nullptr;
  for (unsigned c = 0; c < animation.mNumMorphMeshChannels; ++c)
  {
    if (std::string(animation.mMorphMeshChannels[c]->mName.C_Str()).rfind("face", 0) == 0)
    {
      channel = animation.mMorphMeshChannels[c];
    }
  }
  ASSERT_NE(channel, nullptr);
  ASSERT_EQ(channel->mNumKeys, 31u);
  const aiMeshMorphKey& key = channel->mKeys[6];
  EXPECT_NEAR(key.mTime, 200.0, 1e-3) << "Assimp gives milliseconds";
  bool found = false;
  for (unsigned j = 0; j < key.mNumValuesAndWeights; ++j)
  {
    if (key.mValues[j] == static_cast<unsigned>(talk6))
    {
      EXPECT_EQ(key.mWeights[j], 1.0);
      found = true;
    }
    else
    {
      EXPECT_EQ(key.mWeights[j], 0.0) << "target " << key.mValues[j];
    }
  }
  EXPECT_TRUE(found);
}

// A rig with a sphincter and a sheet among its linear muscles exports like any other: an
// expression that contracts them is a target holding their evaluated pose.
TEST_P(GltfRoundTrip, AMixedRigsExpressionIsItsEvaluatedPose)
{
  model::Document doc = testing::makeSyntheticDocument({.targetVertices = 3000});
  model::Muscle mouth;
  mouth.name = "Orbicularis_Oris";
  mouth.kind = model::MuscleKind::Sphincter;
  mouth.sphincter = {{0, -4.5f, 8}, {1, 0, 0}, {0, -0.3f, 1}, 2.5f, 1.2f, 1.5f, model::SphincterProfile::Linear};
  model::Muscle brow;
  brow.name = "Frontalis";
  brow.kind = model::MuscleKind::Sheet;
  brow.sheet = {{0, 7.7f, 5.8f}, {0, -1, 0.4f}, {0, 0.6f, 1}, 6, 4, 2.5f, 1.5f, 2};
  doc.face.rig.muscles.insert(doc.face.rig.muscles.begin() + 2, mouth);
  doc.face.rig.muscles.push_back(brow);
  doc.library = {};
  doc.library.add(model::Expression{.name = "Pucker and raise",
                                    .description = {},
                                    .tags = {},
                                    .values = {{"Orbicularis_Oris", 0.8f}, {"Frontalis", 0.6f}}});
  doc.clips.clear();
  const aiScene* scene = exportAndRead(doc);
  ASSERT_NE(scene, nullptr);
  const aiMesh* skin = meshNamed(*scene, "face");
  ASSERT_NE(skin, nullptr);
  ASSERT_EQ(skin->mNumAnimMeshes, 1u);
  const Eigen::Matrix3Xf delta =
    poseDelta(doc.face, model::toValues(doc.library.expressions()[0], doc.buildPrimitives()));
  ASSERT_GT(delta.cwiseAbs().maxCoeff(), 0.05f) << "the sphincter and the sheet move the face";
  EXPECT_LE(largestDeltaError(*skin, *skin->mAnimMeshes[0], delta), 1e-5f);
}

TEST_P(GltfRoundTrip, OptionsLeaveOutClipsExpressionsAndEyes)
{
  const model::Document& doc = defaultDoc();
  const aiScene* scene = exportAndRead(doc, {{"clip_targets", "none"}, {"eyes", "false"}});
  ASSERT_NE(scene, nullptr);
  EXPECT_EQ(scene->mNumAnimations, 0u);
  EXPECT_EQ(meshNamed(*scene, "left_eye"), nullptr);
  const aiMesh* skin = meshNamed(*scene, "face");
  ASSERT_NE(skin, nullptr);
  EXPECT_EQ(skin->mNumAnimMeshes, static_cast<unsigned>(doc.library.size()));

  Assimp::Importer again;
  writeWith(registry_.exporterFor(path_), doc, model::PosedFace{}, path_,
            {{"clip_targets", "none"}, {"expressions", "false"}});
  scene = again.ReadFile(path_.string(), aiProcess_ValidateDataStructure);
  ASSERT_NE(scene, nullptr) << again.GetErrorString();
  EXPECT_EQ(meshNamed(*scene, "face")->mNumAnimMeshes, 0u);
  EXPECT_NE(meshNamed(*scene, "left_eye"), nullptr);
}

// target_names=arkit: the targets are ARKit's shapes the face can make, named as Apple spells
// them, each holding the pose of its shape at 1.
TEST_P(GltfRoundTrip, ArkitTargetNamesGiveTheShapesTheFaceCanMake)
{
  const model::Document& doc = defaultDoc();
  const aiScene* scene = exportAndRead(doc, {{"target_names", "arkit"}, {"clip_targets", "none"}});
  ASSERT_NE(scene, nullptr);
  const aiMesh* skin = meshNamed(*scene, "face");
  ASSERT_NE(skin, nullptr);
  // 52 less the six it cannot make: jawForward, jawLeft, jawRight, mouthClose, cheekPuff, tongueOut.
  ASSERT_EQ(skin->mNumAnimMeshes, 46u);
  EXPECT_STREQ(skin->mAnimMeshes[0]->mName.C_Str(), "eyeBlinkLeft");
  std::vector<std::string> names;
  for (unsigned i = 0; i < skin->mNumAnimMeshes; ++i)
  {
    names.emplace_back(skin->mAnimMeshes[i]->mName.C_Str());
  }
  EXPECT_EQ(std::count(names.begin(), names.end(), "tongueOut"), 0);
  const auto smile = std::find(names.begin(), names.end(), "mouthSmileLeft");
  ASSERT_NE(smile, names.end());
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  model::PrimitiveValues values = primitives.defaults();
  values[static_cast<size_t>(*primitives.find("Left_Zygomatic_Major"))] = 1.3f;
  EXPECT_LE(largestDeltaError(*skin, *skin->mAnimMeshes[smile - names.begin()], poseDelta(doc.face, values)), 1e-5f);
}

// A 1x1 PNG, as a file beside the project would be.
const unsigned char onePixelPng[] = {
  0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
  0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00,
  0x0d, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0x64, 0x60, 0xf8, 0x5f, 0x0f, 0x00, 0x02, 0x87, 0x01, 0x80,
  0xeb, 0x47, 0xba, 0x92, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// Colours, UVs, an image and two parts (a third of the triangles in neither): one primitive per
// part and one for the rest, each with its material; the image embedded in the file.
TEST_P(GltfRoundTrip, PartsColoursUvsAndTheTextureComeThrough)
{
  model::Document doc = testing::makeSyntheticDocument({.targetVertices = 400, .musclePairs = 9, .eyeSegments = 8});
  model::Face& face = doc.face;
  const Eigen::Index n = face.mesh.vertexCount();
  face.uvs.resize(2, n);
  face.skinColours.resize(3, n);
  for (Eigen::Index v = 0; v < n; ++v)
  {
    face.uvs.col(v) = Eigen::Vector2f(static_cast<float>(v) / static_cast<float>(n), 0.25f);
    face.skinColours.col(v) = Eigen::Vector3f(0.2f, 0.4f, 0.6f);
  }
  const int third = face.mesh.triangleCount() / 3;
  model::MeshPart lips{"lips", {}, Eigen::Vector3f(0.8f, 0.1f, 0.1f)};
  model::MeshPart brow{"brow", {}, std::nullopt};
  for (int t = 0; t < third; ++t)
  {
    lips.triangles.push_back(t);
    brow.triangles.push_back(third + t);
  }
  face.parts = {lips, brow};
  face.baseColourTexture = dir_ / "skin.png";
  std::ofstream(face.baseColourTexture, std::ios::binary)
    .write(reinterpret_cast<const char*>(onePixelPng), sizeof onePixelPng);

  const aiScene* scene = exportAndRead(doc);
  ASSERT_NE(scene, nullptr);
  unsigned skinMeshes = 0;
  unsigned triangles = 0;
  bool sawLips = false;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i)
  {
    const aiMesh& mesh = *scene->mMeshes[i];
    if (std::string(mesh.mName.C_Str()).rfind("face", 0) != 0)
    {
      continue;
    }
    ++skinMeshes;
    triangles += mesh.mNumFaces;
    ASSERT_TRUE(mesh.HasTextureCoords(0));
    ASSERT_TRUE(mesh.HasVertexColors(0));
    EXPECT_NEAR(mesh.mTextureCoords[0][5].y, 0.25f, 1e-6f) << "v flipped on the way out and back";
    EXPECT_NEAR(mesh.mColors[0][5].g, 0.4f, 1e-6f);
    const aiMaterial& material = *scene->mMaterials[mesh.mMaterialIndex];
    EXPECT_EQ(material.GetTextureCount(aiTextureType_DIFFUSE) + material.GetTextureCount(aiTextureType_BASE_COLOR) > 0,
              true);
    if (std::string(material.GetName().C_Str()) == "lips")
    {
      sawLips = true;
      aiColor4D colour;
      ASSERT_EQ(material.Get(AI_MATKEY_BASE_COLOR, colour), AI_SUCCESS);
      EXPECT_NEAR(colour.r, 0.8f, 1e-6f);
    }
  }
  EXPECT_EQ(skinMeshes, 3u) << "lips, brow and the triangles of no part";
  EXPECT_EQ(triangles, static_cast<unsigned>(face.mesh.triangleCount()));
  EXPECT_TRUE(sawLips);
  ASSERT_EQ(scene->mNumTextures, 1u) << "embedded in the buffer, .gltf as well as .glb";
  EXPECT_EQ(scene->mTextures[0]->mHeight, 0u) << "kept compressed";
  EXPECT_EQ(scene->mTextures[0]->mWidth, sizeof onePixelPng);
  EXPECT_EQ(std::memcmp(scene->mTextures[0]->pcData, onePixelPng, sizeof onePixelPng), 0);
}

// Test names end in the extension without its dot (a lambda here would shadow the macro's own names).
std::string extensionName(const ::testing::TestParamInfo<const char*>& format)
{
  return format.param + 1;
}
INSTANTIATE_TEST_SUITE_P(Formats, GltfRoundTrip, ::testing::Values(".glb", ".gltf"), extensionName);

class GltfExport : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = testFolder();
    registerBuiltins(registry_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The message of what writing `path` with `options` throws.
  std::string errorOf(const fs::path& path, const OptionText& options, const model::Document& doc = defaultDoc())
  {
    try
    {
      writeWith(registry_.exporterFor(path), doc, model::PosedFace{}, path, options);
    }
    catch (const std::exception& e)
    {
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
  Registry registry_;
};

TEST_F(GltfExport, ChosenByExtensionBinaryForGlb)
{
  EXPECT_EQ(registry_.exporterFor("face.glb").name(), "gltf");
  EXPECT_EQ(registry_.exporterFor("face.gltf").name(), "gltf");
  EXPECT_EQ(registry_.exporterFor("face.ply").name(), "ply-mesh");
  const Exporter& gltf = registry_.exporterFor("face.glb");
  EXPECT_EQ(gltf.provides(), static_cast<unsigned>(providesMesh | providesExpressions | providesClips));

  model::Document small = testing::makeSyntheticDocument({.targetVertices = 400, .musclePairs = 9, .eyeSegments = 8});
  writeWith(gltf, small, model::PosedFace{}, dir_ / "a.glb");
  writeWith(gltf, small, model::PosedFace{}, dir_ / "a.gltf");
  std::ifstream glb(dir_ / "a.glb", std::ios::binary);
  std::string magic(4, '\0');
  glb.read(magic.data(), 4);
  EXPECT_EQ(magic, "glTF");
  std::ifstream gltfText(dir_ / "a.gltf");
  std::string head(64, '\0');
  gltfText.read(head.data(), 64);
  EXPECT_EQ(head.front(), '{');
  EXPECT_NE(head.find("\"accessors\""), std::string::npos) << head;
}

TEST_F(GltfExport, AFailedWriteLeavesNoFileAndNamesIt)
{
  const fs::path path = dir_ / "missing" / "face.glb";
  const std::string message = errorOf(path, {});
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(GltfExport, BadOptionValuesAreRefusedNamingTheOptionAndTheAllowedValues)
{
  const fs::path path = dir_ / "face.glb";
  try
  {
    writeWith(registry_.exporterFor(path), defaultDoc(), model::PosedFace{}, path, {{"clip_targets", "bogus"}});
    FAIL() << "accepted clip_targets=bogus";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "gltf: option 'clip_targets': 'bogus' is not one of: frames (every sampled frame a "
                           "morph target), none (no animations)");
  }
  EXPECT_NE(errorOf(path, {{"fps", "-3"}})
              .find("gltf: option 'fps': expected 0 (each clip's own rate) or a rate in (0, 1000], got -3"),
            std::string::npos);
  EXPECT_NE(errorOf(path, {{"normals", "true"}}).find("gltf: no option 'normals'"), std::string::npos);
  EXPECT_NE(errorOf(path, {{"target_names", "blender"}})
              .find("gltf: option 'target_names': 'blender' is not one of: expressions (the library's), arkit"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path));
}

// Frames beyond the target limit are refused before anything is evaluated, saying what to change.
TEST_F(GltfExport, TooManyFrameTargetsAreRefusedWithWhatToChange)
{
  model::Document doc = defaultDoc();
  model::Curve jaw;
  jaw.insertKey({0.0, 0});
  jaw.insertKey({200.0, 10}); // 6001 frames at 30 fps
  doc.clips.push_back({"Long", 30, {{"jaw", jaw}}});
  const fs::path path = dir_ / "face.glb";
  const std::string message = errorOf(path, {}, doc);
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("morph targets"), std::string::npos) << message;
  EXPECT_NE(message.find("clip_targets=none"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(errorOf(path, {{"clip_targets", "none"}}, doc), "no error");
}

TEST(GltfMorphPlan, FramesCoverTheClipOnTheFrameGrid)
{
  model::Clip clip{"c", 30, {}};
  model::Curve curve;
  curve.insertKey({0.1, 0});
  curve.insertKey({0.25, 1});
  clip.curves["jaw"] = curve;
  const gltf::FrameRange frames = gltf::clipFrames(clip, 30);
  EXPECT_EQ(frames.first, 3); // 0.1 s is frame 3 exactly
  EXPECT_EQ(frames.last, 8);  // 0.25 s is frame 7.5: covered up to frame 8
  EXPECT_EQ(gltf::clipFrames(clip, 10).first, 1);
  EXPECT_EQ(gltf::clipFrames(clip, 10).last, 3);
  EXPECT_EQ(gltf::clipFrames(model::Clip{}, 30).count(), 1) << "an empty clip is one frame, the rest pose";
  EXPECT_THROW(gltf::parseClipTargets("Frames", "gltf"), std::invalid_argument);
}

} // namespace
} // namespace mien::plugin

namespace mien::plugin
{
namespace
{

// The round trip a user makes to compare blend shapes with muscles: export the library as morph
// targets, import the glTF back (Assimp importer), add a target over the rest shape: the skin is
// where the muscles put it.
TEST(GltfMorphRoundTrip, AnImportedTargetOverTheRestShapeIsTheMusclePose)
{
  const model::Document doc = model::defaultDocument({.triangles = 4000});
  const fs::path dir = testFolder();
  const fs::path file = dir / "face.glb";
  const std::unique_ptr<Registry> registry = makeRegistry();
  model::PosedFace rest;
  model::PoseEvaluator(doc.face).evaluate(doc.buildPrimitives().defaults(), rest);
  writeWith(registry->exporterFor(file), doc, rest, file, {{"clip_targets", "none"}});
  const ImportResult back = readWith(registry->importerFor(file), file);
  const model::Face& imported = back.document.face;
  ASSERT_EQ(imported.morphTargets.size(), static_cast<size_t>(doc.library.size()));

  model::PosedFace happy;
  model::PoseEvaluator(doc.face).evaluate(model::toValues(*doc.library.find("Happiness"), doc.buildPrimitives()),
                                          happy);
  model::PosedFace shown{imported.mesh.restPositions(), imported.mesh.restNormals(), {}, {}, {}, {}};
  model::addMorphTargets(imported, {{"Happiness", 1.0f}}, shown);
  // The skin comes first in the imported mesh (the eyeballs follow it).
  const Eigen::Index skin = doc.face.mesh.vertexCount();
  ASSERT_GE(shown.positions.cols(), skin);
  EXPECT_LT((shown.positions.leftCols(skin) - happy.positions).cwiseAbs().maxCoeff(), 1e-4f);
  // Half the weight moves half as far.
  model::PosedFace half{imported.mesh.restPositions(), imported.mesh.restNormals(), {}, {}, {}, {}};
  model::addMorphTargets(imported, {{"Happiness", 0.5f}}, half);
  const Eigen::Matrix3Xf expected = 0.5f * (happy.positions + doc.face.mesh.restPositions());
  EXPECT_LT((half.positions.leftCols(skin) - expected).cwiseAbs().maxCoeff(), 1e-4f);
  // Unknown names are refused, naming what the face has.
  try
  {
    model::addMorphTargets(imported, {{"Glee", 1.0f}}, shown);
    ADD_FAILURE() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("no morph target \"Glee\" (the face has: Neutral, Happiness,", 0), 0u)
      << e.what();
  }
  fs::remove_all(dir);
}

} // namespace
} // namespace mien::plugin
