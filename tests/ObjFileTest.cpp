// OBJ: exact writing and the strict reader's errors; materials (usemtl, MTL) that must survive
// a project file.

#include "model/formats/ObjFile.h"
#include "model/base/JsonReader.h"
#include "model/formats/ProjectFile.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace mien::model
{
namespace
{

std::string errorOf(const std::string& text)
{
  try
  {
    parseObjMesh(text, "face.obj");
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(ObjFile, WriteThenReadGivesTheSameFloatsBitForBit)
{
  Eigen::Matrix3Xf p(3, 4);
  p << 0.1f, -1e-7f, 123456.789f, 1.0f / 3.0f, //
    2.5f, 3.4e29f, -0.0f, 7.0f,                //
    1e-30f, 0.3f, 42.0f, -2.0f / 7.0f;
  Eigen::Matrix3Xi t(3, 2);
  t << 0, 0, 1, 2, 2, 3;
  std::ostringstream out;
  writeObj(out, {{"face", &p, nullptr, &t}});
  const TriangleMesh back = parseObjMesh(out.str(), "written.obj");
  ASSERT_EQ(back.vertexCount(), 4);
  EXPECT_EQ(back.restPositions(), p);
  EXPECT_EQ(back.triangles(), t);
}

TEST(ObjFile, ReadsPolygonsTexturedIndicesAndNegativeIndices)
{
  const TriangleMesh mesh = parseObjMesh("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                         "vt 0 0\n# a quad\nf 1/1 2/1 3/1 4/1\nf -4 -2 -1\n",
                                         "quad.obj");
  EXPECT_EQ(mesh.triangleCount(), 3);
  EXPECT_EQ(mesh.triangles().col(1), Eigen::Vector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles().col(2), Eigen::Vector3i(0, 2, 3));
}

TEST(ObjFile, KeepsUvsPerVertexColoursAndMaterialPartsWithVertexOrderUnchanged)
{
  const ObjContents obj = parseObj("mtllib m.mtl\n"
                                   "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\nv 0 1 0 1 1 1\n"
                                   "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n"
                                   "f 1/1 2/2 3/3\nusemtl skin\nf 1/1 3/3 4/4\nusemtl lips\nf 4/5 3/3 2/2\n"
                                   "usemtl skin\nf 2/2 4/4 1/1\n",
                                   "quad.obj");
  ASSERT_EQ(obj.mesh.vertexCount(), 4);
  EXPECT_EQ(obj.mesh.restPositions().col(2), Eigen::Vector3f(1, 1, 0));
  ASSERT_EQ(obj.uvs.cols(), 4);
  EXPECT_EQ(obj.uvs.col(3), Eigen::Vector2f(0, 1)); // the first UV given to vertex 4 is kept ...
  ASSERT_EQ(obj.warnings.size(), 1u);               // ... and the seam is reported
  EXPECT_EQ(obj.warnings[0], "quad.obj: 1 vertices have more than one texture coordinate (UV seams); each keeps "
                             "its first, so the texture may smear along the seams");
  ASSERT_EQ(obj.colours.cols(), 4);
  EXPECT_EQ(obj.colours.col(1), Eigen::Vector3f(0, 1, 0));
  EXPECT_EQ(obj.materialLibraries, std::vector<std::string>{"m.mtl"});
  // Triangles before the first usemtl form a part of their own; a material used twice is one part.
  ASSERT_EQ(obj.parts.size(), 3u);
  EXPECT_EQ(obj.parts[0].name, "default");
  EXPECT_EQ(obj.parts[0].triangles, std::vector<int>{0});
  EXPECT_EQ(obj.parts[1].name, "skin");
  EXPECT_EQ(obj.parts[1].triangles, (std::vector<int>{1, 3}));
  EXPECT_EQ(obj.parts[2].name, "lips");
  EXPECT_EQ(obj.parts[2].triangles, std::vector<int>{2});
}

TEST(ObjFile, MaterialLibrariesGiveColoursAndTextures)
{
  const auto materials = parseMtl("# comment\nnewmtl skin\nKd 0.8 0.6 0.5\nmap_Kd -s 1 1 1 skin diffuse.png\n"
                                  "newmtl plain\nKa 0 0 0\n",
                                  "m.mtl");
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(*materials.at("skin").diffuse, Eigen::Vector3f(0.8f, 0.6f, 0.5f));
  EXPECT_EQ(materials.at("skin").diffuseMap, "diffuse.png");
  EXPECT_FALSE(materials.at("plain").diffuse.has_value());
  const auto mtlError = [](const std::string& text) {
    try
    {
      parseMtl(text, "m.mtl");
    }
    catch (const FileFormatError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(mtlError("Kd 1 1 1\n"), "m.mtl:1: 'Kd' before any 'newmtl'");
  EXPECT_EQ(mtlError("newmtl a\nKd 1 2 1\n"), "m.mtl:2: expected 3 numbers in [0, 1] after 'Kd', got \"2\"");
  EXPECT_EQ(mtlError("newmtl a\nmap_Kd\n"), "m.mtl:2: expected an image file name after 'map_Kd'");
  EXPECT_EQ(mtlError("newmtl\n"), "m.mtl:1: expected a material name of 1 to 256 bytes after 'newmtl'");
}

TEST(ObjFile, ErrorsNameTheFileLineAndWhatWasExpected)
{
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0\n"), "face.obj:2: expected 3 finite numbers after 'v', got \"\"");
  EXPECT_EQ(errorOf("v 0 0 nan\n"), "face.obj:1: expected 3 finite numbers after 'v', got \"nan\"");
  EXPECT_EQ(errorOf("v 0 0 0 1\n"), "face.obj:1: expected x y z, or x y z r g b, after 'v', got 4 numbers");
  EXPECT_EQ(errorOf("v 0 0 0\nvt 0\n"), "face.obj:2: expected 2 finite numbers after 'vt', got \"\"");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"),
            "face.obj:5: texture coordinate index 2 is out of range (1 so far)");
  EXPECT_EQ(errorOf("v 0 0 0\nusemtl " + std::string(257, 'm') + "\n"),
            "face.obj:2: expected a material name of 1 to 256 bytes after 'usemtl'");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
            "face.obj:4: vertex index 4 is out of range (3 vertices so far)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2\n"), "face.obj:3: a face needs at least 3 vertices, got 2");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 x\n"), "face.obj:3: expected a vertex index after 'f', got \"x\"");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 1\n"), "face.obj: no faces: every face repeats a vertex");
  EXPECT_EQ(errorOf("v 0 0 0\n"), "face.obj: no faces: expected at least one 'f' line");
  EXPECT_EQ(errorOf(""), "face.obj: no faces: expected at least one 'f' line");
}

std::string mtlErrorOf(const std::string& text)
{
  try
  {
    parseMtl(text, "face.mtl");
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

// The face the obj-mesh importer makes of the contents, saved as a project and loaded back.
Document savedAndLoaded(const ObjContents& obj)
{
  Document doc;
  doc.face = meshOnlyFace(obj);
  return parseProject(projectToText(doc), "saved.mien", ".").document;
}

// A material name that is not UTF-8 (Latin-1, from older exporters) is read as Latin-1, with a
// warning. Found by fuzzing (fuzz/obj.cpp), when such names were kept as bytes: the face then
// could not be saved (the JSON writer throws on them); then they were refused, and now a user's
// file opens, and saves.
TEST(ObjFile, AMaterialNameThatIsNotUtf8IsReadAsLatin1)
{
  const ObjContents latin1 = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl peau \xe9t\xe9\nf 1 2 3\n", "face.obj");
  ASSERT_EQ(latin1.parts.size(), 1u);
  EXPECT_EQ(latin1.parts[0].name, "peau \xc3\xa9t\xc3\xa9");
  EXPECT_EQ(latin1.warnings, std::vector<std::string>{"face.obj:4: the material name after 'usemtl' is not UTF-8: read "
                                                      "as Latin-1, \"peau \xc3\xa9t\xc3\xa9\""});
  EXPECT_EQ(savedAndLoaded(latin1).face.parts, latin1.parts);
  const ObjContents fuzzed = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl sk\x97in\nf 1 2 3\n", "face.obj");
  EXPECT_EQ(fuzzed.parts.at(0).name, "sk\xc2\x97in");
  EXPECT_EQ(savedAndLoaded(fuzzed).face.parts, fuzzed.parts);
  // UTF-8 is read as it is, without a warning.
  const ObjContents obj = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl peau \xc3\xa9t\xc3\xa9\nf 1 2 3\n", "face.obj");
  ASSERT_EQ(obj.parts.size(), 1u);
  EXPECT_EQ(obj.parts[0].name, "peau \xc3\xa9t\xc3\xa9");
  EXPECT_TRUE(obj.warnings.empty());
  EXPECT_EQ(savedAndLoaded(obj).face.parts, obj.parts);
}

// `usemtl` without a name (some exporters write it for "no material") is the default material:
// the faces after it join the faces before any `usemtl`, with one warning for all such lines.
TEST(ObjFile, AUsemtlWithoutANameIsTheDefaultMaterial)
{
  const ObjContents obj = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl skin\nf 1 2 3\nusemtl\nf 2 4 3\n"
                                   "usemtl \nf 1 3 4\n",
                                   "face.obj");
  ASSERT_EQ(obj.parts.size(), 2u);
  EXPECT_EQ(obj.parts[0].name, "default");
  EXPECT_EQ(obj.parts[0].triangles, (std::vector<int>{1, 2}));
  EXPECT_EQ(obj.parts[1].name, "skin");
  EXPECT_EQ(obj.parts[1].triangles, std::vector<int>{0});
  EXPECT_EQ(obj.warnings, std::vector<std::string>{"face.obj:7: 'usemtl' without a material name (2 lines, the first "
                                                   "here): those faces are in the default material"});
}

// A face that repeats a vertex: its degenerate triangles are dropped and counted, the rest of
// the file (and of the face) is kept.
TEST(ObjFile, TrianglesThatRepeatAVertexAreDroppedAndCounted)
{
  const ObjContents obj = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 2 4\nf 1 3 3 4\n", "face.obj");
  Eigen::Matrix3Xi expected(3, 2);
  expected << 0, 0, //
    1, 2,           //
    2, 3;
  EXPECT_EQ(obj.mesh.triangles(), expected); // f 1 3 3 4 fans into (1 3 3), dropped, and (1 3 4)
  EXPECT_EQ(obj.warnings, std::vector<std::string>{"face.obj:6: 2 degenerate triangles (a face repeating a vertex) "
                                                   "dropped, the first here"});
}

// Numbers as exporters write them: a leading '+' (C's strtod and every OBJ reader take it),
// exponents, "1." and ".5"; what is not a finite number is still refused.
TEST(ObjFile, NumbersMayHaveAPlusSignAndEveryFormStrtodReads)
{
  const ObjContents obj =
    parseObj("v +1 -1 +1\nv 1. .5 -.25\nv 1e2 +2.5E-1 -0e+0\nvt +0.5 +1\nf +1/+1 2/1 3/1\n", "face.obj");
  Eigen::Matrix3Xf expected(3, 3);
  expected << 1, 1, 100, //
    -1, 0.5f, 0.25f,     //
    1, -0.25f, -0.0f;
  EXPECT_EQ(obj.mesh.restPositions(), expected);
  EXPECT_EQ(obj.uvs.col(0), Eigen::Vector2f(0.5f, 1.0f));
  for (const char* bad : {"+nan", "inf", "-inf", "++1", "+-1", "+", "1e", "1.5f", "0x10", "1,5"})
  {
    EXPECT_EQ(errorOf(std::string("v 0 0 ") + bad + "\n"),
              std::string("face.obj:1: expected 3 finite numbers after 'v', got \"") + bad + "\"")
      << bad;
  }
}

// Found by fuzzing: faces before the first usemtl form the part "default"; a material the file
// names "default" made a second part of that name, which a project refuses to load.
TEST(ObjFile, AMaterialNamedDefaultIsThePartOfTheFacesBeforeTheFirstUsemtl)
{
  const ObjContents obj = parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nusemtl skin\nf 2 4 3\n"
                                   "usemtl default\nf 1 3 4\n",
                                   "face.obj");
  ASSERT_EQ(obj.parts.size(), 2u);
  EXPECT_EQ(obj.parts[0].name, "skin");
  EXPECT_EQ(obj.parts[0].triangles, std::vector<int>{1});
  EXPECT_EQ(obj.parts[1].name, "default");
  EXPECT_EQ(obj.parts[1].triangles, (std::vector<int>{0, 2}));
  EXPECT_EQ(savedAndLoaded(obj).face.parts, obj.parts);
}

// As `usemtl`: a `newmtl` name that is not UTF-8 is read as Latin-1, so the two still match.
// An image file name must still be UTF-8 (it names a file on disk, and is saved in the project).
TEST(ObjFile, MtlNamesAreReadAsLatin1WhenNotUtf8AndImageFilesMustBeUtf8)
{
  std::vector<std::string> warnings;
  const auto latin1 = parseMtl("newmtl sk\xffin\nKd 1 1 1\n", "face.mtl", &warnings);
  ASSERT_EQ(latin1.count("sk\xc3\xbfin"), 1u);
  EXPECT_EQ(warnings, std::vector<std::string>{"face.mtl:1: the material name after 'newmtl' is not UTF-8: read as "
                                               "Latin-1, \"sk\xc3\xbfin\""});
  EXPECT_EQ(mtlErrorOf("newmtl skin\nmap_Kd -s 1 1 sk\xe9in.png\n"),
            "face.mtl:2: expected an image file name in UTF-8 of at most 4096 bytes after 'map_Kd'");
  const auto materials = parseMtl("newmtl skin\nKd 1 0.5 0\nmap_Kd -s 1 1 peau\xc3\xa9.png\n", "face.mtl");
  ASSERT_EQ(materials.count("skin"), 1u);
  EXPECT_EQ(materials.at("skin").diffuseMap, "peau\xc3\xa9.png");
}

// The OBJ and its MTL both in Latin-1: the part gets the material's colour.
TEST(ObjFile, ALatin1MaterialMatchesAcrossTheObjAndItsMtl)
{
  const std::filesystem::path dir =
    std::filesystem::temp_directory_path() / ("mien-obj-latin1-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "face.mtl", std::ios::binary) << "newmtl caf\xe9\nKd 0.25 0.5 1\n";
  std::ofstream(dir / "face.obj", std::ios::binary)
    << "mtllib face.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl caf\xe9\nf 1 2 3\n";
  const ObjContents obj = readObj(dir / "face.obj");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(obj.parts.size(), 1u);
  EXPECT_EQ(obj.parts[0].name, "caf\xc3\xa9");
  EXPECT_EQ(obj.parts[0].colour, Eigen::Vector3f(0.25f, 0.5f, 1.0f));
  EXPECT_EQ(obj.warnings.size(), 2u); // one for the OBJ's name, one for the MTL's
}

} // namespace
} // namespace mien::model
