#include "gui/curves/TimelineWidget.h"

#include "gui/curves/ClipEdits.h"
#include "gui/curves/GridTicks.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <set>

namespace mien::gui
{

TimelineWidget::TimelineWidget(QWidget* parent)
  : QWidget(parent)
{
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

void TimelineWidget::setClip(const model::Clip& clip)
{
  clip_ = clip;
  update();
}

void TimelineWidget::setLength(double seconds)
{
  length_ = std::isfinite(seconds) ? seconds : 0;
  update();
}

double TimelineWidget::shownEnd() const
{
  return std::max({length_, clip_.endTime(), 1.0});
}

void TimelineWidget::setTime(double seconds)
{
  if (std::isfinite(seconds) && seconds != time_)
  {
    time_ = seconds;
    update();
  }
}

double TimelineWidget::timeToX(double seconds) const
{
  const double w = std::max(1.0, width() - 2 * margin);
  return margin + seconds / shownEnd() * w;
}

double TimelineWidget::xToTime(double x) const
{
  const double w = std::max(1.0, width() - 2 * margin);
  return (x - margin) / w * shownEnd();
}

double TimelineWidget::requestedTime(double x) const
{
  return std::clamp(snapToFrame(xToTime(x), clip_.fps), 0.0, shownEnd());
}

void TimelineWidget::mousePressEvent(QMouseEvent* event)
{
  if (event->button() == Qt::LeftButton)
  {
    emit playheadRequested(requestedTime(event->position().x()));
  }
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* event)
{
  if (event->buttons() & Qt::LeftButton)
  {
    emit playheadRequested(requestedTime(event->position().x()));
  }
}

void TimelineWidget::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.fillRect(rect(), QColor(0x23, 0x23, 0x23));
  const double fps = clip_.fps > 0 ? clip_.fps : 30;
  const double end = shownEnd();
  const double top = 2, bottom = height() - 2;
  // The clip's own span (0 .. last key) is lighter than the rest of the shown range.
  p.fillRect(QRectF(timeToX(0), top, timeToX(clip_.endTime()) - timeToX(0), bottom - top), QColor(0x30, 0x30, 0x30));

  QFont font = p.font();
  font.setPointSizeF(8);
  p.setFont(font);
  const double pxPerFrame = (timeToX(1) - timeToX(0)) / fps;
  if (pxPerFrame >= 3)
  {
    p.setPen(QColor(0x48, 0x48, 0x48));
    for (double f : ticksBetween(0, end * fps, 1))
    {
      const double x = timeToX(f / fps);
      p.drawLine(QPointF(x, bottom - 4), QPointF(x, bottom));
    }
  }
  const double labelStep = std::max(1.0, niceStep(60 / pxPerFrame));
  for (double f : ticksBetween(0, end * fps, labelStep))
  {
    const double x = timeToX(f / fps);
    p.setPen(QColor(0x66, 0x66, 0x66));
    p.drawLine(QPointF(x, bottom - 9), QPointF(x, bottom));
    p.setPen(QColor(0xa8, 0xa8, 0xa8));
    p.drawText(QRectF(x - 30, top, 60, 14), Qt::AlignCenter, QString::number(f, 'f', 0));
  }

  // Key ticks: one per distinct key time, so stacked keys of many curves do not darken.
  std::set<long long> frames;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    for (const model::Key& k : curve.keys())
    {
      frames.insert(std::llround(k.time * fps * 16)); // sixteenth-frame resolution
    }
  }
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(QPen(QColor(0x10, 0x10, 0x10), 1));
  p.setBrush(QColor(0xe8, 0xc0, 0x4a));
  const double keyY = (top + bottom) / 2 + 5;
  for (long long f : frames)
  {
    const double x = timeToX(static_cast<double>(f) / (fps * 16));
    const QPointF pts[4] = {{x, keyY - 4.5}, {x + 4.5, keyY}, {x, keyY + 4.5}, {x - 4.5, keyY}};
    p.drawPolygon(pts, 4);
  }

  const double x = timeToX(time_);
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(QPen(QColor(0x4c, 0x8d, 0xff), 2));
  p.drawLine(QPointF(x, top), QPointF(x, bottom));
}

} // namespace mien::gui
