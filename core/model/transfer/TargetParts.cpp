#include "model/transfer/TargetParts.h"

#include "model/base/Strings.h"
#include "model/mesh/MeshGraph.h"
#include "model/transfer/RigTransfer.h"

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

namespace mien::model
{

namespace
{

bool isEyeballName(const std::string& name)
{
  return containsAny(toLower(name), {"eyeball", "sclera", "iris", "pupil", "cornea"});
}

} // namespace

std::vector<std::string> carvePartRanges(Face& face, const std::vector<PartRange>& ranges)
{
  std::vector<std::string> notes;
  const Eigen::Matrix3Xi& t = face.mesh.triangles();
  for (const auto& [name, range] : ranges)
  {
    const auto inRange = [&](int tri) {
      for (int k = 0; k < 3; ++k)
      {
        if (t(k, tri) < range.first || t(k, tri) > range.second)
        {
          return false;
        }
      }
      return true;
    };
    // The one part the range lies in, if it lies in one.
    MeshPart* owner = nullptr;
    std::vector<int> carved;
    bool across = false;
    for (MeshPart& part : face.parts)
    {
      std::vector<int> inside;
      std::copy_if(part.triangles.begin(), part.triangles.end(), std::back_inserter(inside), inRange);
      if (inside.empty())
      {
        continue;
      }
      across = across || owner != nullptr;
      owner = &part;
      carved = std::move(inside);
    }
    if (!owner || across || carved.size() == owner->triangles.size() || isInnerPartName(owner->name) ||
        std::any_of(face.parts.begin(), face.parts.end(), [&](const MeshPart& p) { return p.name == name; }))
    {
      continue;
    }
    std::vector<int> kept;
    std::set_difference(owner->triangles.begin(), owner->triangles.end(), carved.begin(), carved.end(),
                        std::back_inserter(kept));
    owner->triangles = std::move(kept);
    MeshPart part;
    part.name = name;
    part.triangles = std::move(carved);
    // The inside of the mouth in the face's material reads as pale skin when the jaw opens: the
    // mouth's lining is dark red (the default head's is this colour at its front).
    part.colour =
      containsAny(toLower(name), {"mouth"}) ? std::optional(Eigen::Vector3f(0.42f, 0.16f, 0.16f)) : owner->colour;
    notes.push_back("part " + name + ": " + std::to_string(part.triangles.size()) + " triangles of part " +
                    owner->name + " (vertices " + std::to_string(range.first) + "-" + std::to_string(range.second) +
                    ")");
    face.parts.push_back(std::move(part));
  }
  return notes;
}

std::vector<std::string> cutOpenings(Face& face, const std::vector<Opening>& openings)
{
  std::vector<std::string> notes;
  for (const auto& [name, loop] : openings)
  {
    if (loop.size() < 3)
    {
      continue;
    }
    const int n = face.mesh.vertexCount();
    std::vector<char> onLoop(static_cast<size_t>(n), 0);
    for (const int v : loop)
    {
      if (v >= 0 && v < n)
      {
        onLoop[static_cast<size_t>(v)] = 1;
      }
    }
    const Eigen::Matrix3Xi& t = face.mesh.triangles();
    // How many triangles use each edge of the loop: one each where it is open already.
    std::map<std::pair<int, int>, int> uses;
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      uses[{std::min(a, b), std::max(a, b)}] = 0;
    }
    std::vector<char> spans(static_cast<size_t>(t.cols()), 0);
    int spanning = 0;
    for (Eigen::Index i = 0; i < t.cols(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = t(k, i), b = t((k + 1) % 3, i);
        if (const auto it = uses.find({std::min(a, b), std::max(a, b)}); it != uses.end())
        {
          ++it->second;
        }
      }
      if (onLoop[static_cast<size_t>(t(0, i))] && onLoop[static_cast<size_t>(t(1, i))] &&
          onLoop[static_cast<size_t>(t(2, i))])
      {
        spans[static_cast<size_t>(i)] = 1;
        ++spanning;
      }
    }
    const bool open = std::all_of(uses.begin(), uses.end(), [](const auto& e) { return e.second <= 1; });
    if (open || spanning == 0)
    {
      continue;
    }
    // The triangles kept, renumbered; the parts follow.
    std::vector<int> renumbered(static_cast<size_t>(t.cols()), -1);
    Eigen::Matrix3Xi kept(3, t.cols() - spanning);
    Eigen::Index next = 0;
    for (Eigen::Index i = 0; i < t.cols(); ++i)
    {
      if (!spans[static_cast<size_t>(i)])
      {
        renumbered[static_cast<size_t>(i)] = static_cast<int>(next);
        kept.col(next++) = t.col(i);
      }
    }
    for (MeshPart& part : face.parts)
    {
      std::vector<int> triangles;
      for (const int i : part.triangles)
      {
        if (renumbered[static_cast<size_t>(i)] >= 0)
        {
          triangles.push_back(renumbered[static_cast<size_t>(i)]);
        }
      }
      part.triangles = std::move(triangles);
    }
    face.mesh = TriangleMesh(face.mesh.restPositions(), std::move(kept));
    notes.push_back("opening " + name + ": cut open along its loop of " + std::to_string(loop.size()) + " vertices (" +
                    std::to_string(spanning) + " triangles spanning it taken out)");
  }
  return notes;
}

int carryLidsIntoEyeSockets(Face& face)
{
  const Eigen::Matrix3Xi& t = face.mesh.triangles();
  std::vector<char> socket(static_cast<size_t>(face.mesh.vertexCount()), 0);
  bool any = false;
  for (const MeshPart& part : face.parts)
  {
    const std::string name = toLower(part.name);
    if (containsAny(name, {"socket"}) && containsAny(name, {"eye"}))
    {
      for (const int tri : part.triangles)
      {
        for (int k = 0; k < 3; ++k)
        {
          socket[static_cast<size_t>(t(k, tri))] = 1;
          any = true;
        }
      }
    }
  }
  if (!any)
  {
    return 0;
  }
  const std::vector<std::vector<int>> around = vertexNeighbours(face.mesh);
  int gained = 0;
  for (const TagRotation* hinge : {&face.rig.leftEyelid, &face.rig.rightEyelid})
  {
    Tag* tag = face.tags.find(hinge->tag);
    if (tag == nullptr)
    {
      continue;
    }
    std::unordered_map<int, float> weight;
    for (size_t i = 0; i < tag->vertices.size(); ++i)
    {
      weight[tag->vertices[i]] = tag->weights[i];
    }
    // One ring: what the lid's vertices hand on, read from the weights as they were.
    std::map<int, float> reached;
    for (const auto& [v, w] : weight)
    {
      for (const int u : around[static_cast<size_t>(v)])
      {
        if (socket[static_cast<size_t>(u)] != 0 && weight.find(u) == weight.end())
        {
          reached[u] = std::max(reached[u], 0.5f * w);
        }
      }
    }
    for (const auto& [u, w] : reached)
    {
      if (w > 1e-4f)
      {
        tag->vertices.push_back(u);
        tag->weights.push_back(w);
        ++gained;
      }
    }
  }
  return gained;
}

std::pair<Eigen::Vector3f, float> fitSphere(const std::vector<Eigen::Vector3f>& points)
{
  // |x|² = 2 c·x + (r² - |c|²): linear in (c, d = r² - |c|²).
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 4)
  {
    return {Eigen::Vector3f::Zero(), 0.0f};
  }
  Eigen::MatrixX4d a(n, 4);
  Eigen::VectorXd b(n);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : points)
  {
    mean += p.cast<double>();
  }
  mean /= static_cast<double>(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::Vector3d p = points[static_cast<size_t>(i)].cast<double>() - mean; // centred: better conditioned
    a.row(i) << 2.0 * p.x(), 2.0 * p.y(), 2.0 * p.z(), 1.0;
    b(i) = p.squaredNorm();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixX4d> qr(a);
  if (qr.rank() < 4)
  {
    return {Eigen::Vector3f::Zero(), 0.0f};
  }
  const Eigen::Vector4d x = qr.solve(b);
  const double r2 = x(3) + x.head<3>().squaredNorm();
  return {(x.head<3>() + mean).cast<float>(), r2 > 0 ? static_cast<float>(std::sqrt(r2)) : 0.0f};
}

std::vector<std::string> adoptEyeballParts(Face& out, float reach)
{
  std::vector<std::string> notes;
  struct EyeSide
  {
    const char* name;
    Eigen::Vector3f carried;
    std::vector<int> triangles;
    std::vector<Eigen::Vector3f> sclera, all;
    std::vector<size_t> parts;
  };
  std::array<EyeSide, 2> sides{EyeSide{"left", out.rig.leftEyeCentre, {}, {}, {}, {}},
                               EyeSide{"right", out.rig.rightEyeCentre, {}, {}, {}, {}}};
  const Eigen::Matrix3Xf& x = out.mesh.restPositions();
  for (size_t p = 0; p < out.parts.size(); ++p)
  {
    const MeshPart& part = out.parts[p];
    if (!isEyeballName(part.name))
    {
      continue;
    }
    const bool sclera = containsAny(toLower(part.name), {"eyeball", "sclera"});
    // Each connected piece on its own: one part may hold both eyes.
    std::unordered_map<int, int> pieceOf;
    const std::vector<std::vector<int>> pieces = connectedPieces(out.mesh, part.triangles);
    for (size_t i = 0; i < pieces.size(); ++i)
    {
      for (const int v : pieces[i])
      {
        pieceOf[v] = static_cast<int>(i);
      }
    }
    std::vector<int> sideOfPiece(pieces.size(), -1);
    for (size_t i = 0; i < pieces.size(); ++i)
    {
      Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
      for (const int v : pieces[i])
      {
        centroid += x.col(v);
      }
      centroid /= static_cast<float>(pieces[i].size());
      const float dl = (centroid - sides[0].carried).norm(), dr = (centroid - sides[1].carried).norm();
      const int s = dl <= dr ? 0 : 1;
      if (std::min(dl, dr) <= reach)
      {
        sideOfPiece[i] = s;
        for (const int v : pieces[i])
        {
          (sclera ? sides[s].sclera : sides[s].all).push_back(x.col(v));
        }
        if (std::find(sides[s].parts.begin(), sides[s].parts.end(), p) == sides[s].parts.end())
        {
          sides[s].parts.push_back(p);
        }
      }
    }
    for (const int tri : part.triangles)
    {
      const int s = sideOfPiece[static_cast<size_t>(pieceOf[out.mesh.triangles()(0, tri)])];
      if (s >= 0)
      {
        sides[static_cast<size_t>(s)].triangles.push_back(tri);
      }
    }
  }
  for (size_t s = 0; s < sides.size(); ++s)
  {
    EyeSide& side = sides[s];
    if (side.triangles.empty())
    {
      continue;
    }
    const std::vector<Eigen::Vector3f>& fitTo = side.sclera.size() >= 4 ? side.sclera : side.all;
    const auto [centre, radius] = fitSphere(fitTo);
    if (radius <= 0.0f || (centre - side.carried).norm() > reach)
    {
      notes.push_back(std::string("eyes: the ") + side.name +
                      " eyeball parts are not round about the eye (no sphere fits them): Mien's eyeball is kept");
      continue;
    }
    // The eye's own mesh: its triangles, their vertices numbered afresh.
    std::unordered_map<int, int> index;
    Eigen::Matrix3Xi tris(3, static_cast<Eigen::Index>(side.triangles.size()));
    std::vector<int> order;
    for (size_t i = 0; i < side.triangles.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int v = out.mesh.triangles()(k, side.triangles[i]);
        const auto [it, fresh] = index.emplace(v, static_cast<int>(order.size()));
        if (fresh)
        {
          order.push_back(v);
        }
        tris(k, static_cast<Eigen::Index>(i)) = it->second;
      }
    }
    Eigen::Matrix3Xf positions(3, static_cast<Eigen::Index>(order.size()));
    for (size_t i = 0; i < order.size(); ++i)
    {
      positions.col(static_cast<Eigen::Index>(i)) = x.col(order[i]);
    }
    TriangleMesh eye(std::move(positions), std::move(tris));
    TagRotation& lid = s == 0 ? out.rig.leftEyelid : out.rig.rightEyelid;
    lid.pivot += centre - side.carried;
    (s == 0 ? out.rig.leftEyeCentre : out.rig.rightEyeCentre) = centre;
    (s == 0 ? out.leftEye : out.rightEye) = std::move(eye);
    std::string names;
    for (const size_t p : side.parts)
    {
      out.parts[p].hidden = true;
      names += (names.empty() ? "" : ", ") + out.parts[p].name;
    }
    char figures[96];
    std::snprintf(figures, sizeof figures, "centre %.3g %.3g %.3g, radius %.3g", static_cast<double>(centre.x()),
                  static_cast<double>(centre.y()), static_cast<double>(centre.z()), static_cast<double>(radius));
    notes.push_back(std::string("eyes: the ") + side.name + " eye is the target's own (" + names + "; " + figures +
                    "), turned by the gaze; its parts are drawn as the eye, not the skin");
  }
  return notes;
}

} // namespace mien::model
