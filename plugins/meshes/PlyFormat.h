#pragma once
// The parts of the PLY validator (PlyReader.cpp), for its own files only: the header read
// into elements and properties (PlyHeader.cpp), which of them are the coordinates, colours,
// texture coordinates and index list (PlyHeader.cpp), and the body read through that layout,
// ASCII or binary (PlyBody.cpp); elements and properties of other names are read and skipped.

#include "meshes/PolygonMesh.h"

#include <string>
#include <utility>
#include <vector>

namespace mien::meshes::ply
{

enum class Type
{
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  float32,
  float64
};

bool parseType(std::string_view t, Type& type);
size_t typeSize(Type t);
bool isInteger(Type t);
std::pair<long long, long long> integerRange(Type t);
// The type's name in messages.
const char* typeName(Type t);

struct Property
{
  std::string name;
  std::string label; // "property NAME", for messages
  Type type = Type::float32;
  bool list = false;
  Type countType = Type::uint8;
};

struct Element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Property> properties;
};

enum class Format
{
  ascii,
  little,
  big
};

struct Header
{
  Format format = Format::ascii;
  std::vector<Element> elements;     // in file order; vertex and face each at most once
  std::string textureFile;           // the first `comment TextureFile NAME`
  size_t dataStart = 0;              // the byte after the "end_header" line
  size_t lines = 1;                  // the number of the "end_header" line
  std::vector<std::string> warnings; // header lines skipped
};

// Checks the header's bytes and statements (each alone on its line: format, comment, obj_info,
// element and property; other lines are skipped with a warning).
Header readHeader(const std::string& bytes, const std::string& name);

// Which properties are which: indices into the element's properties, -1 for none.
struct Layout
{
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  int xyz[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  bool colours = false; // red, green and blue all present
  int uv[2] = {-1, -1}; // the first pair of texture coordinates present in full
  bool uvs = false;
  int listIndex = -1;     // the face's vertex index list
  int texcoordIndex = -1; // MeshLab's per-corner ("wedge") texture coordinates
};

// The vertex and face elements' layout, refused where the file lacks something (coordinates,
// the index list); for a binary file, also refused when the data is shorter than the header's
// counts need (`dataBytes`: the bytes after the header).
Layout readLayout(const Header& header, unsigned long long dataBytes, const std::string& name);

// Reads and checks every vertex and face of the body into `mesh` (positions, colours, texture
// coordinates, polygons, warnings), and that nothing follows the last face.
void readBody(const std::string& bytes, const Header& header, const Layout& layout, const std::string& name,
              PolygonMesh& mesh);

} // namespace mien::meshes::ply
