#pragma once
// The curve editor as one panel: a toolbar of key operations, the list of curves (visibility and
// colour), the graph view, the timeline and the transport bar. Like its parts it never changes
// the clip: it forwards clipEdited and the other requests, and the application calls setClip,
// setPlayhead, setPlaying and setLooping back.

#include "model/animation/Clip.h"

#include <QString>
#include <QWidget>

class QComboBox;
class QTreeWidget;
class QTreeWidgetItem;
class QToolBar;

namespace mien::gui
{

class CurveView;
class TimelineWidget;
class TransportBar;

class CurveEditorPanel : public QWidget
{
  Q_OBJECT

public:
  explicit CurveEditorPanel(QWidget* parent = nullptr);

  void setClip(const mien::model::Clip& clip);
  const mien::model::Clip& currentClip() const;

  CurveView* curveView() const { return view_; }
  TimelineWidget* timeline() const { return timeline_; }
  TransportBar* transport() const { return transport_; }
  QTreeWidget* curveList() const { return list_; }
  QToolBar* toolBar() const { return toolBar_; } // view and key operations
  QToolBar* typeBar() const { return typeBar_; } // interpolation, handles, extrapolation

  // The end of the shown and played range: the transport's End, at least the clip's last key
  // and 1 s. The application's playback timer wraps or stops there.
  double playbackEnd() const;

public slots:
  void setPlayhead(double seconds);
  void setPlaying(bool playing);
  void setLooping(bool looping);
  // At the playhead, on the curves selected in the list (else those of the selected keys, else
  // every visible curve), at their current values.
  void insertKeys();

signals:
  void clipEdited(const mien::model::Clip& after, const QString& actionName, int mergeId);
  void playheadRequested(double seconds);
  void keyPoseRequested();
  void playToggled(bool play);
  void loopToggled(bool loop);
  void fpsEdited(double fps);

private:
  // The constructor's steps, in order.
  void buildToolBar();
  void buildTypeBar();
  void buildList();
  void buildLayout();
  void connectParts();
  void applyDarkPalette();

  void rebuildList();
  void listSelectionChanged();
  void listItemChanged(QTreeWidgetItem* item);
  void chooseColour(QTreeWidgetItem* item);
  void showTargetExtrapolation();
  void extrapolationChosen();

  CurveView* view_;
  TimelineWidget* timeline_;
  TransportBar* transport_;
  QTreeWidget* list_;
  QToolBar* toolBar_;
  QToolBar* typeBar_;
  QComboBox* pre_;
  QComboBox* post_;
};

} // namespace mien::gui
