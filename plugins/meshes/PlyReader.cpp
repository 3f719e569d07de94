// PLY (ASCII, binary little- and big-endian), read in full: the header (PlyHeader.cpp), then the
// body through the header's layout (PlyBody.cpp).

#include "meshes/PlyFormat.h"
#include "meshes/PolygonMesh.h"
#include "model/base/FileFormatError.h"

namespace mien::meshes
{

bool looksLikePly(const std::string& head)
{
  return head.rfind("ply\n", 0) == 0 || head.rfind("ply\r\n", 0) == 0;
}

PolygonMesh readPly(const std::string& bytes, const std::string& name)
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
  PolygonMesh mesh;
  mesh.textureFile = header.textureFile;
  mesh.warnings = header.warnings;
  ply::readBody(bytes, header, layout, name, mesh);
  return mesh;
}

} // namespace mien::meshes
