// PLY's header: its statements read into elements and properties, then which properties are
// the coordinates, colours, texture coordinates and index list.

#include "meshes/PlyFormat.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <algorithm>

namespace mien::meshes::ply
{

bool parseType(std::string_view t, Type& type)
{
  static const std::pair<const char*, Type> names[] = {
    {"char", Type::int8},     {"int8", Type::int8},       {"uchar", Type::uint8},    {"uint8", Type::uint8},
    {"short", Type::int16},   {"int16", Type::int16},     {"ushort", Type::uint16},  {"uint16", Type::uint16},
    {"int", Type::int32},     {"int32", Type::int32},     {"uint", Type::uint32},    {"uint32", Type::uint32},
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

bool isInteger(Type t)
{
  return t != Type::float32 && t != Type::float64;
}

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

namespace
{

// ---------------------------------------------------------------------------------------------
// Header statements

// The byte after the header: the first line that is "end_header" ends it (not the first
// occurrence of the word, which a comment may hold). Looked for in the first megabyte only.
size_t findDataStart(const std::string& bytes, const std::string& name)
{
  for (size_t pos = 0; pos < bytes.size() && pos <= 1'000'000;)
  {
    const size_t end = bytes.find('\n', pos);
    std::string_view line =
      std::string_view(bytes).substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    line.remove_prefix(std::min(line.size(), line.find_first_not_of(" \t\r\f\v")));
    if (line.substr(0, 10) == "end_header" &&
        (line.size() == 10 || std::string_view(" \t\r\f\v").find(line[10]) != std::string_view::npos))
    {
      if (end == std::string::npos)
      {
        throw model::FileFormatError(name + ": no line break after \"end_header\"");
      }
      return end + 1;
    }
    pos = end == std::string::npos ? bytes.size() : end + 1;
  }
  throw model::FileFormatError(name + ": no \"end_header\": the PLY header is incomplete");
}

void checkHeaderBytes(std::string_view header, const std::string& name)
{
  for (const char c : header)
  {
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\r' && c != '\t') ||
        static_cast<unsigned char>(c) > 0x7e)
    {
      throw model::FileFormatError(name + ": unreadable bytes in the PLY header");
    }
  }
}

// The statements of a header, one a line.
class HeaderParser
{
public:
  HeaderParser(std::string_view text, const std::string& name, Header& header)
    : h_(text, name)
    , header_(header)
  {
  }

  void parse()
  {
    h_.nextLine(false); // "ply"
    bool haveFormat = false;
    while (h_.nextLine(false))
    {
      header_.lines = h_.line();
      const std::string_view keyword = h_.token();
      if (keyword == "format")
      {
        format();
        haveFormat = true;
      }
      else if (keyword == "comment" || keyword == "obj_info")
      {
        // MeshLab names the texture in a comment; the first such comment counts.
        if (keyword == "comment" && h_.token() == "TextureFile" && header_.textureFile.empty())
        {
          header_.textureFile = std::string(h_.restOfLine());
        }
      }
      else if (keyword == "element")
      {
        element();
      }
      else if (keyword == "property")
      {
        property();
      }
      else if (keyword == "end_header")
      {
        break;
      }
      else
      {
        // Not a PLY statement (e.g. "Created by ..." written without `comment`): lenient readers
        // skip such lines, and so do we, with a warning.
        if (skippedLines++ == 0)
        {
          firstSkipped = h_.line();
          firstSkippedText = std::string(keyword.substr(0, 40));
        }
      }
    }
    if (skippedLines > 0)
    {
      header_.warnings.push_back(h_.name() + ":" + std::to_string(firstSkipped) + ": " +
                                 model::countOf(skippedLines, "header line") +
                                 (skippedLines == 1 ? " that is not a PLY statement" : " that are not PLY statements") +
                                 " skipped (the first starts \"" + firstSkippedText + "\")");
    }
    if (!haveFormat)
    {
      throw model::FileFormatError(h_.name() + ": the PLY header has no format line");
    }
  }

private:
  // Each statement on a line of its own, with no words beyond its own: more is a malformed
  // statement (a count or type that is not where it should be), not one to guess at.
  void endOfStatement(const char* statement)
  {
    if (!h_.atLineEnd())
    {
      h_.fail("\"" + std::string(h_.token()) + "\" after the " + statement + " statement");
    }
  }

  void format()
  {
    const std::string_view f = h_.token();
    if (f == "ascii")
      header_.format = Format::ascii;
    else if (f == "binary_little_endian")
      header_.format = Format::little;
    else if (f == "binary_big_endian")
      header_.format = Format::big;
    else
      h_.fail("unknown PLY format \"" + std::string(f) + "\"");
    if (h_.token() != "1.0")
    {
      h_.fail("expected PLY version 1.0");
    }
    endOfStatement("format");
  }

  void element()
  {
    Element e;
    e.name = std::string(h_.token());
    if (e.name.empty())
    {
      h_.fail("an element needs a name");
    }
    const bool ours = e.name == "vertex" || e.name == "face";
    for (const Element& other : header_.elements)
    {
      if (ours && other.name == e.name)
      {
        h_.fail("element \"" + e.name + "\" declared twice");
      }
    }
    if (header_.elements.size() >= 64)
    {
      h_.fail("too many elements (the limit is 64)");
    }
    // Other elements (edge, material, ...) are read and skipped; their counts are bounded like
    // the faces', and a binary file's length bounds them again (readLayout).
    const long long max =
      static_cast<long long>(e.name == "vertex" ? model::limits::maxVertices : model::limits::maxTriangles);
    e.count = static_cast<unsigned long long>(h_.integer("the " + e.name + " count", 0, max));
    endOfStatement("element");
    header_.elements.push_back(std::move(e));
  }

  void property()
  {
    if (header_.elements.empty())
    {
      h_.fail("a property before any element");
    }
    Property p;
    std::string_view t = h_.token();
    if (t == "list")
    {
      p.list = true;
      if (!parseType(h_.token(), p.countType) || !isInteger(p.countType))
      {
        h_.fail("a list's count needs an integer type");
      }
      t = h_.token();
    }
    if (!parseType(t, p.type))
    {
      h_.fail("unknown property type \"" + std::string(t) + "\"");
    }
    p.name = std::string(h_.token());
    p.label = "property " + p.name;
    if (p.name.empty())
    {
      h_.fail("a property needs a name");
    }
    endOfStatement("property");
    if (header_.elements.back().properties.size() >= 256)
    {
      h_.fail("too many properties in element \"" + header_.elements.back().name + "\" (the limit is 256)");
    }
    header_.elements.back().properties.push_back(std::move(p));
  }

  model::TextScanner h_;
  Header& header_;
  size_t skippedLines = 0;
  size_t firstSkipped = 0;
  std::string firstSkippedText;
};

// ---------------------------------------------------------------------------------------------
// Layout

void findElements(const Header& header, Layout& layout, const std::string& name)
{
  for (const Element& e : header.elements)
  {
    if (e.name == "vertex")
    {
      layout.vertex = &e;
    }
    else if (e.name == "face")
    {
      layout.face = &e;
    }
  }
  if (layout.vertex == nullptr || layout.vertex->count == 0)
  {
    throw model::FileFormatError(name + ": no vertices: the header declares no vertex element");
  }
  if (layout.face == nullptr || layout.face->count == 0)
  {
    throw model::FileFormatError(name + ": no faces: the header declares no face element (or 0 faces)");
  }
}

// The coordinates and colours (list properties, which no writer gives a vertex that we know
// of, are read and skipped).
void vertexLayout(Layout& layout, const std::string& name)
{
  static const char* axisNames[3] = {"x", "y", "z"};
  static const char* colourNames[3] = {"red", "green", "blue"};
  const std::vector<Property>& properties = layout.vertex->properties;
  for (size_t i = 0; i < properties.size(); ++i)
  {
    const Property& p = properties[i];
    for (int c = 0; c < 3 && !p.list; ++c)
    {
      if (p.name == axisNames[c]) layout.xyz[c] = static_cast<int>(i);
      if (p.name == colourNames[c]) layout.rgb[c] = static_cast<int>(i);
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    if (layout.xyz[c] < 0)
    {
      throw model::FileFormatError(name + ": the vertex element has no \"" + axisNames[c] + "\" property");
    }
  }
  layout.colours = layout.rgb[0] >= 0 && layout.rgb[1] >= 0 && layout.rgb[2] >= 0;
}

// Texture coordinates under the names writers use (Blender and OpenMesh: s t; others: u v;
// MeshLab: texture_u texture_v); the first pair the vertex has in full.
void uvLayout(Layout& layout)
{
  static const char* uvNames[][2] = {{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}};
  const std::vector<Property>& properties = layout.vertex->properties;
  for (const auto& names : uvNames)
  {
    int found[2] = {-1, -1};
    for (size_t i = 0; i < properties.size(); ++i)
    {
      for (int c = 0; c < 2 && !properties[i].list; ++c)
      {
        if (properties[i].name == names[c]) found[c] = static_cast<int>(i);
      }
    }
    if (layout.uv[0] < 0 && found[0] >= 0 && found[1] >= 0)
    {
      layout.uv[0] = found[0];
      layout.uv[1] = found[1];
    }
  }
  layout.uvs = layout.uv[0] >= 0;
}

// The index list and MeshLab's texcoord list (other lists are read and skipped).
void faceLayout(Layout& layout, const std::string& name)
{
  const std::vector<Property>& properties = layout.face->properties;
  for (size_t i = 0; i < properties.size(); ++i)
  {
    const Property& p = properties[i];
    if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && layout.listIndex < 0)
    {
      if (!isInteger(p.type))
      {
        throw model::FileFormatError(name + ": face property \"" + p.name + "\" needs an integer type");
      }
      layout.listIndex = static_cast<int>(i);
    }
    else if (p.list && p.name == "texcoord" && layout.texcoordIndex < 0 && !isInteger(p.type))
    {
      layout.texcoordIndex = static_cast<int>(i);
    }
  }
  if (layout.listIndex < 0)
  {
    throw model::FileFormatError(name + ": the face element has no \"vertex_indices\" list property");
  }
}

// The fewest bytes a binary element can take: its scalars, its lists' counts, and the three
// indices a face's index list holds at least.
unsigned long long minimumBytes(const Element& e, const Layout& layout)
{
  unsigned long long bytes = 0;
  for (size_t i = 0; i < e.properties.size(); ++i)
  {
    const Property& p = e.properties[i];
    const bool indexList = &e == layout.face && static_cast<int>(i) == layout.listIndex;
    bytes += p.list ? typeSize(p.countType) + (indexList ? 3 * typeSize(p.type) : 0) : typeSize(p.type);
  }
  return bytes;
}

} // namespace

Header readHeader(const std::string& bytes, const std::string& name)
{
  Header header;
  header.dataStart = findDataStart(bytes, name);
  const std::string_view text = std::string_view(bytes).substr(0, header.dataStart);
  checkHeaderBytes(text, name);
  HeaderParser(text, name, header).parse();
  return header;
}

Layout readLayout(const Header& header, unsigned long long dataBytes, const std::string& name)
{
  Layout layout;
  findElements(header, layout, name);
  vertexLayout(layout, name);
  uvLayout(layout);
  faceLayout(layout, name);
  if (header.format != Format::ascii)
  {
    unsigned long long need = 0;
    for (const Element& e : header.elements)
    {
      // At most 64 elements of 2^32 entries of 256 properties of 8 bytes: no overflow.
      need += e.count * minimumBytes(e, layout);
    }
    if (need > dataBytes)
    {
      throw model::FileFormatError(
        name + ": truncated: the header declares " + std::to_string(layout.vertex->count) + " vertices and " +
        std::to_string(layout.face->count) + " faces" + (header.elements.size() > 2 ? " (and other elements)" : "") +
        ", needing at least " + std::to_string(need) + " bytes of data, but the file has " + std::to_string(dataBytes));
    }
  }
  return layout;
}

} // namespace mien::meshes::ply
