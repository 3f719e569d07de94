// The view transform: CurveViewTransform's maths, and the CurveView members that use it (the
// mapping between (time, value) and pixels, the visible range, framing keys, zooming with the
// wheel).

#include "gui/curves/CurveViewTransform.h"

#include "gui/curves/CurveView.h"

#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mien::gui
{

// ---------------------------------------------------------------------------------------------
// CurveViewTransform

bool CurveViewTransform::acceptable(double t0, double t1, double v0, double v1)
{
  constexpr double minSpan = 1e-6, maxSpan = 1e7;
  return std::isfinite(t0) && std::isfinite(t1) && std::isfinite(v0) && std::isfinite(v1) &&
         !(t1 - t0 < minSpan || v1 - v0 < minSpan || t1 - t0 > maxSpan || v1 - v0 > maxSpan);
}

QPointF CurveViewTransform::toScreen(QPointF tv, const QRectF& r) const
{
  return {r.left() + (tv.x() - t0_) / (t1_ - t0_) * r.width(), r.bottom() - (tv.y() - v0_) / (v1_ - v0_) * r.height()};
}

QPointF CurveViewTransform::toView(QPointF pixel, const QRectF& r) const
{
  return {t0_ + (pixel.x() - r.left()) / r.width() * (t1_ - t0_),
          v0_ + (r.bottom() - pixel.y()) / r.height() * (v1_ - v0_)};
}

QPointF CurveViewTransform::toViewDelta(QPointF d, const QRectF& r) const
{
  return {d.x() / r.width() * (t1_ - t0_), -d.y() / r.height() * (v1_ - v0_)};
}

CurveViewTransform CurveViewTransform::zoomed(QPointF anchor, double ft, double fv) const
{
  return {anchor.x() - (anchor.x() - t0_) * ft, anchor.x() + (t1_ - anchor.x()) * ft,
          anchor.y() - (anchor.y() - v0_) * fv, anchor.y() + (v1_ - anchor.y()) * fv};
}

CurveViewTransform CurveViewTransform::panned(QPointF by) const
{
  return {t0_ + by.x(), t1_ + by.x(), v0_ + by.y(), v1_ + by.y()};
}

CurveViewTransform CurveViewTransform::framing(double tMin, double tMax, double vMin, double vMax)
{
  double dt = tMax - tMin, dv = vMax - vMin;
  if (dt < 1e-6)
  {
    tMin -= 0.5;
    tMax += 0.5;
    dt = 1;
  }
  if (dv < 1e-6)
  {
    vMin -= 0.5;
    vMax += 0.5;
    dv = 1;
  }
  // Margins; more on the left where the value labels sit.
  return {tMin - 0.12 * dt, tMax + 0.06 * dt, vMin - 0.1 * dv, vMax + 0.1 * dv};
}

// ---------------------------------------------------------------------------------------------
// CurveView: mapping and framing

QRectF CurveView::plotRect() const
{
  return QRectF(0, rulerHeight, std::max(1, width()), std::max(1, height() - rulerHeight));
}

QRectF CurveView::visibleRange() const
{
  return view_.range();
}

void CurveView::setVisibleRange(double t0, double t1, double v0, double v1)
{
  // Degenerate or absurd ranges would make the mapping singular or the grid meaningless.
  if (!CurveViewTransform::acceptable(t0, t1, v0, v1))
  {
    return;
  }
  view_ = {t0, t1, v0, v1};
  update();
}

void CurveView::setView(const CurveViewTransform& view)
{
  setVisibleRange(view.t0(), view.t1(), view.v0(), view.v1());
}

QPointF CurveView::viewToScreen(QPointF tv) const
{
  return view_.toScreen(tv, plotRect());
}

QPointF CurveView::screenToView(QPointF pixel) const
{
  return view_.toView(pixel, plotRect());
}

void CurveView::frameAll()
{
  std::vector<KeyRef> all;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      for (std::size_t i = 0; i < curve.size(); ++i)
      {
        all.push_back({primitive, i});
      }
    }
  }
  frame(all);
}

void CurveView::frameSelected()
{
  if (selection_.empty())
  {
    frameAll();
    return;
  }
  frame(selectedKeys());
}

void CurveView::frame(const std::vector<KeyRef>& keys)
{
  double tMin = std::numeric_limits<double>::infinity(), tMax = -tMin;
  double vMin = tMin, vMax = -tMin;
  auto include = [&](double t, double v) {
    tMin = std::min(tMin, t);
    tMax = std::max(tMax, t);
    vMin = std::min(vMin, v);
    vMax = std::max(vMax, v);
  };
  std::set<std::string> curves;
  for (const KeyRef& ref : keys)
  {
    if (const model::Key* k = findKey(clip_, ref))
    {
      include(k->time, k->value);
      curves.insert(ref.primitive);
    }
  }
  if (curves.empty())
  {
    setVisibleRange(-0.1, std::max(1.0, clip_.endTime()) + 0.1, -0.1, 1.1);
    return;
  }
  // Bezier segments can overshoot their keys: include the curves between the framed keys.
  const double t0 = tMin, t1 = tMax;
  for (const std::string& primitive : curves)
  {
    const model::Curve& curve = clip_.curves.at(primitive);
    for (int i = 0; i <= 200 && t1 > t0; ++i)
    {
      const double t = t0 + (t1 - t0) * i / 200.0;
      if (t >= curve.startTime() && t <= curve.endTime())
      {
        include(t, curve.evaluate(t));
      }
    }
  }
  setView(CurveViewTransform::framing(tMin, tMax, vMin, vMax));
}

void CurveView::wheelEvent(QWheelEvent* event)
{
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0)
  {
    event->ignore();
    return;
  }
  const double factor = std::pow(0.85, steps); // < 1 zooms in
  const QPointF anchor = screenToView(event->position());
  const bool timeOnly = event->modifiers() & Qt::ShiftModifier;
  const bool valueOnly = event->modifiers() & Qt::ControlModifier;
  const double ft = valueOnly ? 1.0 : factor, fv = timeOnly ? 1.0 : factor;
  setView(view_.zoomed(anchor, ft, fv));
  event->accept();
}

} // namespace mien::gui
