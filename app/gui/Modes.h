#pragma once
// The workstation's three modes (the book's adjust, animation and random) and the controller
// that owns the current one: which values are on screen in each (the working pose, the clip at
// the playhead, the random proposal), where the composer's edits and the library's applies go
// (the pose, or keys at the playhead), and random mode's generator, proposal and timer. The main
// window keeps the actions, menus and status bar and follows modeChanged.

#include "model/animation/Expression.h"
#include "model/animation/RandomExpression.h"
#include "model/rig/Primitive.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mien::gui
{

class AnimationPanel;
class Playback;
class Session;

enum class Mode
{
  Adjust,    // primitives and expressions are edited directly
  Animation, // the clip drives the face
  Random,    // a seeded generator proposes expressions
};

class ModeController : public QObject
{
  Q_OBJECT

public:
  // `animation` gives the clip shown and takes keys at the playhead of `playback`.
  ModeController(Session& session, Playback& playback, AnimationPanel& animation, QObject* parent = nullptr);

  Mode mode() const { return mode_; }
  void setMode(Mode mode);
  // The values on screen: the pose (adjust), the clip at the playhead (animation), the
  // proposal (random).
  model::PrimitiveValues shownValues() const;
  const model::Expression& proposal() const { return proposal_; }

  // The composer's edits: the pose (adjust), keys at the playhead (animation), nothing (random:
  // the composer is read-only there).
  void valuesEdited(const std::vector<std::pair<std::string, float>>& values, int mergeId);
  // The same, named in the undo history by `action` (a unit slider moves many primitives).
  void namedValuesEdited(const std::vector<std::pair<std::string, float>>& values, const QString& action, int mergeId);
  // Applies a library expression the way the mode says (the pose, or keys at the playhead).
  void applyExpression(const QString& name, float intensity = 1.0f);

  // Random mode: a new proposal, keeping it in the library, making it the pose.
  void proposeRandom();
  void keepRandom();
  void useRandom();
  void setRandomInterval(int seconds);
  void setRandomSeed(std::uint64_t seed);

signals:
  // After the mode changed, before the values it shows are (shownValuesChanged follows).
  void modeChanged(mien::gui::Mode mode);
  // What shownValues() returns may have changed: show it again.
  void shownValuesChanged();
  void message(const QString& text, bool warning);

private:
  void showIfAnimating();

  Session& session_;
  Playback& playback_;
  AnimationPanel& animation_;
  Mode mode_ = Mode::Adjust;
  model::RandomExpressionGenerator random_;
  model::Expression proposal_;
  QTimer randomTimer_;
};

} // namespace mien::gui
