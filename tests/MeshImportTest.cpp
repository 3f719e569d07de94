// The mesh importers: PLY (ASCII, binary), OFF, STL (ASCII, binary) through our own readers,
// and glTF through Assimp with a morph target. Good files keep vertex order and
// coordinates exactly; bad ones get an error naming the file and the line or element.

#include "ImporterFixture.h"
#include "builtins/Builtins.h"
#include "meshes/MeshImporters.h"
#include "model/base/FileFormatError.h"
#include "model/formats/ProjectFile.h"

#include <gtest/gtest.h>

#include <random>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

class MeshImport : public ImporterTest
{
};

// Five vertices with awkward coordinates, a quad (fan: 0 1 2, 0 2 3) and a triangle.
const float corners[5][3] = {
  {0.1f, -2.5f, 3.0f}, {1e-7f, 1.0f, -0.3f}, {1.25f, 1.0f, 0.0f}, {-0.0f, 123456.78f, 2.0f}, {3.0f, 3.0f, 3.0f}};
const unsigned char rgb[5][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}, {128, 128, 128}};

std::string floatText(float f)
{
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, f).ptr;
  return std::string(buffer, end);
}

void expectTheFiveCorners(const ImportResult& r, bool colours)
{
  const model::TriangleMesh& mesh = r.document.face.mesh;
  ASSERT_EQ(mesh.vertexCount(), 5);
  for (int v = 0; v < 5; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(mesh.restPositions()(c, v), corners[v][c]) << "vertex " << v;
    }
  }
  Eigen::Matrix3Xi expected(3, 3);
  expected << 0, 0, 1, //
    1, 2, 4,           //
    2, 3, 2;
  EXPECT_EQ(mesh.triangles(), expected);
  if (colours)
  {
    ASSERT_EQ(r.document.face.skinColours.cols(), 5);
    EXPECT_EQ(r.document.face.skinColours(0, 0), 1.0f);
    EXPECT_EQ(r.document.face.skinColours(1, 3), static_cast<float>(20 / 255.0));
    EXPECT_EQ(r.document.face.skinColours(2, 4), static_cast<float>(128 / 255.0));
  }
  // A mesh only.
  EXPECT_TRUE(r.document.face.rig.muscles.empty());
  EXPECT_TRUE(r.document.face.tags.tags().empty());
  EXPECT_TRUE(r.document.face.rig.jaw.tag.empty());
}

std::string plyHeader(const std::string& format, int faces = 2)
{
  return "ply\nformat " + format +
         " 1.0\ncomment made by a test\nelement vertex 5\nproperty float x\n"
         "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "element face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string asciiPly(const std::string& faceLines = "4 0 1 2 3\n3 1 4 2\n")
{
  std::string text = plyHeader("ascii");
  for (int v = 0; v < 5; ++v)
  {
    text += floatText(corners[v][0]) + " " + floatText(corners[v][1]) + " " + floatText(corners[v][2]);
    for (int c = 0; c < 3; ++c)
    {
      text += " " + std::to_string(rgb[v][c]);
    }
    text += "\n";
  }
  return text + faceLines;
}

template <typename T>
void put(std::string& out, T value, bool bigEndian)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (bigEndian)
  {
    std::reverse(raw, raw + sizeof(T));
  }
  out.append(raw, sizeof(T));
}

std::string binaryPly(bool bigEndian)
{
  std::string out = plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian");
  for (int v = 0; v < 5; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      put(out, corners[v][c], bigEndian);
    }
    for (int c = 0; c < 3; ++c)
    {
      out.push_back(static_cast<char>(rgb[v][c]));
    }
  }
  for (const std::vector<int>& face : {std::vector<int>{0, 1, 2, 3}, std::vector<int>{1, 4, 2}})
  {
    out.push_back(static_cast<char>(face.size()));
    for (int i : face)
    {
      put(out, static_cast<int32_t>(i), bigEndian);
    }
  }
  return out;
}

TEST_F(MeshImport, AsciiPlyKeepsOrderCoordinatesAndColoursAndFansTheQuad)
{
  const fs::path path = write("face.ply", asciiPly());
  EXPECT_EQ(registry_.importerFor(path).name(), "ply-mesh");
  EXPECT_EQ(registry_.importerFor(path).provides(), unsigned(providesMesh));
  expectTheFiveCorners(import(path), true);
}

TEST_F(MeshImport, BinaryPlyBothEndiannessesReadTheSame)
{
  expectTheFiveCorners(import(write("little.ply", binaryPly(false))), true);
  expectTheFiveCorners(import(write("big.ply", binaryPly(true))), true);
}

TEST_F(MeshImport, ColouredOffKeepsOrderCoordinatesAndColours)
{
  std::string text = "COFF\n# a comment\n5 2 0\n";
  for (int v = 0; v < 5; ++v)
  {
    text += floatText(corners[v][0]) + " " + floatText(corners[v][1]) + " " + floatText(corners[v][2]) + " " +
            std::to_string(rgb[v][0]) + " " + std::to_string(rgb[v][1]) + " " + std::to_string(rgb[v][2]) + " 255\n";
  }
  text += "4 0 1 2 3\n3 1 4 2\n";
  const fs::path path = write("face.off", text);
  EXPECT_EQ(registry_.importerFor(path).name(), "off-mesh");
  expectTheFiveCorners(import(path), true);
}

// Two triangles sharing the edge (1, 2): STL repeats the corners, the import shares them.
const float stlTriangles[2][3][3] = {{{0.1f, -2.5f, 3.0f}, {1e-7f, 1.0f, -0.3f}, {1.25f, 1.0f, 0.0f}},
                                     {{1e-7f, 1.0f, -0.3f}, {3.0f, 3.0f, 3.0f}, {1.25f, 1.0f, 0.0f}}};

void expectTheStlMesh(const ImportResult& r)
{
  const model::TriangleMesh& mesh = r.document.face.mesh;
  ASSERT_EQ(mesh.vertexCount(), 4); // merged, in order of first occurrence
  const float expected[4][3] = {{0.1f, -2.5f, 3.0f}, {1e-7f, 1.0f, -0.3f}, {1.25f, 1.0f, 0.0f}, {3.0f, 3.0f, 3.0f}};
  for (int v = 0; v < 4; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(mesh.restPositions()(c, v), expected[v][c]);
    }
  }
  Eigen::Matrix3Xi triangles(3, 2);
  triangles << 0, 1, //
    1, 3,            //
    2, 2;
  EXPECT_EQ(mesh.triangles(), triangles);
  bool warned = false;
  for (const std::string& w : r.warnings)
  {
    warned = warned || w.find("6 triangle corners merged into 4 vertices") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST_F(MeshImport, AsciiStlMergesEqualCornersInFirstOccurrenceOrder)
{
  std::string text = "solid test\n";
  for (const auto& tri : stlTriangles)
  {
    text += "  facet normal 0 0 1\n    outer loop\n";
    for (const auto& p : tri)
    {
      text += "      vertex " + floatText(p[0]) + " " + floatText(p[1]) + " " + floatText(p[2]) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid test\n";
  const fs::path path = write("face.stl", text);
  EXPECT_EQ(registry_.importerFor(path).name(), "stl-mesh");
  expectTheStlMesh(import(path));
}

std::string binaryStl(uint32_t declared, size_t triangles)
{
  std::string out(80, ' ');
  out.replace(0, 5, "Mien "); // not "solid"
  put(out, declared, false);
  for (size_t t = 0; t < triangles; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      put(out, 0.0f, false);
    }
    for (const auto& p : stlTriangles[t % 2])
    {
      for (float f : p)
      {
        put(out, f, false);
      }
    }
    put(out, uint16_t{0}, false);
  }
  return out;
}

// OpenMesh's ASCII STL reader starts a facet at any line holding "outer" (here the solid's name)
// and takes the three lines after it for vertices, blank or not: it reads the same coordinates
// one statement a line, and the file imports as written.
TEST_F(MeshImport, AsciiStlThatOpenMeshMisreadImportsAsWritten)
{
  std::string text = "solid outer_ear\n";
  for (const auto& tri : stlTriangles)
  {
    text += "  facet normal 0 0 1\n    outer loop\n\n";
    for (const auto& p : tri)
    {
      text += "      vertex " + floatText(p[0]) + " " + floatText(p[1]) + " " + floatText(p[2]) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid outer_ear\n";
  expectTheStlMesh(import(write("ear.stl", text)));
}

TEST_F(MeshImport, BinaryStlMergesEqualCornersInFirstOccurrenceOrder)
{
  const fs::path path = write("face.stl", binaryStl(2, 2));
  EXPECT_EQ(registry_.importerFor(path).name(), "stl-mesh");
  expectTheStlMesh(import(path));
}

TEST_F(MeshImport, BadFilesGetTheSpecificError)
{
  const std::string d = dir_.string() + "/";
  // Line 20 is the second face line (13 header lines, 5 vertex lines).
  EXPECT_EQ(errorOf(write("range.ply", asciiPly("4 0 1 2 3\n3 1 99 2\n")), "ply-mesh"),
            d + "range.ply:20: element face 1: vertex index 99 out of range (0..4)");
  std::string nan = asciiPly();
  nan.replace(nan.find("0.1 "), 4, "nan ");
  EXPECT_EQ(errorOf(write("nan.ply", nan), "ply-mesh"),
            d + "nan.ply:14: element vertex 0: coordinate x is not a finite number");
  std::string noFaces = plyHeader("ascii", 0);
  for (int v = 0; v < 5; ++v)
  {
    noFaces += "0 0 0 0 0 0\n";
  }
  EXPECT_EQ(errorOf(write("nofaces.ply", noFaces), "ply-mesh"),
            d + "nofaces.ply: no faces: the header declares no face element (or 0 faces)");
  const std::string binary = binaryPly(false);
  EXPECT_EQ(errorOf(write("truncated.ply", binary.substr(0, binary.size() - 30)), "ply-mesh"),
            d + "truncated.ply: truncated: the header declares 5 vertices and 2 faces, needing at least 101 bytes "
                "of data, but the file has 75");
  // Truncated past the minimum (a quad's extra index missing): the element is named.
  EXPECT_EQ(errorOf(write("cut.ply", binary.substr(0, binary.size() - 2)), "ply-mesh"),
            d + "cut.ply: element face 1: the file ends early: truncated at byte " + std::to_string(binary.size() - 2));
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  const fs::path fake = write("picture.ply", png);
  EXPECT_EQ(registry_.importerFor(fake, "ply-mesh").score(fake), 0);
  EXPECT_EQ(errorOf(fake, "ply-mesh"), d + "picture.ply: not a PLY file: it does not start with \"ply\"");
  EXPECT_EQ(errorOf(write("empty.ply", ""), "ply-mesh"), d + "empty.ply: empty file: expected a PLY header");
  EXPECT_EQ(errorOf(write("empty.off", ""), "off-mesh"), d + "empty.off: empty file: expected \"OFF\"");
  EXPECT_EQ(errorOf(write("empty.stl", ""), "stl-mesh"), d + "empty.stl: empty file: expected an STL");
  EXPECT_EQ(errorOf(write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "off-mesh"),
            d + "range.off:6: face 0: vertex index 3 out of range (0..2)");
  EXPECT_EQ(errorOf(write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"), "off-mesh"),
            d + "nan.off:4: vertex 1 y is not a finite number (\"nan\")");
  EXPECT_EQ(errorOf(write("nofaces.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "off-mesh"),
            d + "nofaces.off:2: no faces: the header declares 0 faces");
  EXPECT_EQ(errorOf(write("fourcounts.off", "OFF\n3 1 0 7\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "off-mesh"),
            d + "fourcounts.off:2: expected the counts of vertices, faces and (optionally) edges on the line, and "
                "nothing more");
  EXPECT_EQ(errorOf(write("short.stl", binaryStl(3, 2)), "stl-mesh"),
            d + "short.stl: not an STL file: a binary STL declaring 3 triangles must be 234 bytes, this one is 184, "
                "and it does not start with \"solid\"");
  std::string nanStl = binaryStl(2, 2);
  const float bad = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nanStl.data() + 84 + 50 + 12 + 4, &bad, 4);
  EXPECT_EQ(errorOf(write("nan.stl", nanStl), "stl-mesh"),
            d + "nan.stl: triangle 1: a coordinate is not a finite number");
  // A PNG named .stl, .off: not the format, scored 0.
  EXPECT_EQ(registry_.importerFor(write("picture.stl", png), "stl-mesh").score(dir_ / "picture.stl"), 0);
  EXPECT_EQ(registry_.importerFor(write("picture.off", png), "off-mesh").score(dir_ / "picture.off"), 0);
  EXPECT_EQ(errorOf(dir_ / "picture.off", "off-mesh"), d + "picture.off: unreadable bytes: not a text OFF file");
}

// Three triangles on one edge: a half-edge mesh cannot hold the third, but the face mesh keeps
// every face over the file's own vertices, and says so.
TEST_F(MeshImport, NonManifoldFacesAreKeptOverTheFilesVertices)
{
  const fs::path path = write("fin.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                                         "property float z\nelement face 3\nproperty list uchar int vertex_indices\n"
                                         "end_header\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const ImportResult r = import(path);
  EXPECT_EQ(r.document.face.mesh.vertexCount(), 5);
  ASSERT_EQ(r.document.face.mesh.triangleCount(), 3);
  EXPECT_EQ(r.document.face.mesh.triangles().col(2), Eigen::Vector3i(0, 1, 4));
  EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(),
                      path.string() + ": the mesh is not manifold (1 edge shared by three or more faces, 0 vertices "
                                      "where faces meet at the vertex only): every face is kept as written"),
            r.warnings.end());
}

// Found by fuzzing (fuzz/ply.cpp): OpenMesh reads the PLY header word by word, so a statement
// with a word too many put it out of step, and with "element" as that word it never stopped
// reading (it then expects a count and finds none). Each statement must now end its line.
TEST_F(MeshImport, APlyHeaderStatementWithMoreWordsThanItTakesIsRefused)
{
  std::string text = asciiPly();
  text.replace(text.find("property float z\n"), 17, "property float z element\n");
  EXPECT_EQ(errorOf(write("words.ply", text), "ply-mesh"),
            (dir_ / "words.ply").string() + ":7: \"element\" after the property statement");
  text = asciiPly();
  text.replace(text.find("format ascii 1.0\n"), 17, "format ascii 1.0 1.0\n");
  EXPECT_EQ(errorOf(write("format.ply", text), "ply-mesh"),
            (dir_ / "format.ply").string() + ":2: \"1.0\" after the format statement");
}

// Valid PLY files that OpenMesh's reader misread when the importer read through it (found by
// fuzzing and by reading its source): each imports exactly.
TEST_F(MeshImport, PlyHeadersOpenMeshMisreadImportAsWritten)
{
  const std::string binary = binaryPly(false);
  const size_t end = binary.find("end_header\n");
  std::vector<std::pair<std::string, std::string>> files;
  // A comment just before end_header: OpenMesh started the binary data one byte late.
  files.emplace_back("comment-last.ply", binary.substr(0, end) + "comment last words\n" + binary.substr(end));
  // obj_info words are header keywords to OpenMesh.
  files.emplace_back("obj-info.ply", binary.substr(0, end) + "obj_info element vertex 9\n" + binary.substr(end));
  // A comment that holds the word end_header does not end the header.
  files.emplace_back("comment-end.ply", binary.substr(0, end) + "comment no end_header here\n" + binary.substr(end));
  // Spaces after end_header: OpenMesh started one byte early.
  files.emplace_back("spaces.ply", binary.substr(0, end) + "end_header  \n" + binary.substr(end + 11));
  // Colours of a type OpenMesh does not read as colours (it read no bytes for them).
  std::string ushortColours = plyHeader("binary_little_endian");
  for (const char* c : {"red", "green", "blue"})
  {
    const std::string from = std::string("property uchar ") + c + "\n";
    ushortColours.replace(ushortColours.find(from), from.size(), std::string("property ushort ") + c + "\n");
  }
  for (int v = 0; v < 5; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      put(ushortColours, corners[v][c], false);
    }
    for (int c = 0; c < 3; ++c)
    {
      put(ushortColours, static_cast<uint16_t>(rgb[v][c]), false);
    }
  }
  ushortColours += binary.substr(binary.size() - 30); // the two faces: 1 + 16 and 1 + 12 bytes
  files.emplace_back("ushort-colours.ply", ushortColours);
  for (const auto& [name, bytes] : files)
  {
    SCOPED_TRACE(name);
    expectTheFiveCorners(import(write(name, bytes)), true);
  }
}

// Layouts OpenMesh could not read, refused while the importer read through it: binary doubles,
// a property before the index list, 16-bit counts and indices. Valid PLY, and each imports exactly.
TEST_F(MeshImport, PlyLayoutsOfAnyTypeAndOrderImportAsWritten)
{
  std::string text = plyHeader("binary_little_endian");
  text.replace(text.find("property float x"), 16, "property double x");
  for (int v = 0; v < 5; ++v)
  {
    put(text, static_cast<double>(corners[v][0]), false);
    put(text, corners[v][1], false);
    put(text, corners[v][2], false);
    text.append(reinterpret_cast<const char*>(rgb[v]), 3);
  }
  const std::string binary = binaryPly(false);
  text += binary.substr(binary.size() - 30); // the faces
  expectTheFiveCorners(import(write("double.ply", text)), true);

  text = asciiPly("7 4 0 1 2 3\n7 3 1 4 2\n");
  text.replace(text.find("property list"), 0, "property uchar flags\n");
  expectTheFiveCorners(import(write("first.ply", text)), true);

  text = plyHeader("binary_big_endian");
  text.replace(text.find("list uchar int"), 14, "list ushort ushort");
  for (int v = 0; v < 5; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      put(text, corners[v][c], true);
    }
    text.append(reinterpret_cast<const char*>(rgb[v]), 3);
  }
  for (const std::vector<uint16_t>& face : {std::vector<uint16_t>{0, 1, 2, 3}, std::vector<uint16_t>{1, 4, 2}})
  {
    put(text, static_cast<uint16_t>(face.size()), true);
    for (const uint16_t i : face)
    {
      put(text, i, true);
    }
  }
  expectTheFiveCorners(import(write("short.ply", text)), true);
}

// The same refusals as ever for what is malformed.
TEST_F(MeshImport, PlyValuesBeyondTheirTypeAreRefusedByName)
{
  const std::string d = dir_.string() + "/";
  // A text value beyond its declared type (the index would overflow on the way to a message).
  EXPECT_EQ(errorOf(write("range.ply", asciiPly("4 0 1 2 3\n3 1 9223372036854775807 2\n")), "ply-mesh"),
            d + "range.ply:20: element face 1: expected an integer in int's range (-2147483648..2147483647) for a "
                "vertex index, got 9223372036854775807");
}

// Valid OFF files that OpenMesh's reader misread (found by fuzzing, fuzz/off.cpp): counts on the
// OFF line (it took the first vertex for the counts: -11 as 4294967285 vertices ran it out of
// memory), a face colour (read as the next face's vertex count), an edge count beyond 32 bits
// (all reading after it failed), a comment before the keyword. OpenMesh now reads the same
// numbers laid out one statement a line, and each file imports exactly.
TEST_F(MeshImport, OffLayoutsOpenMeshMisreadImportAsWritten)
{
  const std::string v = "-11 0 0\n1 0 0\n0 1 0\n1 1 0\n";
  const std::pair<std::string, std::string> files[] = {
    {"inline.off", "OFF 4 2 0\n" + v + "3 0 1 2\n3 1 3 2\n"},
    {"face-colour.off", "OFF\n4 2 0\n" + v + "3 0 1 2 4000000000 0 0\n3 1 3 2 0.5 0.5 0.5 1\n"},
    {"edges.off", "OFF\n4 2 34359738368\n" + v + "3 0 1 2\n3 1 3 2\n"},
    {"comment-first.off", "# made by hand\nOFF\n4 2 0 # counts\n" + v + "3 0 1 2\n3 1 3 2\n"},
  };
  for (const auto& [name, text] : files)
  {
    SCOPED_TRACE(name);
    const model::TriangleMesh mesh = import(write(name, text)).document.face.mesh;
    ASSERT_EQ(mesh.vertexCount(), 4);
    EXPECT_EQ(mesh.restPositions().col(0), Eigen::Vector3f(-11, 0, 0));
    EXPECT_EQ(mesh.triangles().col(1), Eigen::Vector3i(1, 3, 2));
  }
}

// Found by fuzzing (fuzz/stl.cpp): an ASCII STL vertex at 1.7e34 was imported, and the face then
// saved as a project that did not load (a project keeps numbers of at most 1e30 in magnitude, as
// the binary STL, PLY and OBJ readers already required). OFF had the same gap.
TEST_F(MeshImport, TextCoordinatesBeyondAProjectsRangeAreRefused)
{
  std::string stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1.6666667e+34 0\nvertex 0 1 0\n"
                    "endloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(errorOf(write("huge.stl", stl), "stl-mesh"),
            (dir_ / "huge.stl").string() +
              ":5: triangle 0 vertex coordinate is beyond 1e30 in magnitude (\"1.6666667e+34\")");
  EXPECT_EQ(errorOf(write("huge.off", "OFF\n3 1 0\n0 0 0\n1 0 -2e30\n0 1 0\n3 0 1 2\n"), "off-mesh"),
            (dir_ / "huge.off").string() + ":4: vertex 1 z is beyond 1e30 in magnitude (\"-2e30\")");
}

// Found by fuzzing: a COFF colour of 1e30 was converted to an integer (undefined behaviour) to
// see whether it was whole.
TEST_F(MeshImport, AHugeOffColourIsOutOfRangeNotUndefined)
{
  EXPECT_EQ(
    errorOf(write("colour.off", "COFF\n3 1 0\n0 0 0 255 0 1e30\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n"), "off-mesh"),
    (dir_ / "colour.off").string() + ":3: vertex 0: colour out of range (0..255 or 0..1)");
}

TEST_F(MeshImport, TheRegistryListsTheNewImportersAndKeepsOurObjReader)
{
  std::vector<std::string> names;
  for (const auto& importer : registry_.importers())
  {
    names.push_back(importer->name());
  }
  for (const char* name : {"ply-mesh", "off-mesh", "stl-mesh", "assimp", "obj-mesh"})
  {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(registry_.importerFor("face.obj").name(), "obj-mesh");
  EXPECT_EQ(registry_.importerFor("face.gltf").name(), "assimp");
  EXPECT_EQ(registry_.importerFor("face.glb").name(), "assimp");
  EXPECT_EQ(registry_.importerFor("face.fbx").name(), "assimp");
  const Importer& assimp = registry_.importerFor("x", "assimp");
  EXPECT_EQ(assimp.score("face.obj"), 0);
  EXPECT_EQ(assimp.score("face.ply"), 0);
}

// OpenMesh abort()s on some malformed input, so no corruption of a good file may get through to
// it unchecked: each mutated file either imports as a valid mesh or gets a FileFormatError
// naming the file (a crash ends the test program, which fails the test).
TEST_F(MeshImport, CorruptedFilesNeverCrashAndAlwaysNameTheFile)
{
  std::string asciiStl = "solid t\n";
  for (const auto& tri : stlTriangles)
  {
    asciiStl += "facet normal 0 0 1\nouter loop\n";
    for (const auto& p : tri)
    {
      asciiStl += "vertex " + floatText(p[0]) + " " + floatText(p[1]) + " " + floatText(p[2]) + "\n";
    }
    asciiStl += "endloop\nendfacet\n";
  }
  asciiStl += "endsolid t\n";
  const std::pair<std::string, std::string> goods[] = {
    {"a.ply", asciiPly()},
    {"b.ply", binaryPly(false)},
    {"c.off", "COFF\n5 2 0\n0 0 0 1 0 0\n1 0 0 0 1 0\n1 1 0 0 0 1\n0 1 0 1 1 1\n2 2 2 0 0 0\n4 0 1 2 3\n3 1 4 2\n"},
    {"d.stl", asciiStl},
    {"e.stl", binaryStl(2, 2)}};
  std::mt19937 rng(7);
  const std::string alphabet = "0123456789 \n-.#eE+naif\xff\x00";
  int imported = 0, refused = 0;
  for (const auto& [name, good] : goods)
  {
    const fs::path path = dir_ / name;
    const std::string importer = name.substr(2) == "ply"   ? "ply-mesh"
                                 : name.substr(2) == "off" ? "off-mesh"
                                                           : "stl-mesh";
    for (int round = 0; round < 150; ++round)
    {
      std::string bad = good;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits && !bad.empty(); ++e)
      {
        const size_t at = rng() % bad.size();
        switch (rng() % 4)
        {
          case 0: bad[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: bad.erase(at, 1 + rng() % 8); break;
          case 2: bad.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
          default: bad.resize(at); break;
        }
      }
      write(name, bad);
      try
      {
        const ImportResult r = readWith(registry_.importerFor(path, importer), path);
        EXPECT_GT(r.document.face.mesh.triangleCount(), 0);
        ++imported;
      }
      catch (const model::FileFormatError& e)
      {
        EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":", 0), 0u) << e.what();
        ++refused;
      }
    }
  }
  EXPECT_GT(refused, 300); // most corruptions are caught ...
  EXPECT_GT(imported, 0);  // ... and some (a changed digit) are still good files
}

std::string base64(const std::string& bytes)
{
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3)
  {
    uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

std::string gltfBuffer()
{
  const float base[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float delta[9] = {0, 0, 0.5f, 0, 0, 0, 0.25f, 0, 0};
  std::string buffer;
  for (float f : base) put(buffer, f, false);
  for (float f : delta) put(buffer, f, false);
  for (uint16_t i : {0, 1, 2}) put(buffer, i, false);
  buffer += std::string(2, '\0');
  return buffer;
}

// A triangle with one morph target "smile", in a node with `transform` (a glTF node member);
// the buffer embedded as a data URI, or (`bufferUri` empty) the GLB's binary chunk.
std::string gltfJson(const std::string& transform, const std::string& bufferUri)
{
  return R"({"asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0, )" +
         transform + R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 2, "targets": [{"POSITION": 1}]}],
              "weights": [0], "extras": {"targetNames": ["smile"]}}],
  "buffers": [{"byteLength": 80)" +
         (bufferUri.empty() ? std::string() : ", \"uri\": \"" + bufferUri + "\"") + R"(}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36, "target": 34962},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 36, "target": 34962},
                  {"buffer": 0, "byteOffset": 72, "byteLength": 6, "target": 34963}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [0.25, 0, 0.5]},
                {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

// Translated by (1, 0, 0): positions move, deltas do not.
std::string gltfWithAMorphTarget()
{
  return gltfJson(R"("translation": [1, 0, 0])", "data:application/octet-stream;base64," + base64(gltfBuffer()));
}

// The binary container: 12-byte header, a JSON chunk padded with spaces, a BIN chunk.
std::string glbWithAMorphTarget(const std::string& transform)
{
  std::string json = gltfJson(transform, "");
  json.resize((json.size() + 3) / 4 * 4, ' ');
  const std::string bin = gltfBuffer();
  std::string out = "glTF";
  put(out, uint32_t{2}, false);
  put(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()), false);
  put(out, static_cast<uint32_t>(json.size()), false);
  out += "JSON" + json;
  put(out, static_cast<uint32_t>(bin.size()), false);
  out += std::string("BIN\0", 4) + bin;
  return out;
}

// Scaled by 2: positions and deltas both double (a delta is a direction, the linear part applies).
TEST_F(MeshImport, GlbMorphTargetDeltasFollowTheNodeScale)
{
  const fs::path path = write("face.glb", glbWithAMorphTarget(R"("scale": [2, 2, 2])"));
  ASSERT_EQ(registry_.importerFor(path).name(), "assimp");
  const model::Face face = import(path).document.face;
  Eigen::Matrix3Xf positions(3, 3);
  positions << 0, 2, 0, //
    0, 0, 2,            //
    0, 0, 0;
  EXPECT_EQ(face.mesh.restPositions(), positions);
  ASSERT_EQ(face.morphTargets.size(), 1u);
  EXPECT_EQ(face.morphTargets[0].name, "smile");
  Eigen::Matrix3Xf deltas(3, 3);
  deltas << 0, 0, 0.5f, //
    0, 0, 0,            //
    1.0f, 0, 0;
  EXPECT_EQ(face.morphTargets[0].deltas, deltas);
}

TEST_F(MeshImport, GltfMorphTargetImportsAndSurvivesTheProjectFile)
{
  const fs::path path = write("face.gltf", gltfWithAMorphTarget());
  ASSERT_EQ(registry_.importerFor(path).name(), "assimp");
  const ImportResult r = import(path);
  const model::Face& face = r.document.face;
  ASSERT_EQ(face.mesh.vertexCount(), 3);
  ASSERT_EQ(face.mesh.triangleCount(), 1);
  // The node's translation applies to positions, not to deltas.
  Eigen::Matrix3Xf positions(3, 3);
  positions << 1, 2, 1, //
    0, 0, 1,            //
    0, 0, 0;
  EXPECT_EQ(face.mesh.restPositions(), positions);
  ASSERT_EQ(face.morphTargets.size(), 1u);
  EXPECT_EQ(face.morphTargets[0].name, "smile");
  Eigen::Matrix3Xf deltas(3, 3);
  deltas << 0, 0, 0.25f, //
    0, 0, 0,             //
    0.5f, 0, 0;
  EXPECT_EQ(face.morphTargets[0].deltas, deltas);
  EXPECT_TRUE(face.rig.muscles.empty());

  const fs::path project = dir_ / "face.mien";
  model::saveProject(r.document, project);
  const model::LoadedProject loaded = model::loadProject(project);
  EXPECT_EQ(loaded.document.face, r.document.face);
  EXPECT_EQ(model::projectToText(loaded.document), model::projectToText(r.document)); // byte-identical round trip
  EXPECT_NE(model::projectToText(r.document).find("\"morph_targets\""), std::string::npos);
}

TEST_F(MeshImport, BadMorphTargetsInAProjectNameTheirJsonPointer)
{
  model::Document doc = import(write("face.gltf", gltfWithAMorphTarget())).document;
  std::string text = model::projectToText(doc);
  try
  {
    doc.face.morphTargets[0].deltas.resize(3, 2);
    doc.face.morphTargets[0].deltas.setZero();
    model::parseProject(model::projectToText(doc), "bad.mien", ".");
    FAIL() << "accepted deltas for 2 of 3 vertices";
  }
  catch (const model::FileFormatError& e)
  {
    EXPECT_STREQ(e.what(), "bad.mien: /morph_targets/0/deltas: expected 3 numbers per skin vertex (9), got 6");
  }
  text.replace(text.find("\"smile\""), 7, "\"\"");
  EXPECT_THROW(model::parseProject(text, "bad.mien", "."), model::FileFormatError);
}

// Three triangles over four vertices, one primitive (and material) each, the materials named
// `names` (JSON string contents).
std::string gltfWithMaterials(const std::vector<std::string>& names)
{
  std::string buffer;
  for (float f : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0.0f}) put(buffer, f, false);
  for (uint16_t i : {0, 1, 2, 0, 2, 3, 0, 1, 3}) put(buffer, i, false);
  buffer += std::string(2, '\0');
  std::string json = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [)";
  for (int p = 0; p < 3; ++p)
  {
    json += std::string(p > 0 ? ", " : "") + R"({"attributes": {"POSITION": 0}, "indices": )" + std::to_string(p + 1) +
            R"(, "material": )" + std::to_string(p) + "}";
  }
  json += R"(]}], "materials": [)";
  for (size_t m = 0; m < names.size(); ++m)
  {
    json += std::string(m > 0 ? ", " : "") + R"({"name": ")" + names[m] +
            R"(", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0, 1]}})";
  }
  return json + R"(], "buffers": [{"byteLength": 68, "uri": "data:application/octet-stream;base64,)" + base64(buffer) +
         R"("}], "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 18}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "byteOffset": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
                {"bufferView": 1, "byteOffset": 6, "componentType": 5123, "count": 3, "type": "SCALAR"},
                {"bufferView": 1, "byteOffset": 12, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

// What Assimp imports must survive the project file (found by fuzzing, fuzz/assimp.cpp: a
// material name that is not UTF-8 could not be saved). Names that are not UTF-8 are read as
// Latin-1; names a project cannot keep (longer than 256 bytes) become "material N"; part names
// stay unique.
TEST_F(MeshImport, AssimpNamesAProjectCannotKeepAreReplacedAndPartNamesStayUnique)
{
  const auto savesAndLoadsBack = [&](const ImportResult& r) {
    EXPECT_EQ(model::parseProject(model::projectToText(r.document), "saved.mien", dir_).document.face, r.document.face);
  };
  const fs::path obj =
    write("bytes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl sk\x97in\nf 1 2 3\nusemtl lips\nf 1 3 2\n");
  const ImportResult fromObj = readWith(registry_.importerFor(obj, "assimp"), obj);
  ASSERT_EQ(fromObj.document.face.parts.size(), 2u);
  // Not UTF-8: read as Latin-1, the rule of every reader (the obj-mesh importer's too).
  EXPECT_EQ(fromObj.document.face.parts[0].name, "sk\xc2\x97in");
  EXPECT_NE(std::find(fromObj.warnings.begin(), fromObj.warnings.end(),
                      obj.string() + ": 1 material or morph target names are not UTF-8: read as Latin-1"),
            fromObj.warnings.end());
  EXPECT_EQ(fromObj.document.face.parts[1].name, "lips");
  savesAndLoadsBack(fromObj);

  const ImportResult named = import(write("names.gltf", gltfWithMaterials({std::string(300, 'n'), "b", "c"})));
  ASSERT_EQ(named.document.face.parts.size(), 3u);
  EXPECT_EQ(named.document.face.parts[0].name, "material 0");
  EXPECT_NE(std::find(named.warnings.begin(), named.warnings.end(),
                      (dir_ / "names.gltf").string() +
                        ": 1 material or morph target names renamed (a name must be 1 to 256 bytes of UTF-8)"),
            named.warnings.end());
  savesAndLoadsBack(named);

  // "x (2)" is taken when the third material, a second "x", would get it.
  const ImportResult same = import(write("same.gltf", gltfWithMaterials({"x (2)", "x", "x"})));
  ASSERT_EQ(same.document.face.parts.size(), 3u);
  EXPECT_EQ(same.document.face.parts[0].name, "x (2)");
  EXPECT_EQ(same.document.face.parts[1].name, "x");
  EXPECT_EQ(same.document.face.parts[2].name, "x (3)");
  savesAndLoadsBack(same);
}

// A project keeps numbers of at most 1e30 in magnitude: a morph target moving further is refused
// as a position would be.
TEST_F(MeshImport, AHugeMorphTargetDeltaIsRefused)
{
  std::string buffer = gltfBuffer();
  const float huge = 3e38f;
  std::memcpy(buffer.data() + 36 + 8, &huge, 4); // the target's vertex 0, z
  const fs::path path = write(
    "huge.gltf", gltfJson(R"("translation": [0, 0, 0])", "data:application/octet-stream;base64," + base64(buffer)));
  EXPECT_EQ(errorOf(path, "assimp"),
            path.string() + ": morph target \"smile\" vertex 0: a delta is not a finite number");
}

// Found by fuzzing (fuzz/assimp.cpp): Debian's Assimp 5.2.5 crashes on some malformed files, a
// crash no try can catch: this DirectX file (a MeshMaterialList whose material is an unknown
// object: a null pointer) and an FBX whose model is connected to itself (endless recursion). Each
// file is first read by Assimp in a child process (AssimpProbe.h): such a file is refused by name,
// the program lives on, and valid DirectX files open again.
const std::string malformedDirectX = "xof 0303txt 0032\n"
                                     "Frame root {\n"
                                     " FrameTransformMatrix { 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, 0.0,0.0,1.0,0.0, "
                                     "0.0,0.0,0.0,1.0;; }\n"
                                     " Mesh tri {\n"
                                     "  4;\n"
                                     "  0.0;0.0;0.0;,\n"
                                     "  1.0;0.0;0.0;,\n"
                                     "  1.0;1.0;0.0;,\n"
                                     "  0.0;1.0;0.0;;\n"
                                     "  2;\n"
                                     "  3;0,1,2;,\n"
                                     "  4;0,1,2,3;;\n"
                                     "  MeshMaterialList {\n"
                                     "   1;\n"
                                     "   2;\n"
                                     "   0,\n"
                                     "   0;;\n"
                                     "   \"animations\"n {\n"
                                     "    0.8;0.6;0.=;1.0;;\n"
                                     "    10.0;\n"
                                     "    0.0;0.0;0.0;;\n"
                                     "    0.0;0.0;0.0;;\n"
                                     "   }\n"
                                     "  }\n"
                                     "  MeshTextureCoords {\n"
                                     "   4;\n"
                                     "   0.0;0.0;,\n"
                                     "   1.0;0.0;,\n"
                                     "   1.0;1.0;,\n"
                                     "   0.0;1.0;;\n"
                                     "  }\n"
                                     " }\n"
                                     "}\n";

// "(Segmentation fault)" in a plain build; under AddressSanitizer, which catches the signal in the
// child and exits, "(exit status 1)".
void expectCrashRefused(const std::string& message, const fs::path& path)
{
  const std::string start =
    path.string() + ": Assimp (Debian's 5.2.5, which reads this format) crashed reading the file (";
  const std::string end = "): it is malformed in a way Assimp does not check, and is refused";
  EXPECT_EQ(message.rfind(start, 0), 0u) << message;
  EXPECT_TRUE(message.size() > end.size() && message.compare(message.size() - end.size(), end.size(), end) == 0)
    << message;
}

TEST_F(MeshImport, AFileThatCrashesAssimpIsRefusedAndTheProgramLivesOn)
{
  for (const char* name : {"face.x", "face.X"})
  {
    const fs::path path = write(name, malformedDirectX);
    EXPECT_EQ(registry_.importerFor(path).name(), "assimp");
    expectCrashRefused(errorOf(path), path);
  }
}

// The FBX the fuzzer made of our seed (fuzz/corpus/assimp/triangle.fbx, its first byte the
// target's format choice): the mesh's model connected to itself. Assimp recursed until the stack
// ran out, and Mien crashed with it.
TEST_F(MeshImport, AnFbxWhoseModelIsConnectedToItselfIsRefused)
{
  std::ifstream seed(std::string(MIEN_SOURCE_DIR) + "/fuzz/corpus/assimp/triangle.fbx", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(seed)), std::istreambuf_iterator<char>());
  ASSERT_GT(text.size(), 1u);
  text.erase(0, 1);
  const std::string from = "C: \"OO\",1000,2000";
  ASSERT_NE(text.find(from), std::string::npos);
  EXPECT_EQ(import(write("triangle.fbx", text)).document.face.mesh.triangleCount(), 2); // the seed opens
  text.replace(text.find(from), from.size(), "C: \"OO\",2000,2000");
  const fs::path path = write("looped.fbx", text);
  expectCrashRefused(errorOf(path), path);
}

TEST_F(MeshImport, AValidDirectXFileOpens)
{
  std::string valid = malformedDirectX;
  const size_t list = valid.find("  MeshMaterialList {");
  valid.erase(list, valid.find("  MeshTextureCoords {") - list);
  const ImportResult r = import(write("quad.x", valid));
  EXPECT_EQ(r.document.face.mesh.vertexCount(), 4);
  EXPECT_EQ(r.document.face.mesh.triangleCount(), 3); // the triangle, and the quad as two
}

TEST_F(MeshImport, AssimpErrorsNameTheFile)
{
  const fs::path path = write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{]");
  const std::string message = errorOf(path, "assimp");
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find("not a FileFormatError"), std::string::npos) << message;
}

} // namespace
} // namespace mien::plugin
