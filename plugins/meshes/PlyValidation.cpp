// PLY (ASCII, binary little- and big-endian) checked in full before OpenMesh reads it: the
// header (PlyHeader.cpp), the body (PlyBody.cpp), then what OpenMesh reads in its place.

#include "meshes/PlyFormat.h"
#include "meshes/ValidatedMesh.h"
#include "model/base/FileFormatError.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

namespace mien::meshes
{
namespace
{

using ply::Element;
using ply::Format;
using ply::Property;

// When the faces have a texcoord list: OpenMesh cannot skip a second face list, so it gets the
// checked positions and polygons alone, as binary (exact floats), counts and indices as 32-bit
// integers.
std::string positionsAndPolygons(const ValidatedMesh& mesh, const ply::Layout& layout)
{
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(layout.vertex->count) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(layout.face->count) + "\nproperty list int int vertex_indices\nend_header\n";
  const auto put = [&out](auto value) {
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    if constexpr (std::endian::native == std::endian::big)
    {
      std::reverse(raw, raw + sizeof value);
    }
    out.append(raw, sizeof value);
  };
  for (const float c : mesh.positions)
  {
    put(c);
  }
  for (size_t f = 0; f + 1 < mesh.polygonOffsets.size(); ++f)
  {
    put(static_cast<int32_t>(mesh.polygonOffsets[f + 1] - mesh.polygonOffsets[f]));
    for (int k = mesh.polygonOffsets[f]; k < mesh.polygonOffsets[f + 1]; ++k)
    {
      put(static_cast<int32_t>(mesh.indices[static_cast<size_t>(k)]));
    }
  }
  return out;
}

// Otherwise the data as it is, under a header of one statement a line, the type names OpenMesh
// knows, and every property but the coordinates and the index list renamed so that it skips
// them by size (it would otherwise read colours, normals and texture coordinates of any type as
// if they had the type it expects).
std::string headerAnew(const std::string& bytes, const ply::Header& header, const ply::Layout& layout)
{
  const Format format = header.format;
  std::string out = std::string("ply\nformat ") +
                    (format == Format::ascii    ? "ascii"
                     : format == Format::little ? "binary_little_endian"
                                                : "binary_big_endian") +
                    " 1.0\n";
  const auto listType = [&](ply::Type t) { return format == Format::ascii || ply::typeSize(t) == 4 ? "int" : "uchar"; };
  for (const Element& e : header.elements)
  {
    out += "element " + e.name + " " + std::to_string(e.count) + "\n";
    for (size_t i = 0; i < e.properties.size(); ++i)
    {
      const Property& p = e.properties[i];
      const int index = static_cast<int>(i);
      if (&e == layout.vertex && (index == layout.xyz[0] || index == layout.xyz[1] || index == layout.xyz[2]))
      {
        out += "property float " + p.name + "\n";
      }
      else if (&e == layout.face && index == layout.listIndex)
      {
        out += std::string("property list ") + listType(p.countType) + " " + listType(p.type) + " vertex_indices\n";
      }
      else
      {
        out += std::string("property ") + ply::typeName(p.type) + " p" + std::to_string(i) + "\n";
      }
    }
  }
  out += "end_header\n";
  out.append(bytes, header.dataStart, std::string::npos);
  return out;
}

} // namespace

bool looksLikePly(const std::string& head)
{
  return head.rfind("ply\n", 0) == 0 || head.rfind("ply\r\n", 0) == 0;
}

ValidatedMesh validatePly(const std::string& bytes, const std::string& name)
{
  if (bytes.empty())
  {
    throw model::FileFormatError(name + ": empty file: expected a PLY header");
  }
  if (!looksLikePly(bytes))
  {
    throw model::FileFormatError(name + ": not a PLY file: it does not start with \"ply\"");
  }
  const ply::Header header = ply::readHeader(bytes, name);
  const ply::Layout layout = ply::readLayout(header, bytes.size() - header.dataStart, name);
  ValidatedMesh mesh;
  mesh.textureFile = header.textureFile;
  ply::readBody(bytes, header, layout, name, mesh);
  mesh.forOpenMesh = layout.texcoordIndex >= 0 ? positionsAndPolygons(mesh, layout) : headerAnew(bytes, header, layout);
  return mesh;
}

} // namespace mien::meshes
