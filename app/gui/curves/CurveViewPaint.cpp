// Painting the curve view, in a Blender-like dark theme: the grid (frame and second lines,
// value lines and their labels, the span outside the clip dimmed), each visible curve as
// Curve::evaluate draws it (extrapolation dashed), the keys and the handles of selected keys,
// the playhead, the selection box and the time ruler.

#include "gui/curves/CurveView.h"

#include "gui/curves/GridTicks.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace mien::gui
{

namespace
{

// A Blender-like dark theme.
const QColor backgroundColour(0x2e, 0x2e, 0x2e);
const QColor outsideClipColour(0x28, 0x28, 0x28); // before 0 and after the last key
const QColor minorGridColour(0x36, 0x36, 0x36);
const QColor majorGridColour(0x42, 0x42, 0x42);
const QColor zeroLineColour(0x5a, 0x5a, 0x5a);
const QColor rulerColour(0x1e, 0x1e, 0x1e);
const QColor labelColour(0xa8, 0xa8, 0xa8);
const QColor playheadColour(0x4c, 0x8d, 0xff);
const QColor selectedKeyColour(0xff, 0x9f, 0x1c);
const QColor keyColour(0x16, 0x16, 0x16);
const QColor keyOutlineColour(0xd8, 0xd8, 0xd8);

// Blender's colour coding of handle types, so the type is visible at a glance.
QColor handleColour(model::HandleType type)
{
  switch (type)
  {
    case model::HandleType::Free: return {0xd0, 0xd0, 0xd0};
    case model::HandleType::Aligned: return {0xf0, 0x8c, 0xd2};
    case model::HandleType::Auto: return {0xf0, 0xd2, 0x50};
    case model::HandleType::AutoClamped: return {0xf0, 0x8c, 0x5a};
  }
  return Qt::white;
}

// Pixel coordinates far outside the widget overflow QPainter's fixed-point rasteriser.
QPointF clampPixel(QPointF p)
{
  constexpr double limit = 1e5;
  return {std::clamp(p.x(), -limit, limit), std::clamp(p.y(), -limit, limit)};
}

} // namespace

void CurveView::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.fillRect(rect(), backgroundColour);
  const QRectF plot = plotRect();
  p.save();
  p.setClipRect(plot);
  drawGrid(p);
  p.setRenderHint(QPainter::Antialiasing);
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive) && !curve.empty())
    {
      drawCurve(p, primitive, curve);
    }
  }
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      drawKeys(p, primitive, curve);
    }
  }
  p.setRenderHint(QPainter::Antialiasing, false);
  const double x = viewToScreen({playhead_, 0}).x();
  p.setPen(QPen(playheadColour, 2));
  p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  if (drag_ == DragMode::BoxSelect)
  {
    p.setPen(QPen(QColor(255, 255, 255, 180), 1, Qt::DashLine));
    p.setBrush(QColor(255, 255, 255, 24));
    p.drawRect(QRectF(pressPixel_, lastPixel_).normalized());
  }
  p.restore();
  drawRuler(p);
}

void CurveView::drawGrid(QPainter& p) const
{
  const QRectF plot = plotRect();
  const double pxPerSecond = plot.width() / view_.timeSpan();
  const double pxPerValue = plot.height() / view_.valueSpan();

  // Outside the clip's time span (0 .. last key) is a shade darker, as Blender dims frames
  // outside the scene range.
  const double left = viewToScreen({0, 0}).x();
  const double right = viewToScreen({std::max(clip_.endTime(), 0.0), 0}).x();
  p.fillRect(QRectF(plot.left(), plot.top(), std::clamp(left - plot.left(), 0.0, plot.width()), plot.height()),
             outsideClipColour);
  if (right < plot.right())
  {
    p.fillRect(
      QRectF(std::max(right, plot.left()), plot.top(), plot.right() - std::max(right, plot.left()), plot.height()),
      outsideClipColour);
  }

  // Frame lines when frames are far enough apart to tell apart.
  if (clip_.fps > 0 && pxPerSecond / clip_.fps >= 8)
  {
    p.setPen(minorGridColour);
    for (double f : ticksBetween(view_.t0() * clip_.fps, view_.t1() * clip_.fps, 1))
    {
      const double x = viewToScreen({f / clip_.fps, 0}).x();
      p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
  }
  const double timeStep = niceStep(80 / pxPerSecond);
  p.setPen(majorGridColour);
  for (double t : ticksBetween(view_.t0(), view_.t1(), timeStep))
  {
    const double x = viewToScreen({t, 0}).x();
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
  const double valueStep = niceStep(36 / pxPerValue);
  p.setPen(minorGridColour);
  for (double v : ticksBetween(view_.v0(), view_.v1(), valueStep / 2))
  {
    const double y = viewToScreen({0, v}).y();
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  const std::vector<double> values = ticksBetween(view_.v0(), view_.v1(), valueStep);
  for (double v : values)
  {
    const double y = viewToScreen({0, v}).y();
    p.setPen(v == 0 ? zeroLineColour : majorGridColour);
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  // Value labels down the left edge, on a strip so curves passing under stay readable.
  QFont font = p.font();
  font.setPointSizeF(8);
  p.setFont(font);
  const double labelWidth = 44;
  p.fillRect(QRectF(plot.left(), plot.top(), labelWidth, plot.height()), QColor(0x22, 0x22, 0x22, 200));
  p.setPen(labelColour);
  for (double v : values)
  {
    const double y = viewToScreen({0, v}).y();
    p.drawText(QRectF(plot.left() + 2, y - 8, labelWidth - 6, 16), Qt::AlignRight | Qt::AlignVCenter,
               tickLabel(v, valueStep));
  }
}

std::vector<double> CurveView::sampleTimes(const model::Curve& curve) const
{
  const double t0 = view_.t0(), t1 = view_.t1();
  const double start = curve.startTime(), end = curve.endTime();
  const double period = end - start;
  // Samples every two pixels, plus each key time (and a hair before it, for Constant steps)
  // in every visible cycle, so corners and steps are drawn sharp.
  std::vector<double> times;
  const int samples = std::max(2, static_cast<int>(plotRect().width() / 2));
  for (int i = 0; i <= samples; ++i)
  {
    times.push_back(t0 + (t1 - t0) * i / samples);
  }
  const double hair = (t1 - t0) * 1e-6;
  auto addKeyTimes = [&](double offset) {
    for (const model::Key& k : curve.keys())
    {
      const double t = k.time + offset;
      if (t >= t0 - hair && t <= t1 + hair)
      {
        times.push_back(t);
        times.push_back(t - hair);
      }
    }
  };
  addKeyTimes(0);
  const bool cycles = (curve.preExtrapolation() == model::Extrapolation::Cycle ||
                       curve.postExtrapolation() == model::Extrapolation::Cycle) &&
                      period > 0 && (t1 - t0) / period < 200;
  if (cycles)
  {
    const double first = std::floor((t0 - start) / period), last = std::ceil((t1 - start) / period);
    for (double c = first; c <= last; ++c)
    {
      if (c != 0)
      {
        addKeyTimes(c * period);
      }
    }
  }
  times.push_back(start);
  times.push_back(end);
  std::sort(times.begin(), times.end());
  return times;
}

void CurveView::drawCurve(QPainter& p, const std::string& primitive, const model::Curve& curve) const
{
  const double start = curve.startTime(), end = curve.endTime();
  QPainterPath before, inside, after;
  auto extend = [&](QPainterPath& path, double t) {
    const QPointF pt = clampPixel(viewToScreen({t, curve.evaluate(t)}));
    if (path.elementCount() == 0)
    {
      path.moveTo(pt);
    }
    else
    {
      path.lineTo(pt);
    }
  };
  for (double t : sampleTimes(curve))
  {
    if (t <= start)
    {
      extend(before, t);
    }
    if (t >= start && t <= end)
    {
      extend(inside, t);
    }
    if (t >= end)
    {
      extend(after, t);
    }
  }
  const QColor colour = curveColour(primitive);
  bool hasSelection = false;
  for (const KeyRef& ref : selection_)
  {
    hasSelection = hasSelection || ref.primitive == primitive;
  }
  p.setBrush(Qt::NoBrush);
  QColor dim = colour;
  dim.setAlpha(150);
  QPen dashed(dim, 1.3, Qt::DashLine);
  p.setPen(dashed);
  p.drawPath(before);
  p.drawPath(after);
  p.setPen(QPen(colour, hasSelection ? 2.2 : 1.6));
  p.drawPath(inside);
}

void CurveView::drawKeys(QPainter& p, const std::string& primitive, const model::Curve& curve) const
{
  // Handles under the keys.
  for (std::size_t i = 0; i < curve.size(); ++i)
  {
    const KeyRef ref{primitive, i};
    if (selection_.count(ref) == 0)
    {
      continue;
    }
    const model::Key& k = curve.keys()[i];
    const QPointF keyPixel = viewToScreen({k.time, k.value});
    const QColor colour = handleColour(k.handle);
    for (TangentSide side : {TangentSide::In, TangentSide::Out})
    {
      if (const auto h = handlePosition(ref, side))
      {
        const QPointF knob = clampPixel(viewToScreen(*h));
        p.setPen(QPen(colour, 1.2));
        p.drawLine(keyPixel, knob);
        p.setPen(QPen(QColor(0x10, 0x10, 0x10), 1));
        p.setBrush(colour);
        p.drawEllipse(knob, 3.5, 3.5);
      }
    }
  }
  for (std::size_t i = 0; i < curve.size(); ++i)
  {
    const model::Key& k = curve.keys()[i];
    const QPointF pixel = viewToScreen({k.time, k.value});
    const bool selected = selection_.count({primitive, i}) != 0;
    p.setPen(QPen(selected ? QColor(0xff, 0xf0, 0xd8) : keyOutlineColour, 1.2));
    p.setBrush(selected ? selectedKeyColour : keyColour);
    // Diamonds for keys whose segment is stepped, circles otherwise (as in Natron's editor).
    if (k.interpolation == model::Interpolation::Constant)
    {
      const double r = selected ? 5 : 4.5;
      const QPointF pts[4] = {pixel + QPointF(0, -r), pixel + QPointF(r, 0), pixel + QPointF(0, r),
                              pixel + QPointF(-r, 0)};
      p.drawPolygon(pts, 4);
    }
    else
    {
      const double r = selected ? 4.5 : 3.8;
      p.drawEllipse(pixel, r, r);
    }
  }
}

void CurveView::drawRuler(QPainter& p) const
{
  const QRectF ruler(0, 0, width(), rulerHeight);
  p.fillRect(ruler, rulerColour);
  p.setPen(QColor(0x12, 0x12, 0x12));
  p.drawLine(ruler.bottomLeft(), ruler.bottomRight());
  const QRectF plot = plotRect();
  const double pxPerSecond = plot.width() / view_.timeSpan();
  QFont font = p.font();
  font.setPointSizeF(8);
  p.setFont(font);
  if (clip_.fps > 0 && pxPerSecond / clip_.fps >= 4)
  {
    p.setPen(QColor(0x55, 0x55, 0x55));
    for (double f : ticksBetween(view_.t0() * clip_.fps, view_.t1() * clip_.fps, 1))
    {
      const double x = viewToScreen({f / clip_.fps, 0}).x();
      p.drawLine(QPointF(x, rulerHeight - 4), QPointF(x, rulerHeight - 1));
    }
  }
  const double step = niceStep(80 / pxPerSecond);
  for (double t : ticksBetween(view_.t0() - step, view_.t1() + step, step))
  {
    const double x = viewToScreen({t, 0}).x();
    p.setPen(QColor(0x70, 0x70, 0x70));
    p.drawLine(QPointF(x, rulerHeight - 8), QPointF(x, rulerHeight - 1));
    p.setPen(labelColour);
    p.drawText(QRectF(x + 3, 0, 80, rulerHeight - 4), Qt::AlignLeft | Qt::AlignVCenter,
               tickLabel(t, step) + QStringLiteral(" s"));
  }
  // The playhead's badge shows its frame number.
  const double x = viewToScreen({playhead_, 0}).x();
  const QString frame = QString::number(std::llround(playhead_ * clip_.fps));
  const double w = p.fontMetrics().horizontalAdvance(frame) + 10;
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(playheadColour);
  p.drawRoundedRect(QRectF(x - w / 2, 2, w, rulerHeight - 5), 3, 3);
  p.setPen(Qt::white);
  p.drawText(QRectF(x - w / 2, 2, w, rulerHeight - 5), Qt::AlignCenter, frame);
  p.setRenderHint(QPainter::Antialiasing, false);
}

} // namespace mien::gui
