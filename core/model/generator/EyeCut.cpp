// The eye openings: the cut cells, the rims snapped onto the almond and the skin wrapped round
// the eyeballs (see EyeCut.h).
#include "model/generator/EyeCut.h"

#include "model/generator/Lids.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mien::model::detail
{
namespace
{

// The point of the almond (rim) nearest to (dx, dy): on its upper half-ellipse or its lower one.
Eigen::Vector2f nearestOnAlmond(const HeadBuilder& h, float dx, float dy)
{
  Eigen::Vector2f best(h.eyeHalfWidth_, 0.0f);
  float bestDistance = std::numeric_limits<float>::max();
  for (const float hh : {h.eyeUp_, -h.eyeDown_})
  {
    // (a cos t, hh sin t), t in [0, pi]: coarse samples, then a local refinement.
    const auto at = [&](float t) { return Eigen::Vector2f(h.eyeHalfWidth_ * std::cos(t), hh * std::sin(t)); };
    const auto distance = [&](float t) { return (at(t) - Eigen::Vector2f(dx, dy)).squaredNorm(); };
    constexpr int samples = 256;
    float t0 = 0;
    for (int i = 0; i <= samples; ++i)
    {
      const float t = pi * static_cast<float>(i) / samples;
      if (distance(t) < distance(t0))
      {
        t0 = t;
      }
    }
    float lo = std::max(0.0f, t0 - pi / samples);
    float hi = std::min(pi, t0 + pi / samples);
    for (int i = 0; i < 40; ++i)
    {
      const float m1 = lo + (hi - lo) / 3;
      const float m2 = hi - (hi - lo) / 3;
      if (distance(m1) < distance(m2))
      {
        hi = m2;
      }
      else
      {
        lo = m1;
      }
    }
    const float t = 0.5f * (lo + hi);
    if (distance(t) < bestDistance)
    {
      bestDistance = distance(t);
      best = at(t);
    }
  }
  return best;
}

} // namespace

float wrapRadius(const EyeFit& fit, float dy)
{
  const float t = smoothstep(-2.0f, 2.0f, dy);
  return fit.wrapLower + (fit.wrapUpper - fit.wrapLower) * t;
}

float almondRadius(const HeadBuilder& h, float dx, float dy)
{
  const float hh = dy > 0 ? h.eyeUp_ : h.eyeDown_;
  return std::sqrt((dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_) + (dy / hh) * (dy / hh));
}

std::vector<char> eyeCutCells(const HeadBuilder& h, const HeadGrid& grid, const std::vector<Eigen::Vector3f>& points)
{
  const int rows = grid.rows;
  const int columns = grid.columns;
  // Eye openings: faces whose centre falls inside either almond are cut.
  const auto insideEye = [&](const Eigen::Vector3f& p) {
    if (p.z() <= 0)
    {
      return false;
    }
    const float dx = std::fabs(p.x()) - h.eyeX_;
    const float dy = p.y();
    const float hh = dy > 0 ? h.eyeUp_ : h.eyeDown_;
    return (dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_) + (dy / hh) * (dy / hh) < 1.0f;
  };
  // Eye openings: grid cells whose centre falls inside an almond are cut. Per row the cut cells
  // of one eye form a run; runs of neighbouring rows are made to overlap by a column, so that the
  // opening is a single hole with no vertex where two parts of it touch.
  std::vector<char> cutCell(static_cast<size_t>(rows * columns), 0);
  for (const float side : {1.0f, -1.0f})
  {
    std::vector<std::pair<int, int>> runs(static_cast<size_t>(rows), {-1, -1});
    for (int r = 0; r + 1 < rows; ++r)
    {
      for (int c = 0; c < columns; ++c)
      {
        const Eigen::Vector3f centre =
          (points[static_cast<size_t>(grid(r, c))] + points[static_cast<size_t>(grid(r, c + 1))] +
           points[static_cast<size_t>(grid(r + 1, c))] + points[static_cast<size_t>(grid(r + 1, c + 1))]) /
          4.0f;
        if (centre.x() * side > 0 && insideEye(centre))
        {
          auto& run = runs[static_cast<size_t>(r)];
          run.first = run.first < 0 ? c : std::min(run.first, c);
          run.second = std::max(run.second, c);
        }
      }
    }
    for (int r = 0; r + 1 < rows; ++r)
    {
      auto& a = runs[static_cast<size_t>(r)];
      auto& b = runs[static_cast<size_t>(r + 1)];
      if (a.first >= 0 && b.first >= 0)
      {
        if (a.second < b.first)
        {
          b.first = a.second;
        }
        else if (b.second < a.first)
        {
          a.first = b.second;
        }
      }
    }
    for (int r = 0; r + 1 < rows; ++r)
    {
      const auto& run = runs[static_cast<size_t>(r)];
      for (int c = run.first; run.first >= 0 && c <= run.second; ++c)
      {
        cutCell[static_cast<size_t>(r * columns + c)] = 1;
      }
    }
  }
  return cutCell;
}

EyeFit fitEyes(const HeadBuilder& h, std::vector<Eigen::Vector3f>& points, const std::vector<int>& kept,
               const std::vector<int>& cut)
{
  EyeFit fit;
  fit.wrapUpper = h.eyeRadius_ + 1.8f * h.p_.eyeSize;
  fit.wrapLower = h.eyeRadius_ + 1.0f * h.p_.eyeSize;
  fit.wrapX = h.eyeHalfWidth_ + 3.0f * h.p_.eyeSize;
  const float rimTop = h.skinZ(h.eyeX_, h.eyeUp_);
  fit.centreZ = rimTop - fit.wrapUpper * std::sqrt(1.0f - (h.eyeUp_ / fit.wrapUpper) * (h.eyeUp_ / fit.wrapUpper));
  std::vector<char> onCut(points.size(), 0);
  std::vector<char> onKept(points.size(), 0);
  for (int v : cut)
  {
    onCut[static_cast<size_t>(v)] = 1;
  }
  for (int v : kept)
  {
    onKept[static_cast<size_t>(v)] = 1;
  }
  for (size_t v = 0; v < points.size(); ++v)
  {
    Eigen::Vector3f& p = points[v];
    if (p.z() <= 0)
    {
      continue;
    }
    const float side = p.x() > 0 ? 1.0f : -1.0f;
    float dx = std::fabs(p.x()) - h.eyeX_;
    float dy = p.y();
    float q = almondRadius(h, dx, dy);
    const bool onRim = onCut[v] && onKept[v] && q > 1e-3f;
    if (onRim)
    {
      // Onto the rim: to the nearest point of the almond, which moves rim vertices across the
      // rim in the middle and towards the corner near it, continuously, so that the rim's
      // vertices keep their order along it (a switch between projections made neighbours cross).
      const Eigen::Vector2f rim = nearestOnAlmond(h, dx, dy);
      dx = rim.x();
      dy = rim.y();
      q = 1.0f;
      p.x() = side * (h.eyeX_ + dx);
      p.y() = dy;
    }
    const float b = wrapRadius(fit, dy);
    const float inside = 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b);
    // Past the corners, where the spheroid ends, the skin is not drawn back onto its end (that
    // dug a dark pit beside each corner): the wrap fades out before it.
    const float w = smoothstep(1.9f, 1.0f, q) * smoothstep(0.0f, 0.3f, inside);
    if (w > 0)
    {
      const float wrapped = fit.centreZ + b * std::sqrt(std::max(0.0f, inside));
      p.z() += w * (wrapped - p.z());
    }
    if (q < 3.5f)
    {
      shapeLid(h, fit, side, dx, dy, onRim, p); // the margin and the crease
    }
  }
  return fit;
}

float closingAngle(const HeadBuilder& h, const EyeFit& fit, float dx)
{
  const float along = 1.0f - (dx / h.eyeHalfWidth_) * (dx / h.eyeHalfWidth_);
  if (along <= 0)
  {
    return 0;
  }
  const auto angle = [&](float dy) {
    const float b = wrapRadius(fit, dy);
    const float dz = b * std::sqrt(std::max(0.0f, 1.0f - (dx / fit.wrapX) * (dx / fit.wrapX) - (dy / b) * (dy / b)));
    return std::atan2(dy, dz);
  };
  return angle(h.eyeUp_ * std::sqrt(along)) - angle(-h.eyeDown_ * std::sqrt(along));
}

} // namespace mien::model::detail
