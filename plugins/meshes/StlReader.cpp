// STL, binary (84-byte header, then 50 bytes a triangle) and ASCII ("solid" ... "endsolid", one
// block or several, each then a part), read in full. Equal positions are merged into shared
// vertices in order of first occurrence, comparing values (so -0 and 0 are one).

#include "meshes/PolygonMesh.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>

namespace mien::meshes
{
namespace
{

class Merger
{
public:
  explicit Merger(PolygonMesh& mesh)
    : mesh_(mesh)
  {
  }
  // Returns whether the triangle was kept (not degenerate after merging).
  bool add(const std::array<float, 9>& corners)
  {
    std::vector<int> tri;
    for (int c = 0; c < 3; ++c)
    {
      const std::array<float, 3> p{corners[3 * c], corners[3 * c + 1], corners[3 * c + 2]};
      ++corners_;
      const auto [it, added] = index_.try_emplace(p, static_cast<int>(index_.size()));
      if (added)
      {
        mesh_.positions.insert(mesh_.positions.end(), p.begin(), p.end());
      }
      tri.push_back(it->second);
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      ++degenerate_;
      return false;
    }
    addPolygon(mesh_.polygonOffsets, mesh_.indices, tri, [](const std::string&) {});
    return true;
  }
  void finish(const std::string& name)
  {
    mesh_.warnings.push_back(name + ": STL has no shared vertices: " + std::to_string(corners_) +
                             " triangle corners merged into " + std::to_string(mesh_.vertexCount()) +
                             " vertices at exactly equal positions");
    if (degenerate_ > 0)
    {
      mesh_.warnings.push_back(name + ": " + model::countOf(degenerate_, "degenerate triangle") +
                               " (two equal corners) dropped");
    }
    if (mesh_.indices.empty())
    {
      throw model::FileFormatError(name + ": no faces: every triangle is degenerate");
    }
  }

private:
  PolygonMesh& mesh_;
  std::map<std::array<float, 3>, int> index_;
  size_t corners_ = 0;
  size_t degenerate_ = 0;
};

bool binarySizeMatches(const std::string& bytes)
{
  if (bytes.size() < 84)
  {
    return false;
  }
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4); // little-endian; this program runs on x86-64/arm64
  return bytes.size() == 84 + 50ULL * count;
}

PolygonMesh readBinary(const std::string& bytes, const std::string& name)
{
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  if (count == 0)
  {
    throw model::FileFormatError(name + ": no faces: the binary STL header declares 0 triangles");
  }
  if (count > model::limits::maxTriangles)
  {
    throw model::FileFormatError(name + ": too many triangles (" + std::to_string(count) + ", the limit is " +
                                 std::to_string(model::limits::maxTriangles) + ")");
  }
  PolygonMesh mesh;
  Merger merger(mesh);
  for (uint32_t t = 0; t < count; ++t)
  {
    std::array<float, 9> corners;
    std::memcpy(corners.data(), bytes.data() + 84 + 50ULL * t + 12, sizeof corners);
    for (const float c : corners)
    {
      if (!std::isfinite(c) || std::fabs(c) > 1e30f)
      {
        throw model::FileFormatError(name + ": triangle " + std::to_string(t) +
                                     ": a coordinate is not a finite number");
      }
    }
    merger.add(corners);
  }
  merger.finish(name);
  return mesh;
}

void checkAsciiBytes(const std::string& bytes, const std::string& name)
{
  for (const char c : bytes)
  {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\r' && c != '\t')
    {
      throw model::FileFormatError(name + ": unreadable bytes: neither a binary STL (its size does not match the "
                                          "triangle count at byte 80) nor a text one");
    }
  }
}

// The next line, which must start with `word`.
void expectLine(model::TextScanner& s, std::string_view word)
{
  if (!s.nextLine(false))
  {
    s.fail("the file ends early: expected \"" + std::string(word) + "\"");
  }
  const std::string_view got = s.token();
  if (got != word)
  {
    s.fail("expected \"" + std::string(word) + "\", got \"" + std::string(got.substr(0, 40)) + "\"");
  }
}

// The rest of a facet, after its "facet" word: its corners.
std::array<float, 9> readFacet(model::TextScanner& s, size_t triangle)
{
  if (s.token() != "normal")
  {
    s.fail("expected \"facet normal nx ny nz\"");
  }
  for (int c = 0; c < 3; ++c)
  {
    s.finiteFloat("the facet normal");
  }
  expectLine(s, "outer");
  if (s.token() != "loop")
  {
    s.fail("expected \"outer loop\"");
  }
  std::array<float, 9> corners;
  for (int v = 0; v < 3; ++v)
  {
    expectLine(s, "vertex");
    for (int c = 0; c < 3; ++c)
    {
      corners[static_cast<size_t>(3 * v + c)] =
        s.coordinate("triangle " + std::to_string(triangle) + " vertex coordinate");
    }
    if (!s.atLineEnd())
    {
      s.fail("more than 3 coordinates after \"vertex\"");
    }
  }
  expectLine(s, "endloop");
  expectLine(s, "endfacet");
  return corners;
}

// A solid's name for its part: the words after "solid", or "solid N" (counted from 1) when there
// are none or they repeat an earlier solid's (a part's name is its own).
std::string solidName(std::string_view written, size_t index, const std::vector<PolygonGroup>& groups)
{
  // Read as the other formats' names are (UTF-8, else Latin-1); too long to keep, numbered.
  std::string name = model::asUtf8(written);
  if (name.size() > model::limits::maxNameBytes)
  {
    name.clear();
  }
  const auto taken = [&](const std::string& n) {
    return std::any_of(groups.begin(), groups.end(), [&](const PolygonGroup& g) { return g.name == n; });
  };
  if (name.empty() || taken(name))
  {
    name = "solid " + std::to_string(index + 1);
  }
  while (taken(name))
  {
    name += "'";
  }
  return name;
}

// The facets of one solid, after its "solid" line, up to and including its "endsolid"; returns
// how many facets it has.
size_t readSolid(model::TextScanner& s, Merger& merger, size_t& triangle)
{
  size_t facets = 0;
  while (true)
  {
    if (!s.nextLine(false))
    {
      s.fail("the file ends early: expected \"facet\" or \"endsolid\"");
    }
    const std::string_view word = s.token();
    if (word == "endsolid")
    {
      return facets;
    }
    if (word != "facet")
    {
      s.fail("expected \"facet\" or \"endsolid\", got \"" + std::string(word.substr(0, 40)) + "\"");
    }
    merger.add(readFacet(s, triangle));
    ++facets;
    if (++triangle > model::limits::maxTriangles)
    {
      s.fail("too many triangles (the limit is " + std::to_string(model::limits::maxTriangles) + ")");
    }
  }
}

// One solid, or several one after another (CAD programs write an assembly so): each becomes a
// group (a part) when there are more than one.
PolygonMesh readAscii(const std::string& bytes, const std::string& name)
{
  checkAsciiBytes(bytes, name);
  model::TextScanner s(bytes, name);
  PolygonMesh mesh;
  Merger merger(mesh);
  size_t triangle = 0;
  std::vector<PolygonGroup> solids;
  while (s.nextLine(false))
  {
    if (s.token() != "solid")
    {
      s.fail(solids.empty() ? "expected \"solid\""
                            : "expected \"solid\" (another solid) or the end of the file after \"endsolid\"");
    }
    if (solids.size() >= model::limits::maxMeshParts)
    {
      s.fail("too many solids (the limit is " + std::to_string(model::limits::maxMeshParts) + ")");
    }
    solids.push_back({solidName(s.restOfLine(), solids.size(), solids), mesh.polygonCount()});
    readSolid(s, merger, triangle);
  }
  if (solids.empty())
  {
    s.fail("the file ends early: expected \"solid\"");
  }
  if (triangle == 0)
  {
    throw model::FileFormatError(name + ": no faces: the STL has no facets");
  }
  if (solids.size() > 1)
  {
    mesh.groups = std::move(solids);
    mesh.warnings.push_back(name + ": " + std::to_string(mesh.groups.size()) + " solids: one part each");
  }
  merger.finish(name);
  return mesh;
}

} // namespace

bool looksLikeStl(const std::string& head, unsigned long long fileSize)
{
  if (head.rfind("solid", 0) == 0)
  {
    return true;
  }
  if (head.size() < 84 || fileSize < 84)
  {
    return false;
  }
  uint32_t count = 0;
  std::memcpy(&count, head.data() + 80, 4);
  return fileSize == 84 + 50ULL * count;
}

PolygonMesh readStl(const std::string& bytes, const std::string& name)
{
  if (bytes.empty())
  {
    throw model::FileFormatError(name + ": empty file: expected an STL");
  }
  if (binarySizeMatches(bytes))
  {
    return readBinary(bytes, name); // even when its 80-byte header starts with "solid"
  }
  if (bytes.rfind("solid", 0) == 0)
  {
    return readAscii(bytes, name);
  }
  if (bytes.size() >= 84)
  {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    throw model::FileFormatError(name + ": not an STL file: a binary STL declaring " + std::to_string(count) +
                                 " triangles must be " + std::to_string(84 + 50ULL * count) + " bytes, this one is " +
                                 std::to_string(bytes.size()) + ", and it does not start with \"solid\"");
  }
  throw model::FileFormatError(name + ": not an STL file: too short for a binary STL (" + std::to_string(bytes.size()) +
                               " bytes) and it does not start with \"solid\"");
}

} // namespace mien::meshes
