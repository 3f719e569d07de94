#include "waters/WatersFace.h"

#include "model/base/FileFormatError.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

namespace mien::waters
{
namespace
{

namespace fs = std::filesystem;

// Whitespace-separated tokens with their line numbers, as Waters' scanf-based readers see them.
class Tokens
{
public:
  Tokens(const fs::path& file, std::string_view text)
    : name_(file.string())
    , text_(text)
  {
  }

  std::string word(const char* what)
  {
    skipSpace();
    if (pos_ >= text_.size())
    {
      line_ = lastTokenLine_; // the end of the file is reported where its last token is
      fail(std::string("expected ") + what + ", got the end of the file");
    }
    lastTokenLine_ = line_;
    const size_t begin = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
    {
      ++pos_;
    }
    return std::string(text_.substr(begin, pos_ - begin));
  }

  // A muscle or expression name: it must survive saving as a project (JSON text is UTF-8, and
  // the project reader takes names of at most limits::maxNameBytes that are no primitive's).
  std::string name(const char* what)
  {
    std::string w = word(what);
    if (w.size() > model::limits::maxNameBytes)
    {
      fail(std::string("expected ") + what + " of at most " + std::to_string(model::limits::maxNameBytes) +
           " bytes, got " + std::to_string(w.size()));
    }
    if (!model::isValidUtf8(w))
    {
      fail(std::string("expected ") + what + " in UTF-8, got bytes that are not");
    }
    return w;
  }

  long long integer(const char* what, long long min, long long max)
  {
    const std::string w = word(what);
    long long value = 0;
    if (!model::parseWhole(std::string_view(w), value) || value < min || value > max)
    {
      fail(std::string("expected ") + what + " (an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
           "]), got \"" + w + "\"");
    }
    return value;
  }

  float number(const char* what)
  {
    const std::string w = word(what);
    float value = 0;
    if (!model::parseCoordinate(w, value))
    {
      fail(std::string("expected ") + what + " (a finite number), got \"" + w + "\"");
    }
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const
  {
    throw model::FileFormatError(name_ + ":" + std::to_string(line_) + ": " + message);
  }

private:
  void skipSpace()
  {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
    {
      line_ += text_[pos_] == '\n' ? 1 : 0;
      ++pos_;
    }
  }

  std::string name_;
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
  int lastTokenLine_ = 1;
};

fs::path folderOf(const fs::path& path)
{
  return fs::is_directory(path) ? path : path.parent_path();
}

} // namespace

bool looksLikeWatersData(const fs::path& path)
{
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    return fs::is_regular_file(path / "faceline.dat", ec);
  }
  const std::string name = path.filename().string();
  return (name == "faceline.dat" || name == "index.dat" || name == "muscle.dat" || name == "expression-macros.dat") &&
         fs::is_regular_file(path.parent_path() / "faceline.dat", ec);
}

model::Document readWatersFace(const fs::path& path, std::vector<std::string>& warnings)
{
  const fs::path folder = folderOf(path);
  constexpr std::uintmax_t maxBytes = 64u << 20; // the real files are a few kB
  WatersTexts texts;
  texts.faceline = model::readInputFile(folder / "faceline.dat", maxBytes);
  texts.index = model::readInputFile(folder / "index.dat", maxBytes);
  texts.muscle = model::readInputFile(folder / "muscle.dat", maxBytes);
  const fs::path macros = folder / "expression-macros.dat";
  std::error_code ec;
  if (fs::is_regular_file(macros, ec))
  {
    texts.macros = model::readInputFile(macros, maxBytes);
  }
  return parseWatersFace(texts, folder, warnings);
}

namespace
{

// faceline.dat: the half-face vertices, then their mirrors; a vertex on x = 0 is its own mirror.
struct Vertices
{
  int half = 0; // the vertices in the file
  std::vector<Eigen::Vector3f> points;
  std::vector<int> mirror; // of each of the file's vertices
};

Vertices readVertices(Tokens& faceline)
{
  Vertices v;
  v.half = static_cast<int>(faceline.integer("the vertex count", 3, 1'000'000));
  v.points.resize(static_cast<size_t>(v.half));
  for (auto& p : v.points)
  {
    p.x() = faceline.number("x");
    p.y() = faceline.number("y");
    p.z() = faceline.number("z");
  }
  v.mirror.resize(static_cast<size_t>(v.half));
  for (int k = 0; k < v.half; ++k)
  {
    const Eigen::Vector3f& p = v.points[static_cast<size_t>(k)];
    if (p.x() == 0.0f)
    {
      v.mirror[static_cast<size_t>(k)] = k;
    }
    else
    {
      v.mirror[static_cast<size_t>(k)] = static_cast<int>(v.points.size());
      v.points.emplace_back(-p.x(), p.y(), p.z());
    }
  }
  return v;
}

// A triangle as stored (clockwise), counter-clockwise, then its mirror (p1', p0', p2').
void addTriangle(std::vector<int>& triangles, const std::vector<int>& mirror, int a, int b, int c)
{
  triangles.insert(triangles.end(), {c, b, a});
  const int ma = mirror[static_cast<size_t>(a)], mb = mirror[static_cast<size_t>(b)],
            mc = mirror[static_cast<size_t>(c)];
  triangles.insert(triangles.end(), {mc, ma, mb});
}

// index.dat: polygons. Stored clockwise seen from the front; each triangle's mirror (p1', p0', p2')
// follows it. We store them counter-clockwise (outward normals by the right-hand rule).
std::vector<int> readPolygons(Tokens& index, const Vertices& vertices)
{
  const int half = vertices.half;
  // Each record gives up to two triangles and their two mirrors.
  const int records =
    static_cast<int>(index.integer("the polygon count", 1, static_cast<long long>(model::limits::maxTriangles / 4)));
  std::vector<int> triangles;
  for (int r = 0; r < records; ++r)
  {
    const long long first = index.integer("a node number or 1000", 1, 1000);
    int node[4];
    int count = 4;
    if (first == 1000)
    {
      count = 3;
      for (int i = 0; i < 3; ++i)
      {
        node[i] = static_cast<int>(index.integer("a node number", 1, half)) - 1;
      }
    }
    else
    {
      if (first > half)
      {
        index.fail("node " + std::to_string(first) + " is out of range (faceline.dat has " + std::to_string(half) +
                   ")");
      }
      node[0] = static_cast<int>(first) - 1;
      for (int i = 1; i < 4; ++i)
      {
        node[i] = static_cast<int>(index.integer("a node number", 1, half)) - 1;
      }
    }
    addTriangle(triangles, vertices.mirror, node[0], node[1], node[2]);
    if (count == 4)
    {
      addTriangle(triangles, vertices.mirror, node[0], node[2], node[3]);
    }
  }
  return triangles;
}

// A half triangle that lies on the midline mirrors onto itself; keep one copy of each.
std::vector<int> uniqueTriangles(const std::vector<int>& triangles, const Tokens& index)
{
  std::vector<int> unique;
  std::map<std::array<int, 3>, bool> seen;
  for (size_t t = 0; t < triangles.size(); t += 3)
  {
    std::array<int, 3> key{triangles[t], triangles[t + 1], triangles[t + 2]};
    if (key[0] == key[1] || key[1] == key[2] || key[0] == key[2])
    {
      continue; // degenerate after welding the midline
    }
    std::array<int, 3> sorted = key;
    std::sort(sorted.begin(), sorted.end());
    if (seen.emplace(sorted, true).second)
    {
      unique.insert(unique.end(), key.begin(), key.end());
    }
  }
  if (unique.empty())
  {
    index.fail("no triangles: every polygon is degenerate once the midline is welded");
  }
  return unique;
}

model::TriangleMesh readMesh(const WatersTexts& texts, const fs::path& folder)
{
  Tokens faceline(folder / "faceline.dat", texts.faceline);
  const Vertices vertices = readVertices(faceline);
  Tokens index(folder / "index.dat", texts.index);
  const std::vector<int> triangles = readPolygons(index, vertices);
  Eigen::Matrix3Xf rest(3, static_cast<Eigen::Index>(vertices.points.size()));
  for (size_t i = 0; i < vertices.points.size(); ++i)
  {
    rest.col(static_cast<Eigen::Index>(i)) = vertices.points[i];
  }
  std::vector<int> unique = uniqueTriangles(triangles, index);
  return model::TriangleMesh(
    std::move(rest), Eigen::Map<Eigen::Matrix3Xi>(unique.data(), 3, static_cast<Eigen::Index>(unique.size() / 3)));
}

// One muscle of muscle.dat, checked against those before it.
model::Muscle readMuscle(Tokens& muscles, const model::Rig& rig)
{
  model::Muscle muscle;
  muscle.name = muscles.name("a muscle name");
  for (int c = 0; c < 3; ++c)
  {
    muscle.head[c] = muscles.number("a head coordinate");
  }
  for (int c = 0; c < 3; ++c)
  {
    muscle.tail[c] = muscles.number("a tail coordinate");
  }
  muscle.falloffStart = muscles.number("the fall-off start");
  muscle.falloffEnd = muscles.number("the fall-off end");
  muscle.zoneDegrees = muscles.number("the zone angle");
  muscles.number("the (unused) clamp value");
  if (!(muscle.zoneDegrees > 0 && muscle.zoneDegrees < 90) || muscle.falloffEnd < muscle.falloffStart)
  {
    muscles.fail("muscle " + muscle.name + ": expected a zone in (0, 90) and fall-off start <= end");
  }
  // The project reader's rules too, so that what is read here can be saved and loaded back.
  if (muscle.head == muscle.tail || muscle.falloffStart < 0 || !(muscle.falloffEnd > 0))
  {
    muscles.fail("muscle " + muscle.name +
                 ": expected a head different from the tail and fall-off distances >= 0 and > 0");
  }
  if (model::PrimitiveSet::isReservedName(muscle.name))
  {
    muscles.fail("\"" + muscle.name + "\" is the name of a built-in primitive");
  }
  if (rig.findMuscle(muscle.name) >= 0)
  {
    muscles.fail("a second muscle named \"" + muscle.name + "\"");
  }
  // Waters' "Left_" muscles lie at x < 0 (the viewer's left); names are kept as they are.
  const bool left = muscle.name.rfind("Left_", 0) == 0;
  const bool right = muscle.name.rfind("Right_", 0) == 0;
  muscle.side = left ? model::Side::Left : right ? model::Side::Right : model::Side::Centre;
  return muscle;
}

// "Left_X" and "Right_X" are each other's mirror.
void pairMirrors(model::Rig& rig)
{
  for (model::Muscle& m : rig.muscles)
  {
    const std::string partner = m.side == model::Side::Left    ? "Right_" + m.name.substr(5)
                                : m.side == model::Side::Right ? "Left_" + m.name.substr(6)
                                                               : std::string();
    if (!partner.empty() && rig.findMuscle(partner) >= 0)
    {
      m.mirror = partner;
    }
  }
}

// Muscles, in file order (expressions refer to them by position).
void readMuscles(const std::string& text, const fs::path& folder, model::Rig& rig)
{
  Tokens muscles(folder / "muscle.dat", text);
  const int muscleCount =
    static_cast<int>(muscles.integer("the muscle count", 0, static_cast<long long>(model::limits::maxMuscles)));
  for (int m = 0; m < muscleCount; ++m)
  {
    rig.muscles.push_back(readMuscle(muscles, rig));
  }
  pairMirrors(rig);
}

// Expressions: a name, then one (ignored name, value) pair per muscle, by position.
void readExpressions(const std::string& text, const fs::path& folder, model::Document& doc)
{
  Tokens expressions(folder / "expression-macros.dat", text);
  const int count = static_cast<int>(expressions.integer("the expression count", 0, 100'000));
  for (int e = 0; e < count; ++e)
  {
    model::Expression expression;
    expression.name = expressions.name("an expression name");
    expression.description = "from Waters' expression-macros.dat";
    for (const model::Muscle& m : doc.face.rig.muscles)
    {
      expressions.word("a muscle name");
      expression.values[m.name] = expressions.number("a contraction");
    }
    if (doc.library.find(expression.name) != nullptr)
    {
      expressions.fail("a second expression named \"" + expression.name + "\"");
    }
    doc.library.add(std::move(expression));
  }
}

} // namespace

model::Document parseWatersFace(const WatersTexts& texts, const fs::path& folder, std::vector<std::string>& warnings)
{
  model::Document doc;
  doc.face.mesh = readMesh(texts, folder);
  readMuscles(texts.muscle, folder, doc.face.rig);
  if (texts.macros)
  {
    readExpressions(*texts.macros, folder, doc);
  }

  doc.face.rig.jaw.tag.clear();
  doc.face.rig.leftEyelid.tag.clear();
  doc.face.rig.rightEyelid.tag.clear();
  const Eigen::Vector3f lo = doc.face.mesh.restPositions().rowwise().minCoeff();
  const Eigen::Vector3f hi = doc.face.mesh.restPositions().rowwise().maxCoeff();
  doc.face.rig.neckPivot = Eigen::Vector3f(0, lo.y(), 0.5f * (lo.z() + hi.z()));
  warnings.push_back(folder.string() + ": Waters' data has no jaw or eyelid tags and no eyeballs: "
                                       "the jaw and eyelid primitives move nothing");
  return doc;
}

} // namespace mien::waters
