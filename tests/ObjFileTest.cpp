// OBJ: exact writing and the strict reader's errors.

#include "JsonReader.h"
#include "ObjFile.h"
#include "SyntheticFace.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mien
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
    2.5f, 3.4e29f, -0.0f, 7.0f,             //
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

TEST(ObjFile, ErrorsNameTheFileLineAndWhatWasExpected)
{
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0\n"), "face.obj:2: expected 3 finite numbers after 'v', got \"\"");
  EXPECT_EQ(errorOf("v 0 0 nan\n"), "face.obj:1: expected 3 finite numbers after 'v', got \"nan\"");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
            "face.obj:4: vertex index 4 is out of range (3 vertices so far)");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2\n"), "face.obj:3: a face needs at least 3 vertices, got 2");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 x\n"), "face.obj:3: expected a vertex index after 'f', got \"x\"");
  EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\nf 1 2 1\n"), "face.obj:3: face repeats a vertex");
  EXPECT_EQ(errorOf("v 0 0 0\n"), "face.obj: no faces: expected at least one 'f' line");
  EXPECT_EQ(errorOf(""), "face.obj: no faces: expected at least one 'f' line");
}

} // namespace
} // namespace mien
