#pragma once
// Wavefront OBJ for the project's own needs: writing posed meshes exactly, and reading a mesh a
// project refers to. A strict reader of our own (v and f lines), because Debian's OpenMesh
// aborts on malformed OBJ input; the importer plugins handle the full format.

#include "TriangleMesh.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace mien
{

struct ObjObject
{
  std::string name;
  const Eigen::Matrix3Xf* positions;
  const Eigen::Matrix3Xf* normals; // may be null
  const Eigen::Matrix3Xi* triangles;
};

// Writes the objects in order, vertices first-to-last as given (no reordering, recentring or
// rescaling), each coordinate with the fewest digits that read back as the same float.
void writeObj(std::ostream& out, const std::vector<ObjObject>& objects);

// Reads `v` and `f` lines (polygons fan-triangulated; `v/vt/vn` and negative indices accepted);
// other statements are ignored. Throws FileFormatError naming the file and line.
TriangleMesh readObjMesh(const std::filesystem::path& path);
TriangleMesh parseObjMesh(const std::string& text, const std::string& sourceName);

} // namespace mien
