// Every reader refuses input beyond the limits in core/model/Limits.h (and Curve::maxKeys) with
// a message naming the limit, before allocating for it.

#include "model/base/Limits.h"
#include "model/animation/Curve.h"
#include "model/base/AtomicFile.h"
#include "model/base/JsonReader.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "support/SyntheticFace.h"
#include "waters/WatersFace.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

Json sampleProject()
{
  return Json::parse(
    projectToText(testing::makeSyntheticDocument({.targetVertices = 200, .musclePairs = 9, .eyeSegments = 8})));
}

std::string projectError(const Json& j)
{
  try
  {
    parseProject(j.dump(), "big.mien", ".");
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

// An array of `count` zeros: the count is checked before any element is read.
Json zeros(size_t count)
{
  return Json(Json::array_t(count, Json(0)));
}

std::string tooMany(const std::string& where, size_t limit)
{
  return "big.mien: " + where + ": too many entries: " + std::to_string(limit + 1) + " (the limit is " +
         std::to_string(limit) + ")";
}

TEST(Limits, ProjectCounts)
{
  Json j = sampleProject();
  j["rig"]["muscles"] = zeros(limits::maxMuscles + 1);
  EXPECT_EQ(projectError(j), tooMany("/rig/muscles", limits::maxMuscles));
  j = sampleProject();
  j["rig"]["wrinkles"] = zeros(limits::maxWrinkles + 1);
  EXPECT_EQ(projectError(j), tooMany("/rig/wrinkles", limits::maxWrinkles));
  j = sampleProject();
  j["tags"] = zeros(limits::maxTags + 1);
  EXPECT_EQ(projectError(j), tooMany("/tags", limits::maxTags));
  j = sampleProject();
  j["expressions"] = zeros(limits::maxExpressions + 1);
  EXPECT_EQ(projectError(j), tooMany("/expressions", limits::maxExpressions));
  j = sampleProject();
  j["clips"] = zeros(limits::maxClips + 1);
  EXPECT_EQ(projectError(j), tooMany("/clips", limits::maxClips));
  j = sampleProject();
  j["clips"][0]["curves"]["jaw"]["keys"] = zeros(Curve::maxKeys + 1);
  EXPECT_EQ(projectError(j), "big.mien: /clips/0/curves/jaw/keys: too many keys (1000001, the limit is 1000000)");
}

// The one costly case (10M values; the triangle limit is checked by the same code, and cheaply
// through Waters' polygon count below): the text is made directly, not through nlohmann.
TEST(Limits, ProjectVertices)
{
  Json j = sampleProject();
  j["mesh"]["vertices"] = "VERTICES";
  std::string text = j.dump();
  std::string vertices = "[";
  vertices.reserve(2 * (limits::maxVertices + 1));
  for (size_t v = 0; v <= limits::maxVertices; ++v)
  {
    vertices += v == 0 ? "0" : ",0";
  }
  vertices += "]";
  text.replace(text.find("\"VERTICES\""), 10, vertices);
  try
  {
    parseProject(text, "big.mien", ".");
    FAIL();
  }
  catch (const FileFormatError& e)
  {
    EXPECT_EQ(e.what(), tooMany("/mesh/vertices", limits::maxVertices));
  }
}

TEST(Limits, StringSizes)
{
  Json j = sampleProject();
  j["expressions"][0]["description"] = std::string(limits::maxStringBytes + 1, 'a');
  EXPECT_EQ(projectError(j), "big.mien: /expressions/0/description: string too long: 4097 bytes (the limit is 4096)");
  j = sampleProject();
  j["rig"]["muscles"][0]["name"] = std::string(limits::maxNameBytes + 1, 'm');
  EXPECT_EQ(projectError(j), "big.mien: /rig/muscles/0/name: string too long: 257 bytes (the limit is 256)");
  j = sampleProject();
  j["mesh"] = Json{{"path", std::string(limits::maxStringBytes + 1, 'p')}};
  EXPECT_EQ(projectError(j), "big.mien: /mesh/path: string too long: 4097 bytes (the limit is 4096)");
}

TEST(Limits, JsonNesting)
{
  std::string nested = "0";
  for (size_t depth = 1; depth < limits::maxJsonDepth; ++depth)
  {
    nested = "[" + nested + "]";
  }
  // At the limit the JSON parses (and the reader then says what it wanted instead).
  EXPECT_EQ(projectError(Json::parse("{\"format\": " + nested + "}")).rfind("big.mien: /format: expected \"mien\"", 0),
            0u);
  try
  {
    parseProject("{\"format\": [" + nested + "]}", "big.mien", ".");
    FAIL();
  }
  catch (const FileFormatError& e)
  {
    EXPECT_STREQ(e.what(), "big.mien: not valid JSON: nested deeper than 64 levels");
  }
}

// The file size is checked before reading: a sparse file takes no space.
TEST(Limits, FileSize)
{
  const fs::path file = fs::temp_directory_path() / ("mien-huge-" + std::to_string(::getpid()) + ".mien");
  const int fd = ::open(file.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, static_cast<off_t>(limits::maxFileBytes + 1)), 0);
  ::close(fd);
  try
  {
    loadProject(file);
    ADD_FAILURE() << "a file over the limit loaded";
  }
  catch (const FileFormatError& e)
  {
    EXPECT_EQ(std::string(e.what()), file.string() + ": too large (2000000001 bytes; the limit is 2000000000)");
  }
  fs::remove(file);
}

TEST(Limits, ObjVertices)
{
  std::string text;
  text.reserve(8 * (limits::maxVertices + 1));
  for (size_t v = 0; v <= limits::maxVertices; ++v)
  {
    text += "v 0 0 0\n";
  }
  try
  {
    parseObjMesh(text, "big.obj");
    FAIL();
  }
  catch (const FileFormatError& e)
  {
    EXPECT_STREQ(e.what(), "big.obj:10000001: too many vertices (the limit is 10000000)");
  }
}

std::string watersError(const waters::WatersTexts& texts)
{
  std::vector<std::string> warnings;
  try
  {
    waters::parseWatersFace(texts, "w", warnings);
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(Limits, WatersCountsAndNames)
{
  waters::WatersTexts texts;
  texts.faceline = "4\n0 0 1\n-1 0 1\n-1 1 1\n0 1 1\n";
  texts.index = "1\n1 2 3 4\n";
  texts.muscle = "1\nLeft_Test\n-1 0 1\n-1 1 0\n0.1 2 40 1\n";
  ASSERT_EQ(watersError(texts), "no error");
  waters::WatersTexts t = texts;
  t.faceline = "1000001\n";
  EXPECT_EQ(watersError(t),
            "w/faceline.dat:1: expected the vertex count (an integer in [3, 1000000]), got \"1000001\"");
  t = texts;
  t.index = "5000001\n";
  EXPECT_EQ(watersError(t), "w/index.dat:1: expected the polygon count (an integer in [1, 5000000]), got \"5000001\"");
  t = texts;
  t.muscle = "4097\n";
  EXPECT_EQ(watersError(t), "w/muscle.dat:1: expected the muscle count (an integer in [0, 4096]), got \"4097\"");
  t = texts;
  t.macros = "100001\n";
  EXPECT_EQ(watersError(t),
            "w/expression-macros.dat:1: expected the expression count (an integer in [0, 100000]), got \"100001\"");
  t = texts;
  t.muscle = "1\n" + std::string(257, 'm') + "\n-1 0 1\n-1 1 0\n0.1 2 40 1\n";
  EXPECT_EQ(watersError(t), "w/muscle.dat:2: expected a muscle name of at most 256 bytes, got 257");
  t = texts;
  t.macros = "1\n" + std::string(257, 'e') + "\nLeft_Test 1\n";
  EXPECT_EQ(watersError(t), "w/expression-macros.dat:2: expected an expression name of at most 256 bytes, got 257");
}

} // namespace
} // namespace mien::model
