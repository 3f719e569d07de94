#include "gui/Playback.h"

#include <algorithm>
#include <cmath>

namespace mien::gui
{

Playback::Playback(QObject* parent)
  : QObject(parent)
{
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &Playback::tick);
}

void Playback::setRange(double start, double end)
{
  start_ = start;
  end_ = std::max(end, start + 1.0 / fps_);
  if (time_ < start_ || time_ > end_)
  {
    seek(std::clamp(time_, start_, end_));
  }
}

void Playback::setFps(double fps)
{
  fps_ = std::clamp(fps, 1.0, 240.0);
  timer_.setInterval(static_cast<int>(std::lround(1000.0 / fps_)));
}

double Playback::snapped(double t) const
{
  return std::round(t * fps_) / fps_;
}

void Playback::seek(double time)
{
  time_ = snapped(time);
  clockStartTime_ = time_;
  clock_.restart();
  emit timeChanged(time_);
}

void Playback::step()
{
  double next = snapped(time_ + 1.0 / fps_);
  if (next > end_ + 1e-9)
  {
    if (!loop_)
    {
      time_ = end_;
      pause();
      emit timeChanged(time_);
      return;
    }
    next = start_;
  }
  time_ = next;
  emit timeChanged(time_);
}

void Playback::play()
{
  if (timer_.isActive())
  {
    return;
  }
  if (!loop_ && time_ >= end_ - 1e-9)
  {
    time_ = start_; // playing from the end starts over
  }
  setFps(fps_);
  clockStartTime_ = time_;
  clock_.start();
  timer_.start();
  emit playingChanged(true);
}

void Playback::pause()
{
  if (!timer_.isActive())
  {
    return;
  }
  timer_.stop();
  emit playingChanged(false);
}

void Playback::tick()
{
  // Where the wall clock says the clip is, on a frame.
  const double length = end_ - start_;
  double t = clockStartTime_ + static_cast<double>(clock_.nsecsElapsed()) / 1e9;
  if (t > end_)
  {
    if (!loop_)
    {
      time_ = end_;
      pause();
      emit timeChanged(time_);
      return;
    }
    t = start_ + std::fmod(t - start_, length);
  }
  const double next = snapped(t);
  if (next != time_)
  {
    time_ = next;
    emit timeChanged(time_);
  }
}

} // namespace mien::gui
