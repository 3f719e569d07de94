#pragma once
// The animation mode's clock: plays a clip's time range at its frame rate, once or looping.
// Time advances by the wall clock (a slow frame skips ahead rather than slowing the clip), and
// each tick lands on a frame time, so what plays is what renders frame by frame.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace mien::gui
{

class Playback : public QObject
{
  Q_OBJECT

public:
  explicit Playback(QObject* parent = nullptr);

  void setRange(double start, double end);
  void setFps(double fps);
  double fps() const { return fps_; }
  void setLooping(bool loop) { loop_ = loop; }
  bool looping() const { return loop_; }
  bool playing() const { return timer_.isActive(); }
  double time() const { return time_; }
  double start() const { return start_; }
  double end() const { return end_; }

  // Moves the playhead (scrubbing); snapped to the nearest frame.
  void seek(double time);
  // One frame on (wrapping when looping, stopping at the end otherwise): what a tick does.
  void step();

public slots:
  void play();
  void pause();
  void setPlaying(bool on) { on ? play() : pause(); }

signals:
  void timeChanged(double time);
  void playingChanged(bool playing);

private:
  void tick();
  double snapped(double t) const;

  QTimer timer_;
  QElapsedTimer clock_;
  double clockStartTime_ = 0;
  double time_ = 0;
  double start_ = 0;
  double end_ = 1;
  double fps_ = 30;
  bool loop_ = true;
};

} // namespace mien::gui
