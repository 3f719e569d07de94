#include "gui/AnimationPanel.h"

#include "gui/Playback.h"
#include "gui/Session.h"
#include "gui/curves/CurveEditorPanel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>

namespace mien::gui
{

AnimationPanel::AnimationPanel(Session& session, Playback& playback, std::function<model::PrimitiveValues()> pose,
                               QWidget* parent)
  : QWidget(parent)
  , session_(session)
  , playback_(playback)
  , pose_(std::move(pose))
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Clip")));
  chooser_ = new QComboBox;
  chooser_->setObjectName("clipChooser");
  chooser_->setMinimumWidth(140);
  top->addWidget(chooser_);
  const auto button = [&](const QString& text, const QString& tip, auto slot) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, slot);
    top->addWidget(b);
  };
  button(tr("New"), tr("A new, empty clip"), [this] { newClip(); });
  button(tr("Duplicate"), tr("Copy this clip"), [this] { duplicateClip(); });
  button(tr("Rename"), tr("Rename this clip"), [this] {
    bool ok = false;
    const model::Clip* c = clip();
    const QString name = QInputDialog::getText(this, tr("Rename clip"), tr("New name:"), QLineEdit::Normal,
                                               c ? QString::fromStdString(c->name) : QString(), &ok);
    if (ok)
    {
      renameClip(name);
    }
  });
  button(tr("Delete"), tr("Remove this clip"), [this] { deleteClip(); });
  top->addStretch();
  layout->addLayout(top);
  curves_ = new CurveEditorPanel;
  layout->addWidget(curves_, 1);

  connect(chooser_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (!updating_)
    {
      setClipIndex(index);
    }
  });
  connect(curves_, &CurveEditorPanel::clipEdited, this,
          [this](const model::Clip& after, const QString& action, int mergeId) {
            if (clip_ >= 0)
            {
              session_.setClip(clip_, after, action, mergeId);
            }
          });
  connect(curves_, &CurveEditorPanel::playheadRequested, &playback_, &Playback::seek);
  connect(curves_, &CurveEditorPanel::keyPoseRequested, this, &AnimationPanel::keyPose);
  connect(curves_, &CurveEditorPanel::playToggled, &playback_, &Playback::setPlaying);
  connect(curves_, &CurveEditorPanel::loopToggled, &playback_, &Playback::setLooping);
  connect(curves_, &CurveEditorPanel::fpsEdited, this, [this](double fps) {
    if (const model::Clip* c = clip(); c != nullptr && c->fps != fps)
    {
      model::Clip changed = *c;
      changed.fps = fps;
      session_.setClip(clip_, std::move(changed), tr("Set clip frame rate"));
    }
  });
  connect(&playback_, &Playback::timeChanged, curves_, &CurveEditorPanel::setPlayhead);
  connect(&playback_, &Playback::playingChanged, curves_, &CurveEditorPanel::setPlaying);
  connect(&session_, &Session::clipsChanged, this, [this] {
    rebuildChooser();
    showClip();
  });
  connect(&session_, &Session::documentReplaced, this, [this] {
    clip_ = session_.document().clips.empty() ? -1 : 0;
    rebuildChooser();
    showClip();
  });
}

const model::Clip* AnimationPanel::clip() const
{
  const auto& clips = session_.document().clips;
  return clip_ >= 0 && clip_ < static_cast<int>(clips.size()) ? &clips[static_cast<size_t>(clip_)] : nullptr;
}

void AnimationPanel::setClipIndex(int index)
{
  const int count = static_cast<int>(session_.document().clips.size());
  clip_ = count == 0 ? -1 : std::clamp(index, 0, count - 1);
  rebuildChooser();
  showClip();
  emit clipChosen(clip_);
}

void AnimationPanel::rebuildChooser()
{
  updating_ = true;
  const auto& clips = session_.document().clips;
  if (clip_ >= static_cast<int>(clips.size()))
  {
    clip_ = static_cast<int>(clips.size()) - 1;
  }
  if (clip_ < 0 && !clips.empty())
  {
    clip_ = 0;
  }
  chooser_->clear();
  for (const model::Clip& c : clips)
  {
    chooser_->addItem(QString::fromStdString(c.name));
  }
  chooser_->setCurrentIndex(clip_);
  updating_ = false;
}

void AnimationPanel::showClip()
{
  const model::Clip* c = clip();
  curves_->setEnabled(c != nullptr);
  curves_->setClip(c ? *c : model::Clip{});
  playback_.setFps(c ? c->fps : 30.0);
  playback_.setRange(0.0, curves_->playbackEnd());
  curves_->setPlayhead(playback_.time());
  curves_->setLooping(playback_.looping());
}

void AnimationPanel::keyValues(const std::vector<std::pair<std::string, float>>& values, int mergeId)
{
  std::vector<model::Clip> clips = session_.document().clips;
  if (clip_ < 0)
  {
    clips.push_back(model::Clip{"Clip 1", 30.0, {}});
    clip_ = static_cast<int>(clips.size()) - 1;
  }
  model::Clip& target = clips[static_cast<size_t>(clip_)];
  const double t = playback_.time();
  for (const auto& [name, value] : values)
  {
    model::Curve& curve = target.curves[name];
    bool moved = false;
    for (size_t k = 0; k < curve.size(); ++k)
    {
      if (std::fabs(curve.keys()[k].time - t) <= 0.5 / std::max(1.0, target.fps))
      {
        curve.moveKey(k, t, value); // keeps the key's interpolation and handles
        moved = true;
        break;
      }
    }
    if (!moved)
    {
      curve.insertKey(model::Key{t, value});
    }
  }
  const QString what =
    values.size() == 1 ? QString::fromStdString(values.front().first) : tr("%1 primitives").arg(values.size());
  // A slider sweep in animation mode moves one key: one undo step.
  session_.edit(tr("Key %1 at %2 s").arg(what).arg(t, 0, 'f', 2), DocumentParts::ofClips(std::move(clips)), mergeId);
}

void AnimationPanel::keyPose()
{
  const model::PrimitiveSet& primitives = session_.primitives();
  const model::PrimitiveValues values = pose_();
  const model::Clip* c = clip();
  std::vector<std::pair<std::string, float>> keys;
  for (int i = 0; i < primitives.size(); ++i)
  {
    const model::PrimitiveInfo& info = primitives[i];
    const bool animated = c != nullptr && c->curves.count(info.name) != 0;
    if (animated || values[static_cast<size_t>(i)] != info.defaultValue)
    {
      keys.emplace_back(info.name, values[static_cast<size_t>(i)]);
    }
  }
  if (keys.empty())
  {
    emit message(tr("Key pose: every primitive is at its default; nothing to key"), true);
    return;
  }
  keyValues(keys, 0);
}

void AnimationPanel::newClip()
{
  std::vector<model::Clip> clips = session_.document().clips;
  std::string name = "Clip " + std::to_string(clips.size() + 1);
  for (int n = static_cast<int>(clips.size()) + 2; session_.document().findClip(name) != nullptr; ++n)
  {
    name = "Clip " + std::to_string(n);
  }
  clips.push_back(model::Clip{name, 30.0, {}});
  clip_ = static_cast<int>(clips.size()) - 1;
  session_.setClips(std::move(clips), tr("New clip %1").arg(QString::fromStdString(name)));
}

void AnimationPanel::duplicateClip()
{
  const model::Clip* c = clip();
  if (c == nullptr)
  {
    return;
  }
  std::vector<model::Clip> clips = session_.document().clips;
  model::Clip copy = *c;
  copy.name = c->name + " copy";
  for (int n = 2; session_.document().findClip(copy.name) != nullptr; ++n)
  {
    copy.name = c->name + " copy " + std::to_string(n);
  }
  const QString name = QString::fromStdString(copy.name);
  clips.insert(clips.begin() + clip_ + 1, std::move(copy));
  ++clip_;
  session_.setClips(std::move(clips), tr("Duplicate clip as %1").arg(name));
}

void AnimationPanel::renameClip(const QString& name)
{
  const model::Clip* c = clip();
  const std::string to = name.trimmed().toStdString();
  if (c == nullptr || to == c->name)
  {
    return;
  }
  if (to.empty() || session_.document().findClip(to) != nullptr)
  {
    emit message(tr("Rename clip: \"%1\" is empty or taken").arg(name), true);
    return;
  }
  std::vector<model::Clip> clips = session_.document().clips;
  clips[static_cast<size_t>(clip_)].name = to;
  session_.setClips(std::move(clips), tr("Rename clip to %1").arg(name.trimmed()));
}

void AnimationPanel::deleteClip()
{
  const model::Clip* c = clip();
  if (c == nullptr)
  {
    return;
  }
  const QString name = QString::fromStdString(c->name);
  std::vector<model::Clip> clips = session_.document().clips;
  clips.erase(clips.begin() + clip_);
  clip_ = std::min(clip_, static_cast<int>(clips.size()) - 1);
  session_.setClips(std::move(clips), tr("Delete clip %1").arg(name));
}

} // namespace mien::gui
