// PLY's body, read through the header's layout: the values of each element's properties from
// ASCII tokens (one element a line) or binary bytes (either byte order), each checked, in the
// header's order of elements; elements and list properties that are not ours are read and
// skipped, so that what follows them is read from the right place.

#include "meshes/PlyFormat.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"
#include "model/mesh/FaceImage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mien::meshes::ply
{
namespace
{

// Values of one element's properties, read from ASCII tokens or binary bytes.
class ValueSource
{
public:
  ValueSource(const std::string& bytes, const Header& header, const std::string& name)
    : bytes_(bytes)
    , offset_(header.dataStart)
    , format_(header.format)
    , text_(std::string_view(bytes).substr(header.dataStart), name, header.lines + 1)
    , name_(name)
  {
  }

  void beginElement(const std::string& element, unsigned long long index)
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
    return format_ == Format::ascii ? asciiValue(type, what) : binaryValue(type);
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

  // "<file>:<line>: element E I: <message>" (ASCII) or "<file>: element E I: <message>".
  [[noreturn]] void fail(const std::string& message) const
  {
    const std::string where = "element " + element_ + " " + std::to_string(index_);
    if (format_ == Format::ascii)
    {
      text_.fail(where + ": " + message);
    }
    throw model::FileFormatError(name_ + ": " + where + ": " + message);
  }

private:
  double asciiValue(Type type, std::string_view what)
  {
    const std::string_view t = text_.token();
    if (isInteger(type))
    {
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
    double v = 0;
    if (!model::parseWhole(t, v))
    {
      fail("expected a number for " + std::string(what) + ", got \"" + std::string(t) + "\"");
    }
    if (type == Type::float32)
    {
      float f = 0;
      model::parseWhole(t, f); // the text rounded once to float, as a float property is
      return f;
    }
    return v;
  }

  double binaryValue(Type type)
  {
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
      std::reverse(raw, raw + size);
    }
    switch (type)
    {
      case Type::int8: {
        int8_t v;
        std::memcpy(&v, raw, 1);
        return v;
      }
      case Type::uint8: {
        uint8_t v;
        std::memcpy(&v, raw, 1);
        return v;
      }
      case Type::int16: {
        int16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case Type::uint16: {
        uint16_t v;
        std::memcpy(&v, raw, 2);
        return v;
      }
      case Type::int32: {
        int32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Type::uint32: {
        uint32_t v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Type::float32: {
        float v;
        std::memcpy(&v, raw, 4);
        return v;
      }
      case Type::float64: {
        double v;
        std::memcpy(&v, raw, 8);
        return v;
      }
    }
    return 0;
  }

  const std::string& bytes_;
  size_t offset_;
  Format format_;
  model::TextScanner text_;
  std::string name_;
  std::string element_;
  unsigned long long index_ = 0;
};

// Within a project's range of numbers, as coordinates are.
bool projectNumber(double value)
{
  return std::isfinite(value) && std::fabs(value) <= 1e30;
}

// A list property that is not ours: its count, then that many values, read and dropped.
void skipList(ValueSource& source, const Property& p)
{
  const double count = source.value(p.countType, p.label + "'s count");
  if (count < 0)
  {
    source.fail(p.label + ": a list count cannot be negative");
  }
  for (double k = 0; k < count; ++k)
  {
    source.value(p.type, p.label);
  }
}

// A property that is not ours.
void skipProperty(ValueSource& source, const Property& p)
{
  if (p.list)
  {
    skipList(source, p);
  }
  else
  {
    source.value(p.type, p.label);
  }
}

void skipElements(ValueSource& source, const Element& e)
{
  for (unsigned long long i = 0; i < e.count; ++i)
  {
    source.beginElement(e.name, i);
    for (const Property& p : e.properties)
    {
      skipProperty(source, p);
    }
    source.endElement();
  }
}

void readVertices(ValueSource& source, const Layout& layout, PolygonMesh& mesh)
{
  const Element& vertex = *layout.vertex;
  mesh.positions.reserve(3 * vertex.count);
  for (unsigned long long v = 0; v < vertex.count; ++v)
  {
    source.beginElement("vertex", v);
    float position[3] = {0, 0, 0};
    float colour[3] = {0, 0, 0};
    float texture[2] = {0, 0};
    for (size_t i = 0; i < vertex.properties.size(); ++i)
    {
      const Property& p = vertex.properties[i];
      if (p.list)
      {
        skipList(source, p);
        continue;
      }
      const double value = source.value(p.type, p.label);
      const int index = static_cast<int>(i);
      for (int c = 0; layout.uvs && c < 2; ++c)
      {
        if (index == layout.uv[c])
        {
          if (!projectNumber(value))
          {
            source.fail("texture coordinate " + p.name + " is not a finite number");
          }
          texture[c] = static_cast<float>(value);
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        if (index == layout.xyz[c])
        {
          if (!projectNumber(value))
          {
            source.fail("coordinate " + p.name + " is not a finite number");
          }
          position[c] = static_cast<float>(value);
        }
        if (layout.colours && index == layout.rgb[c])
        {
          const double unit = isInteger(p.type) ? value / 255.0 : value;
          if (!(unit >= 0.0 && unit <= 1.0))
          {
            source.fail("colour " + p.name + " out of range (" + std::string(isInteger(p.type) ? "0..255" : "0..1") +
                        ")");
          }
          colour[c] = static_cast<float>(unit);
        }
      }
    }
    source.endElement();
    mesh.positions.insert(mesh.positions.end(), position, position + 3);
    if (layout.colours)
    {
      mesh.colours.insert(mesh.colours.end(), colour, colour + 3);
    }
    if (layout.uvs)
    {
      mesh.uvs.insert(mesh.uvs.end(), texture, texture + 2);
    }
  }
}

// Per-corner texture coordinates become per-vertex ones (the vertex order is the file's): each
// vertex keeps its first, as OBJ's reader does.
struct WedgeUvs
{
  std::vector<float> uvs; // u v per vertex
  std::vector<char> set;  // per vertex: 0 none yet, 1 kept, 2 kept and counted as a seam
  size_t seamVertices = 0;

  void add(size_t v, const float corner[2])
  {
    if (!set[v])
    {
      set[v] = 1;
      uvs[2 * v] = corner[0];
      uvs[2 * v + 1] = corner[1];
    }
    else if (set[v] == 1 && (uvs[2 * v] != corner[0] || uvs[2 * v + 1] != corner[1]))
    {
      set[v] = 2; // counted once
      ++seamVertices;
    }
  }
};

// The texcoord list of a face whose vertices are `polygon`: 2 values a vertex, kept in `wedges`
// when there is one.
void readTexcoords(ValueSource& source, const Property& p, const std::vector<int>& polygon, WedgeUvs* wedges)
{
  const double count = source.value(p.countType, "the texcoord count");
  if (count != 2.0 * static_cast<double>(polygon.size()))
  {
    source.fail("texcoord has " + std::to_string(static_cast<long long>(count)) + " values, expected 2 per vertex (" +
                std::to_string(2 * polygon.size()) + ")");
  }
  for (const int v : polygon)
  {
    float corner[2] = {0, 0};
    for (float& c : corner)
    {
      const double value = source.value(p.type, "a texture coordinate");
      if (!projectNumber(value))
      {
        source.fail("texture coordinate " + std::to_string(value) + " is not a finite number");
      }
      c = static_cast<float>(value);
    }
    if (wedges != nullptr)
    {
      wedges->add(static_cast<size_t>(v), corner);
    }
  }
}

// The vertex index list: 3 to 1000 indices of the file's vertices.
void readIndices(ValueSource& source, const Property& p, long long lastVertex, std::vector<int>& polygon)
{
  const double count = source.value(p.countType, "the vertex count");
  if (count < 3 || count > 1000)
  {
    source.fail("a face needs 3 to 1000 vertices, got " + std::to_string(static_cast<long long>(count)));
  }
  polygon.clear();
  for (int k = 0; k < static_cast<int>(count); ++k)
  {
    const double index = source.value(p.type, "a vertex index");
    if (index < 0 || index > static_cast<double>(lastVertex))
    {
      source.fail("vertex index " + std::to_string(static_cast<long long>(index)) + " out of range (0.." +
                  std::to_string(lastVertex) + ")");
    }
    polygon.push_back(static_cast<int>(index));
  }
}

void readFaces(ValueSource& source, const Layout& layout, PolygonMesh& mesh, WedgeUvs* wedges)
{
  const Element& face = *layout.face;
  const long long last = static_cast<long long>(layout.vertex->count) - 1;
  std::vector<int> polygon;
  for (unsigned long long f = 0; f < face.count; ++f)
  {
    source.beginElement("face", f);
    for (size_t i = 0; i < face.properties.size(); ++i)
    {
      const Property& p = face.properties[i];
      if (static_cast<int>(i) == layout.texcoordIndex)
      {
        readTexcoords(source, p, polygon, wedges);
      }
      else if (static_cast<int>(i) == layout.listIndex)
      {
        readIndices(source, p, last, polygon);
      }
      else
      {
        skipProperty(source, p);
      }
    }
    source.endElement();
    addPolygon(mesh.polygonOffsets, mesh.indices, polygon, [&](const std::string& m) { source.fail(m); });
    if (mesh.indices.size() > 3 * model::limits::maxTriangles)
    {
      source.fail("too many triangles (the limit is " + std::to_string(model::limits::maxTriangles) + ")");
    }
  }
}

} // namespace

void readBody(const std::string& bytes, const Header& header, const Layout& layout, const std::string& name,
              PolygonMesh& mesh)
{
  ValueSource source(bytes, header, name);
  // Vertex UVs, where the file has both, win over per-corner ones.
  const bool wedges = layout.texcoordIndex >= 0 && !layout.uvs;
  const size_t n = wedges ? layout.vertex->count : 0;
  WedgeUvs wedgeUvs{std::vector<float>(2 * n, 0.0f), std::vector<char>(n, 0)};
  for (const Element& e : header.elements)
  {
    if (&e == layout.vertex)
    {
      readVertices(source, layout, mesh);
    }
    else if (&e == layout.face)
    {
      readFaces(source, layout, mesh, wedges ? &wedgeUvs : nullptr);
    }
    else
    {
      skipElements(source, e);
    }
  }
  source.finish();
  if (wedges)
  {
    mesh.uvs = std::move(wedgeUvs.uvs);
    const size_t without = static_cast<size_t>(std::count(wedgeUvs.set.begin(), wedgeUvs.set.end(), 0));
    model::addUvWarnings(mesh.warnings, name, wedgeUvs.seamVertices, without);
  }
}

} // namespace mien::meshes::ply
