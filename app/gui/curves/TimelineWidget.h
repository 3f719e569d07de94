#pragma once
// A strip showing a clip's time span in frames: frame numbers, a tick for every key of every
// curve, and the playhead. Clicking or dragging asks for the playhead (snapped to frames); the
// application moves it with setTime, as it does while playing.

#include "model/animation/Clip.h"

#include <QWidget>

namespace mien::gui
{

class TimelineWidget : public QWidget
{
  Q_OBJECT

public:
  explicit TimelineWidget(QWidget* parent = nullptr);

  void setClip(const mien::model::Clip& clip);
  // Shown span is 0 .. max(length, the clip's last key, 1 s).
  void setLength(double seconds);
  double shownEnd() const;
  double time() const { return time_; }

  // Seconds <-> widget x.
  double timeToX(double seconds) const;
  double xToTime(double x) const;

  QSize sizeHint() const override { return {640, 40}; }
  QSize minimumSizeHint() const override { return {120, 34}; }

public slots:
  void setTime(double seconds);

signals:
  void playheadRequested(double seconds);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;

private:
  double requestedTime(double x) const;

  model::Clip clip_;
  double length_ = 0;
  double time_ = 0;
  static constexpr double margin = 14; // room for the first and last frame labels
};

} // namespace mien::gui
