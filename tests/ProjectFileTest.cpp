// The project file: exact round trips, atomic saves and specific errors for bad files.

#include "model/formats/ProjectFile.h"
#include "model/base/AtomicFile.h"
#include "model/base/JsonReader.h"
#include "model/generator/DefaultFace.h"
#include "support/ProjectErrors.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using testing::projectErrorFor;

class TempDir
{
public:
  TempDir()
  {
    std::string pattern = (fs::temp_directory_path() / "mien-test-XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

Document sampleDocument()
{
  return testing::makeSyntheticDocument({.targetVertices = 300, .musclePairs = 9, .eyeSegments = 8});
}

TEST(ProjectFile, SaveLoadSaveIsByteIdenticalAndLosesNothing)
{
  const Document doc = sampleDocument();
  const std::string first = projectToText(doc);
  const LoadedProject loaded = parseProject(first, "sample.mien", ".");
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document, doc);
  EXPECT_EQ(projectToText(loaded.document), first);
}

// The working pose is kept (by name, defaults left out) and survives save -> load -> save
// byte for byte; a file without one (every file written before it was kept) loads at rest and
// saves without one.
TEST(ProjectFile, TheWorkingPoseIsKeptByNameWithoutDefaults)
{
  Document doc = sampleDocument();
  const std::string atRest = projectToText(doc);
  EXPECT_EQ(atRest.find("\"pose\""), std::string::npos) << "a face at rest writes no pose";
  EXPECT_TRUE(parseProject(atRest, "rest.mien", ".").document.pose.values.empty());

  const PrimitiveSet primitives = doc.buildPrimitives();
  doc.pose.values = {{primitives[0].name, 1.25f}, {primnames::jaw, 12.5f}, {primnames::headY, -3.0f}};
  const std::string first = projectToText(doc);
  const Json j = Json::parse(first);
  ASSERT_TRUE(j.contains("pose"));
  EXPECT_EQ(j["pose"].size(), 3u);
  EXPECT_EQ(j["pose"][primnames::jaw], 12.5);
  const LoadedProject loaded = parseProject(first, "posed.mien", ".");
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document.pose, doc.pose);
  EXPECT_EQ(loaded.document, doc);
  EXPECT_EQ(projectToText(loaded.document), first);

  // A value equal to its primitive's default is not written.
  Document withDefault = doc;
  withDefault.pose.values[primnames::leftEyeX] = primitives[*primitives.find(primnames::leftEyeX)].defaultValue;
  EXPECT_EQ(projectToText(withDefault), first);
}

TEST(ProjectFile, ABadPoseIsRefusedByNameAndAnUnknownPrimitiveKeptWithAWarning)
{
  Json j = Json::parse(projectToText(sampleDocument()));
  j["pose"] = Json{{"jaw", "open"}};
  EXPECT_EQ(projectErrorFor(j.dump()), "bad.mien: /pose/jaw: expected a number, got \"open\"");
  j["pose"] = Json::array({1, 2});
  EXPECT_EQ(projectErrorFor(j.dump()),
            "bad.mien: /pose: expected an object of primitive name -> value, got an array of 2");
  j["pose"] = Json{{"Old_Muscle", 0.5}};
  const LoadedProject loaded = parseProject(j.dump(), "face.mien", ".");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("/pose/Old_Muscle"), std::string::npos);
  EXPECT_FLOAT_EQ(loaded.document.pose.values.at("Old_Muscle"), 0.5f);
}

TEST(ProjectFile, FloatsAreWrittenShortAndExact)
{
  Document doc = sampleDocument();
  doc.face.rig.muscles[0].falloffStart = 0.1f;
  const std::string text = projectToText(doc);
  EXPECT_NE(text.find("\"falloff_start\": 0.1,"), std::string::npos);
  EXPECT_EQ(text.find("0.10000000149"), std::string::npos);
  EXPECT_EQ(text.rfind("{\n  \"format\": \"mien\",\n  \"version\": 1,", 0), 0u);
}

TEST(ProjectFile, SavesAtomicallyAndLeavesNoTemporaryFiles)
{
  TempDir dir;
  const fs::path file = dir.path() / "face.mien";
  const Document doc = sampleDocument();
  saveProject(doc, file);
  saveProject(doc, file); // over an existing file
  EXPECT_EQ(loadProject(file).document, doc);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path()))
  {
    ++entries;
  }
  EXPECT_EQ(entries, 2); // the file and its .bak (the previous version)
  // A save that cannot happen throws and leaves the old file as it was.
  const std::string before = readFile(file, 1u << 30);
  EXPECT_THROW(saveProject(doc, dir.path() / "missing-folder" / "face.mien"), std::runtime_error);
  EXPECT_EQ(readFile(file, 1u << 30), before);
}

// Coordinates beyond int's range once made the writer convert a float to int (undefined; found
// by fuzzing): they must save and load back exactly.
TEST(ProjectFile, LargeCoordinatesRoundTrip)
{
  Document doc = sampleDocument();
  doc.face.mesh = TriangleMesh(doc.face.mesh.restPositions() * 3e10f, doc.face.mesh.triangles());
  doc.face.rig.muscles[0].head.x() = -1.2222e10f;
  const std::string text = projectToText(doc);
  EXPECT_EQ(parseProject(text, "big.mien", ".").document, doc);
}

TEST(ProjectFile, MeshMayLiveInAnObjBesideTheProject)
{
  TempDir dir;
  std::ofstream(dir.path() / "skin.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n";
  Json j = Json::parse(projectToText(sampleDocument()));
  j["mesh"] = Json{{"path", "skin.obj"}};
  j["tags"] = Json::array({Json{{"name", "jaw"}, {"vertices", {3}}, {"weights", {1.0}}},
                           Json{{"name", "left_eyelid"}, {"vertices", Json::array()}, {"weights", Json::array()}},
                           Json{{"name", "right_eyelid"}, {"vertices", Json::array()}, {"weights", Json::array()}}});
  const fs::path file = dir.path() / "face.mien";
  std::ofstream(file) << j.dump();
  const Document doc = loadProject(file).document;
  EXPECT_EQ(doc.face.mesh.vertexCount(), 4);
  EXPECT_EQ(doc.meshPath, "skin.obj");
  const std::string text = projectToText(doc);
  EXPECT_NE(text.find("\"mesh\": {\n    \"path\": \"skin.obj\"\n  }"), std::string::npos);
}

TEST(ProjectFile, UnknownPrimitivesInExpressionsAreKeptWithAWarning)
{
  Json j = Json::parse(projectToText(sampleDocument()));
  j["expressions"][0]["values"]["Old_Muscle"] = 0.5;
  const LoadedProject loaded = parseProject(j.dump(), "face.mien", ".");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("/expressions/0/values/Old_Muscle"), std::string::npos);
  EXPECT_FLOAT_EQ(loaded.document.library.expressions()[0].values.at("Old_Muscle"), 0.5f);
}

// Each malformed variant of a valid project gives its own, specific message.
struct Malformation
{
  const char* name;
  std::function<void(Json&)> mutate;
  const char* message;
};

TEST(ProjectFile, MalformedFilesGetErrorsNamingTheFieldAndWhatWasExpected)
{
  const std::vector<Malformation> cases{
    {"wrong format", [](Json& j) { j["format"] = "obj"; }, "bad.mien: /format: expected \"mien\", got \"obj\""},
    {"future version", [](Json& j) { j["version"] = 2; },
     "bad.mien: /version: this program reads version 1 project files, not version 2"},
    {"no rig", [](Json& j) { j.erase("rig"); }, "bad.mien: /rig: missing"},
    {"neck fade upside down",
     [](Json& j) {
       j["rig"]["neck_fade"] = Json{{"top", -170.0}, {"bottom", -120.0}};
     },
     "bad.mien: /rig/neck_fade: expected top above bottom"},
    {"neck fade without a bottom",
     [](Json& j) {
       j["rig"]["neck_fade"] = Json{{"top", -120.0}};
     },
     "bad.mien: /rig/neck_fade/bottom: missing"},
    {"short vertex",
     [](Json& j) {
       j["mesh"]["vertices"][1] = Json::array({1, 2});
     },
     "bad.mien: /mesh/vertices/1: expected an array of 3 numbers [x, y, z], got an array of 2"},
    {"string coordinate", [](Json& j) { j["mesh"]["vertices"][2][1] = "up"; },
     "bad.mien: /mesh/vertices/2/1: expected a number, got \"up\""},
    {"index out of range", [](Json& j) { j["mesh"]["triangles"][0][2] = 100000; },
     "bad.mien: /mesh/triangles/0/2: expected an integer in [0, "},
    {"degenerate triangle",
     [](Json& j) {
       j["mesh"]["triangles"][3] = Json::array({4, 4, 5});
     },
     "bad.mien: /mesh/triangles/3: a triangle needs 3 different vertices"},
    {"zone too wide", [](Json& j) { j["rig"]["muscles"][0]["zone_degrees"] = 120; },
     "bad.mien: /rig/muscles/0/zone_degrees: expected an angle in (0, 90) degrees, got 120"},
    {"edge softness past one", [](Json& j) { j["rig"]["muscles"][0]["edge_softness"] = 1.5; },
     "bad.mien: /rig/muscles/0/edge_softness: expected a number in [0, 1], got 1.5"},
    {"edge softness not a number", [](Json& j) { j["rig"]["muscles"][2]["edge_softness"] = "soft"; },
     "bad.mien: /rig/muscles/2/edge_softness: expected a number"},
    {"end softness below zero", [](Json& j) { j["rig"]["muscles"][1]["end_softness"] = -0.1; },
     "bad.mien: /rig/muscles/1/end_softness: expected a number in [0, 1], got -0.1"},
    {"tail softness past one", [](Json& j) { j["rig"]["muscles"][3]["tail_softness"] = 2; },
     "bad.mien: /rig/muscles/3/tail_softness: expected a number in [0, 1], got 2"},
    {"fall-off end before start", [](Json& j) { j["rig"]["muscles"][2]["falloff_end"] = 0.01; },
     "bad.mien: /rig/muscles/2/falloff_end: expected a number > 0 and >= falloff_start, got 0.01"},
    {"duplicate muscle", [](Json& j) { j["rig"]["muscles"][1]["name"] = j["rig"]["muscles"][0]["name"]; },
     "bad.mien: /rig/muscles/1/name: a second muscle named \"Left_Zygomatic_Major\""},
    {"reserved muscle name", [](Json& j) { j["rig"]["muscles"][0]["name"] = "jaw"; },
     "bad.mien: /rig/muscles/0/name: \"jaw\" is the name of a built-in primitive"},
    {"unknown mirror", [](Json& j) { j["rig"]["muscles"][0]["mirror"] = "Nobody"; },
     "bad.mien: /rig/muscles/0/mirror: no muscle named \"Nobody\""},
    {"bad side", [](Json& j) { j["rig"]["muscles"][0]["side"] = "up"; },
     "bad.mien: /rig/muscles/0/side: expected one of \"left\", \"right\", \"centre\", got \"up\""},
    {"misspelt field", [](Json& j) { j["rig"]["muscles"][0]["colour"] = "red"; },
     "bad.mien: /rig/muscles/0/colour: unknown field (expected one of: name, side, mirror, head, tail, "},
    {"tag weight above one", [](Json& j) { j["tags"][0]["weights"][0] = 1.5; },
     "bad.mien: /tags/0/weights/0: expected a number in [0, 1], got 1.5"},
    {"weights do not match", [](Json& j) { j["tags"][0]["weights"].erase(0); },
     "bad.mien: /tags/0/weights: expected one weight per vertex"},
    {"tag vertex twice", [](Json& j) { j["tags"][0]["vertices"][1] = j["tags"][0]["vertices"][0]; },
     "bad.mien: /tags/0/vertices/1: vertex "},
    {"jaw names a missing tag", [](Json& j) { j["rig"]["jaw"]["tag"] = "chin"; },
     "bad.mien: /rig/jaw/tag: no tag named \"chin\" (see /tags)"},
    {"zero hinge axis",
     [](Json& j) {
       j["rig"]["eyelids"]["left"]["axis"] = Json::array({0, 0, 0});
     },
     "bad.mien: /rig/eyelids/left/axis: expected a non-zero axis"},
    {"expression value not a number", [](Json& j) { j["expressions"][0]["values"]["jaw"] = "wide"; },
     "bad.mien: /expressions/0/values/jaw: expected a number, got \"wide\""},
    {"duplicate expression", [](Json& j) { j["expressions"][1]["name"] = "Smile"; },
     "bad.mien: /expressions/1/name: a second expression named \"Smile\""},
    {"empty expression name", [](Json& j) { j["expressions"][0]["name"] = ""; },
     "bad.mien: /expressions/0/name: expected a non-empty name"},
    {"bad frame rate", [](Json& j) { j["clips"][0]["fps"] = 0; },
     "bad.mien: /clips/0/fps: expected a frame rate in (0, 1000], got 0"},
    {"bad interpolation", [](Json& j) { j["clips"][0]["curves"]["jaw"]["keys"][0]["interp"] = "cubic"; },
     "bad.mien: /clips/0/curves/jaw/keys/0/interp: expected one of \"constant\", \"linear\", \"bezier\""},
    {"huge coordinate", [](Json& j) { j["mesh"]["vertices"][0][0] = 1e300; },
     "bad.mien: /mesh/vertices/0/0: expected a number of at most 1e30 in magnitude, got 1e+300"},
  };
  const std::string valid = projectToText(sampleDocument());
  for (const Malformation& c : cases)
  {
    Json j = Json::parse(valid);
    c.mutate(j);
    const std::string error = projectErrorFor(j.dump());
    EXPECT_EQ(error.rfind(c.message, 0), 0u) << c.name << ":\n  got      " << error << "\n  expected " << c.message;
  }
}

TEST(ProjectFile, TextThatIsNotJsonNamesTheLineAndColumn)
{
  EXPECT_EQ(projectErrorFor("{\n  \"format\": \"mien\",\n  \"version\": 1,,\n}"),
            "bad.mien: not valid JSON: parse error at line 3, column 16: syntax error while parsing "
            "object key - unexpected ','; expected string literal");
  EXPECT_EQ(projectErrorFor("").rfind("bad.mien: not valid JSON: parse error at line 1, column 1", 0), 0u);
  EXPECT_EQ(projectErrorFor("{\"format\": \"mi\xff\xfe\"}").rfind("bad.mien: not valid JSON: ", 0), 0u);
  EXPECT_EQ(projectErrorFor("[1, 2]"), "bad.mien: /: expected an object, got an array of 2");
}

TEST(ProjectFile, FilesThatCannotBeReadSaySo)
{
  TempDir dir;
  const auto messageFor = [](const fs::path& p) -> std::string {
    try
    {
      loadProject(p);
    }
    catch (const FileFormatError& e)
    {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(messageFor(dir.path()), dir.path().string() + ": is a directory, expected a file");
  EXPECT_EQ(messageFor(dir.path() / "nope.mien").rfind((dir.path() / "nope.mien").string() + ": cannot open", 0), 0u);
}

TEST(ProjectFile, AFailedLoadLeavesTheOpenDocumentAsItWas)
{
  Document open = sampleDocument();
  const Document before = open;
  Json j = Json::parse(projectToText(open));
  j["clips"][0]["fps"] = -1; // the last thing read: everything before it was fine
  try
  {
    open = parseProject(j.dump(), "bad.mien", ".").document;
    FAIL() << "the bad file loaded";
  }
  catch (const FileFormatError&)
  {
  }
  EXPECT_EQ(open, before);
}

} // namespace
} // namespace mien::model

namespace mien::model
{
namespace
{

// The example the quick start opens must stay readable and in the current format exactly.
TEST(ProjectFile, ShippedExampleLoadsAndIsInTheCurrentFormat)
{
  const std::filesystem::path example = std::filesystem::path(MIEN_RESOURCES) / "examples" / "ellipsoid-head.mien";
  const LoadedProject loaded = loadProject(example);
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document.face.rig.muscles.size(), 18u);
  EXPECT_EQ(projectToText(loaded.document), readFile(example, 1u << 30));
}

} // namespace
} // namespace mien::model

namespace mien::model
{
namespace
{

TEST(ProjectFile, SkinColoursRoundTripAndAreValidated)
{
  Document doc = testing::makeSyntheticDocument({.targetVertices = 200, .musclePairs = 9, .eyeSegments = 8});
  doc.face.skinColours = Eigen::Matrix3Xf::Constant(3, doc.face.mesh.vertexCount(), 0.5f);
  doc.face.skinColours(0, 3) = 0.9f;
  const std::string text = projectToText(doc);
  const LoadedProject loaded = parseProject(text, "c.mien", ".");
  EXPECT_EQ(loaded.document.face.skinColours, doc.face.skinColours);
  EXPECT_EQ(projectToText(loaded.document), text);

  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  j["mesh"]["colours"][2][1] = 1.5;
  EXPECT_EQ(projectErrorFor(j.dump()), "bad.mien: /mesh/colours/2/1: expected a number in [0, 1], got 1.5");
  j["mesh"]["colours"].erase(0);
  EXPECT_EQ(projectErrorFor(j.dump()).rfind("bad.mien: /mesh/colours: expected one colour per vertex", 0), 0u);
}

TEST(ProjectFile, UvsTextureAndPartsRoundTripAndAreValidated)
{
  Document doc = testing::makeSyntheticDocument({.targetVertices = 200, .musclePairs = 9, .eyeSegments = 8});
  const int n = doc.face.mesh.vertexCount();
  doc.face.uvs = Eigen::Matrix2Xf::Zero(2, n);
  doc.face.uvs(0, 1) = 0.25f;
  doc.face.uvs(1, 2) = 1.0f / 3.0f;
  doc.face.baseColourTexture = "/textures/skin.png";
  doc.face.parts = {{"skin", {0, 1, 2}, Eigen::Vector3f(0.9f, 0.7f, 0.6f)},
                    {"lips", {3, 4}, std::nullopt},
                    {"teeth", {5}, Eigen::Vector3f(0.9f, 0.9f, 0.8f), false}};
  const std::string text = projectToText(doc);
  // Only a part the muscles leave alone says so.
  EXPECT_EQ(nlohmann::ordered_json::parse(text)["mesh"]["parts"][2]["muscles"], false);
  EXPECT_FALSE(nlohmann::ordered_json::parse(text)["mesh"]["parts"][0].contains("muscles"));
  const LoadedProject loaded = parseProject(text, "p.mien", ".");
  EXPECT_EQ(loaded.document.face, doc.face);
  EXPECT_EQ(projectToText(loaded.document), text);
  // A relative texture is found beside the project.
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  j["mesh"]["texture"] = "maps/skin.png";
  EXPECT_EQ(parseProject(j.dump(), "p.mien", "/projects/a").document.face.baseColourTexture,
            std::filesystem::path("/projects/a/maps/skin.png"));

  const auto broken = [&](const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json b = nlohmann::ordered_json::parse(text);
    edit(b);
    return projectErrorFor(b.dump());
  };
  EXPECT_EQ(broken([](auto& b) { b["mesh"]["uvs"][1] = {0.5}; }),
            "bad.mien: /mesh/uvs/1: expected an array of 2 numbers [u, v], got an array of 1");
  EXPECT_EQ(
    broken([](auto& b) { b["mesh"]["uvs"].erase(0); }).rfind("bad.mien: /mesh/uvs: expected one [u, v] per vertex", 0),
    0u);
  EXPECT_EQ(broken([](auto& b) { b["mesh"]["texture"] = ""; }),
            "bad.mien: /mesh/texture: expected the path of a PNG or JPEG image, got an empty string");
  EXPECT_EQ(broken([](auto& b) { b["mesh"]["parts"][1]["triangles"][0] = 2; }),
            "bad.mien: /mesh/parts/1/triangles/0: triangle 2 is already in a part");
  EXPECT_EQ(broken([](auto& b) { b["mesh"]["parts"][1]["name"] = "skin"; }),
            "bad.mien: /mesh/parts/1/name: a part named \"skin\" comes earlier");
  EXPECT_EQ(broken([](auto& b) {
              b["mesh"]["parts"][0]["triangles"][0] = 1 << 30;
            }).rfind("bad.mien: /mesh/parts/0/triangles/0: expected an integer in [0, ", 0),
            0u);
  EXPECT_EQ(broken([](auto& b) {
              b["mesh"]["parts"][0]["colour"] = {1, 2, 0};
            }),
            "bad.mien: /mesh/parts/0/colour/1: expected a number in [0, 1], got 2");
  EXPECT_EQ(broken([](auto& b) {
              b["mesh"]["parts"][2]["muscles"] = 0;
            }).rfind("bad.mien: /mesh/parts/2/muscles: expected true or false", 0),
            0u);
}

// The default face survives a save and a load exactly (so a user can start from it).
TEST(ProjectFile, DefaultFaceRoundTrips)
{
  const Document doc = defaultDocument({.triangles = 4000});
  const std::string text = projectToText(doc);
  const LoadedProject loaded = parseProject(text, "default.mien", ".");
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document, doc);
  EXPECT_EQ(projectToText(loaded.document), text);
  // Its zygomatic major has a soft edge, written as such; a muscle at Waters' hard edge is
  // written without the field (so older projects are written as they were) and read back as 0.
  const auto& muscles = doc.face.rig.muscles;
  ASSERT_EQ(muscles.front().name, "Left_Zygomatic_Major");
  EXPECT_EQ(muscles.front().edgeSoftness, 0.5f);
  EXPECT_EQ(muscles.front().tailSoftness, 0.7f);
  EXPECT_EQ(muscles[2].tailSoftness, 0.0f);
  const Json json = Json::parse(text);
  EXPECT_EQ(json["rig"]["muscles"][0]["edge_softness"], 0.5);
  EXPECT_FALSE(json["rig"]["muscles"][2].contains("edge_softness"));
  EXPECT_EQ(muscles[2].edgeSoftness, 0.0f);
  // Every linear muscle of the default head has a soft end; Waters' own data has none, and a
  // project without the field (written before it) reads as Waters' end.
  EXPECT_EQ(muscles[2].endSoftness, 0.2f);
  EXPECT_EQ(json["rig"]["muscles"][2]["end_softness"], 0.2);
  Json old = json;
  old["rig"]["muscles"][2].erase("end_softness");
  EXPECT_EQ(parseProject(old.dump(), "old.mien", ".").document.face.rig.muscles[2].endSoftness, 0.0f);
}

} // namespace
} // namespace mien::model
