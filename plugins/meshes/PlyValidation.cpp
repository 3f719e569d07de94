// PLY (ASCII, binary little- and big-endian) checked in full before OpenMesh reads it.

#include "model/mesh/FaceImage.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"
#include "meshes/ValidatedMesh.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace mien::meshes
{
namespace
{

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

bool parseType(std::string_view t, Type& type)
{
  static const std::pair<const char*, Type> names[] = {
    {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},   {"uint8", Type::uint8},
    {"short", Type::int16},   {"int16", Type::int16},     {"ushort", Type::uint16}, {"uint16", Type::uint16},
    {"int", Type::int32},     {"int32", Type::int32},     {"uint", Type::uint32},   {"uint32", Type::uint32},
    {"float", Type::float32}, {"float32", Type::float32}, {"double", Type::float64}, {"float64", Type::float64}};
  for (const auto& [name, value] : names)
  {
    if (t == name)
    {
      type = value;
      return true;
    }
  }
  return false;
}

size_t typeSize(Type t)
{
  switch (t)
  {
  case Type::int8:
  case Type::uint8: return 1;
  case Type::int16:
  case Type::uint16: return 2;
  case Type::int32:
  case Type::uint32:
  case Type::float32: return 4;
  case Type::float64: return 8;
  }
  return 0;
}

bool isInteger(Type t) { return t != Type::float32 && t != Type::float64; }

std::pair<long long, long long> integerRange(Type t)
{
  switch (t)
  {
  case Type::int8: return {-128, 127};
  case Type::uint8: return {0, 255};
  case Type::int16: return {-32768, 32767};
  case Type::uint16: return {0, 65535};
  case Type::int32: return {-2147483648LL, 2147483647LL};
  default: return {0, 4294967295LL};
  }
}

// The type's name in messages and in the header written for OpenMesh.
const char* typeName(Type t)
{
  switch (t)
  {
  case Type::int8: return "char";
  case Type::uint8: return "uchar";
  case Type::int16: return "short";
  case Type::uint16: return "ushort";
  case Type::int32: return "int";
  case Type::uint32: return "uint";
  case Type::float32: return "float";
  case Type::float64: return "double";
  }
  return "";
}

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

enum class Format { ascii, little, big };

// Values of one element's properties, read from ASCII tokens or binary bytes.
class ValueSource
{
public:
  ValueSource(const std::string& bytes, size_t offset, Format format, const std::string& name, size_t line)
    : bytes_(bytes)
    , offset_(offset)
    , format_(format)
    , text_(std::string_view(bytes).substr(offset), name, line + 1)
    , name_(name)
  {
  }

  void beginElement(const char* element, unsigned long long index)
  {
    element_ = element;
    index_ = index;
    if (format_ == Format::ascii && !text_.nextLine(false))
    {
      fail("the file ends early (the header promised more elements)");
    }
  }
  void endElement()
  {
    if (format_ == Format::ascii && !text_.atLineEnd())
    {
      fail("more values on the line than the header's properties");
    }
  }

  double value(Type type, std::string_view what)
  {
    if (format_ == Format::ascii)
    {
      if (isInteger(type))
      {
        const std::string_view t = text_.token();
        long long v = 0;
        if (!model::parseWhole(t, v))
        {
          fail("expected an integer for " + std::string(what) + ", got \"" + std::string(t) + "\"");
        }
        // Within the declared type, as a binary file's would be: every value read is then exact
        // as a double and converts back to an integer without overflow.
        const auto [min, max] = integerRange(type);
        if (v < min || v > max)
        {
          fail("expected an integer in " + std::string(typeName(type)) + "'s range (" + std::to_string(min) + ".." +
               std::to_string(max) + ") for " + std::string(what) + ", got " + std::string(t));
        }
        return static_cast<double>(v);
      }
      const std::string_view t = text_.token();
      double v = 0;
      if (!model::parseWhole(t, v))
      {
        fail("expected a number for " + std::string(what) + ", got \"" + std::string(t) + "\"");
      }
      if (type == Type::float32)
      {
        float f = 0;
        model::parseWhole(t, f); // the float OpenMesh reads, rounded once
        return f;
      }
      return v;
    }
    const size_t size = typeSize(type);
    if (offset_ + size > bytes_.size())
    {
      fail("the file ends early: truncated at byte " + std::to_string(bytes_.size()));
    }
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + offset_, size);
    offset_ += size;
    const bool swap = (format_ == Format::big) != (std::endian::native == std::endian::big);
    if (swap)
    {
      for (size_t i = 0; i < size / 2; ++i)
      {
        std::swap(raw[i], raw[size - 1 - i]);
      }
    }
    switch (type)
    {
    case Type::int8: { int8_t v; std::memcpy(&v, raw, 1); return v; }
    case Type::uint8: { uint8_t v; std::memcpy(&v, raw, 1); return v; }
    case Type::int16: { int16_t v; std::memcpy(&v, raw, 2); return v; }
    case Type::uint16: { uint16_t v; std::memcpy(&v, raw, 2); return v; }
    case Type::int32: { int32_t v; std::memcpy(&v, raw, 4); return v; }
    case Type::uint32: { uint32_t v; std::memcpy(&v, raw, 4); return v; }
    case Type::float32: { float v; std::memcpy(&v, raw, 4); return v; }
    case Type::float64: { double v; std::memcpy(&v, raw, 8); return v; }
    }
    return 0;
  }

  void finish()
  {
    if (format_ == Format::ascii)
    {
      if (text_.nextLine(false))
      {
        text_.fail("data after the last element the header declares");
      }
    }
    else if (offset_ != bytes_.size())
    {
      throw model::FileFormatError(name_ + ": " + std::to_string(bytes_.size() - offset_) +
                            " bytes after the last element the header declares");
    }
  }

  [[noreturn]] void fail(const std::string& message) const
  {
    const std::string where = "element " + std::string(element_) + " " + std::to_string(index_);
    if (format_ == Format::ascii)
    {
      text_.fail(where + ": " + message);
    }
    throw model::FileFormatError(name_ + ": " + where + ": " + message);
  }

private:
  const std::string& bytes_;
  size_t offset_;
  Format format_;
  model::TextScanner text_;
  std::string name_;
  const char* element_ = "";
  unsigned long long index_ = 0;
};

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
  // The header ends with the first line that is "end_header" (not at the first occurrence of the
  // word, which a comment may hold).
  size_t dataStart = std::string::npos;
  for (size_t pos = 0; pos < bytes.size() && pos <= 1'000'000 && dataStart == std::string::npos;)
  {
    const size_t end = bytes.find('\n', pos);
    std::string_view line = std::string_view(bytes).substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    line.remove_prefix(std::min(line.size(), line.find_first_not_of(" \t\r\f\v")));
    if (line.substr(0, 10) == "end_header" &&
        (line.size() == 10 || std::string_view(" \t\r\f\v").find(line[10]) != std::string_view::npos))
    {
      if (end == std::string::npos)
      {
        throw model::FileFormatError(name + ": no line break after \"end_header\"");
      }
      dataStart = end + 1;
    }
    pos = end == std::string::npos ? bytes.size() : end + 1;
  }
  if (dataStart == std::string::npos)
  {
    throw model::FileFormatError(name + ": no \"end_header\": the PLY header is incomplete");
  }
  const std::string header = bytes.substr(0, dataStart);
  for (const char c : header)
  {
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\r' && c != '\t') ||
        static_cast<unsigned char>(c) > 0x7e)
    {
      throw model::FileFormatError(name + ": unreadable bytes in the PLY header");
    }
  }
  model::TextScanner h(header, name);
  h.nextLine(false); // "ply"
  Format format = Format::ascii;
  bool haveFormat = false;
  std::vector<Element> elements;
  std::string textureFile;
  size_t headerLines = 1;
  // Each statement on a line of its own: OpenMesh reads the header word by word, and a statement
  // with more words than it takes throws it out of step (it never stops reading, when the next
  // word it expects as a number is not).
  const auto endOfStatement = [&](const char* statement) {
    if (!h.atLineEnd())
    {
      h.fail("\"" + std::string(h.token()) + "\" after the " + statement + " statement");
    }
  };
  while (h.nextLine(false))
  {
    headerLines = h.line();
    const std::string_view keyword = h.token();
    if (keyword == "format")
    {
      const std::string_view f = h.token();
      if (f == "ascii") format = Format::ascii;
      else if (f == "binary_little_endian") format = Format::little;
      else if (f == "binary_big_endian") format = Format::big;
      else h.fail("unknown PLY format \"" + std::string(f) + "\"");
      if (h.token() != "1.0")
      {
        h.fail("expected PLY version 1.0");
      }
      endOfStatement("format");
      haveFormat = true;
    }
    else if (keyword == "comment" || keyword == "obj_info")
    {
      // MeshLab names the texture in a comment; the first such comment counts.
      if (keyword == "comment" && h.token() == "TextureFile" && textureFile.empty())
      {
        textureFile = std::string(h.restOfLine());
      }
    }
    else if (keyword == "element")
    {
      Element e;
      e.name = std::string(h.token());
      if (e.name != "vertex" && e.name != "face")
      {
        h.fail("element \"" + e.name + "\": only vertex and face elements are supported");
      }
      for (const Element& other : elements)
      {
        if (other.name == e.name)
        {
          h.fail("element \"" + e.name + "\" declared twice");
        }
      }
      const long long max = static_cast<long long>(e.name == "vertex" ? model::limits::maxVertices : model::limits::maxTriangles);
      e.count = static_cast<unsigned long long>(h.integer("the " + e.name + " count", 0, max));
      endOfStatement("element");
      elements.push_back(std::move(e));
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        h.fail("a property before any element");
      }
      Property p;
      std::string_view t = h.token();
      if (t == "list")
      {
        p.list = true;
        if (!parseType(h.token(), p.countType) || !isInteger(p.countType))
        {
          h.fail("a list's count needs an integer type");
        }
        t = h.token();
      }
      if (!parseType(t, p.type))
      {
        h.fail("unknown property type \"" + std::string(t) + "\"");
      }
      p.name = std::string(h.token());
      p.label = "property " + p.name;
      if (p.name.empty())
      {
        h.fail("a property needs a name");
      }
      endOfStatement("property");
      elements.back().properties.push_back(std::move(p));
    }
    else if (keyword == "end_header")
    {
      break;
    }
    else
    {
      h.fail("unknown header line \"" + std::string(keyword) + "\"");
    }
  }
  if (!haveFormat)
  {
    throw model::FileFormatError(name + ": the PLY header has no format line");
  }
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : elements)
  {
    (e.name == "vertex" ? vertex : face) = &e;
  }
  if (vertex == nullptr || vertex->count == 0)
  {
    throw model::FileFormatError(name + ": no vertices: the header declares no vertex element");
  }
  if (face == nullptr || face->count == 0)
  {
    throw model::FileFormatError(name + ": no faces: the header declares no face element (or 0 faces)");
  }
  if (&elements.front() != vertex)
  {
    throw model::FileFormatError(name + ": the vertex element must come before the face element");
  }
  // Which vertex properties are which.
  int xyz[3] = {-1, -1, -1};
  int rgb[3] = {-1, -1, -1};
  static const char* axisNames[3] = {"x", "y", "z"};
  static const char* colourNames[3] = {"red", "green", "blue"};
  size_t vertexBytes = 0;
  for (size_t i = 0; i < vertex->properties.size(); ++i)
  {
    const Property& p = vertex->properties[i];
    if (p.list)
    {
      throw model::FileFormatError(name + ": vertex property \"" + p.name + "\": list properties on vertices are not supported");
    }
    vertexBytes += typeSize(p.type);
    for (int c = 0; c < 3; ++c)
    {
      if (p.name == axisNames[c]) xyz[c] = static_cast<int>(i);
      if (p.name == colourNames[c]) rgb[c] = static_cast<int>(i);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    if (xyz[c] < 0)
    {
      throw model::FileFormatError(name + ": the vertex element has no \"" + axisNames[c] + "\" property");
    }
  }
  // OpenMesh reads binary coordinates as float and nothing else (of a double it reads no bytes,
  // and every value after it from the wrong place).
  const std::string om = " (OpenMesh, which this importer reads through, ";
  for (int c = 0; c < 3; ++c)
  {
    const Property& p = vertex->properties[static_cast<size_t>(xyz[c])];
    if (format != Format::ascii && p.type != Type::float32)
    {
      throw model::FileFormatError(name + ": vertex property \"" + p.name + "\" is " + typeName(p.type) +
                            ": binary coordinates must be float" + om + "reads no other type)");
    }
  }
  const bool colours = rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0;
  // Texture coordinates under the names writers use (Blender and OpenMesh: s t; others: u v;
  // MeshLab: texture_u texture_v); the first pair the vertex has in full.
  int uv[2] = {-1, -1};
  static const char* uvNames[][2] = {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  for (const auto& names : uvNames)
  {
    int found[2] = {-1, -1};
    for (size_t i = 0; i < vertex->properties.size(); ++i)
    {
      for (int c = 0; c < 2; ++c)
      {
        if (vertex->properties[i].name == names[c]) found[c] = static_cast<int>(i);
      }
    }
    if (uv[0] < 0 && found[0] >= 0 && found[1] >= 0)
    {
      uv[0] = found[0];
      uv[1] = found[1];
    }
  }
  const bool uvs = uv[0] >= 0;
  int listIndex = -1;
  int texcoordIndex = -1;
  size_t faceMinBytes = 0;
  for (size_t i = 0; i < face->properties.size(); ++i)
  {
    const Property& p = face->properties[i];
    if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && listIndex < 0)
    {
      if (!isInteger(p.type))
      {
        throw model::FileFormatError(name + ": face property \"" + p.name + "\" needs an integer type");
      }
      listIndex = static_cast<int>(i);
    }
    else if (p.list && p.name == "texcoord" && texcoordIndex < 0 && !isInteger(p.type))
    {
      texcoordIndex = static_cast<int>(i); // MeshLab's per-corner ("wedge") texture coordinates
    }
    else if (p.list)
    {
      throw model::FileFormatError(name + ": face property \"" + p.name +
                            "\": only the vertex index list and a float texcoord list may be lists");
    }
    faceMinBytes += p.list ? typeSize(p.countType) + 3 * typeSize(p.type) : typeSize(p.type);
  }
  if (listIndex < 0)
  {
    throw model::FileFormatError(name + ": the face element has no \"vertex_indices\" list property");
  }
  // OpenMesh drops the face properties declared before the index list (and then reads their
  // values as counts and indices), and reads binary counts and indices of 1 or 4 bytes only.
  const Property& list = face->properties[static_cast<size_t>(listIndex)];
  if (listIndex > 0)
  {
    throw model::FileFormatError(name + ": face property \"" + face->properties.front().name + "\" comes before \"" +
                          list.name + "\": the index list must come first" + om + "drops what comes before it)");
  }
  if (format != Format::ascii && (typeSize(list.countType) == 2 || typeSize(list.type) == 2))
  {
    throw model::FileFormatError(name + ": face property \"" + list.name + "\" (list " + typeName(list.countType) + " " +
                          typeName(list.type) + "): binary counts and indices must be 8- or 32-bit integers" + om +
                          "reads no others)");
  }
  if (format != Format::ascii)
  {
    const unsigned long long need = vertex->count * vertexBytes + face->count * faceMinBytes;
    const unsigned long long have = bytes.size() - dataStart;
    if (need > have)
    {
      throw model::FileFormatError(name + ": truncated: the header declares " + std::to_string(vertex->count) +
                            " vertices and " + std::to_string(face->count) + " faces, needing at least " +
                            std::to_string(need) + " bytes of data, but the file has " + std::to_string(have));
    }
  }

  ValidatedMesh mesh;
  mesh.textureFile = std::move(textureFile);
  mesh.positions.reserve(3 * vertex->count);
  ValueSource source(bytes, dataStart, format, name, headerLines);
  for (unsigned long long v = 0; v < vertex->count; ++v)
  {
    source.beginElement("vertex", v);
    float position[3] = {0, 0, 0};
    float colour[3] = {0, 0, 0};
    float texture[2] = {0, 0};
    for (size_t i = 0; i < vertex->properties.size(); ++i)
    {
      const Property& p = vertex->properties[i];
      const double value = source.value(p.type, p.label);
      for (int c = 0; uvs && c < 2; ++c)
      {
        if (static_cast<int>(i) == uv[c])
        {
          // Within a project's range of numbers, as coordinates are.
          if (!std::isfinite(value) || std::fabs(value) > 1e30)
          {
            source.fail("texture coordinate " + p.name + " is not a finite number");
          }
          texture[c] = static_cast<float>(value);
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        if (static_cast<int>(i) == xyz[c])
        {
          if (!std::isfinite(value) || std::fabs(value) > 1e30)
          {
            source.fail("coordinate " + p.name + " is not a finite number");
          }
          position[c] = static_cast<float>(value);
        }
        if (colours && static_cast<int>(i) == rgb[c])
        {
          const double unit = isInteger(p.type) ? value / 255.0 : value;
          if (!(unit >= 0.0 && unit <= 1.0))
          {
            source.fail("colour " + p.name + " out of range (" +
                        std::string(isInteger(p.type) ? "0..255" : "0..1") + ")");
          }
          colour[c] = static_cast<float>(unit);
        }
      }
    }
    source.endElement();
    mesh.positions.insert(mesh.positions.end(), position, position + 3);
    if (colours)
    {
      mesh.colours.insert(mesh.colours.end(), colour, colour + 3);
    }
    if (uvs)
    {
      mesh.uvs.insert(mesh.uvs.end(), texture, texture + 2);
    }
  }
  const long long last = static_cast<long long>(vertex->count) - 1;
  std::vector<int> polygon;
  // Per-corner texture coordinates become per-vertex ones (the vertex order is the file's): each
  // vertex keeps its first, as OBJ's reader does. Vertex UVs, where the file has both, win.
  const bool wedges = texcoordIndex >= 0 && !uvs;
  std::vector<float> wedgeUvs(wedges ? 2 * vertex->count : 0, 0.0f);
  std::vector<char> wedgeSet(wedges ? vertex->count : 0, 0);
  size_t seamVertices = 0;
  for (unsigned long long f = 0; f < face->count; ++f)
  {
    source.beginElement("face", f);
    for (size_t i = 0; i < face->properties.size(); ++i)
    {
      const Property& p = face->properties[i];
      if (static_cast<int>(i) == texcoordIndex)
      {
        const double count = source.value(p.countType, "the texcoord count");
        if (count != 2.0 * static_cast<double>(polygon.size()))
        {
          source.fail("texcoord has " + std::to_string(static_cast<long long>(count)) + " values, expected 2 per vertex (" +
                      std::to_string(2 * polygon.size()) + ")");
        }
        for (size_t k = 0; k < polygon.size(); ++k)
        {
          float corner[2] = {0, 0};
          for (int c = 0; c < 2; ++c)
          {
            const double value = source.value(p.type, "a texture coordinate");
            if (!std::isfinite(value) || std::fabs(value) > 1e30)
            {
              source.fail("texture coordinate " + std::to_string(value) + " is not a finite number");
            }
            corner[c] = static_cast<float>(value);
          }
          if (!wedges)
          {
            continue;
          }
          const size_t v = static_cast<size_t>(polygon[k]);
          if (!wedgeSet[v])
          {
            wedgeSet[v] = 1;
            wedgeUvs[2 * v] = corner[0];
            wedgeUvs[2 * v + 1] = corner[1];
          }
          else if (wedgeSet[v] == 1 && (wedgeUvs[2 * v] != corner[0] || wedgeUvs[2 * v + 1] != corner[1]))
          {
            wedgeSet[v] = 2; // counted once
            ++seamVertices;
          }
        }
        continue;
      }
      if (static_cast<int>(i) != listIndex)
      {
        source.value(p.type, p.label);
        continue;
      }
      const double count = source.value(p.countType, "the vertex count");
      if (count < 3 || count > 1000)
      {
        source.fail("a face needs 3 to 1000 vertices, got " + std::to_string(static_cast<long long>(count)));
      }
      polygon.clear();
      for (int k = 0; k < static_cast<int>(count); ++k)
      {
        const double index = source.value(p.type, "a vertex index");
        if (index < 0 || index > static_cast<double>(last))
        {
          source.fail("vertex index " + std::to_string(static_cast<long long>(index)) + " out of range (0.." +
                      std::to_string(last) + ")");
        }
        polygon.push_back(static_cast<int>(index));
      }
    }
    source.endElement();
    addPolygon(mesh.polygonOffsets, mesh.indices, polygon, [&](const std::string& m) { source.fail(m); });
    if (mesh.indices.size() > 3 * model::limits::maxTriangles)
    {
      source.fail("too many triangles (the limit is " + std::to_string(model::limits::maxTriangles) + ")");
    }
  }
  source.finish();
  if (wedges)
  {
    mesh.uvs = std::move(wedgeUvs);
    const size_t without = static_cast<size_t>(std::count(wedgeSet.begin(), wedgeSet.end(), 0));
    model::addUvWarnings(mesh.warnings, name, seamVertices, without);
  }

  // What OpenMesh reads: the data as it is, under a header of one statement a line, the type
  // names it knows, and every property but the coordinates and the index list renamed so that
  // it skips them by size (it would otherwise read colours, normals and texture coordinates of
  // any type as if they had the type it expects).
  std::string& out = mesh.forOpenMesh;
  if (texcoordIndex >= 0)
  {
    // OpenMesh cannot skip a second face list: it gets the checked positions and polygons alone,
    // as binary (exact floats), counts and indices as 32-bit integers.
    out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertex->count) +
          "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(face->count) +
          "\nproperty list int int vertex_indices\nend_header\n";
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
    return mesh;
  }
  out = std::string("ply\nformat ") +
        (format == Format::ascii ? "ascii" : format == Format::little ? "binary_little_endian" : "binary_big_endian") +
        " 1.0\n";
  const auto listType = [&](Type t) { return format == Format::ascii || typeSize(t) == 4 ? "int" : "uchar"; };
  for (const Element& e : elements)
  {
    out += "element " + e.name + " " + std::to_string(e.count) + "\n";
    for (size_t i = 0; i < e.properties.size(); ++i)
    {
      const Property& p = e.properties[i];
      if (&e == vertex && (static_cast<int>(i) == xyz[0] || static_cast<int>(i) == xyz[1] || static_cast<int>(i) == xyz[2]))
      {
        out += "property float " + p.name + "\n";
      }
      else if (&e == face && static_cast<int>(i) == listIndex)
      {
        out += std::string("property list ") + listType(p.countType) + " " + listType(p.type) + " vertex_indices\n";
      }
      else
      {
        out += std::string("property ") + typeName(p.type) + " p" + std::to_string(i) + "\n";
      }
    }
  }
  out += "end_header\n";
  out.append(bytes, dataStart, std::string::npos);
  return mesh;
}

} // namespace mien::meshes
