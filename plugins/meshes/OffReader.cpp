// OFF and COFF (ASCII), read in full: the keyword, the counts (on its line or the next; the edge
// count, which nothing uses, may be left out), then one vertex or face per line, `#` comments.
// COFF colours are integers 0..255 or decimals 0..1 (an optional alpha is ignored).

#include "meshes/PolygonMesh.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <cmath>

namespace mien::meshes
{

bool looksLikeOff(const std::string& head)
{
  // After blank and `#` comment lines.
  size_t start = head.find_first_not_of(" \t\r\n");
  while (start != std::string::npos && head[start] == '#')
  {
    const size_t end = head.find('\n', start);
    start = end == std::string::npos ? end : head.find_first_not_of(" \t\r\n", end);
  }
  if (start == std::string::npos)
  {
    return false;
  }
  const std::string_view h = std::string_view(head).substr(start);
  for (const std::string_view keyword : {"OFF", "COFF"})
  {
    if (h.substr(0, keyword.size()) == keyword &&
        (h.size() == keyword.size() || std::string_view(" \t\r\n").find(h[keyword.size()]) != std::string_view::npos))
    {
      return true;
    }
  }
  return false;
}

namespace
{

struct OffHeader
{
  bool colours = false; // COFF
  long long vertexCount = 0;
  long long faceCount = 0;
};

void checkTextBytes(const std::string& bytes, const std::string& name)
{
  if (bytes.empty())
  {
    throw model::FileFormatError(name + ": empty file: expected \"OFF\"");
  }
  for (const char c : bytes)
  {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\r' && c != '\t')
    {
      throw model::FileFormatError(name + ": unreadable bytes: not a text OFF file");
    }
  }
}

// The keyword, then the vertex, face and edge counts (on its line or the next).
OffHeader readHeader(model::TextScanner& s, const std::string& bytes, const std::string& name)
{
  if (!s.nextLine())
  {
    throw model::FileFormatError(name + ": empty file: expected \"OFF\"");
  }
  const std::string_view keyword = s.token();
  if (keyword != "OFF" && keyword != "COFF")
  {
    s.fail("not an OFF file: expected \"OFF\" or \"COFF\", got \"" + std::string(keyword.substr(0, 20)) + "\"");
  }
  OffHeader header;
  header.colours = keyword == "COFF";
  if (s.atLineEnd() && !s.nextLine())
  {
    s.fail("the file ends before the vertex and face counts");
  }
  header.vertexCount = s.integer("the vertex count", 1, static_cast<long long>(model::limits::maxVertices));
  header.faceCount = s.integer("the face count", 0, static_cast<long long>(model::limits::maxTriangles));
  if (!s.atLineEnd())
  {
    s.integer("the edge count", 0, 1LL << 40);
  }
  if (!s.atLineEnd())
  {
    s.fail("expected the counts of vertices, faces and (optionally) edges on the line, and nothing more");
  }
  if (header.faceCount == 0)
  {
    s.fail("no faces: the header declares 0 faces");
  }
  if (static_cast<unsigned long long>(header.vertexCount + header.faceCount) > bytes.size() / 2)
  {
    s.fail("the header declares " + std::to_string(header.vertexCount) + " vertices and " +
           std::to_string(header.faceCount) + " faces, more than a file of " + std::to_string(bytes.size()) +
           " bytes can hold");
  }
  return header;
}

// A COFF vertex's r g b (and optional alpha), as 0..1 into mesh.colours.
void readColour(model::TextScanner& s, const std::string& where, PolygonMesh& mesh)
{
  float rgb[3];
  bool anyDecimal = false;
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = s.finiteFloat(where + " colour");
  }
  // Whole numbers above 1 are bytes 0..255; otherwise the colour is already 0..1.
  for (const float c : rgb)
  {
    // std::trunc, not a cast to an integer: converting a float beyond the integer's range
    // is undefined (found by fuzzing, fuzz/off.cpp, with a colour of 1e30).
    anyDecimal = anyDecimal || c != std::trunc(c);
  }
  const bool bytesScale = !anyDecimal && (rgb[0] > 1 || rgb[1] > 1 || rgb[2] > 1);
  for (float c : rgb)
  {
    const float unit = bytesScale ? c / 255.0f : c;
    if (!(unit >= 0.0f && unit <= 1.0f))
    {
      s.fail(where + ": colour out of range (0..255 or 0..1)");
    }
    mesh.colours.push_back(unit);
  }
  if (!s.atLineEnd())
  {
    s.finiteFloat(where + " alpha");
  }
}

void readVertices(model::TextScanner& s, const OffHeader& header, PolygonMesh& mesh)
{
  for (long long v = 0; v < header.vertexCount; ++v)
  {
    const std::string where = "vertex " + std::to_string(v);
    if (!s.nextLine())
    {
      s.fail("the file ends early: " + std::to_string(header.vertexCount) + " vertices declared, " + std::to_string(v) +
             " found");
    }
    for (const char* axis : {"x", "y", "z"})
    {
      mesh.positions.push_back(s.coordinate(where + " " + axis));
    }
    if (header.colours)
    {
      readColour(s, where, mesh);
    }
    if (!s.atLineEnd())
    {
      s.fail(where + ": more values than expected on the line");
    }
  }
}

void readFaces(model::TextScanner& s, const OffHeader& header, PolygonMesh& mesh)
{
  std::vector<int> polygon;
  for (long long f = 0; f < header.faceCount; ++f)
  {
    const std::string where = "face " + std::to_string(f);
    if (!s.nextLine())
    {
      s.fail("the file ends early: " + std::to_string(header.faceCount) + " faces declared, " + std::to_string(f) +
             " found");
    }
    const long long n = s.integer(where + " vertex count", 3, 1000);
    polygon.clear();
    for (long long k = 0; k < n; ++k)
    {
      polygon.push_back(static_cast<int>(s.integer(where + ": vertex index", 0, header.vertexCount - 1)));
    }
    // The rest of the line may be a face colour; it must be numbers.
    while (!s.atLineEnd())
    {
      s.finiteFloat(where + " colour");
    }
    addPolygon(mesh.polygonOffsets, mesh.indices, polygon, [&](const std::string& m) { s.fail(where + ": " + m); });
    if (mesh.indices.size() > 3 * model::limits::maxTriangles)
    {
      s.fail("too many triangles (the limit is " + std::to_string(model::limits::maxTriangles) + ")");
    }
  }
}

} // namespace

PolygonMesh readOff(const std::string& bytes, const std::string& name)
{
  checkTextBytes(bytes, name);
  model::TextScanner s(bytes, name);
  const OffHeader header = readHeader(s, bytes, name);
  PolygonMesh mesh;
  mesh.positions.reserve(3 * static_cast<size_t>(header.vertexCount));
  readVertices(s, header, mesh);
  readFaces(s, header, mesh);
  if (s.nextLine())
  {
    s.fail("data after the last face the header declares");
  }
  return mesh;
}

} // namespace mien::meshes
