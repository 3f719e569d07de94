#pragma once
// Wavefront OBJ for the project's own needs: writing posed meshes exactly, and reading a mesh a
// project refers to. A strict reader of our own (v and f lines), because Debian's OpenMesh
// aborts on malformed OBJ input; the importer plugins handle the full format.

#include "model/mesh/TriangleMesh.h"
#include "model/rig/Face.h"

#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mien::model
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

// What an OBJ file holds beyond the mesh.
struct ObjContents
{
  TriangleMesh mesh;
  Eigen::Matrix2Xf uvs;                       // one per vertex (see Face::uvs), or empty when no face names one
  Eigen::Matrix3Xf colours;                   // from `v x y z r g b`, when every vertex has one; else empty
  std::vector<MeshPart> parts;                // one per `usemtl` material, in order of first use; empty without
  std::vector<std::string> materialLibraries; // `mtllib` names, as written
  std::filesystem::path texture;              // the first used material's map_Kd (readObj only)
  std::vector<std::string> warnings;
};

// Reads v (with optional r g b), vt, f (polygons fan-triangulated; v, v/vt, v/vt/vn, v//vn and
// negative indices), usemtl and mtllib; other statements are ignored. Triangles that repeat a
// vertex are dropped, material names that are not UTF-8 read as Latin-1 and a nameless `usemtl`
// taken as the default material, each with a warning. Throws FileFormatError naming the file
// and line.
ObjContents parseObj(const std::string& text, const std::string& sourceName);

// A material as far as we show it: the diffuse colour and image.
struct ObjMaterial
{
  std::optional<Eigen::Vector3f> diffuse;
  std::string diffuseMap; // as written in the file (readObj resolves it beside the .mtl)
};
// Material names that are not UTF-8 are read as Latin-1 (see asUtf8), with a warning in `warnings`.
std::map<std::string, ObjMaterial> parseMtl(const std::string& text, const std::string& sourceName,
                                            std::vector<std::string>* warnings = nullptr);

// parseObj on the file, then its material libraries (beside it): parts get their Kd colour, the
// texture is the first map_Kd. A missing .mtl or image is a warning, not an error.
ObjContents readObj(const std::filesystem::path& path);

// The face the obj-mesh importer makes of the contents (meshOnlyFace with the UVs, colours, parts
// and texture); the warnings stay with the contents. One function for the importer, the fuzz
// target and the tests, so that what they check is what users get.
Face meshOnlyFace(ObjContents contents);

// Reads `v` and `f` lines (polygons fan-triangulated; `v/vt/vn` and negative indices accepted);
// other statements are ignored. Throws FileFormatError naming the file and line.
TriangleMesh readObjMesh(const std::filesystem::path& path);
TriangleMesh parseObjMesh(const std::string& text, const std::string& sourceName);

} // namespace mien::model
