#pragma once
// Our own strict reading of PLY, OFF and STL files, done before OpenMesh sees them: Debian's
// OpenMesh is built with assertions and abort()s on some malformed input, so a file reaches it
// only once every header, count, index and number in it has been checked here. Each function
// throws FileFormatError naming the file and the line (text) or element (binary) at fault.
//
// OpenMesh's PLY and OFF readers also lose their place in files that are valid (found by
// fuzzing, fuzz/ply.cpp and fuzz/off.cpp): a header statement split differently across lines,
// an obj_info line, OFF counts on the OFF line, a face colour, an edge count beyond 32 bits, and
// then they read counts from coordinates, loop for billions of elements or never stop reading
// the header; its ASCII STL reader starts a facet at any line holding "outer". So OpenMesh reads
// not the file but `forOpenMesh`: the same values in the layout its readers expect (a PLY header
// written anew over the file's own data; OFF and ASCII STL re-laid out one statement a line from
// the file's own number texts; binary STL as it is).

#include <string>
#include <vector>

namespace mien::meshes
{

struct ValidatedMesh
{
  std::vector<float> positions;    // x y z per vertex, in file order
  std::vector<int> polygonOffsets; // polygon p is indices[offsets[p] .. offsets[p + 1])
  std::vector<int> indices;
  std::vector<float> colours; // r g b in 0..1 per vertex, or empty
  std::vector<float> uvs;     // u v per vertex (PLY s t, u v, texture_u texture_v, or the first
                              // of MeshLab's per-corner texcoord list), or empty
  std::string textureFile;    // PLY `comment TextureFile NAME` (MeshLab's), as written
  std::vector<std::string> warnings;
  std::string forOpenMesh; // what OpenMesh reads in place of the file (empty: the file as it is)

  size_t vertexCount() const { return positions.size() / 3; }
  size_t polygonCount() const { return polygonOffsets.empty() ? 0 : polygonOffsets.size() - 1; }
};

// `bytes` is the whole file; `name` prefixes the messages.
ValidatedMesh validatePly(const std::string& bytes, const std::string& name);
ValidatedMesh validateOff(const std::string& bytes, const std::string& name);
// STL has no shared vertices: exactly equal positions are merged (first occurrence order), as
// OpenMesh's STL reader does, and a warning says so; triangles left degenerate are dropped.
ValidatedMesh validateStl(const std::string& bytes, const std::string& name);

// Appends polygon `poly` after checking its size and that it repeats no vertex; `fail` throws.
template <typename Fail>
void addPolygon(std::vector<int>& offsets, std::vector<int>& indices, const std::vector<int>& poly, Fail&& fail)
{
  if (poly.size() < 3)
  {
    fail("a face needs at least 3 vertices, got " + std::to_string(poly.size()));
  }
  for (size_t i = 0; i < poly.size(); ++i)
  {
    for (size_t j = i + 1; j < poly.size(); ++j)
    {
      if (poly[i] == poly[j])
      {
        fail("face repeats vertex " + std::to_string(poly[i]));
      }
    }
  }
  if (offsets.empty())
  {
    offsets.push_back(0);
  }
  indices.insert(indices.end(), poly.begin(), poly.end());
  offsets.push_back(static_cast<int>(indices.size()));
}

// Whether the bytes start like the format (for the importers' scores).
bool looksLikePly(const std::string& head);
bool looksLikeOff(const std::string& head);
bool looksLikeStl(const std::string& head, unsigned long long fileSize);

} // namespace mien::meshes
