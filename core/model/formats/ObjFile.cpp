#include "model/formats/ObjFile.h"

#include "model/base/FileFormatError.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"
#include "model/mesh/FaceImage.h"

#include <algorithm>
#include <charconv>
#include <ostream>
#include <string_view>

namespace mien::model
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

namespace
{

// A 1-based (or negative, relative) OBJ index into `count` items; -1 when malformed or out of range.
long long parseIndex(std::string_view token, long long count)
{
  long long index = 0;
  if (!parseWhole(token, index) || index == 0)
  {
    return -2;
  }
  const long long zeroBased = index > 0 ? index - 1 : count + index;
  return zeroBased >= 0 && zeroBased < count ? zeroBased : -1;
}

// OBJ and MTL split tokens at spaces, tabs and carriage returns only, and have no comments
// but lines that start with '#' (whose keyword nothing takes).
TextScanner objScanner(const std::string& text, const std::string& sourceName)
{
  return TextScanner(text, sourceName, 1, " \t\r");
}

// parseObj's state while it reads the lines: one member function per statement it takes.
struct ObjReader
{
  ObjReader(const std::string& text, const std::string& sourceName)
    : s(objScanner(text, sourceName))
  {
  }

  void readLines()
  {
    while (s.nextLine(false))
    {
      const std::string_view keyword = s.token();
      if (keyword == "v")
      {
        readVertex();
      }
      else if (keyword == "vt")
      {
        readTexCoord();
      }
      else if (keyword == "usemtl")
      {
        readUseMtl();
      }
      else if (keyword == "mtllib")
      {
        readMtlLib();
      }
      else if (keyword == "f")
      {
        readFace();
      }
    }
  }

  // v x y z, or v x y z r g b.
  void readVertex()
  {
    float xyz[6];
    int count = 0;
    for (std::string_view token = s.token(); !token.empty() && count < 7; token = s.token(), ++count)
    {
      if (count >= 6 || !parseCoordinate(token, xyz[count]))
      {
        s.fail(count < 3 ? "expected 3 finite numbers after 'v', got \"" + std::string(token) + "\""
                         : "expected x y z, or x y z r g b, after 'v', got \"" + std::string(token) + "\"");
      }
    }
    if (count < 3)
    {
      s.fail("expected 3 finite numbers after 'v', got \"\"");
    }
    if (count != 3 && count != 6)
    {
      s.fail("expected x y z, or x y z r g b, after 'v', got " + std::to_string(count) + " numbers");
    }
    coords.insert(coords.end(), xyz, xyz + 3);
    if (count == 6 && everyVertexColoured)
    {
      colours.insert(colours.end(), xyz + 3, xyz + 6);
    }
    else
    {
      everyVertexColoured = false;
    }
    if (coords.size() / 3 > limits::maxVertices)
    {
      s.fail("too many vertices (the limit is " + std::to_string(limits::maxVertices) + ")");
    }
  }

  // vt u v.
  void readTexCoord()
  {
    float uv[2];
    for (float& c : uv)
    {
      const std::string_view token = s.token();
      if (!parseCoordinate(token, c))
      {
        s.fail("expected 2 finite numbers after 'vt', got \"" + std::string(token) + "\"");
      }
    }
    texCoords.insert(texCoords.end(), uv, uv + 2);
    if (texCoords.size() / 2 > limits::maxVertices)
    {
      s.fail("too many texture coordinates (the limit is " + std::to_string(limits::maxVertices) + ")");
    }
  }

  // usemtl name: the faces that follow belong to that material's part. A name that is not UTF-8
  // is read as Latin-1 (older exporters'), as the MTL's `newmtl` is, so the two still match; a
  // `usemtl` without a name is the default material (the faces before any `usemtl`).
  void readUseMtl()
  {
    const std::string_view written = s.restOfLine();
    if (written.empty())
    {
      if (namelessUseMtl++ == 0)
      {
        namelessUseMtlLine = s.line();
      }
      currentPart = -1;
      return;
    }
    bool latin1 = false;
    const std::string name = asUtf8(written, &latin1);
    // The name becomes a part's, saved in the project (JSON text is UTF-8).
    if (name.size() > 256)
    {
      s.fail("expected a material name of 1 to 256 bytes after 'usemtl'");
    }
    if (latin1 && std::find(latin1Names.begin(), latin1Names.end(), name) == latin1Names.end())
    {
      latin1Names.push_back(name);
      result.warnings.push_back(s.name() + ":" + std::to_string(s.line()) +
                                ": the material name after 'usemtl' is not UTF-8: read as Latin-1, \"" + name + "\"");
    }
    currentPart = -1;
    for (size_t p = 0; p < result.parts.size(); ++p)
    {
      if (result.parts[p].name == name)
      {
        currentPart = static_cast<int>(p);
      }
    }
    if (currentPart < 0)
    {
      if (result.parts.size() >= limits::maxMeshParts)
      {
        s.fail("too many materials (the limit is " + std::to_string(limits::maxMeshParts) + ")");
      }
      result.parts.push_back({name, {}, std::nullopt});
      currentPart = static_cast<int>(result.parts.size()) - 1;
    }
  }

  void readMtlLib()
  {
    const std::string name(s.restOfLine());
    if (!name.empty() && result.materialLibraries.size() < 64)
    {
      result.materialLibraries.push_back(name);
    }
  }

  // f v[/vt[/vn]] ...: a polygon, fan-triangulated.
  void readFace()
  {
    const long long vertexCount = static_cast<long long>(coords.size() / 3);
    readFaceCorners(vertexCount);
    addFaceTriangles();
    countSeams(vertexCount);
    if (indices.size() / 3 > limits::maxTriangles)
    {
      s.fail("too many triangles (the limit is " + std::to_string(limits::maxTriangles) + ")");
    }
  }

  // The face's vertex indices into `polygon`, its texture coordinate indices (or -1) into `polygonUvs`.
  void readFaceCorners(long long vertexCount)
  {
    polygon.clear();
    polygonUvs.clear();
    const long long uvCount = static_cast<long long>(texCoords.size() / 2);
    for (std::string_view token = s.token(); !token.empty(); token = s.token())
    {
      const size_t slash = token.find('/');
      const long long index = parseIndex(token.substr(0, slash), vertexCount);
      if (index == -2)
      {
        s.fail("expected a vertex index after 'f', got \"" + std::string(token) + "\"");
      }
      if (index < 0)
      {
        s.fail("vertex index " + std::string(token.substr(0, slash)) + " is out of range (" +
               std::to_string(vertexCount) + " vertices so far)");
      }
      polygon.push_back(static_cast<int>(index));
      long long uv = -1;
      if (slash != std::string_view::npos)
      {
        const std::string_view rest2 = token.substr(slash + 1);
        const std::string_view uvToken = rest2.substr(0, rest2.find('/'));
        if (!uvToken.empty())
        {
          uv = parseIndex(uvToken, uvCount);
          if (uv < 0)
          {
            s.fail("texture coordinate index " + std::string(uvToken) + " is " +
                   (uv == -2 ? "not a number" : "out of range (" + std::to_string(uvCount) + " so far)"));
          }
        }
      }
      polygonUvs.push_back(uv);
    }
    if (polygon.size() < 3)
    {
      s.fail("a face needs at least 3 vertices, got " + std::to_string(polygon.size()));
    }
  }

  // The polygon fan-triangulated from its first vertex, into the current part if there is one.
  // A triangle that repeats a vertex (a face written with a vertex twice) has no area and no
  // normal: it is dropped and counted, and the rest of the face is kept.
  void addFaceTriangles()
  {
    for (size_t i = 1; i + 1 < polygon.size(); ++i)
    {
      const int a = polygon[0], b = polygon[i], c = polygon[i + 1];
      if (a == b || b == c || a == c)
      {
        if (degenerateTriangles++ == 0)
        {
          degenerateLine = s.line();
        }
        continue;
      }
      if (currentPart >= 0)
      {
        result.parts[static_cast<size_t>(currentPart)].triangles.push_back(static_cast<int>(indices.size() / 3));
      }
      indices.insert(indices.end(), {a, b, c});
    }
  }

  // The warnings counted while reading, once every line is read.
  void addCountedWarnings(const std::string& sourceName)
  {
    if (degenerateTriangles > 0)
    {
      result.warnings.push_back(sourceName + ":" + std::to_string(degenerateLine) + ": " +
                                countOf(degenerateTriangles, "degenerate triangle") +
                                " (a face repeating a vertex) dropped, the first here");
    }
    if (namelessUseMtl > 0)
    {
      result.warnings.push_back(sourceName + ":" + std::to_string(namelessUseMtlLine) +
                                ": 'usemtl' without a material name (" + countOf(namelessUseMtl, "line") +
                                ", the first here): those faces are in the default material");
    }
  }

  // Each vertex keeps the first texture coordinate a face gives it; a vertex given a different
  // one is counted once as a seam vertex.
  void countSeams(long long vertexCount)
  {
    if (uvOfVertex.size() < static_cast<size_t>(vertexCount))
    {
      uvOfVertex.resize(static_cast<size_t>(vertexCount), -1);
      seamCounted.resize(static_cast<size_t>(vertexCount), 0);
    }
    for (size_t i = 0; i < polygon.size(); ++i)
    {
      const long long uv = polygonUvs[i];
      long long& kept = uvOfVertex[static_cast<size_t>(polygon[i])];
      if (uv < 0)
      {
        continue;
      }
      if (kept < 0)
      {
        kept = uv;
      }
      else if (kept != uv &&
               (texCoords[2 * kept] != texCoords[2 * uv] || texCoords[2 * kept + 1] != texCoords[2 * uv + 1]) &&
               seamCounted[static_cast<size_t>(polygon[i])] == 0)
      {
        seamCounted[static_cast<size_t>(polygon[i])] = 1;
        ++seamVertices;
      }
    }
  }

  // The mesh and the vertex colours, once every line is read.
  void buildMesh(const std::string& sourceName)
  {
    if (indices.empty())
    {
      throw FileFormatError(sourceName + (degenerateTriangles > 0 ? ": no faces: every face repeats a vertex"
                                                                  : ": no faces: expected at least one 'f' line"));
    }
    const Eigen::Index n = static_cast<Eigen::Index>(coords.size() / 3);
    Eigen::Matrix3Xf positions = Eigen::Map<const Eigen::Matrix3Xf>(coords.data(), 3, n);
    Eigen::Matrix3Xi triangles =
      Eigen::Map<const Eigen::Matrix3Xi>(indices.data(), 3, static_cast<Eigen::Index>(indices.size() / 3));
    result.mesh = TriangleMesh(std::move(positions), std::move(triangles));

    if (everyVertexColoured && n > 0)
    {
      result.colours = Eigen::Map<const Eigen::Matrix3Xf>(colours.data(), 3, n).cwiseMax(0.0f).cwiseMin(1.0f);
    }
  }

  // One texture coordinate per vertex, when any face names one; the warnings about seams and
  // vertices of faces without one.
  void buildUvs(const std::string& sourceName)
  {
    const Eigen::Index n = static_cast<Eigen::Index>(coords.size() / 3);
    uvOfVertex.resize(static_cast<size_t>(n), -1);
    size_t withoutUv = 0;
    bool anyUv = false;
    for (long long uv : uvOfVertex)
    {
      anyUv = anyUv || uv >= 0;
    }
    if (anyUv)
    {
      result.uvs.setZero(2, n);
      for (Eigen::Index v = 0; v < n; ++v)
      {
        const long long uv = uvOfVertex[static_cast<size_t>(v)];
        if (uv >= 0)
        {
          result.uvs.col(v) = Eigen::Vector2f(texCoords[2 * uv], texCoords[2 * uv + 1]);
        }
        else if (!result.mesh.vertexTriangles().empty() &&
                 result.mesh.vertexTriangleOffsets()[v] != result.mesh.vertexTriangleOffsets()[v + 1])
        {
          ++withoutUv;
        }
      }
    }
    addUvWarnings(result.warnings, sourceName, seamVertices, withoutUv);
  }

  TextScanner s;
  std::vector<float> coords;
  std::vector<float> colours; // r g b per vertex, while every vertex so far has one
  bool everyVertexColoured = true;
  std::vector<float> texCoords;
  std::vector<int> indices;
  std::vector<int> polygon;
  std::vector<long long> polygonUvs;
  std::vector<long long> uvOfVertex; // index into texCoords / 2, or -1
  size_t seamVertices = 0;
  std::vector<char> seamCounted;
  ObjContents result;
  int currentPart = -1;
  size_t degenerateTriangles = 0;
  size_t degenerateLine = 0;
  size_t namelessUseMtl = 0;
  size_t namelessUseMtlLine = 0;
  std::vector<std::string> latin1Names; // the names read as Latin-1 so far, each warned of once
};

// When there are parts: the triangles of none join a part, and parts without triangles are dropped.
void completeParts(ObjContents& result, const std::string& sourceName)
{
  if (result.parts.empty())
  {
    return;
  }
  // Triangles before the first usemtl form a part of their own.
  std::vector<char> inPart(static_cast<size_t>(result.mesh.triangleCount()), 0);
  for (const MeshPart& part : result.parts)
  {
    for (int t : part.triangles)
    {
      inPart[static_cast<size_t>(t)] = 1;
    }
  }
  MeshPart unassigned{"default", {}, std::nullopt};
  for (int t = 0; t < result.mesh.triangleCount(); ++t)
  {
    if (inPart[static_cast<size_t>(t)] == 0)
    {
      unassigned.triangles.push_back(t);
    }
  }
  // A material the file itself names "default" is the same part (two parts of one name could
  // not be saved and loaded back).
  const auto named =
    std::find_if(result.parts.begin(), result.parts.end(), [](const MeshPart& part) { return part.name == "default"; });
  if (!unassigned.triangles.empty() && named != result.parts.end())
  {
    named->triangles.insert(named->triangles.end(), unassigned.triangles.begin(), unassigned.triangles.end());
    std::sort(named->triangles.begin(), named->triangles.end());
  }
  else if (!unassigned.triangles.empty())
  {
    if (result.parts.size() >= limits::maxMeshParts)
    {
      throw FileFormatError(sourceName + ": too many materials (the limit is " + std::to_string(limits::maxMeshParts) +
                            ", counting the faces before the first 'usemtl')");
    }
    result.parts.insert(result.parts.begin(), std::move(unassigned));
  }
  std::erase_if(result.parts, [](const MeshPart& part) { return part.triangles.empty(); });
}

} // namespace

ObjContents parseObj(const std::string& text, const std::string& sourceName)
{
  ObjReader reader(text, sourceName);
  reader.readLines();
  reader.addCountedWarnings(sourceName);
  reader.buildMesh(sourceName);
  reader.buildUvs(sourceName);
  ObjContents result = std::move(reader.result);
  completeParts(result, sourceName);
  return result;
}

TriangleMesh parseObjMesh(const std::string& text, const std::string& sourceName)
{
  return parseObj(text, sourceName).mesh;
}

std::map<std::string, ObjMaterial> parseMtl(const std::string& text, const std::string& sourceName,
                                            std::vector<std::string>* warnings)
{
  std::map<std::string, ObjMaterial> materials;
  ObjMaterial* current = nullptr;
  TextScanner s = objScanner(text, sourceName);
  while (s.nextLine(false))
  {
    const std::string_view keyword = s.token();
    if (keyword == "newmtl")
    {
      bool latin1 = false;
      const std::string name = asUtf8(s.restOfLine(), &latin1); // as parseObj reads `usemtl`
      if (name.empty() || name.size() > 256)
      {
        s.fail("expected a material name of 1 to 256 bytes after 'newmtl'");
      }
      if (latin1 && warnings != nullptr)
      {
        warnings->push_back(sourceName + ":" + std::to_string(s.line()) +
                            ": the material name after 'newmtl' is not UTF-8: read as Latin-1, \"" + name + "\"");
      }
      if (materials.size() >= limits::maxMeshParts)
      {
        s.fail("too many materials (the limit is " + std::to_string(limits::maxMeshParts) + ")");
      }
      current = &materials[name];
    }
    else if (keyword == "Kd" || keyword == "map_Kd")
    {
      if (current == nullptr)
      {
        s.fail("'" + std::string(keyword) + "' before any 'newmtl'");
      }
      if (keyword == "Kd")
      {
        Eigen::Vector3f rgb;
        for (int c = 0; c < 3; ++c)
        {
          const std::string_view token = s.token();
          if (!parseCoordinate(token, rgb[c]) || rgb[c] < 0.0f || rgb[c] > 1.0f)
          {
            s.fail("expected 3 numbers in [0, 1] after 'Kd', got \"" + std::string(token) + "\"");
          }
        }
        current->diffuse = rgb;
      }
      else
      {
        // map_Kd [-option value ...] file: the options are ours to skip; the file is the last word.
        std::string_view file;
        for (std::string_view token = s.token(); !token.empty(); token = s.token())
        {
          file = token;
        }
        if (file.empty())
        {
          s.fail("expected an image file name after 'map_Kd'");
        }
        // The path is saved in the project (UTF-8 JSON text, at most maxStringBytes).
        if (!isValidUtf8(file) || file.size() > limits::maxStringBytes)
        {
          s.fail("expected an image file name in UTF-8 of at most " + std::to_string(limits::maxStringBytes) +
                 " bytes after 'map_Kd'");
        }
        current->diffuseMap = std::string(file);
      }
    }
  }
  return materials;
}

ObjContents readObj(const std::filesystem::path& path)
{
  ObjContents contents = parseObj(readInputFile(path, limits::maxFileBytes), path.string());
  std::map<std::string, ObjMaterial> materials;
  for (const std::string& library : contents.materialLibraries)
  {
    const std::filesystem::path mtl = path.parent_path() / library;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(mtl, ec))
    {
      contents.warnings.push_back(path.string() + ": material library " + library +
                                  " not found beside it; parts keep the default colour");
      continue;
    }
    for (auto& [name, material] : parseMtl(readInputFile(mtl, limits::maxFileBytes), mtl.string(), &contents.warnings))
    {
      if (material.diffuseMap.size() > 0)
      {
        material.diffuseMap = (mtl.parent_path() / material.diffuseMap).string();
      }
      materials.emplace(name, std::move(material));
    }
  }
  for (MeshPart& part : contents.parts)
  {
    const auto found = materials.find(part.name);
    if (found == materials.end())
    {
      continue;
    }
    part.colour = found->second.diffuse;
    if (contents.texture.empty() && !found->second.diffuseMap.empty())
    {
      contents.texture = found->second.diffuseMap;
    }
  }
  if (!contents.texture.empty())
  {
    if (const auto problem = textureFileProblem(contents.texture, contents.uvs.cols() > 0))
    {
      contents.warnings.push_back(path.string() + ": texture " + contents.texture.string() + " (map_Kd) " + *problem);
      contents.texture.clear();
    }
  }
  return contents;
}

Face meshOnlyFace(ObjContents contents)
{
  Face face = meshOnlyFace(std::move(contents.mesh));
  face.uvs = std::move(contents.uvs);
  face.skinColours = std::move(contents.colours);
  face.parts = std::move(contents.parts);
  face.baseColourTexture = std::move(contents.texture);
  return face;
}

TriangleMesh readObjMesh(const std::filesystem::path& path)
{
  return parseObjMesh(readInputFile(path, limits::maxFileBytes), path.string());
}

} // namespace mien::model
