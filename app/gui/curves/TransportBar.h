#pragma once
// Playback controls. The bar only shows state and reports what the user asked for: the
// application owns the playback timer and answers with setPlaying / setLooping / setTime.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QToolButton;

namespace mien::gui
{

class TransportBar : public QWidget
{
  Q_OBJECT

public:
  explicit TransportBar(QWidget* parent = nullptr);

  bool isPlaying() const;
  bool isLooping() const;
  double fps() const;
  double length() const;

  QToolButton* playButton() const { return play_; }
  QCheckBox* loopBox() const { return loop_; }
  QDoubleSpinBox* fpsBox() const { return fps_; }
  QDoubleSpinBox* lengthBox() const { return length_; }
  QLabel* timeLabel() const { return time_; }

public slots:
  void setPlaying(bool playing);
  void setLooping(bool looping);
  void setTime(double seconds);
  void setFps(double fps);
  void setLength(double seconds);

signals:
  void playToggled(bool play);
  void loopToggled(bool loop);
  void fpsEdited(double fps);
  // The shown/playback range's end, in seconds (a view setting, not part of the clip).
  void lengthEdited(double seconds);

private:
  void showTime();
  void showPlaying(bool playing);

  QToolButton* play_;
  QCheckBox* loop_;
  QDoubleSpinBox* fps_;
  QDoubleSpinBox* length_;
  QLabel* time_;
  double seconds_ = 0;
};

} // namespace mien::gui
