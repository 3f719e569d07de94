// The corpus of bad inputs (tests/data/bad): every file is refused with its own message — the
// file, where in it (JSON pointer or line) and what was expected — and a document that was open
// before the failed load stays exactly as it was. Plus the cases git cannot hold (a directory
// where a file is expected, a FIFO), made at run time.

#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sys/stat.h>

namespace mien::model
{
namespace
{

namespace fs = std::filesystem;

const fs::path corpus = fs::path(MIEN_TEST_DATA) / "bad";

// The message after the file's path and ": " (after ":" when it starts with a line number, as
// "face.obj:5: ..."). "@" stands for the corpus folder (messages about a file a project refers
// to name that file).
struct BadInput
{
  const char* file;
  const char* message;
};

const BadInput badInputs[] = {
  // Not JSON at all, or not the right JSON.
  {"empty.mien",
   "not valid JSON: parse error at line 1, column 1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"},
  {"not-json.mien",
   "not valid JSON: parse error at line 1, column 1: syntax error while parsing value - invalid literal; last read: 'T'"},
  {"truncated.mien",
   "not valid JSON: parse error at line 11, column 12: syntax error while parsing object key - invalid string: missing closing quote; last read: '\"muscle'; expected string literal"},
  {"array-root.mien", "/: expected an object, got an array of 3"},
  {"deep-nesting.mien", "not valid JSON: nested deeper than 64 levels"},
  {"non-utf8-name.mien",
   "not valid JSON: parse error at line 12, column 28: syntax error while parsing value - invalid string: ill-formed UTF-8 byte; last read: '\"Left_Souri\\xE9\"'"},
  {"wrong-format.mien", "/format: expected \"mien\", got \"obj\""},
  {"future-version.mien", "/version: this program reads version 1 project files, not version 7"},
  // Wrong types.
  {"vertices-not-array.mien", "/mesh/vertices: expected an array, got \"many\""},
  {"short-vertex.mien", "/mesh/vertices/1: expected an array of 3 numbers [x, y, z], got an array of 2"},
  {"muscle-not-object.mien", "/rig/muscles/0: expected an object, got \"Left_Smile\""},
  {"zone-wrong-type.mien", "/rig/muscles/0/zone_degrees: expected a number, got \"wide\""},
  {"weight-not-number.mien", "/tags/0/weights/0: expected a number, got true"},
  {"expression-value-string.mien", "/expressions/0/values/jaw: expected a number, got \"open\""},
  {"key-time-string.mien", "/clips/0/curves/jaw/keys/0/t: expected a number, got \"soon\""},
  {"fractional-index.mien", "/mesh/triangles/0/1: expected an integer, got 1.5"},
  // NaN and infinity (JSON has neither: as a string, or a number beyond a double's range).
  {"nan-coordinate.mien", "/mesh/vertices/2/0: expected a number, got \"NaN\""},
  {"infinite-coordinate.mien", "not valid JSON: number overflow parsing '1e999'"},
  {"key-value-infinite.mien", "not valid JSON: number overflow parsing '-1e999'"},
  {"huge-coordinate.mien", "/mesh/vertices/0/2: expected a number of at most 1e30 in magnitude, got 1e+300"},
  // Indices out of range, huge counts.
  {"index-out-of-range.mien", "/mesh/triangles/1/2: expected an integer in [0, 3], got 4"},
  {"negative-index.mien", "/mesh/triangles/0/0: expected an integer in [0, 3], got -1"},
  {"huge-index.mien", "/mesh/triangles/0/1: expected an integer in [0, 3], got 18446744073709551615"},
  {"tag-vertex-out-of-range.mien", "/tags/0/vertices/1: expected an integer in [0, 3], got 9"},
  {"no-triangles.mien", "/mesh/triangles: expected at least one triangle"},
  {"long-name.mien", "/expressions/0/name: string too long: 300 bytes (the limit is 256)"},
  // Duplicates, missing and unknown fields.
  {"duplicate-muscle.mien", "/rig/muscles/1/name: a second muscle named \"Left_Smile\""},
  {"duplicate-tag.mien", "/tags/1/name: a second tag named \"jaw\""},
  {"duplicate-expression.mien", "/expressions/1/name: a second expression named \"Smile\""},
  {"duplicate-key-time.mien",
   "/clips/0/curves/jaw/keys/2/t: duplicate time 1.0, keys 1 and 2 are less than 1e-9 apart"},
  {"missing-neck.mien", "/rig/neck_pivot: missing"},
  {"unknown-field.mien",
   "/rig/spine: unknown field (expected one of: muscles, wrinkles, jaw, eyelids, neck_pivot, neck_fade)"},
  // The mesh a project refers to.
  {"missing-obj.mien", "/mesh/path: cannot read the mesh: @/no-such-face.obj: cannot open: No such file or directory"},
  {"broken-obj.mien",
   "/mesh/path: cannot read the mesh: @/broken.obj:5: vertex index 7 is out of range (3 vertices so far)"},
  {"mesh-path-directory.mien", "/mesh/path: cannot read the mesh: @/.: is a directory, expected a file"},
  // OBJ meshes.
  {"broken.obj", "5: vertex index 7 is out of range (3 vertices so far)"},
  {"truncated.obj", "3: expected 3 finite numbers after 'v', got \"\""},
  {"nan.obj", "2: expected 3 finite numbers after 'v', got \"nan\""},
  {"infinite.obj", "2: expected 3 finite numbers after 'v', got \"1e999\""},
  {"huge-index.obj", "4: expected a vertex index after 'f', got \"99999999999999999999\""},
  {"zero-index.obj", "4: expected a vertex index after 'f', got \"0\""},
  {"word-index.obj", "4: expected a vertex index after 'f', got \"one\""},
  {"empty.obj", "no faces: expected at least one 'f' line"},
  {"binary.obj", "no faces: expected at least one 'f' line"},
  // Expression libraries.
  {"empty.json",
   "not valid JSON: parse error at line 1, column 1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"},
  {"not-json.json",
   "not valid JSON: parse error at line 1, column 1: syntax error while parsing value - invalid literal; last read: 'H'"},
  {"library-truncated.json",
   "not valid JSON: parse error at line 1, column 61: syntax error while parsing object key - invalid string: missing closing quote; last read: '\"n'; expected string literal"},
  {"library-non-utf8.json",
   "not valid JSON: parse error at line 1, column 237: syntax error while parsing value - invalid string: ill-formed UTF-8 byte; last read: '\"Regard\\xE9\"'"},
  {"library-wrong-format.json", "/format: expected \"mien-library\", got \"mien\""},
  {"library-duplicate-expression.json", "/expressions/1/name: a second expression named \"Smile\""},
  {"library-value-string.json", "/expressions/0/values/jaw: expected a number, got \"wide\""},
  {"library-expressions-object.json", "/expressions: expected an array, got an object"},
};

Document openDocument()
{
  return testing::makeSyntheticDocument({.targetVertices = 200, .musclePairs = 9, .eyeSegments = 8});
}

// Loads `path` into `open` the way the program would (a new document, or a new mesh or library
// for the open one) and returns the error; "no error" if it loaded.
std::string loadInto(Document& open, const fs::path& path)
{
  try
  {
    const std::string extension = path.extension().string();
    if (extension == ".obj")
    {
      open.face.mesh = readObjMesh(path);
    }
    else if (extension == ".json")
    {
      std::vector<std::string> warnings;
      open.library =
        parseLibrary(readInputFile(path, limits::maxFileBytes), path.string(), open.buildPrimitives(), warnings);
    }
    else
    {
      open = loadProject(path).document;
    }
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

std::string expand(std::string message)
{
  for (size_t at = message.find('@'); at != std::string::npos; at = message.find('@', at))
  {
    message.replace(at, 1, corpus.string());
    at += corpus.string().size();
  }
  return message;
}

TEST(BadInputs, EachFileGetsItsOwnMessageAndTheOpenDocumentIsUnchanged)
{
  const Document before = openDocument();
  for (const BadInput& bad : badInputs)
  {
    Document open = before;
    const fs::path path = corpus / bad.file;
    ASSERT_TRUE(fs::is_regular_file(path)) << path;
    const std::string error = loadInto(open, path);
    const bool line = bad.message[0] >= '0' && bad.message[0] <= '9';
    const std::string expected = path.string() + (line ? ":" : ": ") + expand(bad.message);
    EXPECT_EQ(error.rfind(expected, 0), 0u) << bad.file << "\n  got      " << error << "\n  expected " << expected;
    EXPECT_EQ(open, before) << bad.file << " changed the open document";
  }
}

// Every file in the corpus is in the table (a new one cannot be forgotten), and the table names
// no file twice.
TEST(BadInputs, TheTableCoversTheWholeCorpus)
{
  std::set<std::string> listed;
  for (const BadInput& bad : badInputs)
  {
    EXPECT_TRUE(listed.insert(bad.file).second) << bad.file << " is listed twice";
  }
  for (const auto& entry : fs::directory_iterator(corpus))
  {
    EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path() << " has no expected message";
  }
}

class BadInputsMadeAtRunTime : public ::testing::Test
{
protected:
  void SetUp() override
  {
    std::string pattern = (fs::temp_directory_path() / "mien-bad-XXXXXX").string();
    dir_ = ::mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BadInputsMadeAtRunTime, ADirectoryWhereAFileIsExpected)
{
  const Document before = openDocument();
  for (const char* name : {"face.mien", "skin.obj", "library.json"})
  {
    fs::create_directory(dir_ / name);
    Document open = before;
    EXPECT_EQ(loadInto(open, dir_ / name), (dir_ / name).string() + ": is a directory, expected a file");
    EXPECT_EQ(open, before);
  }
}

// A FIFO (or /dev/zero) named as a project or as its mesh would block or never end.
TEST_F(BadInputsMadeAtRunTime, AFileThatIsNotARegularFile)
{
  const fs::path fifo = dir_ / "face.mien";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Document open = openDocument();
  const Document before = open;
  EXPECT_EQ(loadInto(open, fifo), fifo.string() + ": not a regular file");
  EXPECT_EQ(loadInto(open, "/dev/zero"), "/dev/zero: not a regular file");
  EXPECT_EQ(open, before);
}

// Nesting that deep used to overflow the stack when the clip's curve was copied for reading.
TEST_F(BadInputsMadeAtRunTime, NestingAMillionLevelsDeepIsRefusedWithoutRecursion)
{
  const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
  const std::string text = "{\"format\": \"mien\", \"clips\": [{\"curves\": {\"jaw\": " + deep + "}}]}";
  std::ofstream(dir_ / "deep.mien") << text;
  Document open = openDocument();
  const Document before = open;
  EXPECT_EQ(loadInto(open, dir_ / "deep.mien"),
            (dir_ / "deep.mien").string() + ": not valid JSON: nested deeper than 64 levels");
  EXPECT_EQ(open, before);
}

} // namespace
} // namespace mien::model
