#include "model/transfer/TagTransfer.h"

#include "model/base/Smoothstep.h"
#include "model/base/Strings.h"
#include "model/mesh/MeshGraph.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/transfer/MouthSides.h"
#include "model/transfer/RigTransfer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace mien::model
{

namespace
{

// Per-vertex weights of a tag (0 where it has none).
std::vector<float> denseWeights(const Tag& tag, int vertexCount)
{
  std::vector<float> dense(static_cast<size_t>(vertexCount), 0.0f);
  for (size_t i = 0; i < tag.vertices.size(); ++i)
  {
    dense[static_cast<size_t>(tag.vertices[i])] = tag.weights[i];
  }
  return dense;
}

// Height above the mouth line, along `up`.
struct MouthFrame
{
  Eigen::Vector3f centre;
  Eigen::Vector3f up;
  float operator()(const Eigen::Vector3f& p) const { return (p - centre).dot(up); }
};

float meanHeight(const std::vector<int>& piece, const Eigen::Matrix3Xf& x, const MouthFrame& height)
{
  float sum = 0.0f;
  for (const int v : piece)
  {
    sum += height(x.col(v));
  }
  return sum / static_cast<float>(piece.size());
}

bool isMouthPart(const MeshPart& part)
{
  return isMouthPartName(part.name);
}

bool isTeethPart(const MeshPart& part)
{
  return containsAny(toLower(part.name), {"teeth", "tooth"});
}

// The target's teeth, each connected piece with its centre, and whether it is in the lower row: a
// tooth's opposite is the piece nearest it across the bite (close sideways and far in height,
// where a neighbour in its own row is close in height and a tooth's width away), and the lower of
// the two is in the lower row. (A split at the widest gap between the pieces' heights flipped
// with a 2° turn of `up`: the occlusal plane curves, and ICT's back upper teeth sit as low as its
// front lower ones.)
struct TeethPieces
{
  std::vector<std::vector<int>> pieces;
  std::vector<float> heights;
  std::vector<char> lower;
};

TeethPieces teethPieces(const Face& target, const MouthFrame& height)
{
  TeethPieces teeth;
  const Eigen::Matrix3Xf& x = target.mesh.restPositions();
  std::vector<Eigen::Vector3f> centres;
  for (const MeshPart& part : target.parts)
  {
    if (isMouthPart(part) && isTeethPart(part))
    {
      for (auto& piece : connectedPieces(target.mesh, part.triangles))
      {
        Eigen::Vector3f c = Eigen::Vector3f::Zero();
        for (const int v : piece)
        {
          c += x.col(v);
        }
        centres.push_back(c / static_cast<float>(piece.size()));
        teeth.heights.push_back(height(centres.back())); // the mean height: `height` is affine
        teeth.pieces.push_back(std::move(piece));
      }
    }
  }
  const size_t n = teeth.pieces.size();
  teeth.lower.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    float best = std::numeric_limits<float>::max();
    size_t opposite = i;
    for (size_t j = 0; j < n; ++j)
    {
      if (j == i)
      {
        continue;
      }
      const Eigen::Vector3f d = centres[j] - centres[i];
      const float across = std::fabs(d.dot(height.up));
      const float sideways = (d - d.dot(height.up) * height.up).norm();
      if (sideways - across < best)
      {
        best = sideways - across;
        opposite = j;
      }
    }
    teeth.lower[i] = opposite != i && teeth.heights[i] < teeth.heights[opposite];
  }
  return teeth;
}

// Where the jaw's rows part, for the parts beside the teeth (gums, a socket): halfway between the
// rows' mean heights; the mouth line (0) without teeth in both rows.
float rowSplit(const TeethPieces& teeth)
{
  float sum[2] = {0.0f, 0.0f};
  int count[2] = {0, 0};
  for (size_t i = 0; i < teeth.pieces.size(); ++i)
  {
    const size_t row = teeth.lower[i] != 0 ? 1 : 0;
    sum[row] += teeth.heights[i];
    ++count[row];
  }
  return count[0] > 0 && count[1] > 0
           ? 0.5f * (sum[0] / static_cast<float>(count[0]) + sum[1] / static_cast<float>(count[1]))
           : 0.0f;
}

// The rows of teeth, as closest-point searches over their triangles: the lower row's pieces and the
// upper's (empty searches where the target has no teeth in one of them).
struct TeethRows
{
  std::vector<int> lowerIds, upperIds;
  std::optional<SurfaceLocator> lower, upper; // both or neither
  std::vector<char> inLowerRow;               // per vertex: a lower tooth's
};

TeethRows teethRows(const Face& target, const TeethPieces& teeth)
{
  TeethRows rows;
  const Eigen::Matrix3Xf& x = target.mesh.restPositions();
  std::vector<char>& below = rows.inLowerRow;
  below.assign(static_cast<size_t>(target.mesh.vertexCount()), 0);
  for (size_t i = 0; i < teeth.pieces.size(); ++i)
  {
    for (const int v : teeth.pieces[i])
    {
      below[static_cast<size_t>(v)] = teeth.lower[i];
    }
  }
  for (const MeshPart& part : target.parts)
  {
    if (!isMouthPart(part) || !isTeethPart(part))
    {
      continue;
    }
    for (const int t : part.triangles)
    {
      (below[static_cast<size_t>(target.mesh.triangles()(0, t))] ? rows.lowerIds : rows.upperIds).push_back(t);
    }
  }
  if (!rows.lowerIds.empty() && !rows.upperIds.empty())
  {
    rows.lower = locatorOf(x, target.mesh.triangles(), rows.lowerIds);
    rows.upper = locatorOf(x, target.mesh.triangles(), rows.upperIds);
  }
  return rows;
}

// The parts inside the mouth in the jaw's weights `w`: each tooth below the rows' split goes with
// the jaw whole, each above stays; a piece on both sides (a mouth socket round the whole mouth,
// gums and tongue in one) goes, vertex by vertex, with the row of teeth it is nearer (so the gums
// stay on their teeth), or without teeth by its height; eased over a tenth of the piece's height
// so that its triangles stretch instead of tearing between the rows.
void jawInnerParts(const Face& target, const Eigen::Vector3f& mouthCentre, const Eigen::Vector3f& up,
                   std::vector<float>& w, std::vector<std::string>& notes)
{
  const Eigen::Matrix3Xf& x = target.mesh.restPositions();
  const MouthFrame height{mouthCentre, up};
  const TeethPieces teeth = teethPieces(target, height);
  const float split = rowSplit(teeth);
  const TeethRows rows = teethRows(target, teeth);
  const bool byTeeth = rows.lower.has_value();
  for (const MeshPart& part : target.parts)
  {
    if (!isMouthPart(part))
    {
      continue;
    }
    int taken = 0, left = 0, across = 0;
    for (const std::vector<int>& piece : connectedPieces(target.mesh, part.triangles))
    {
      float lo = 3.4e38f, hi = -3.4e38f;
      for (const int v : piece)
      {
        lo = std::min(lo, height(x.col(v)) - split);
        hi = std::max(hi, height(x.col(v)) - split);
      }
      const bool straddles = !isTeethPart(part) && lo < -0.25f * (hi - lo) && hi > 0.25f * (hi - lo);
      const bool below = isTeethPart(part) ? rows.inLowerRow[static_cast<size_t>(piece.front())] != 0
                                           : meanHeight(piece, x, height) < split;
      const float band = 0.05f * (hi - lo);
      for (const int v : piece)
      {
        // How far towards the lower row: positive nearer the lower teeth (or below the split).
        const float lean = byTeeth ? rows.upper->closest(x.col(v)).distance - rows.lower->closest(x.col(v)).distance
                                   : split - height(x.col(v));
        const float t = std::clamp((lean + band) / (2.0f * band), 0.0f, 1.0f);
        w[static_cast<size_t>(v)] = straddles ? t * t * (3.0f - 2.0f * t) : (below ? 1.0f : 0.0f);
      }
      (straddles ? across : below ? taken : left) += 1;
    }
    notes.push_back("jaw tag: part " + part.name + ": " + std::to_string(taken) + " pieces below the rows' split " +
                    "go with the jaw, " + std::to_string(left) + " above stay, " + std::to_string(across) +
                    " across it go with the row of teeth they are nearer" + (byTeeth ? "" : " (no teeth: by height)"));
  }
}

// The lower lip off the source, held to the jaw. Where a lower-lip vertex lands off the source
// (ICT's lip roll reaches further into the mouth than the default head's), it reads what the
// source has nearby, fading with the distance, and the jaw left the roll behind: opened, it
// stretched into a pale sheet across the mouth (its middle's weights dipped to 0.05 between 1 at
// the lip's edge and 1 on the socket). There the weight is kept up to the lower lip's at its inner
// landmark, in proportion to how far off the source the vertex is (`offSource`, 0 to 1), fully
// along the middle and not at all at the corners, where the lips meet: by how much nearer over
// the skin the vertex is to the lower lip's inner landmark (distance b) than to the upper lip's
// (a), smoothstep over (a − b) / (a + b) from 0 to 0.4. Returns how many weights were raised.
int holdLowerLipToJaw(const LipDistances& lips, const std::vector<float>& offSource, std::vector<float>& w)
{
  if (lips.lowerVertex < 0 || lips.fromUpper.empty())
  {
    return 0;
  }
  const std::vector<float>& a = lips.fromUpper;
  const std::vector<float>& b = lips.fromLower;
  const float lip = w[static_cast<size_t>(lips.lowerVertex)];
  int raised = 0;
  for (size_t v = 0; v < w.size(); ++v)
  {
    if (!(b[v] < a[v]) || offSource[v] <= 0.0f)
    {
      continue;
    }
    const float apart = std::isfinite(a[v]) ? (a[v] - b[v]) / (a[v] + b[v]) : 1.0f;
    const float floor = offSource[v] * lip * smoothstep(0.0f, 0.4f, apart);
    if (w[v] < floor)
    {
      w[v] = floor;
      ++raised;
    }
  }
  return raised;
}

} // namespace

CarriedSkin carryTags(const Face& source, const Eigen::Matrix3Xf& warpedSource, const Face& target,
                      const Landmarks& targetLandmarks, const TagCarryFrame& frame, std::vector<std::string>& notes)
{
  const std::vector<int> sourceOuter = outerTriangles(source);
  const std::vector<int> targetOuter = outerTriangles(target);
  const SurfaceLocator warpedSurface = locatorOf(warpedSource, source.mesh.triangles(), sourceOuter);
  const int n = target.mesh.vertexCount();
  const std::vector<char> targetOuterVertex = verticesOf(target.mesh, targetOuter);
  const std::vector<std::vector<int>> around = vertexNeighbours(target.mesh);
  // Near the mouth each lip reads only its own lip on the source (MouthSides.h says why).
  const std::vector<MouthSide> targetSides = mouthSides(target.mesh, targetOuterVertex, around, targetLandmarks);
  const std::vector<std::vector<int>> sourceAround = vertexNeighbours(source.mesh); // also the wrinkles' edges
  const std::vector<MouthSide> sourceSides =
    mouthSides(source.mesh, verticesOf(source.mesh, sourceOuter), sourceAround, source.landmarks);
  std::vector<int> upperIds, lowerIds;
  for (const int t : sourceOuter)
  {
    int upper = 0, lower = 0;
    for (int k = 0; k < 3; ++k)
    {
      const MouthSide side = sourceSides[static_cast<size_t>(source.mesh.triangles()(k, t))];
      upper += side == MouthSide::Upper;
      lower += side == MouthSide::Lower;
    }
    if (upper >= 2)
    {
      upperIds.push_back(t);
    }
    else if (lower >= 2)
    {
      lowerIds.push_back(t);
    }
  }
  const SurfaceLocator upperLip = locatorOf(warpedSource, source.mesh.triangles(), upperIds);
  const SurfaceLocator lowerLip = locatorOf(warpedSource, source.mesh.triangles(), lowerIds);
  int sided = 0;
  std::vector<SurfacePoint> landing(static_cast<size_t>(n));
  const Eigen::Matrix3Xf& tx = target.mesh.restPositions();
  tbb::parallel_for(0, n, [&](int v) {
    if (!targetOuterVertex[static_cast<size_t>(v)])
    {
      return;
    }
    const MouthSide side = targetSides[static_cast<size_t>(v)];
    const SurfaceLocator& where = side == MouthSide::Upper && !upperIds.empty()   ? upperLip
                                  : side == MouthSide::Lower && !lowerIds.empty() ? lowerLip
                                                                                  : warpedSurface;
    // On a triangle facing the same way, so that each lip reads its own lip's weights.
    SurfacePoint q = where.closestFacing(tx.col(v), target.mesh.restNormals().col(v), 0.0f);
    landing[static_cast<size_t>(v)] = q.triangle >= 0 ? q : where.closest(tx.col(v));
  });
  for (const MouthSide side : targetSides)
  {
    sided += side != MouthSide::Neither;
  }
  // How far a vertex may be from the warped source before its weight is smoothed: its own edges.
  std::vector<float> blend(static_cast<size_t>(n), 0.0f);
  for (int v = 0; v < n; ++v)
  {
    if (!targetOuterVertex[static_cast<size_t>(v)] || around[static_cast<size_t>(v)].empty())
    {
      continue;
    }
    float edge = 0.0f;
    for (const int u : around[static_cast<size_t>(v)])
    {
      edge += (tx.col(u) - tx.col(v)).norm();
    }
    edge /= static_cast<float>(around[static_cast<size_t>(v)].size());
    blend[static_cast<size_t>(v)] =
      edge > 0 ? std::clamp(landing[static_cast<size_t>(v)].distance / edge, 0.0f, 1.0f) : 0.0f;
  }
  // The mouth line and the up direction on the target, for the parts inside the mouth.
  const auto at = [&](const char* name) { return landmarkPosition(*targetLandmarks.find(name), tx); };
  const Eigen::Vector3f mouthCentre = 0.5f * (at("upper_lip_inner") + at("lower_lip_inner"));
  // Where the target goes on past the source (a bust below the default head's neck), the source
  // says nothing: the weight fades out with the distance, from 2% to 5% of the size.
  // And how far off the source a vertex lands, for the lower lip's roll (holdLowerLipToJaw): from
  // 0 within 0.05% of the size (a face carried onto itself, which keeps its own weights) to 1
  // beyond 0.5%.
  std::vector<float> trust(static_cast<size_t>(n), 0.0f);
  std::vector<float> offSource(static_cast<size_t>(n), 1.0f);
  for (int v = 0; v < n; ++v)
  {
    const SurfacePoint& q = landing[static_cast<size_t>(v)];
    if (q.triangle >= 0)
    {
      const float near = 0.02f * frame.targetSize, far = 0.05f * frame.targetSize;
      trust[static_cast<size_t>(v)] = std::clamp((far - q.distance) / (far - near), 0.0f, 1.0f);
      offSource[static_cast<size_t>(v)] = smoothstep(0.0005f * frame.targetSize, 0.005f * frame.targetSize, q.distance);
    }
  }
  // A per-vertex field of the source read on the target: each outer vertex takes the field where
  // it lands (trusted less as it lands further off), smoothed where it lands off the source: two
  // passes of blending towards the neighbours.
  const auto read = [&](const std::vector<float>& src) {
    std::vector<float> w(static_cast<size_t>(n), 0.0f);
    for (int v = 0; v < n; ++v)
    {
      const SurfacePoint& q = landing[static_cast<size_t>(v)];
      if (q.triangle >= 0)
      {
        const auto tri = source.mesh.triangles().col(q.triangle);
        w[static_cast<size_t>(v)] =
          trust[static_cast<size_t>(v)] *
          (q.barycentric.x() * src[static_cast<size_t>(tri[0])] + q.barycentric.y() * src[static_cast<size_t>(tri[1])] +
           q.barycentric.z() * src[static_cast<size_t>(tri[2])]);
      }
    }
    for (int pass = 0; pass < 2; ++pass)
    {
      std::vector<float> next = w;
      for (int v = 0; v < n; ++v)
      {
        const float b = blend[static_cast<size_t>(v)];
        if (b <= 0.0f)
        {
          continue;
        }
        float sum = 0.0f;
        int count = 0;
        for (const int u : around[static_cast<size_t>(v)])
        {
          if (targetOuterVertex[static_cast<size_t>(u)])
          {
            sum += w[static_cast<size_t>(u)];
            ++count;
          }
        }
        if (count > 0)
        {
          next[static_cast<size_t>(v)] =
            (1.0f - 0.5f * b) * w[static_cast<size_t>(v)] + 0.5f * b * sum / static_cast<float>(count);
        }
      }
      w = std::move(next);
    }
    return w;
  };
  CarriedSkin carried;
  // A wrinkle is a groove a few of the source's edges wide: on a coarser skin it would be a dent
  // as wide as the target's edges, moving what its muscle moves (Waters' mesh, edges 3 to 4 times
  // the default head's). It goes across only where the target's edges under it are at most
  // 1.5 times the source's (scaled).
  const auto meanEdge = [](const Eigen::Matrix3Xf& x, const std::vector<std::vector<int>>& nearby,
                           const std::vector<int>& vertices) {
    double sum = 0.0;
    size_t count = 0;
    for (const int v : vertices)
    {
      for (const int u : nearby[static_cast<size_t>(v)])
      {
        sum += (x.col(u) - x.col(v)).norm();
        ++count;
      }
    }
    return count > 0 ? static_cast<float>(sum / static_cast<double>(count)) : 0.0f;
  };
  int coarse = 0; // left out where the target's skin is too coarse
  int missed = 0; // none of whose skin the target has
  for (const Wrinkle& wrinkle : source.rig.wrinkles)
  {
    std::vector<float> src(static_cast<size_t>(source.mesh.vertexCount()), 0.0f);
    float deepest = 0.0f;
    for (size_t k = 0; k < wrinkle.vertices.size(); ++k)
    {
      src[static_cast<size_t>(wrinkle.vertices[k])] = wrinkle.depths[k];
      deepest = std::max(deepest, std::fabs(wrinkle.depths[k]));
    }
    const std::vector<float> depth = read(src);
    Wrinkle on{wrinkle.name, wrinkle.muscle, {}, {}};
    for (int v = 0; v < n; ++v)
    {
      if (std::fabs(depth[static_cast<size_t>(v)]) > 1e-3f * deepest)
      {
        on.vertices.push_back(v);
        on.depths.push_back(frame.scale * depth[static_cast<size_t>(v)]);
      }
    }
    if (on.vertices.empty())
    {
      ++missed;
      continue;
    }
    const float sourceEdge = frame.scale * meanEdge(source.mesh.restPositions(), sourceAround, wrinkle.vertices);
    if (meanEdge(tx, around, on.vertices) > 1.5f * sourceEdge)
    {
      ++coarse;
      continue;
    }
    carried.wrinkles.push_back(std::move(on));
  }
  for (const Tag& tag : source.tags.tags())
  {
    std::vector<float> w = read(denseWeights(tag, source.mesh.vertexCount()));
    if (tag.name == frame.jawTag)
    {
      // The upper lip is reached round the mouth's corners, so from further than the lower.
      const LipDistances lips = lipDistances(target.mesh, targetOuterVertex, around, targetLandmarks, 2.0f, 0.6f);
      if (const int held = holdLowerLipToJaw(lips, offSource, w); held > 0)
      {
        notes.push_back("jaw tag: " + std::to_string(held) +
                        " weights of the lower lip off the source kept up to the lip's, so that it goes with the jaw");
      }
      jawInnerParts(target, mouthCentre, frame.up, w, notes);
    }
    Tag onTarget;
    onTarget.name = tag.name;
    for (int v = 0; v < n; ++v)
    {
      if (w[static_cast<size_t>(v)] > 1e-4f)
      {
        onTarget.vertices.push_back(v);
        onTarget.weights.push_back(std::min(1.0f, w[static_cast<size_t>(v)]));
      }
    }
    carried.tags.set(std::move(onTarget));
  }
  notes.push_back("tags: " + std::to_string(sided) + " vertices near the mouth read their own lip on the source");
  if (!source.rig.wrinkles.empty())
  {
    notes.push_back(
      "wrinkles: " + std::to_string(carried.wrinkles.size()) + " of the source's " +
      std::to_string(source.rig.wrinkles.size()) + " read onto the skin as the tags are" +
      (coarse > 0 ? "; " + std::to_string(coarse) +
                      " left out where the skin's edges are too long to draw them (over 1.5 times the source's)"
                  : std::string()) +
      (missed > 0 ? "; " + std::to_string(missed) + " where the target has none of the source's skin" : std::string()));
  }
  return carried;
}

} // namespace mien::model
