#include "model/transfer/LandmarkGuess.h"

#include "model/transfer/RigTransfer.h"
#include "model/transfer/SpaceWarp.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace mien::model
{

namespace
{

// The top of the head (highest vertex) and the nose tip (the vertex furthest forward) of the
// marked vertices, for the first placement.
std::pair<Eigen::Vector3f, Eigen::Vector3f> topAndFront(const Eigen::Matrix3Xf& x, const std::vector<char>& marked)
{
  Eigen::Vector3f top = Eigen::Vector3f::Constant(-3.4e38f), front = top;
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    if (!marked[static_cast<size_t>(v)])
    {
      continue;
    }
    top = x(1, v) > top.y() ? Eigen::Vector3f(x.col(v)) : top;
    front = x(2, v) > front.z() ? Eigen::Vector3f(x.col(v)) : front;
  }
  return {top, front};
}

} // namespace

LandmarkGuess guessLandmarks(const Face& reference, const Face& target)
{
  if (reference.landmarks.empty())
  {
    throw std::invalid_argument("the reference face has no landmarks to guess from");
  }
  const std::vector<int> referenceOuter = outerTriangles(reference), targetOuter = outerTriangles(target);
  if (targetOuter.empty() || referenceOuter.empty())
  {
    throw std::invalid_argument("the mesh has no outer skin to place landmarks on");
  }
  const Eigen::Matrix3Xf& rx = reference.mesh.restPositions();
  const Eigen::Matrix3Xf& tx = target.mesh.restPositions();
  std::vector<char> referenceMarked = verticesOf(reference.mesh, referenceOuter);
  // The reference's head, not its neck and shoulders (the default head's bust), is what a mesh of
  // a head or a face is matched to: its skin above the chin less half the chin-to-nose height.
  const Landmark* chin = reference.landmarks.find("menton");
  const Landmark* nose = reference.landmarks.find("nose_tip");
  if (chin != nullptr && nose != nullptr)
  {
    const Eigen::Vector3f c = landmarkPosition(*chin, rx), n = landmarkPosition(*nose, rx);
    const float floor = c.y() - 0.5f * (n.y() - c.y());
    for (Eigen::Index v = 0; v < rx.cols(); ++v)
    {
      if (rx(1, v) < floor)
      {
        referenceMarked[static_cast<size_t>(v)] = 0;
      }
    }
  }
  const SurfaceLocator surface = locatorOf(tx, target.mesh.triangles(), targetOuter);

  // First placement: the nose tips together, the heights from nose tip to top of head matched.
  auto [refTop, refFront] = topAndFront(rx, referenceMarked);
  if (nose != nullptr)
  {
    refFront = landmarkPosition(*nose, rx); // the reference's nose tip is known
  }
  const auto [top, front] = topAndFront(tx, verticesOf(target.mesh, targetOuter));
  const float s0 = std::max(1e-6f, top.y() - front.y()) / std::max(1e-6f, refTop.y() - refFront.y());
  Eigen::Matrix3Xf from(3, 2), to(3, 2);
  float scale = s0;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = front - s0 * refFront;

  // Rounds of closest points: each sample of the reference skin, placed, paired with the nearest
  // point of the mesh facing its way; the nearer 60% of the pairs give the next similarity.
  const std::vector<int> samples = spreadSample(rx, referenceMarked, 800);
  float rms = 0.0f;
  for (int round = 0; round < 20; ++round)
  {
    std::vector<std::pair<float, int>> pairs; // distance, sample index
    std::vector<Eigen::Vector3f> onMesh(samples.size());
    for (size_t i = 0; i < samples.size(); ++i)
    {
      const Eigen::Vector3f p = scale * (rotation * rx.col(samples[i])) + translation;
      const Eigen::Vector3f n = rotation * reference.mesh.restNormals().col(samples[i]);
      SurfacePoint q = surface.closestFacing(p, n, 0.3f);
      if (q.triangle < 0)
      {
        continue;
      }
      onMesh[i] = q.point;
      pairs.emplace_back(q.distance, static_cast<int>(i));
    }
    if (pairs.size() < 8)
    {
      break;
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.resize(std::max<size_t>(8, pairs.size() * 6 / 10));
    from.resize(3, static_cast<Eigen::Index>(pairs.size()));
    to.resize(3, static_cast<Eigen::Index>(pairs.size()));
    double squared = 0;
    for (size_t k = 0; k < pairs.size(); ++k)
    {
      from.col(static_cast<Eigen::Index>(k)) = rx.col(samples[static_cast<size_t>(pairs[k].second)]);
      to.col(static_cast<Eigen::Index>(k)) = onMesh[static_cast<size_t>(pairs[k].second)];
      squared += static_cast<double>(pairs[k].first) * pairs[k].first;
    }
    rms = static_cast<float>(std::sqrt(squared / static_cast<double>(pairs.size())));
    const SpaceWarp fit = SpaceWarp::similarity(from, to);
    scale = static_cast<float>(fit.similarityScale());
    // The similarity's parts, read back from where it sends the origin and the axes.
    translation = fit(Eigen::Vector3f::Zero());
    for (int a = 0; a < 3; ++a)
    {
      rotation.col(a) = (fit(Eigen::Vector3f::Unit(a)) - translation) / scale;
    }
  }

  LandmarkGuess guess;
  guess.fitRms = rms;
  guess.scale = scale;
  // An optional landmark with no surface near where it falls (the ears of a face mask, Waters'
  // face) is left out rather than put on the mesh's rim. On a coarse mesh two may fall on one
  // vertex; a landmark file holds each vertex once, so the later takes the next corner of its
  // triangle, or stays a point on the surface when all three are taken.
  Eigen::Vector3f low = Eigen::Vector3f::Constant(3.4e38f), high = -low;
  for (Eigen::Index v = 0; v < rx.cols(); ++v)
  {
    if (referenceMarked[static_cast<size_t>(v)])
    {
      low = low.cwiseMin(rx.col(v));
      high = high.cwiseMax(rx.col(v));
    }
  }
  const float reach = 0.08f * scale * (high - low).norm();
  std::vector<int> taken;
  for (const Landmark& l : reference.landmarks.list())
  {
    const Eigen::Vector3f p = scale * (rotation * landmarkPosition(l, rx)) + translation;
    // On a surface facing the way the reference's does there (the menton's faces down: the
    // nearest point of any kind may be the front of the neck).
    const Eigen::Vector3f n =
      l.vertex >= 0 ? Eigen::Vector3f(rotation * reference.mesh.restNormals().col(l.vertex)) : Eigen::Vector3f::Zero();
    SurfacePoint q = n.isZero() ? surface.closest(p) : surface.closestFacing(p, n, 0.5f);
    if (q.triangle < 0)
    {
      q = surface.closest(p);
    }
    const LandmarkDefinition* definition = findLandmarkDefinition(l.name);
    if (definition != nullptr && definition->optional && (q.point - p).norm() > reach)
    {
      guess.left.push_back(l.name + " (no surface near)");
      continue;
    }
    const auto tri = target.mesh.triangles().col(q.triangle);
    std::array<int, 3> corners{0, 1, 2};
    std::sort(corners.begin(), corners.end(), [&](int a, int b) { return q.barycentric[a] > q.barycentric[b]; });
    int vertex = -1;
    for (int c : corners)
    {
      if (std::find(taken.begin(), taken.end(), tri[c]) == taken.end())
      {
        vertex = tri[c];
        break;
      }
    }
    if (vertex >= 0)
    {
      taken.push_back(vertex);
      guess.landmarks.set({l.name, vertex, Eigen::Vector3f::Zero()});
    }
    else
    {
      guess.landmarks.set({l.name, -1, q.point});
    }
  }
  return guess;
}

} // namespace mien::model
