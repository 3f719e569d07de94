// The mode controller (see Modes.h): the current mode, the values it shows and where edits go.

#include "gui/Modes.h"

#include "gui/AnimationPanel.h"
#include "gui/Playback.h"
#include "gui/Session.h"

namespace mien::gui
{

ModeController::ModeController(Session& session, Playback& playback, AnimationPanel& animation, QObject* parent)
  : QObject(parent)
  , session_(session)
  , playback_(playback)
  , animation_(animation)
  , random_(1)
{
  connect(&animation_, &AnimationPanel::clipChosen, this, &ModeController::showIfAnimating);
  connect(&playback_, &Playback::timeChanged, this, &ModeController::showIfAnimating);
  connect(&playback_, &Playback::playingChanged, this, [this](bool playing) {
    if (playing && mode_ != Mode::Animation)
    {
      setMode(Mode::Animation); // playing means the clip drives the face
    }
  });
  randomTimer_.setInterval(3000);
  connect(&randomTimer_, &QTimer::timeout, this, &ModeController::proposeRandom);
}

void ModeController::showIfAnimating()
{
  if (mode_ == Mode::Animation)
  {
    emit shownValuesChanged();
  }
}

model::PrimitiveValues ModeController::shownValues() const
{
  const model::PrimitiveSet& primitives = session_.primitives();
  switch (mode_)
  {
    case Mode::Animation:
      if (const model::Clip* clip = animation_.clip())
      {
        return clip->evaluate(playback_.time(), primitives, session_.poseValues());
      }
      return session_.poseValues();
    case Mode::Random: return model::toValues(proposal_, primitives);
    case Mode::Adjust:
    default: return session_.poseValues();
  }
}

void ModeController::setMode(Mode mode)
{
  if (mode_ == Mode::Animation && mode != Mode::Animation)
  {
    playback_.pause();
  }
  mode_ = mode;
  emit modeChanged(mode);
  if (mode == Mode::Random)
  {
    proposeRandom();
    randomTimer_.start();
  }
  else
  {
    randomTimer_.stop();
  }
  emit shownValuesChanged();
}

void ModeController::valuesEdited(const std::vector<std::pair<std::string, float>>& values, int mergeId)
{
  namedValuesEdited(values, {}, mergeId);
}

void ModeController::namedValuesEdited(const std::vector<std::pair<std::string, float>>& values, const QString& action,
                                       int mergeId)
{
  if (mode_ == Mode::Animation)
  {
    animation_.keyValues(values, mergeId); // auto-key at the playhead
    return;
  }
  if (mode_ == Mode::Random)
  {
    return; // the composer is read-only there
  }
  model::Expression pose = session_.poseWith(values);
  if (pose == session_.pose())
  {
    return;
  }
  if (!action.isEmpty())
  {
    session_.edit(action, DocumentParts::ofPose(std::move(pose)), mergeId);
    return;
  }
  const QString what =
    values.size() == 1
      ? QString::fromStdString(values.front().first)
      : tr("%1 and %2").arg(QString::fromStdString(values[0].first), QString::fromStdString(values[1].first));
  session_.edit(values.size() > 2 ? tr("Reset pose") : tr("Set %1").arg(what), DocumentParts::ofPose(std::move(pose)),
                mergeId);
}

void ModeController::applyExpression(const QString& name, float intensity)
{
  const model::Expression* e = session_.document().library.find(name.toStdString());
  if (e == nullptr)
  {
    emit message(tr("No expression \"%1\"").arg(name), true);
    return;
  }
  const model::PrimitiveSet& primitives = session_.primitives();
  // Intensity scales the expression's action (its difference from the default pose).
  const model::PrimitiveValues target =
    model::toValues(intensity == 1.0f ? *e : model::blend(e->name, {{e, intensity}}), primitives);
  if (mode_ == Mode::Animation)
  {
    std::vector<std::pair<std::string, float>> keys;
    for (int i = 0; i < primitives.size(); ++i)
    {
      keys.emplace_back(primitives[i].name, target[static_cast<size_t>(i)]);
    }
    animation_.keyValues(keys, 0);
    emit message(tr("Keyed %1 at %2 s").arg(name).arg(playback_.time()), false);
    return;
  }
  session_.setPoseValues(target, tr("Apply %1").arg(name));
  if (mode_ == Mode::Random)
  {
    setMode(Mode::Adjust);
  }
}

void ModeController::proposeRandom()
{
  proposal_ = random_.next(session_.document().library, session_.primitives());
  if (mode_ == Mode::Random)
  {
    emit shownValuesChanged();
  }
}

void ModeController::keepRandom()
{
  if (proposal_.values.empty())
  {
    return;
  }
  model::ExpressionLibrary library = session_.document().library;
  model::Expression kept = proposal_;
  for (int n = 2; library.find(kept.name) != nullptr; ++n)
  {
    kept.name = proposal_.name + " (" + std::to_string(n) + ")";
  }
  kept.tags = {"random"};
  const QString name = QString::fromStdString(kept.name);
  library.add(std::move(kept));
  session_.setLibrary(std::move(library), tr("Keep %1").arg(name));
  emit message(tr("Kept %1 in the library").arg(name), false);
}

void ModeController::useRandom()
{
  session_.setPoseValues(model::toValues(proposal_, session_.primitives()), tr("Use random proposal"));
  setMode(Mode::Adjust);
}

void ModeController::setRandomInterval(int seconds)
{
  randomTimer_.setInterval(seconds * 1000);
}

void ModeController::setRandomSeed(std::uint64_t seed)
{
  random_.reseed(seed);
  if (mode_ == Mode::Random)
  {
    proposeRandom();
  }
}

} // namespace mien::gui
