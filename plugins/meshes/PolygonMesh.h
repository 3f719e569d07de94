#pragma once
// Our own readers of PLY, OFF and STL files: every header, count, index and number is read and
// checked here, and each function throws FileFormatError naming the file and the line (text) or
// element (binary) at fault. They keep every face the file has, whatever its topology (faces
// sharing an edge three ways or touching at a vertex only are common in scans and game meshes,
// and a half-edge mesh such as OpenMesh's would drop them); the importer triangulates the
// polygons and drops only the triangles that repeat a vertex, with a warning that counts them.

#include <cstddef>
#include <string>
#include <vector>

namespace mien::meshes
{

// A run of polygons with a name of its own: one of an ASCII STL's several `solid` blocks.
struct PolygonGroup
{
  std::string name;
  size_t firstPolygon = 0; // the group runs to the next group's first polygon, or to the end
};

struct PolygonMesh
{
  std::vector<float> positions;    // x y z per vertex, in file order
  std::vector<int> polygonOffsets; // polygon p is indices[offsets[p] .. offsets[p + 1])
  std::vector<int> indices;
  std::vector<float> colours;       // r g b in 0..1 per vertex, or empty
  std::vector<float> uvs;           // u v per vertex (PLY s t, u v, texture_u texture_v, or the first
                                    // of MeshLab's per-corner texcoord list), or empty
  std::string textureFile;          // PLY `comment TextureFile NAME` (MeshLab's), as written
  std::vector<PolygonGroup> groups; // empty: one group (the importer makes a part of each)
  std::vector<std::string> warnings;

  size_t vertexCount() const { return positions.size() / 3; }
  size_t polygonCount() const { return polygonOffsets.empty() ? 0 : polygonOffsets.size() - 1; }
};

// `bytes` is the whole file; `name` prefixes the messages.
PolygonMesh readPly(const std::string& bytes, const std::string& name);
PolygonMesh readOff(const std::string& bytes, const std::string& name);
// STL has no shared vertices: exactly equal positions are merged (first occurrence order), and a
// warning says so; triangles left degenerate are dropped. Several ASCII solids are one group each.
PolygonMesh readStl(const std::string& bytes, const std::string& name);

// Appends polygon `poly` after checking its size; `fail` throws. A polygon may repeat a vertex:
// the importer's triangulation drops the triangles that do (see PolygonMeshImporters.cpp).
template <typename Fail>
void addPolygon(std::vector<int>& offsets, std::vector<int>& indices, const std::vector<int>& poly, Fail&& fail)
{
  if (poly.size() < 3)
  {
    fail("a face needs at least 3 vertices, got " + std::to_string(poly.size()));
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
