// The skin's finer tones (see SkinTone.h).
#include "model/generator/SkinTone.h"

#include "model/mesh/MeshGraph.h"

#include <algorithm>
#include <cmath>

namespace mien::model::detail
{

Eigen::Vector3f toneSkin(const HeadBuilder& h, const Eigen::Vector3f& u, const Eigen::Vector3f& c)
{
  if (u.z() <= 0)
  {
    return c;
  }
  const HeadParameters& p = h.p_;
  const float ax = std::fabs(u.x());
  const float y = u.y();
  const float front = smoothstep(0.0f, 40.0f, u.z());
  Eigen::Vector3f out = c;
  const auto tint = [&](const Eigen::Vector3f& factor, float weight) {
    out =
      out.cwiseProduct(Eigen::Vector3f::Ones() + (factor - Eigen::Vector3f::Ones()) * std::clamp(weight, 0.0f, 1.0f));
  };
  // Round the eyes: the thin skin under them darker and a little blue-violet (the vessels under
  // it), the upper lids and the inner corners pinker.
  const float under = gauss(ax - h.eyeX_, 13.0f * p.eyeSize, y + 9.0f * p.eyeSize, 5.0f * p.eyeSize);
  tint(Eigen::Vector3f(0.88f, 0.84f, 0.90f), 0.9f * under * front);
  const float lid = gauss(ax - h.eyeX_, 11.0f * p.eyeSize, y - 6.0f * p.eyeSize, 3.5f * p.eyeSize);
  tint(Eigen::Vector3f(0.97f, 0.92f, 0.92f), 0.7f * lid * front);
  const float inner = gauss(ax - (h.eyeX_ - h.eyeHalfWidth_ - 2.0f), 4.0f, y + 1.0f, 4.0f);
  tint(Eigen::Vector3f(0.98f, 0.90f, 0.90f), 0.6f * inner * front);
  // The nose tip a touch warmer than the flush round it.
  const float L = p.noseLength;
  const float W = p.noseWidth;
  const float tipY = -38.0f * L;
  const float baseY = -50.0f * L;
  tint(Eigen::Vector3f(1.0f, 0.93f, 0.92f), 0.7f * gauss(u.x(), 7.0f * W, y - tipY, 6.0f));
  // The nostrils: dark inside the hollows of the nose's underside (HeadShape's), with an edge
  // that is soft but there; a little red, as a lit nostril's rim is. Nothing below the nose's base,
  // so the upper lip stays clean.
  const float nostril = std::hypot((ax - 6.5f * W) / (2.6f * W), (y - (baseY + 3.0f)) / 2.0f);
  const float inside = smoothstep(1.15f, 0.55f, nostril) * smoothstep(baseY - 0.5f, baseY + 1.5f, y);
  out = out + (Eigen::Vector3f(0.30f, 0.13f, 0.11f) - out) * (0.7f * inside);
  // Beard shadow: the jaw's and chin's colour a little bluer still, and the shaved skin beside
  // the mouth corners, never the upper lip's middle.
  const float chin =
    smoothstep(h.mouthY_ - 10.0f, h.mouthY_ - 26.0f, y) * smoothstep(h.chinY_ - 22.0f, h.chinY_ - 2.0f, y);
  const float sides = smoothstep(h.mouthHalfWidth_ - 2.0f, h.mouthHalfWidth_ + 10.0f, ax) *
                      smoothstep(h.mouthY_ + 14.0f, h.mouthY_ + 2.0f, y) * smoothstep(52.0f, 40.0f, ax);
  tint(Eigen::Vector3f(0.97f, 0.97f, 1.02f), beardShadow(p.masculinity) * std::max(chin, sides) * front);
  return out.cwiseMax(0.0f).cwiseMin(1.0f);
}

std::vector<float> restCavity(const TriangleMesh& mesh, float radius)
{
  const int n = mesh.vertexCount();
  std::vector<float> cavity(static_cast<size_t>(n), 0.0f);
  if (n == 0)
  {
    return cavity;
  }
  const Eigen::Matrix3Xf& p = mesh.restPositions();
  const Eigen::Matrix3Xf& normals = mesh.restNormals();
  const std::vector<std::vector<int>> neighbours = vertexNeighbours(mesh);
  // The umbrella operator: the neighbours' mean less the vertex, along its normal, over the mean
  // squared edge length, is (about) a quarter of the surface's Laplacian there: 4 L.n / h^2 is
  // twice the mean curvature (for a hollow, positive with outward normals).
  double edgeSum = 0;
  long edges = 0;
  for (int v = 0; v < n; ++v)
  {
    const auto& around = neighbours[static_cast<size_t>(v)];
    if (around.empty())
    {
      continue;
    }
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    float h2 = 0;
    for (int w : around)
    {
      mean += p.col(w);
      h2 += (p.col(w) - p.col(v)).squaredNorm();
      edgeSum += std::sqrt((p.col(w) - p.col(v)).squaredNorm());
    }
    edges += static_cast<long>(around.size());
    const float count = static_cast<float>(around.size());
    mean /= count;
    h2 /= count;
    if (h2 > 0 && std::isfinite(h2))
    {
      const float value = 4.0f * (mean - p.col(v)).dot(normals.col(v)) / h2;
      cavity[static_cast<size_t>(v)] = std::isfinite(value) ? value : 0.0f;
    }
  }
  // Averaged over about `radius`: a few passes of neighbour averaging (each spreads by about an
  // edge), as many as the mesh's density needs; a fine mesh's one-ring sees pores, not folds.
  const double h = edges > 0 ? edgeSum / static_cast<double>(edges) : 1.0;
  const int passes = std::clamp(static_cast<int>(std::lround(2.0 * (radius / h) * (radius / h))), 1, 40);
  std::vector<float> next(cavity.size());
  for (int pass = 0; pass < passes; ++pass)
  {
    for (int v = 0; v < n; ++v)
    {
      const auto& around = neighbours[static_cast<size_t>(v)];
      float sum = cavity[static_cast<size_t>(v)];
      for (int w : around)
      {
        sum += cavity[static_cast<size_t>(w)];
      }
      next[static_cast<size_t>(v)] = sum / static_cast<float>(around.size() + 1);
    }
    cavity.swap(next);
  }
  // Skin that faces down (the nose's underside, where it meets the lip; under the chin) is in
  // the key light's shade already: darkened twice, the fold under the nose reads as a moustache.
  // Hollows there count less (the face's up is +y, as the cameras have it).
  for (int v = 0; v < n; ++v)
  {
    float& c = cavity[static_cast<size_t>(v)];
    if (c > 0)
    {
      const float t = std::clamp((normals(1, v) + 0.35f) / 0.45f, 0.0f, 1.0f);
      c *= 0.15f + 0.85f * t * t * (3.0f - 2.0f * t);
    }
  }
  return cavity;
}

void shadeFolds(const HeadBuilder& h, Face& face)
{
  if (face.skinColours.cols() != face.mesh.vertexCount())
  {
    return;
  }
  const float k = h.p_.size;
  const std::vector<float> cavity = restCavity(face.mesh, 1.5f * k);
  const float baseY = -50.0f * h.p_.noseLength;
  const float borderY = h.mouthY_ + 8.0f;
  for (int v = 0; v < face.mesh.vertexCount(); ++v)
  {
    const Eigen::Vector3f u = face.mesh.restPositions().col(v) / k;
    // Hollows from about a 2.5 mm radius to tighter ones darken, up to the full shade; the
    // head's own convexity (about 1/80 mm) and broad dips change nothing.
    float hollow = std::clamp((cavity[static_cast<size_t>(v)] * k - 0.08f) * 5.0f, 0.0f, 1.0f);
    // The upper lip's skin between the nose's base and the lip's border.
    const float lipZone = smoothstep(borderY - 1.0f, borderY + 2.0f, u.y()) *
                          smoothstep(baseY + 1.5f, baseY - 1.0f, u.y()) * smoothstep(24.0f, 16.0f, std::fabs(u.x())) *
                          (u.z() > 0 ? 1.0f : 0.0f);
    hollow *= 1.0f - 0.8f * lipZone;
    constexpr float maxShade = 0.35f;
    const float keep = 1.0f - maxShade * hollow * (2.0f - hollow);
    // Warm in the fold: blue and green lose more than red.
    face.skinColours.col(v) = face.skinColours.col(v).cwiseProduct(
      Eigen::Vector3f(keep, keep * (1.0f - 0.06f * hollow), keep * (1.0f - 0.10f * hollow)));
  }
}

} // namespace mien::model::detail
