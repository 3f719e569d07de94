#include "model/transfer/RigTransfer.h"

#include "model/transfer/LidSweep.h"
#include "model/transfer/MouthInterior.h"

#include "model/base/Strings.h"
#include "model/mesh/MeshGraph.h"
#include "model/mesh/SurfaceLocator.h"
#include "model/transfer/TagTransfer.h"
#include "model/transfer/TargetParts.h"

#include <Eigen/LU>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace mien::model
{

RigTransferOptions transferOptionsFor(const LandmarkFile& file, RigTransferOptions options)
{
  options.partRanges = file.vertexRanges;
  options.openings = file.openings;
  return options;
}

std::vector<int> outerTriangles(const Face& face)
{
  std::vector<int> result;
  if (face.parts.empty())
  {
    result.resize(static_cast<size_t>(face.mesh.triangleCount()));
    std::iota(result.begin(), result.end(), 0);
    return result;
  }
  for (const MeshPart& part : face.parts)
  {
    if (!isInnerPartName(part.name))
    {
      result.insert(result.end(), part.triangles.begin(), part.triangles.end());
    }
  }
  std::sort(result.begin(), result.end());
  return result;
}

SurfaceLocator locatorOf(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles,
                         const std::vector<int>& ids)
{
  Eigen::Matrix3Xi subset(3, static_cast<Eigen::Index>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i)
  {
    subset.col(static_cast<Eigen::Index>(i)) = triangles.col(ids[i]);
  }
  return SurfaceLocator(positions, subset, ids);
}

std::vector<char> verticesOf(const TriangleMesh& mesh, const std::vector<int>& triangles)
{
  std::vector<char> on(static_cast<size_t>(mesh.vertexCount()), 0);
  for (const int t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      on[static_cast<size_t>(mesh.triangles()(k, t))] = 1;
    }
  }
  return on;
}

std::vector<int> spreadSample(const Eigen::Matrix3Xf& positions, const std::vector<char>& marked, int count)
{
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(3.4e38f), hi = Eigen::Vector3f::Constant(-3.4e38f);
  int total = 0;
  for (Eigen::Index v = 0; v < positions.cols(); ++v)
  {
    if (marked[static_cast<size_t>(v)])
    {
      lo = lo.cwiseMin(positions.col(v));
      hi = hi.cwiseMax(positions.col(v));
      ++total;
    }
  }
  std::vector<int> chosen;
  if (total == 0 || count <= 0)
  {
    return chosen;
  }
  // A surface of area ~ extent² holds about (extent / cell)² samples.
  const Eigen::Vector3f extent = (hi - lo).cwiseMax(1e-12f);
  float cell = std::sqrt((extent.x() * extent.y() + extent.y() * extent.z() + extent.x() * extent.z()) /
                         static_cast<float>(count));
  for (int attempt = 0; attempt < 6; ++attempt)
  {
    std::unordered_map<long long, int> cells;
    for (Eigen::Index v = 0; v < positions.cols(); ++v)
    {
      if (!marked[static_cast<size_t>(v)])
      {
        continue;
      }
      const Eigen::Vector3f g = (positions.col(v) - lo) / cell;
      const long long key =
        (static_cast<long long>(g.x()) * 4096 + static_cast<long long>(g.y())) * 4096 + static_cast<long long>(g.z());
      cells.emplace(key, static_cast<int>(v));
    }
    if (static_cast<int>(cells.size()) >= count / 2 || attempt == 5)
    {
      for (const auto& [key, v] : cells)
      {
        chosen.push_back(v);
      }
      break;
    }
    cell *= 0.7f;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

namespace
{

// The spread sample, made symmetric across x = 0 where the source is (the default head is): the
// vertices on the left and their mirror partners, so a symmetric target gets a symmetric warp.
std::vector<int> symmetricSample(const Face& source, const std::vector<int>& outer, int count)
{
  const Eigen::Matrix3Xf& x = source.mesh.restPositions();
  std::vector<char> marked = verticesOf(source.mesh, outer);
  std::vector<char> left = marked;
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    left[static_cast<size_t>(v)] = left[static_cast<size_t>(v)] && x(0, v) >= 0.0f;
  }
  const std::vector<int> half = spreadSample(x, left, count / 2);
  const SurfaceLocator surface = locatorOf(x, source.mesh.triangles(), outer);
  const float size = (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
  std::vector<int> chosen;
  for (const int v : half)
  {
    const Eigen::Vector3f mirrored(-x(0, v), x(1, v), x(2, v));
    const SurfacePoint q = surface.closest(mirrored, 1e-4f * size);
    if (q.triangle < 0)
    {
      return spreadSample(x, marked, count); // not symmetric
    }
    int corner = 0;
    q.barycentric.maxCoeff(&corner);
    const int partner = source.mesh.triangles()(corner, q.triangle);
    if ((x.col(partner) - mirrored).norm() > 1e-4f * size)
    {
      return spreadSample(x, marked, count);
    }
    chosen.push_back(v);
    if (partner != v)
    {
      chosen.push_back(partner);
    }
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

} // namespace

Eigen::Vector3f carriedNormal(const SpaceWarp& warp, const Eigen::Vector3f& p, const Eigen::Vector3f& n)
{
  const Eigen::Matrix3f j = warp.jacobian(p);
  const Eigen::Vector3f m = j.inverse().transpose() * n;
  const float length = m.norm();
  return length > 0 && std::isfinite(length) ? Eigen::Vector3f(m / length) : n;
}

namespace
{

struct Warps
{
  SpaceWarp landmarks; // through the landmarks alone: smooth inside the head, symmetric as they are
  SpaceWarp surface;   // refined by the closest-point rounds: the skin onto the target's skin
};

Warps fitSplines(const Face& source, const std::vector<int>& sourceOuter, const LandmarkPairs& pairs,
                 const SpaceWarp& similarity, const Face& target, const SurfaceLocator& targetSurface,
                 const RigTransferOptions& options, RigTransferReport& report);

} // namespace

LandmarkPairs mergeCoincidentLandmarks(const LandmarkPairs& pairs)
{
  LandmarkPairs merged;
  {
    const float span = (pairs.from.rowwise().maxCoeff() - pairs.from.rowwise().minCoeff()).norm();
    std::vector<Eigen::Vector3f> from, to;
    std::vector<int> count;
    for (Eigen::Index i = 0; i < pairs.from.cols(); ++i)
    {
      size_t j = 0;
      while (j < from.size() && (from[j] - pairs.from.col(i)).norm() > 1e-4f * span)
      {
        ++j;
      }
      if (j == from.size())
      {
        from.push_back(pairs.from.col(i));
        to.push_back(pairs.to.col(i));
        count.push_back(1);
        merged.names.push_back(pairs.names[static_cast<size_t>(i)]);
      }
      else
      {
        to[j] = (to[j] * static_cast<float>(count[j]) + pairs.to.col(i)) / static_cast<float>(count[j] + 1);
        ++count[j];
      }
    }
    merged.from.resize(3, static_cast<Eigen::Index>(from.size()));
    merged.to.resize(3, static_cast<Eigen::Index>(to.size()));
    for (size_t j = 0; j < from.size(); ++j)
    {
      merged.from.col(static_cast<Eigen::Index>(j)) = from[j];
      merged.to.col(static_cast<Eigen::Index>(j)) = to[j];
    }
  }
  return merged;
}

namespace
{

// The warp: similarity and spline through the landmarks, then closest-point rounds.
Warps fitWarp(const Face& source, const std::vector<int>& sourceOuter, const LandmarkPairs& pairs, const Face& target,
              const SurfaceLocator& targetSurface, const RigTransferOptions& options, RigTransferReport& report)
{
  const SpaceWarp similarity = SpaceWarp::similarity(pairs.from, pairs.to);
  return fitSplines(source, sourceOuter, mergeCoincidentLandmarks(pairs), similarity, target, targetSurface, options,
                    report);
}

Warps fitSplines(const Face& source, const std::vector<int>& sourceOuter, const LandmarkPairs& pairs,
                 const SpaceWarp& similarity, const Face& target, const SurfaceLocator& targetSurface,
                 const RigTransferOptions& options, RigTransferReport& report)
{
  const SpaceWarp byLandmarks =
    similarity.withSpline(pairs.from, pairs.to, std::vector<float>(static_cast<size_t>(pairs.from.cols()), 0.0f));
  SpaceWarp warp = byLandmarks;
  const Eigen::Vector3f lo = pairs.to.rowwise().minCoeff(), hi = pairs.to.rowwise().maxCoeff();
  const float size = (hi - lo).norm();
  const Eigen::Matrix3Xf& x = source.mesh.restPositions();
  const Eigen::Matrix3Xf& normals = source.mesh.restNormals();
  const std::vector<int> samples = symmetricSample(source, sourceOuter, options.samples);
  const Eigen::Matrix3Xf& targetX = target.mesh.restPositions();
  // Stiff to supple: the samples' smoothing falls and so does the distance they may pair over.
  static constexpr float smoothing[] = {3e-2f, 1e-2f, 3e-3f, 1e-3f, 5e-4f, 3e-4f};
  static constexpr float reach[] = {0.08f, 0.06f, 0.045f, 0.035f, 0.03f, 0.025f};
  for (int round = 0; round < options.refinementRounds; ++round)
  {
    const int r = std::min(round, 5);
    std::vector<Eigen::Vector3f> to(samples.size());
    std::vector<char> paired(samples.size(), 0);
    tbb::parallel_for(size_t{0}, samples.size(), [&](size_t i) {
      const Eigen::Vector3f p = x.col(samples[i]);
      const Eigen::Vector3f w = warp(p);
      const SurfacePoint q = targetSurface.closest(w, reach[r] * size);
      if (q.triangle < 0)
      {
        return;
      }
      const Eigen::Vector3f n = carriedNormal(warp, p, normals.col(samples[i]));
      if (n.dot(target.mesh.triangleCross(targetX, q.triangle).normalized()) < 0.5f)
      {
        return;
      }
      to[i] = q.point;
      paired[i] = 1;
    });
    const int count = static_cast<int>(std::count(paired.begin(), paired.end(), 1));
    const Eigen::Index landmarks = pairs.from.cols();
    Eigen::Matrix3Xf from(3, landmarks + count), into(3, landmarks + count);
    std::vector<float> weights(static_cast<size_t>(landmarks + count), 0.0f);
    from.leftCols(landmarks) = pairs.from;
    into.leftCols(landmarks) = pairs.to;
    Eigen::Index k = landmarks;
    float squared = 0.0f;
    for (size_t i = 0; i < samples.size(); ++i)
    {
      if (paired[i])
      {
        from.col(k) = x.col(samples[i]);
        into.col(k) = to[i];
        weights[static_cast<size_t>(k)] = smoothing[r];
        squared += (warp(x.col(samples[i])) - to[i]).squaredNorm();
        ++k;
      }
    }
    report.surfacePairs = count;
    report.surfaceRms = count > 0 ? std::sqrt(squared / static_cast<float>(count)) : 0.0f;
    if (count == 0)
    {
      break;
    }
    // Landmarks drawn from the same surface as the samples must not be duplicated as centres.
    warp = similarity.withSpline(from, into, weights);
  }
  // The fit as it ended: the samples' distance to the target's surface under the final warp.
  float squared = 0.0f;
  int count = 0;
  for (const int v : samples)
  {
    const SurfacePoint q = targetSurface.closest(warp(x.col(v)), reach[std::min(options.refinementRounds, 5)] * size);
    if (q.triangle >= 0)
    {
      squared += q.distance * q.distance;
      ++count;
    }
  }
  report.surfacePairs = count;
  report.surfaceRms = count > 0 ? std::sqrt(squared / static_cast<float>(count)) : 0.0f;
  return {byLandmarks, warp};
}

} // namespace

bool isInnerPartName(const std::string& name)
{
  const std::string n = toLower(name);
  return containsAny(n,
                     {"teeth", "tooth", "gum", "tongue", "eye", "iris", "sclera", "pupil", "cornea", "lash", "socket",
                      "lacrimal", "tear", "occlusion", "mouth", "caruncle", "conjunctiva", "hair", "brow"});
}

bool isMouthPartName(const std::string& name)
{
  const std::string n = toLower(name);
  return containsAny(n, {"teeth", "tooth", "gum", "tongue", "mouth"}) && !containsAny(n, {"eye"});
}

std::vector<std::string> carryRig(const Face& source, const SpaceWarp& warp, Face& out)
{
  std::vector<std::string> notes;
  out.rig = source.rig;
  Rig& rig = out.rig;
  // The wrinkles keep their vertices (the conform keeps the topology; the rig transfer reads them
  // onto the target's skin afterwards) and their depths grow with the head (ICT's is in cm).
  const float scale = static_cast<float>(warp.similarityScale());
  for (Wrinkle& w : rig.wrinkles)
  {
    for (float& d : w.depths)
    {
      d *= scale;
    }
  }
  const std::vector<int> sourceOuter = outerTriangles(source);
  const SurfaceLocator sourceSurface = locatorOf(source.mesh.restPositions(), source.mesh.triangles(), sourceOuter);
  const SurfaceLocator targetSurface = locatorOf(out.mesh.restPositions(), out.mesh.triangles(), outerTriangles(out));
  // The source's size: its landmarks' extent (its mesh's without them).
  Eigen::Matrix3Xf marks(3, source.landmarks.size());
  for (int i = 0; i < source.landmarks.size(); ++i)
  {
    marks.col(i) = landmarkPosition(source.landmarks.list()[static_cast<size_t>(i)], source.mesh.restPositions());
  }
  const Eigen::Matrix3Xf& extentOf = marks.cols() >= 2 ? marks : source.mesh.restPositions();
  const float sourceSize = (extentOf.rowwise().maxCoeff() - extentOf.rowwise().minCoeff()).norm();

  // Muscles. A linear muscle's head on the source skin lands on the target's skin.
  for (Muscle& m : rig.muscles)
  {
    if (m.kind == MuscleKind::Linear)
    {
      const float s = 0.5f * (warp.localScale(m.head) + warp.localScale(m.tail));
      // The head keeps its place relative to the skin: its foot on the source skin goes onto the
      // target's skin, and the head stays as far off it (warped) as it was.
      const SurfacePoint foot = sourceSurface.closest(m.head);
      Eigen::Vector3f head = warp(m.head);
      if (foot.triangle >= 0 && foot.distance <= 0.05f * sourceSize)
      {
        const Eigen::Vector3f footOnTarget = warp(foot.point);
        head = targetSurface.closest(footOnTarget).point + (head - footOnTarget);
      }
      // The fall-off scales with the local size, but never reaches farther past the muscle than
      // on the source: where the warp shortens the muscle more than it shrinks the space round it
      // (the default head's frontalis on ICT's lower forehead), Waters' radial term, which falls
      // with d / length, would otherwise pull the upper lid up with the brow (ICT conformed,
      // Surprise: the lid drawn up into a peak, 155 pairs of its lining through the skin).
      const float sourceLength = (m.head - m.tail).norm();
      m.tail = warp(m.tail);
      m.head = head;
      const float length = (m.head - m.tail).norm();
      const float falloffScale = sourceLength > 0.0f && length > 0.0f ? std::min(s, length / sourceLength) : s;
      m.falloffStart *= falloffScale;
      m.falloffEnd *= falloffScale;
    }
    else if (m.kind == MuscleKind::Sphincter)
    {
      SphincterShape& e = m.sphincter;
      const auto frame = muscleFrame(e.axis, e.normal);
      const Eigen::Matrix3f j = warp.jacobian(e.centre);
      if (frame)
      {
        e.semiAxisX *= (j * frame->u).norm();
        e.semiAxisY *= (j * frame->v).norm();
        e.axis = (j * frame->u).normalized();
      }
      e.normal = carriedNormal(warp, e.centre, e.normal.normalized());
      e.depth *= warp.localScale(e.centre);
      e.centre = warp(e.centre);
    }
    else
    {
      SheetShape& sh = m.sheet;
      const auto frame = muscleFrame(sh.fibre, sh.normal);
      const Eigen::Matrix3f j = warp.jacobian(sh.origin);
      if (frame)
      {
        const float along = (j * frame->u).norm(), across = (j * frame->v).norm();
        sh.length *= along;
        sh.falloffAlong *= along;
        sh.width *= across;
        sh.falloffAcross *= across;
        sh.fibre = (j * frame->u).normalized();
      }
      sh.normal = carriedNormal(warp, sh.origin, sh.normal.normalized());
      sh.depth *= warp.localScale(sh.origin);
      sh.origin = warp(sh.origin);
    }
    if (const auto fault = shapeFault(m))
    {
      notes.push_back("muscle " + m.name + ": its carried shape is unusable (" + fault->field + ": " + fault->expected +
                      "); it keeps the source's");
      m = *std::find_if(source.rig.muscles.begin(), source.rig.muscles.end(),
                        [&](const Muscle& s) { return s.name == m.name; });
    }
  }
  // Pivots and axes.
  rig.jaw.axis = warp.direction(source.rig.jaw.pivot, source.rig.jaw.axis);
  rig.leftEyelid.axis = warp.direction(source.rig.leftEyelid.pivot, source.rig.leftEyelid.axis);
  rig.rightEyelid.axis = warp.direction(source.rig.rightEyelid.pivot, source.rig.rightEyelid.axis);
  for (const Pivot p : allPivots)
  {
    if (isPoint(p))
    {
      rig.pivot(p) = warp(source.rig.pivot(p));
    }
  }
  // The neck's fade: its two heights, warped where they cross the neck (below the pivot's
  // column). On a mesh without a neck they fall below it, and the whole mesh turns rigidly.
  if (source.rig.neckFade)
  {
    const Eigen::Vector3f& n = source.rig.neckPivot;
    const float top = warp(Eigen::Vector3f(n.x(), source.rig.neckFade->top, n.z())).y();
    const float bottom = warp(Eigen::Vector3f(n.x(), source.rig.neckFade->bottom, n.z())).y();
    rig.neckFade = top > bottom ? std::optional<NeckFade>(NeckFade{top, bottom}) : std::nullopt;
  }

  // Eyeballs: the source's, carried rigidly (turned and scaled as the warp is about the eye's centre).
  const auto carryEye = [&](const TriangleMesh& eye, const Eigen::Vector3f& centre) {
    if (eye.empty())
    {
      return eye;
    }
    const Eigen::Matrix3f j = warp.jacobian(centre);
    const Eigen::JacobiSVD<Eigen::Matrix3f> svd(j, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3f rotation = svd.matrixU() * svd.matrixV().transpose();
    if (rotation.determinant() < 0)
    {
      rotation = -rotation;
    }
    const float s = warp.localScale(centre);
    const Eigen::Vector3f c = warp(centre);
    Eigen::Matrix3Xf x = eye.restPositions();
    for (Eigen::Index v = 0; v < x.cols(); ++v)
    {
      x.col(v) = c + s * (rotation * (x.col(v) - centre));
    }
    return TriangleMesh(std::move(x), eye.triangles());
  };
  out.leftEye = carryEye(source.leftEye, source.rig.leftEyeCentre);
  out.rightEye = carryEye(source.rightEye, source.rig.rightEyeCentre);

  return notes;
}

Face transferRig(const Face& source, const Face& targetAsGiven, const Landmarks& targetLandmarks,
                 const RigTransferOptions& options, RigTransferReport* reportOut)
{
  Face target = targetAsGiven;
  std::vector<std::string> partNotes = cutOpenings(target, options.openings);
  for (std::string& note : carvePartRanges(target, options.partRanges))
  {
    partNotes.push_back(std::move(note));
  }
  if (const auto fault = wrinkleFault(source.rig, source.mesh.vertexCount()))
  {
    throw std::invalid_argument("the source face's " + *fault);
  }
  if (const auto fault = landmarkFault(source.landmarks, source.mesh, "the source face's landmarks"))
  {
    throw std::invalid_argument(*fault);
  }
  if (const auto fault = landmarkFault(targetLandmarks, target.mesh, "the target's landmarks"))
  {
    throw std::invalid_argument(*fault);
  }
  RigTransferReport report;
  report.notes = std::move(partNotes);
  const LandmarkPairs pairs =
    pairLandmarks(source.landmarks, source.mesh.restPositions(), targetLandmarks, target.mesh.restPositions());
  report.landmarkPairs = static_cast<int>(pairs.names.size());
  const std::vector<int> sourceOuter = outerTriangles(source);
  const std::vector<int> targetOuter = outerTriangles(target);
  if (targetOuter.empty() || sourceOuter.empty())
  {
    throw std::invalid_argument("the target has no outer skin to fit to (every part is an inner part)");
  }
  const SurfaceLocator targetSurface = locatorOf(target.mesh.restPositions(), target.mesh.triangles(), targetOuter);
  const Warps warps = fitWarp(source, sourceOuter, pairs, target, targetSurface, options, report);
  // The rig's points go through the landmark warp: the closest-point rounds fit the skin to the
  // skin, and what they add bends the inside of the head (muscle tails, pivots) unevenly.
  const SpaceWarp& warp = warps.landmarks;
  report.scale = static_cast<float>(warp.similarityScale());
  for (Eigen::Index i = 0; i < pairs.from.cols(); ++i)
  {
    const float e = (warp(pairs.from.col(i)) - pairs.to.col(i)).norm();
    report.landmarkRms += e * e;
    if (e >= report.landmarkMax)
    {
      report.landmarkMax = e;
      report.worstLandmark = pairs.names[static_cast<size_t>(i)];
    }
  }
  report.landmarkRms = std::sqrt(report.landmarkRms / static_cast<float>(std::max<Eigen::Index>(1, pairs.from.cols())));

  Face out = target;
  out.landmarks = targetLandmarks;
  // Eye shells, tear film and lash cards are drawn transparent or alpha-textured where they come
  // from; drawn opaque they turn the eyes into dark holes, so the rigged face hides them.
  for (MeshPart& part : out.parts)
  {
    const std::string name = toLower(part.name);
    if (containsAny(name, {"occlusion", "blend", "lacrimal", "tear", "lash"}))
    {
      part.hidden = true;
      report.notes.push_back("part " + part.name + " is hidden (drawn opaque it would hide the eye; " +
                             "`mien render --show-part` or the Display dock shows it)");
    }
  }
  for (std::string& note : carryRig(source, warp, out))
  {
    report.notes.push_back(std::move(note));
  }
  out.rig.wrinkles.clear(); // drawn on the source's vertices: read onto the target's with the tags, below
  // The target's own eyeballs, where it has them, turn with the gaze instead of Mien's.
  const float eyeReach = 0.5f * (out.rig.leftEyeCentre - out.rig.rightEyeCentre).norm();
  for (std::string& note : adoptEyeballParts(out, eyeReach))
  {
    report.notes.push_back(std::move(note));
  }
  const Rig& rig = out.rig;
  const float targetSize = (pairs.to.rowwise().maxCoeff() - pairs.to.rowwise().minCoeff()).norm();

  // Tags: each target vertex of the outer skin reads the warped source skin where it lands.
  const Eigen::Vector3f up =
    warp.direction(source.landmarks.find("nose_tip")
                     ? landmarkPosition(*source.landmarks.find("nose_tip"), source.mesh.restPositions())
                     : Eigen::Vector3f::Zero(),
                   Eigen::Vector3f::UnitY());
  CarriedSkin carried = carryTags(source, warps.surface.apply(source.mesh.restPositions()), target, targetLandmarks,
                                  {up, targetSize, rig.jaw.tag, report.scale}, report.notes);
  out.tags = std::move(carried.tags);
  out.rig.wrinkles = std::move(carried.wrinkles);
  // The skin ahead of the lids pushed along where they would turn into it (the eyes' corners),
  // for the turn that closes the source's eyes (LidSweep.h).
  const std::vector<char> skin = verticesOf(out.mesh, outerTriangles(out));
  for (const auto& [hinge, side] : {std::pair{&out.rig.leftEyelid, "left"}, std::pair{&out.rig.rightEyelid, "right"}})
  {
    const Landmark* upper = source.landmarks.find(std::string(side) + "_upper_lid");
    const Landmark* lower = source.landmarks.find(std::string(side) + "_lower_lid");
    const TagRotation& sourceHinge = side == std::string("left") ? source.rig.leftEyelid : source.rig.rightEyelid;
    if (upper == nullptr || lower == nullptr)
    {
      continue;
    }
    const float closing = closingDegrees(sourceHinge, landmarkPosition(*upper, source.mesh.restPositions()),
                                         landmarkPosition(*lower, source.mesh.restPositions()));
    if (const int lowered = pushSkinAheadOfLid(out, *hinge, closing, skin); lowered > 0)
    {
      report.notes.push_back("tags: " + std::to_string(lowered) + " weights of " + hinge->tag +
                             " raised or added: the skin ahead of the lid pushed along where the lid, closing, "
                             "would pass through it");
    }
  }
  if (const int gained = carryLidsIntoEyeSockets(out); gained > 0)
  {
    report.notes.push_back("tags: the lids reach " + std::to_string(gained) +
                           " vertices into the eye sockets, so that the sockets' rims turn with them");
  }
  // A face mask's opened mouth shows the background through it: asked to, the source's mouth goes
  // in behind the lips where the target has none (MouthInterior.h), after the tags, which it adds to.
  if (options.carryMouth)
  {
    for (std::string& note : carryMouthInterior(source, warp, out))
    {
      report.notes.push_back(std::move(note));
    }
  }
  else if (!hasMouthInterior(out) && hasMouthInterior(source))
  {
    report.notes.push_back("mouth: the target has no mouth parts, so an open mouth shows what is behind it "
                           "(`mien rig --mouth` carries the source's teeth, gums, tongue and lining in)");
  }
  report.warp = warps.surface;
  if (reportOut)
  {
    *reportOut = std::move(report);
  }
  return out;
}

} // namespace mien::model
