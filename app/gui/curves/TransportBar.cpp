#include "gui/curves/TransportBar.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QStyle>
#include <QToolButton>

#include <cmath>

namespace mien::gui
{

TransportBar::TransportBar(QWidget* parent)
  : QWidget(parent)
  , play_(new QToolButton(this))
  , loop_(new QCheckBox(tr("Loop"), this))
  , fps_(new QDoubleSpinBox(this))
  , length_(new QDoubleSpinBox(this))
  , time_(new QLabel(this))
{
  play_->setCheckable(true);
  play_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  play_->setShortcut(Qt::Key_Space);
  showPlaying(false);

  // Only finished edits count: typing "24" must not report fps 2 on the way.
  fps_->setKeyboardTracking(false);
  fps_->setRange(1, 240);
  fps_->setDecimals(3);
  fps_->setValue(30);
  fps_->setSuffix(tr(" fps"));
  length_->setKeyboardTracking(false);
  length_->setRange(0, 3600);
  length_->setDecimals(2);
  length_->setValue(1);
  length_->setSuffix(tr(" s"));
  length_->setToolTip(tr("End of the shown and played range"));

  time_->setMinimumWidth(150);
  time_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(play_);
  layout->addWidget(loop_);
  layout->addSpacing(12);
  layout->addWidget(time_);
  layout->addStretch(1);
  layout->addWidget(new QLabel(tr("End"), this));
  layout->addWidget(length_);
  layout->addWidget(fps_);

  // clicked/toggled-by-user signals only: programmatic setPlaying/setLooping stay silent.
  connect(play_, &QToolButton::clicked, this, [this](bool on) {
    showPlaying(on);
    emit playToggled(on);
  });
  connect(loop_, &QCheckBox::clicked, this, &TransportBar::loopToggled);
  connect(fps_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    showTime();
    emit fpsEdited(v);
  });
  connect(length_, &QDoubleSpinBox::valueChanged, this, &TransportBar::lengthEdited);
  showTime();
}

bool TransportBar::isPlaying() const
{
  return play_->isChecked();
}
bool TransportBar::isLooping() const
{
  return loop_->isChecked();
}
double TransportBar::fps() const
{
  return fps_->value();
}
double TransportBar::length() const
{
  return length_->value();
}

void TransportBar::setPlaying(bool playing)
{
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  showPlaying(playing);
}

void TransportBar::setLooping(bool looping)
{
  const QSignalBlocker block(loop_);
  loop_->setChecked(looping);
}

void TransportBar::setTime(double seconds)
{
  seconds_ = seconds;
  showTime();
}

void TransportBar::setFps(double fps)
{
  const QSignalBlocker block(fps_);
  fps_->setValue(fps);
  showTime();
}

void TransportBar::setLength(double seconds)
{
  const QSignalBlocker block(length_);
  length_->setValue(seconds);
}

void TransportBar::showPlaying(bool playing)
{
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  play_->setText(playing ? tr("Pause") : tr("Play"));
}

void TransportBar::showTime()
{
  const long long frame = std::llround(seconds_ * fps_->value());
  time_->setText(tr("%1 s   frame %2").arg(seconds_, 0, 'f', 3).arg(frame));
}

} // namespace mien::gui
