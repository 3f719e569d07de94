#include "model/transfer/Conform.h"

#include "model/base/Smoothstep.h"

#include "model/mesh/MeshChecks.h"
#include "model/mesh/MeshGraph.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/transfer/RigTransfer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace mien::model
{

namespace
{

float extentOf(const Eigen::Matrix3Xf& x)
{
  return x.cols() == 0 ? 0.0f : (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

// Landmarks that are all points get a stand-in mesh through them for the checks (there is no
// surface to be off without a scan).
TriangleMesh throughPoints(const Landmarks& landmarks)
{
  Eigen::Matrix3Xf x(3, landmarks.size());
  for (int i = 0; i < landmarks.size(); ++i)
  {
    x.col(i) = landmarks.list()[static_cast<size_t>(i)].point;
  }
  Eigen::Matrix3Xi t(3, std::max(0, landmarks.size() - 2));
  for (Eigen::Index i = 0; i < t.cols(); ++i)
  {
    t.col(i) = Eigen::Vector3i(0, static_cast<int>(i) + 1, static_cast<int>(i) + 2);
  }
  return TriangleMesh(std::move(x), std::move(t));
}

// The eyes' surroundings, which the last step leaves as the warp shapes them: 1 from twice the
// eyeball's radius out, falling to 0 at 1.4 radii. The default head's lids have a thickness, a
// lining behind them and lashes on their margins; pressed onto a scan's lids, whose opening is
// another (ICT's eyes are narrower), their fronts left the linings and lashes behind: 169 pairs of
// lashes through the skin and the lids through themselves at rest, 45 more crossing at Blink.
float awayFromTheEyes(const Face& head, float eyeRadius, const Eigen::Vector3f& p)
{
  if (eyeRadius <= 0.0f)
  {
    return 1.0f;
  }
  const float d = std::min((p - head.rig.leftEyeCentre).norm(), (p - head.rig.rightEyeCentre).norm()) / eyeRadius;
  return smoothstep(1.4f, 2.0f, d);
}

// The last step: each face-region vertex close to the scan (within `reach`) and facing its way
// goes onto it, in full within half the reach and less to nothing at the reach, times its face
// weight (and less near the eyes); the landmarks stay. Then the moves are blended into the warp:
// each vertex not fully placed takes, in proportion to how little it is, the mean move of its
// neighbours (Jacobi passes), so the moves fade smoothly to none outside the region. Where the
// snapped skin passes through itself and the warped skin did not, or an edge is stretched or
// shrunk by half or more (closest points folding a crease such as the nose's wings), the vertices
// of those triangles and of the triangles round them are placed half as firmly, and the step is
// blended again, up to eight times. Vertices at one place on the head end at one place.
Eigen::Matrix3Xf snapOntoScan(const Face& head, const std::vector<float>& region, const SurfaceLocator& scanSurface,
                              float facing, float reach, Eigen::Matrix3Xf fitted, ConformReport& report)
{
  const TriangleMesh warped(fitted, head.mesh.triangles());
  const int n = static_cast<int>(fitted.cols());
  std::vector<Eigen::Vector3f> move(static_cast<size_t>(n), Eigen::Vector3f::Zero());
  std::vector<float> confidence(static_cast<size_t>(n), 0.0f);
  float eyeRadius = 0.0f;
  for (Eigen::Index i = 0; i < head.leftEye.restPositions().cols(); ++i)
  {
    eyeRadius = std::max(eyeRadius, (head.leftEye.restPositions().col(i) - head.rig.leftEyeCentre).norm());
  }
  tbb::parallel_for(0, n, [&](int v) {
    const float w = region[static_cast<size_t>(v)] * awayFromTheEyes(head, eyeRadius, head.mesh.restPositions().col(v));
    if (w <= 0.0f)
    {
      return;
    }
    const SurfacePoint q = scanSurface.closestFacing(fitted.col(v), facing * warped.restNormals().col(v), 0.7f, reach);
    if (q.triangle >= 0)
    {
      move[static_cast<size_t>(v)] = q.point - fitted.col(v);
      confidence[static_cast<size_t>(v)] =
        w * (1.0f - smoothstep(0.0f, 1.0f, (q.distance - 0.5f * reach) / (0.5f * reach)));
    }
  });
  std::vector<char> landmark(static_cast<size_t>(n), 0);
  for (const Landmark& l : head.landmarks.list())
  {
    if (l.vertex >= 0)
    {
      move[static_cast<size_t>(l.vertex)] = Eigen::Vector3f::Zero();
      confidence[static_cast<size_t>(l.vertex)] = 1.0f;
      landmark[static_cast<size_t>(l.vertex)] = 1;
    }
  }
  const std::vector<std::vector<int>> around = vertexNeighbours(head.mesh);
  // Vertices at one place on the head (the default head's lips meet along such pairs) stay
  // together: each snapped alone, a lower lip's edge found the scan's lower lip a millimetre
  // below its upper lip's partner (ICT's mouth line curves down more), and the mouth opened on
  // the teeth at rest.
  const std::vector<std::vector<int>> coincident = coincidentVertices(head.mesh.restPositions());
  // How much of its own move and of its neighbours' a vertex takes: halved where the step folds.
  std::vector<float> firmness(static_cast<size_t>(n), 1.0f);
  const auto blend = [&] {
    std::vector<Eigen::Vector3f> blended(static_cast<size_t>(n), Eigen::Vector3f::Zero());
    for (int v = 0; v < n; ++v)
    {
      blended[static_cast<size_t>(v)] = confidence[static_cast<size_t>(v)] * move[static_cast<size_t>(v)];
    }
    for (int pass = 0; pass < 12; ++pass)
    {
      std::vector<Eigen::Vector3f> next = blended;
      tbb::parallel_for(0, n, [&](int v) {
        const float c = confidence[static_cast<size_t>(v)];
        const auto& list = around[static_cast<size_t>(v)];
        if (c >= 1.0f || list.empty())
        {
          return;
        }
        Eigen::Vector3f mean = Eigen::Vector3f::Zero();
        for (const int u : list)
        {
          mean += blended[static_cast<size_t>(u)];
        }
        mean /= static_cast<float>(list.size());
        // Outside the region the moves fade: a vertex of face weight 0 keeps none of them.
        const float reachOut = std::max(region[static_cast<size_t>(v)], 0.0f) * firmness[static_cast<size_t>(v)];
        next[static_cast<size_t>(v)] = c * move[static_cast<size_t>(v)] + (1.0f - c) * reachOut * mean;
      });
      blended = std::move(next);
    }
    Eigen::Matrix3Xf out = fitted;
    for (int v = 0; v < n; ++v)
    {
      out.col(v) += blended[static_cast<size_t>(v)];
    }
    for (const std::vector<int>& group : coincident)
    {
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      for (const int v : group)
      {
        mean += out.col(v);
      }
      mean /= static_cast<float>(group.size());
      for (const int v : group)
      {
        out.col(v) = mean;
      }
    }
    return out;
  };
  const Eigen::Matrix3Xi& t = head.mesh.triangles();
  constexpr size_t everyPair = 1000000;
  const auto crossing = selfIntersections(fitted, t, everyPair);
  const std::set<std::pair<int, int>> before(crossing.begin(), crossing.end());
  Eigen::Matrix3Xf snapped = blend();
  for (int attempt = 0; attempt < 8; ++attempt)
  {
    std::vector<char> loosen(static_cast<size_t>(n), 0);
    bool any = false;
    const auto loosenTriangle = [&](int tri) {
      any = true;
      for (int k = 0; k < 3; ++k)
      {
        const int v = t(k, tri);
        loosen[static_cast<size_t>(v)] = 1;
        for (const int u : around[static_cast<size_t>(v)])
        {
          loosen[static_cast<size_t>(u)] = 1;
        }
      }
    };
    for (const std::pair<int, int>& pair : selfIntersections(snapped, t, everyPair))
    {
      if (before.count(pair) != 0)
      {
        continue;
      }
      loosenTriangle(pair.first);
      loosenTriangle(pair.second);
    }
    // Where the step stretches or shrinks an edge of the warped skin by half or more, it has
    // paired neighbours with different parts of the scan: a fold of the nose's wings sent into the
    // scan's nostril and out (crumpled wings, ICT-FaceKit's head as the scan).
    constexpr float stretch = 1.5f;
    for (int tri = 0; tri < t.cols(); ++tri)
    {
      for (int k = 0; k < 3; ++k)
      {
        const float was = (fitted.col(t(k, tri)) - fitted.col(t((k + 1) % 3, tri))).norm();
        const float now = (snapped.col(t(k, tri)) - snapped.col(t((k + 1) % 3, tri))).norm();
        if (now > stretch * was || now * stretch < was)
        {
          loosenTriangle(tri);
          break;
        }
      }
    }
    if (!any)
    {
      break;
    }
    for (int v = 0; v < n; ++v)
    {
      if (loosen[static_cast<size_t>(v)] != 0 && landmark[static_cast<size_t>(v)] == 0)
      {
        confidence[static_cast<size_t>(v)] *= 0.5f;
        firmness[static_cast<size_t>(v)] *= 0.5f;
      }
    }
    ++report.snapBackoffs;
    snapped = blend();
  }
  for (int v = 0; v < n; ++v)
  {
    report.snapped += confidence[static_cast<size_t>(v)] > 0.5f ? 1 : 0;
  }
  return snapped;
}

} // namespace

std::vector<float> faceRegionWeights(const Face& head)
{
  const Eigen::Matrix3Xf& x = head.mesh.restPositions();
  std::vector<float> w(static_cast<size_t>(x.cols()), 0.0f);
  const auto at = [&](const char* name) -> Eigen::Vector3f {
    const Landmark* l = head.landmarks.find(name);
    if (!l)
    {
      throw std::invalid_argument(std::string("the head has no landmark ") + name + " to find its face region by");
    }
    return landmarkPosition(*l, x);
  };
  const float zEar = 0.5f * (at("left_ear").z() + at("right_ear").z());
  const float zCut = zEar + 0.2f * (at("nose_tip").z() - zEar);
  const float nasion = at("nasion").y(), menton = at("menton").y(), forehead = at("forehead").y();
  const float height = nasion - menton;
  const float yLow = menton - 0.05f * height;
  const float yHigh = forehead + 0.5f * (forehead - nasion);
  const float band = 0.1f * height;
  const std::vector<char> outer = verticesOf(head.mesh, outerTriangles(head));
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    if (outer[static_cast<size_t>(v)])
    {
      w[static_cast<size_t>(v)] = smoothstep(0.0f, 1.0f, (x(2, v) - zCut) / band) *
                                  smoothstep(0.0f, 1.0f, (x(1, v) - yLow) / band) *
                                  smoothstep(0.0f, 1.0f, (yHigh - x(1, v)) / band);
    }
  }
  return w;
}

Face conformHead(const Face& head, const Landmarks& landmarks, const Face* scan, const ConformOptions& options,
                 ConformReport* reportOut)
{
  if (const auto fault = landmarkFault(head.landmarks, head.mesh, "the head's landmarks"))
  {
    throw std::invalid_argument(*fault);
  }
  if (!scan)
  {
    for (const Landmark& l : landmarks.list())
    {
      if (l.vertex >= 0)
      {
        throw std::invalid_argument("landmark " + l.name + " is vertex " + std::to_string(l.vertex) +
                                    ", but there is no scan for it to be a vertex of (give the scan, or the point)");
      }
    }
  }
  const TriangleMesh stand = scan ? TriangleMesh() : throughPoints(landmarks);
  const TriangleMesh& onto = scan ? scan->mesh : stand;
  if (const auto fault = landmarkFault(landmarks, onto, scan ? "the landmarks on the scan" : "the landmarks"))
  {
    throw std::invalid_argument(*fault);
  }
  ConformReport report;
  const Eigen::Matrix3Xf& x = head.mesh.restPositions();
  const LandmarkPairs pairs = pairLandmarks(head.landmarks, x, landmarks, onto.restPositions());
  const LandmarkPairs merged = mergeCoincidentLandmarks(pairs);
  const SpaceWarp similarity = SpaceWarp::similarity(pairs.from, pairs.to);
  report.scale = static_cast<float>(similarity.similarityScale());
  const std::vector<float> held(static_cast<size_t>(merged.from.cols()), 0.0f);
  const SpaceWarp byLandmarks = similarity.withSpline(merged.from, merged.to, held);
  SpaceWarp warp = byLandmarks;
  const float size = extentOf(pairs.to);
  const float headSize = extentOf(pairs.from);

  const std::vector<float> region = faceRegionWeights(head);
  for (const float w : region)
  {
    report.faceVertices += w > 0.5f ? 1 : 0;
  }
  std::vector<int> scanOuter;
  if (scan)
  {
    scanOuter = outerTriangles(*scan);
    if (scanOuter.empty())
    {
      throw std::invalid_argument("the scan has no outer skin to fit to (every part is an inner part)");
    }
  }
  const SurfaceLocator scanSurface = scan ? locatorOf(scan->mesh.restPositions(), scan->mesh.triangles(), scanOuter)
                                          : SurfaceLocator(Eigen::Matrix3Xf(3, 0), Eigen::Matrix3Xi(3, 0));
  const auto scanNormal = [&](int t) -> Eigen::Vector3f {
    const Eigen::Matrix3Xf& sx = scan->mesh.restPositions();
    const auto c = scan->mesh.triangles().col(t);
    return (sx.col(c[1]) - sx.col(c[0])).cross(sx.col(c[2]) - sx.col(c[0])).normalized();
  };
  float facing = 1.0f; // -1 when the scan's triangles are wound inwards
  if (scan && options.rounds > 0)
  {
    // Samples of the face region, none at a landmark (a spline cannot pass one place twice).
    std::vector<char> marked(region.size(), 0);
    for (size_t v = 0; v < region.size(); ++v)
    {
      marked[v] = region[v] > 0.5f;
    }
    std::vector<int> samples;
    for (const int v : spreadSample(x, marked, options.samples))
    {
      bool free = true;
      for (Eigen::Index i = 0; i < merged.from.cols() && free; ++i)
      {
        free = (x.col(v) - merged.from.col(i)).norm() > 0.01f * headSize;
      }
      // Nor two close together (across the mouth seam, or the lids): sent to the two lips, they
      // would tear the spline.
      for (size_t i = 0; i < samples.size() && free; ++i)
      {
        free = (x.col(v) - x.col(samples[i])).norm() > 0.008f * headSize;
      }
      if (free)
      {
        samples.push_back(v);
      }
    }
    const Eigen::Matrix3Xf& normals = head.mesh.restNormals();
    static constexpr float smoothing[] = {1e-2f, 5e-3f, 3e-3f, 1e-3f, 5e-4f, 3e-4f, 2e-4f, 1e-4f};
    static constexpr float reach[] = {0.08f, 0.06f, 0.045f, 0.035f, 0.03f, 0.025f, 0.02f, 0.02f};
    for (int round = 0; round < options.rounds; ++round)
    {
      const int r = std::min(round, 7);
      const auto pairRound = [&](float sign, std::vector<Eigen::Vector3f>& to, std::vector<char>& paired) {
        to.assign(samples.size(), Eigen::Vector3f::Zero());
        paired.assign(samples.size(), 0);
        tbb::parallel_for(size_t{0}, samples.size(), [&](size_t i) {
          const Eigen::Vector3f p = x.col(samples[i]);
          const Eigen::Vector3f n = sign * carriedNormal(warp, p, normals.col(samples[i]));
          const SurfacePoint q = scanSurface.closest(warp(p), reach[r] * size);
          const Eigen::Vector3f m = q.triangle >= 0 ? scanNormal(q.triangle) : Eigen::Vector3f::Zero();
          if (q.triangle >= 0 && n.dot(m) >= 0.5f)
          {
            // Along the scan's normal only (point to plane): the closest points slide sideways
            // from one sample to the next, and following that sliding wrinkles the skin.
            const Eigen::Vector3f w = warp(p);
            to[i] = w + m * m.dot(q.point - w);
            paired[i] = 1;
          }
        });
        return static_cast<int>(std::count(paired.begin(), paired.end(), 1));
      };
      std::vector<Eigen::Vector3f> to;
      std::vector<char> paired;
      int count = pairRound(facing, to, paired);
      if (round == 0)
      {
        std::vector<Eigen::Vector3f> flippedTo;
        std::vector<char> flippedPaired;
        if (pairRound(-1.0f, flippedTo, flippedPaired) > 2 * count)
        {
          facing = -1.0f;
          count = pairRound(facing, to, paired);
          report.notes.push_back("the scan's triangles face inwards; its normals are read reversed");
        }
      }
      report.surfacePairs = count;
      Eigen::Matrix3Xf from(3, merged.from.cols() + count), target(3, merged.from.cols() + count);
      std::vector<float> weights = held;
      from.leftCols(merged.from.cols()) = merged.from;
      target.leftCols(merged.from.cols()) = merged.to;
      Eigen::Index c = merged.from.cols();
      for (size_t i = 0; i < samples.size(); ++i)
      {
        if (paired[i])
        {
          from.col(c) = x.col(samples[i]);
          target.col(c) = to[i];
          weights.push_back(smoothing[r]);
          ++c;
        }
      }
      warp = similarity.withSpline(from, target, weights);
    }
  }

  Eigen::Matrix3Xf fitted = warp.apply(x);
  if (scan && options.snap)
  {
    fitted = snapOntoScan(head, region, scanSurface, facing, 0.02f * size, std::move(fitted), report);
  }

  Face out = head;
  out.mesh = TriangleMesh(std::move(fitted), head.mesh.triangles());
  out.morphTargets.clear();
  if (!head.morphTargets.empty())
  {
    report.notes.push_back("the head's morph targets are dropped (they were shaped for the default head)");
  }
  // The rig goes through the landmark warp, as the rig transfer's does: the closest-point rounds fit
  // the skin to the skin, and what they add bends the inside of the head (eyes, tails) unevenly.
  for (std::string& note : carryRig(head, byLandmarks, out))
  {
    report.notes.push_back(std::move(note));
  }
  const Eigen::Matrix3Xf& y = out.mesh.restPositions();
  // The figures: the landmarks' residuals and the face region's distance from the scan.
  float sum = 0.0f;
  for (size_t i = 0; i < pairs.names.size(); ++i)
  {
    const float e =
      (landmarkPosition(*head.landmarks.find(pairs.names[i]), y) - pairs.to.col(static_cast<Eigen::Index>(i))).norm();
    report.landmarks.push_back({pairs.names[i], e});
    sum += e * e;
    if (e >= report.landmarkMax)
    {
      report.landmarkMax = e;
      report.worstLandmark = pairs.names[i];
    }
  }
  report.landmarkRms = std::sqrt(sum / static_cast<float>(std::max<size_t>(1, pairs.names.size())));
  if (scan)
  {
    std::vector<int> faceVertices;
    for (size_t v = 0; v < region.size(); ++v)
    {
      if (region[v] > 0.5f)
      {
        faceVertices.push_back(static_cast<int>(v));
      }
    }
    std::vector<float> d(faceVertices.size(), 0.0f);
    tbb::parallel_for(size_t{0}, faceVertices.size(),
                      [&](size_t i) { d[i] = scanSurface.closest(y.col(faceVertices[i])).distance; });
    double squares = 0.0;
    for (const float e : d)
    {
      squares += static_cast<double>(e) * e;
    }
    if (!d.empty())
    {
      report.surfaceRms = static_cast<float>(std::sqrt(squares / static_cast<double>(d.size())));
      std::sort(d.begin(), d.end());
      report.surfaceP95 = d[std::min(d.size() - 1, static_cast<size_t>(0.95 * static_cast<double>(d.size())))];
    }
  }
  report.warp = warp;
  if (reportOut)
  {
    *reportOut = std::move(report);
  }
  return out;
}

} // namespace mien::model
