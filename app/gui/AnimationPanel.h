#pragma once
// The Curve editor dock: which clip is edited (new, duplicate, rename, delete), its curves in
// the graph view, and the timeline with the transport. The graph view emits edited clips; this
// panel turns them into undoable edits of the session and drives the shared Playback clock.

#include "model/animation/Clip.h"
#include "model/rig/Primitive.h"

#include <QWidget>

#include <functional>

class QComboBox;

namespace mien::gui
{

class CurveEditorPanel;
class Playback;
class Session;

class AnimationPanel : public QWidget
{
  Q_OBJECT

public:
  // `pose` gives the values on screen, for "key the whole pose".
  AnimationPanel(Session& session, Playback& playback, std::function<model::PrimitiveValues()> pose,
                 QWidget* parent = nullptr);

  int clipIndex() const { return clip_; }
  const model::Clip* clip() const;
  void setClipIndex(int index);
  CurveEditorPanel* curves() const { return curves_; }

  // Keys every primitive that differs from its default (and every already animated one) at the
  // playhead with the values on screen.
  void keyPose();
  // Keys the given values at the playhead (auto-key from the composer in animation mode).
  void keyValues(const std::vector<std::pair<std::string, float>>& values, int mergeId);

  void newClip();
  void duplicateClip();
  void renameClip(const QString& name);
  void deleteClip();

signals:
  void clipChosen(int index);
  void message(const QString& text, bool warning);

private:
  void rebuildChooser();
  void showClip();

  Session& session_;
  Playback& playback_;
  std::function<model::PrimitiveValues()> pose_;
  QComboBox* chooser_ = nullptr;
  CurveEditorPanel* curves_ = nullptr;
  int clip_ = -1;
  bool updating_ = false;
};

} // namespace mien::gui
