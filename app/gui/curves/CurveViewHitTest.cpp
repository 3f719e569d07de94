// Hit testing in the curve view: where the handle knobs of the selected keys are, what is under
// a pixel (a handle knob before a key), and which keys a selection box holds.

#include "gui/curves/CurveView.h"

#include <cmath>

namespace mien::gui
{

namespace
{

constexpr double keyHitRadius = 7; // pixels
constexpr double handleHitRadius = 7;

} // namespace

std::optional<QPointF> CurveView::handlePosition(const KeyRef& ref, TangentSide side) const
{
  if (selection_.count(ref) == 0 || !isCurveVisible(ref.primitive))
  {
    return std::nullopt;
  }
  const model::Key* k = findKey(clip_, ref);
  if (k == nullptr)
  {
    return std::nullopt;
  }
  const auto& keys = clip_.curves.at(ref.primitive).keys();
  const model::Key* prev = ref.index > 0 ? &keys[ref.index - 1] : nullptr;
  const model::Key* next = ref.index + 1 < keys.size() ? &keys[ref.index + 1] : nullptr;
  // A handle is shown where it shapes a Bezier segment; an end key shows its outer handle too
  // (it sets the linear extrapolation's slope), as long as its inner segment is Bezier.
  const bool outBezier = k->interpolation == model::Interpolation::Bezier;
  const bool inBezier = prev ? prev->interpolation == model::Interpolation::Bezier : outBezier;
  if ((side == TangentSide::Out && !outBezier) || (side == TangentSide::In && !inBezier))
  {
    return std::nullopt;
  }
  const double inSpan = prev ? k->time - prev->time : (next ? next->time - k->time : 1.0);
  const double outSpan = next ? next->time - k->time : inSpan;
  if (side == TangentSide::Out)
  {
    return QPointF(k->time + outSpan / 3, k->value + k->outSlope * outSpan / 3);
  }
  return QPointF(k->time - inSpan / 3, k->value - k->inSlope * inSpan / 3);
}

CurveView::Hit CurveView::hitTest(QPointF pixel) const
{
  auto distance = [&](QPointF tv) {
    const QPointF d = viewToScreen(tv) - pixel;
    return std::hypot(d.x(), d.y());
  };
  // Handles first: they sit on top of the keys and are only there when asked for.
  Hit best;
  double bestDistance = handleHitRadius;
  for (const KeyRef& ref : selection_)
  {
    for (TangentSide side : {TangentSide::In, TangentSide::Out})
    {
      if (const auto h = handlePosition(ref, side))
      {
        const double d = distance(*h);
        if (d <= bestDistance)
        {
          best = {Hit::Kind::Handle, ref, side};
          bestDistance = d;
        }
      }
    }
  }
  if (best.kind != Hit::Kind::Nothing)
  {
    return best;
  }
  bestDistance = keyHitRadius;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (!isCurveVisible(primitive))
    {
      continue;
    }
    for (std::size_t i = 0; i < curve.size(); ++i)
    {
      const model::Key& k = curve.keys()[i];
      const double d = distance({k.time, k.value});
      if (d <= bestDistance)
      {
        best = {Hit::Kind::Key, {primitive, i}, TangentSide::Out};
        bestDistance = d;
      }
    }
  }
  return best;
}

std::set<KeyRef> CurveView::keysInBox(const QRectF& box) const
{
  std::set<KeyRef> inside;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    for (std::size_t i = 0; i < curve.size() && isCurveVisible(primitive); ++i)
    {
      if (box.contains(viewToScreen({curve.keys()[i].time, curve.keys()[i].value})))
      {
        inside.insert({primitive, i});
      }
    }
  }
  return inside;
}

} // namespace mien::gui
