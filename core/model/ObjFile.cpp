#include "ObjFile.h"

#include "FileFormatError.h"
#include "Limits.h"

#include <charconv>
#include <cmath>
#include <ostream>
#include <string_view>

namespace mien
{
namespace
{

void writeFloat(std::ostream& out, float value)
{
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

// One line per column: `prefix` then x y z.
void writeColumns(std::ostream& out, const char* prefix, const Eigen::Matrix3Xf& columns)
{
  for (Eigen::Index v = 0; v < columns.cols(); ++v)
  {
    out << prefix;
    writeFloat(out, columns(0, v));
    out << ' ';
    writeFloat(out, columns(1, v));
    out << ' ';
    writeFloat(out, columns(2, v));
    out << '\n';
  }
}

std::string_view nextToken(std::string_view& rest)
{
  const size_t begin = rest.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos)
  {
    rest = {};
    return {};
  }
  rest.remove_prefix(begin);
  const size_t end = rest.find_first_of(" \t\r");
  const std::string_view token = rest.substr(0, end);
  rest.remove_prefix(end == std::string_view::npos ? rest.size() : end);
  return token;
}

} // namespace

void writeObj(std::ostream& out, const std::vector<ObjObject>& objects)
{
  out << "# written by Mien\n";
  long long base = 1;
  for (const ObjObject& object : objects)
  {
    out << "o " << object.name << '\n';
    const Eigen::Matrix3Xf& p = *object.positions;
    writeColumns(out, "v ", p);
    if (object.normals != nullptr)
    {
      writeColumns(out, "vn ", *object.normals);
    }
    const Eigen::Matrix3Xi& t = *object.triangles;
    for (Eigen::Index f = 0; f < t.cols(); ++f)
    {
      out << 'f';
      for (int c = 0; c < 3; ++c)
      {
        const long long index = base + t(c, f);
        out << ' ' << index;
        if (object.normals != nullptr)
        {
          out << "//" << index;
        }
      }
      out << '\n';
    }
    base += p.cols();
  }
}

TriangleMesh parseObjMesh(const std::string& text, const std::string& sourceName)
{
  std::vector<float> coords;
  std::vector<int> indices;
  std::vector<int> polygon;
  size_t lineNumber = 0;
  size_t lineStart = 0;
  const auto fail = [&](const std::string& message) {
    throw FileFormatError(sourceName + ":" + std::to_string(lineNumber) + ": " + message);
  };
  while (lineStart < text.size())
  {
    ++lineNumber;
    size_t lineEnd = text.find('\n', lineStart);
    if (lineEnd == std::string::npos)
    {
      lineEnd = text.size();
    }
    std::string_view rest(text.data() + lineStart, lineEnd - lineStart);
    lineStart = lineEnd + 1;
    const std::string_view keyword = nextToken(rest);
    if (keyword == "v")
    {
      for (int c = 0; c < 3; ++c)
      {
        const std::string_view token = nextToken(rest);
        double value = 0;
        const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (token.empty() || ec != std::errc() || ptr != token.data() + token.size() ||
            !std::isfinite(value) || std::fabs(value) > 1e30)
        {
          fail("expected 3 finite numbers after 'v', got \"" + std::string(token) + "\"");
        }
        coords.push_back(static_cast<float>(value));
      }
      if (coords.size() / 3 > limits::maxVertices)
      {
        fail("too many vertices (the limit is " + std::to_string(limits::maxVertices) + ")");
      }
    }
    else if (keyword == "f")
    {
      polygon.clear();
      const long long vertexCount = static_cast<long long>(coords.size() / 3);
      for (std::string_view token = nextToken(rest); !token.empty(); token = nextToken(rest))
      {
        const std::string_view first = token.substr(0, token.find('/'));
        long long index = 0;
        const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), index);
        if (first.empty() || ec != std::errc() || ptr != first.data() + first.size() || index == 0)
        {
          fail("expected a vertex index after 'f', got \"" + std::string(token) + "\"");
        }
        const long long zeroBased = index > 0 ? index - 1 : vertexCount + index;
        if (zeroBased < 0 || zeroBased >= vertexCount)
        {
          fail("vertex index " + std::to_string(index) + " is out of range (" +
               std::to_string(vertexCount) + " vertices so far)");
        }
        polygon.push_back(static_cast<int>(zeroBased));
      }
      if (polygon.size() < 3)
      {
        fail("a face needs at least 3 vertices, got " + std::to_string(polygon.size()));
      }
      for (size_t i = 1; i + 1 < polygon.size(); ++i)
      {
        const int a = polygon[0], b = polygon[i], c = polygon[i + 1];
        if (a == b || b == c || a == c)
        {
          fail("face repeats a vertex");
        }
        indices.insert(indices.end(), {a, b, c});
      }
      if (indices.size() / 3 > limits::maxTriangles)
      {
        fail("too many triangles (the limit is " + std::to_string(limits::maxTriangles) + ")");
      }
    }
  }
  if (indices.empty())
  {
    throw FileFormatError(sourceName + ": no faces: expected at least one 'f' line");
  }
  Eigen::Matrix3Xf positions =
    Eigen::Map<const Eigen::Matrix3Xf>(coords.data(), 3, static_cast<Eigen::Index>(coords.size() / 3));
  Eigen::Matrix3Xi triangles =
    Eigen::Map<const Eigen::Matrix3Xi>(indices.data(), 3, static_cast<Eigen::Index>(indices.size() / 3));
  return TriangleMesh(std::move(positions), std::move(triangles));
}

TriangleMesh readObjMesh(const std::filesystem::path& path)
{
  return parseObjMesh(readInputFile(path, limits::maxFileBytes), path.string());
}

} // namespace mien
