#include "model/transfer/LidSweep.h"

#include "model/mesh/MeshGraph.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <unordered_map>

namespace mien::model
{

namespace
{

// Raises within this are left out (LidSweep.h).
constexpr float tolerance = 0.01f;

struct Polar
{
  int vertex;
  float along;  // along the axis from the pivot
  float radius; // from the axis
  float angle;  // about the axis, in the turn's direction
};

} // namespace

float closingDegrees(const TagRotation& hinge, const Eigen::Vector3f& upper, const Eigen::Vector3f& lower)
{
  const Eigen::Vector3f u = hinge.axis.normalized();
  const Eigen::Vector3f a = (upper - hinge.pivot) - (upper - hinge.pivot).dot(u) * u;
  const Eigen::Vector3f b = (lower - hinge.pivot) - (lower - hinge.pivot).dot(u) * u;
  return std::atan2(a.cross(b).dot(u), a.dot(b)) * 180.0f / std::numbers::pi_v<float>;
}

int pushSkinAheadOfLid(Face& face, const TagRotation& hinge, float largestDegrees,
                       const std::vector<char>& skinVertices)
{
  Tag* tag = face.tags.find(hinge.tag);
  if (tag == nullptr || hinge.axis.squaredNorm() == 0.0f || !(largestDegrees > 0.0f))
  {
    return 0;
  }
  const Eigen::Vector3f u = hinge.axis.normalized();
  // Two directions across the axis: angles are measured from e1 towards e2, which is the way a
  // positive turn goes (d p/dφ = u × (p − c)).
  const Eigen::Vector3f e1 = u.unitOrthogonal();
  const Eigen::Vector3f e2 = u.cross(e1);
  const Eigen::Matrix3Xf& x = face.mesh.restPositions();
  const auto polar = [&](int v) {
    const Eigen::Vector3f q = x.col(v) - hinge.pivot;
    const float along = q.dot(u);
    const Eigen::Vector3f across = q - along * u;
    return Polar{v, along, across.norm(), std::atan2(across.dot(e2), across.dot(e1))};
  };

  // The lid's vertices, and how far out they reach.
  std::unordered_map<int, float> weight; // the tag's, by vertex; what it gains is added here
  float reach = 0.0f;
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    weight[tag->vertices[i]] = tag->weights[i];
    if (tag->weights[i] > 0.0f)
    {
      const Polar p = polar(tag->vertices[i]);
      reach = std::max(reach, p.radius + std::fabs(p.along));
    }
  }
  if (reach == 0.0f)
  {
    return 0;
  }
  // The skin near the lid that it could turn into (the lid's own among it: its weights fall off
  // towards its edge, so its outer vertices are skin ahead of the inner ones).
  std::vector<Polar> skin;
  for (int v = 0; v < x.cols(); ++v)
  {
    if (skinVertices[static_cast<size_t>(v)] != 0 && (x.col(v) - hinge.pivot).norm() <= 1.2f * reach)
    {
      skin.push_back(polar(v));
    }
  }
  const auto weightOf = [&](int v) {
    const auto it = weight.find(v);
    return it == weight.end() ? 0.0f : it->second;
  };
  const float largest = largestDegrees * std::numbers::pi_v<float> / 180.0f;
  const float twoPi = 2.0f * std::numbers::pi_v<float>;
  // For each skin vertex, the skin vertices ahead of it on about its circle (within a band across
  // it of 8% of its distance from the axis, which at a mesh's spacing round an eye holds the
  // vertices the circle passes between), with the angle to each.
  struct Ahead
  {
    int vertex;
    float angle;
  };
  std::vector<std::vector<Ahead>> ahead(skin.size());
  for (size_t i = 0; i < skin.size(); ++i)
  {
    const Polar& p = skin[i];
    const float band = 0.08f * p.radius;
    for (const Polar& q : skin)
    {
      if (q.vertex == p.vertex || std::fabs(q.along - p.along) > band || std::fabs(q.radius - p.radius) > 2.0f * band)
      {
        continue;
      }
      float delta = q.angle - p.angle;
      delta -= twoPi * std::floor(delta / twoPi); // in [0, 2π)
      if (delta > 0.0f && delta < 1.5f * largest)
      {
        ahead[i].push_back({q.vertex, delta});
      }
    }
  }
  // The skin ahead of a turning vertex is pushed along by it (it turns too, enough to stay ahead
  // at the turn `turn`), as the lids bunch where they meet, until nothing changes; the lid keeps
  // its reach, so it still covers the eye.
  std::unordered_map<int, char> raised;
  const auto pushAlong = [&](float turn) {
    for (int round = 0; round < 100; ++round)
    {
      bool any = false;
      for (size_t i = 0; i < skin.size(); ++i)
      {
        const float w = weightOf(skin[i].vertex);
        if (w <= 0.0f)
        {
          continue;
        }
        for (const Ahead& a : ahead[i])
        {
          const float need = w - a.angle / turn;
          if (need > weightOf(a.vertex) + tolerance)
          {
            weight[a.vertex] = std::min(1.0f, need);
            raised[a.vertex] = 1;
            any = true;
          }
        }
      }
      if (!any)
      {
        break;
      }
    }
  };
  const std::unordered_map<int, float> carried = weight;
  pushAlong(largest);
  // Lids found in the way at B are swept again from the carried weights for a turn 5% past it.
  // Pushed just to B's need, a vertex ends where the vertex pushing it lands
  // ((w_v − w_u) · B = Δ): the lids touch along their seam and the check counts each touching
  // pair as a crossing (ICT's Blink: 237 pairs so, 5 with the 5%, 11 with 2%; MediaPipe's
  // 18 → 0). Lids that are nowhere in the way, as a face's own carried onto itself, are left as
  // they were.
  if (!raised.empty())
  {
    weight = carried;
    raised.clear();
    pushAlong(1.05f * largest);
  }
  // What was pushed spreads to the skin round it, falling off over an eighth of the eye's size (over a quarter: half the crossings at ICT's
  // Blink, but the lower lid, pushed that widely, uncovered two eyeball vertices at each corner),
  // so that a pushed vertex does not shear from its neighbours beyond the lid's circles (which
  // would cross them instead). Only raised, so the lid still covers the eye.
  if (!raised.empty())
  {
    const std::vector<std::vector<int>> neighbours = vertexNeighbours(face.mesh);
    float eye = 0.0f;
    for (const Polar& p : skin)
    {
      eye = std::max(eye, p.radius);
    }
    const float slope = 1.0f / (0.12f * eye);
    std::vector<int> front;
    for (const auto& [v, flag] : raised)
    {
      (void)flag;
      front.push_back(v);
    }
    while (!front.empty())
    {
      std::vector<int> next;
      for (const int v : front)
      {
        for (const int n : neighbours[static_cast<size_t>(v)])
        {
          if (skinVertices[static_cast<size_t>(n)] == 0)
          {
            continue;
          }
          const float need = weightOf(v) - slope * (x.col(n) - x.col(v)).norm();
          if (need > weightOf(n) + tolerance)
          {
            weight[n] = need;
            raised[n] = 1;
            next.push_back(n);
          }
        }
      }
      front = std::move(next);
    }
  }
  // The tag's weights, and the vertices it gained, after its own.
  std::unordered_map<int, size_t> slot;
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    slot[tag->vertices[i]] = i;
  }
  for (const auto& [v, flag] : raised)
  {
    (void)flag;
    const auto it = slot.find(v);
    if (it != slot.end())
    {
      tag->weights[it->second] = weight[v];
    }
  }
  std::vector<int> gained;
  for (const auto& [v, flag] : raised)
  {
    (void)flag;
    if (slot.find(v) == slot.end())
    {
      gained.push_back(v);
    }
  }
  std::sort(gained.begin(), gained.end());
  for (const int v : gained)
  {
    tag->vertices.push_back(v);
    tag->weights.push_back(weight[v]);
  }
  return static_cast<int>(raised.size());
}

} // namespace mien::model
