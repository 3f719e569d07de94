#pragma once
// The curve view's visible range (seconds across, curve values up) and its mapping to widget
// pixels, as a small value class: the zoom, pan and framing maths without the widget. The
// CurveView holds one and passes it the plot rectangle (the graph below the time ruler), which
// depends on the widget's size.

#include <QPointF>
#include <QRectF>

namespace mien::gui
{

class CurveViewTransform
{
public:
  CurveViewTransform() = default;
  CurveViewTransform(double t0, double t1, double v0, double v1)
    : t0_(t0)
    , t1_(t1)
    , v0_(v0)
    , v1_(v1)
  {
  }

  // False for ranges that are not finite, degenerate or absurdly wide: they would make the
  // mapping singular or the grid meaningless.
  static bool acceptable(double t0, double t1, double v0, double v1);

  double t0() const { return t0_; }
  double t1() const { return t1_; }
  double v0() const { return v0_; }
  double v1() const { return v1_; }
  double timeSpan() const { return t1_ - t0_; }
  double valueSpan() const { return v1_ - v0_; }
  // (t0, v0) at the top left, as CurveView::visibleRange reports it.
  QRectF range() const { return QRectF(t0_, v0_, t1_ - t0_, v1_ - v0_); }

  // (time, value) <-> pixels of `plot`.
  QPointF toScreen(QPointF timeValue, const QRectF& plot) const;
  QPointF toView(QPointF pixel, const QRectF& plot) const;
  // A pixel offset as a (time, value) offset: value grows upwards.
  QPointF toViewDelta(QPointF pixelDelta, const QRectF& plot) const;

  // Scaled about `anchor` (in time and value); factors below 1 zoom in.
  CurveViewTransform zoomed(QPointF anchor, double timeFactor, double valueFactor) const;
  CurveViewTransform panned(QPointF by) const;
  // The range that shows [tMin, tMax] x [vMin, vMax] with margins (more on the left, where the
  // value labels sit); a span of (almost) nothing is widened to one unit about its middle.
  static CurveViewTransform framing(double tMin, double tMax, double vMin, double vMax);

private:
  double t0_ = -0.1, t1_ = 2.1, v0_ = -0.1, v1_ = 1.1;
};

} // namespace mien::gui
