#pragma once
// A graph editor for one clip, in the manner of Blender's Graph Editor and Natron's curve
// editor: time runs right, value up; every visible curve is drawn from Curve::evaluate (so what
// is shown is exactly what plays), extrapolation dashed and dimmer, keys as points and the
// Bezier handles of selected keys as lines with knobs.
//
// The view never changes its clip: every edit is emitted as the whole clip after it
// (clipEdited) and the application records it for undo and calls setClip back. Likewise the
// playhead only moves through setPlayhead (the view asks with playheadRequested).
//
// Mouse: click a key to select it (Shift toggles); drag empty space for a box selection (Shift
// adds); drag selected keys to move them (Shift keeps the dominant axis only; times snap to
// frames while snapping is on; Escape cancels); drag a handle knob to change that slope; click or drag in the
// time ruler at the top to ask for the playhead. Wheel zooms about the cursor (Ctrl: value axis
// only, Shift: time axis only); middle drag or Alt+drag pans.
// Keys: Delete, Ctrl+C, Ctrl+V (at the playhead), A (select all), F (frame selected, or all
// when nothing is selected), Home (frame all).

#include "gui/curves/ClipEdits.h"
#include "gui/curves/CurveViewTransform.h"

#include "model/animation/Clip.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

class QPainter;

namespace mien::gui
{

// One class in several files along its seams: CurveView.cpp (state, edits, keys),
// CurveViewTransform.cpp (mapping, framing, zoom), CurveViewHitTest.cpp, CurveViewDrag.cpp (the
// mouse's drag state machine) and CurveViewPaint.cpp.
class CurveView : public QWidget
{
  Q_OBJECT
  Q_PROPERTY(bool snapping READ snapping WRITE setSnapping NOTIFY snappingChanged)

public:
  explicit CurveView(QWidget* parent = nullptr);

  // Keeps the selected keys that still exist in the new clip. The first clip with keys frames
  // the view.
  void setClip(const mien::model::Clip& clip);
  const mien::model::Clip& currentClip() const { return clip_; }

  void setPlayhead(double seconds);
  double playhead() const { return playhead_; }

  void setCurveVisible(const std::string& primitive, bool visible);
  bool isCurveVisible(const std::string& primitive) const;
  // A colour of the application's choice; an invalid QColor returns to the automatic one
  // (distinct for the clip's curves, see CurveColours.h).
  void setCurveColour(const std::string& primitive, const QColor& colour);
  QColor curveColour(const std::string& primitive) const;

  // The curves "insert key" and the extrapolation commands act on (the panel's list selection).
  // When empty, those commands use the curves of the selected keys, else every visible curve.
  void setActiveCurves(const std::vector<std::string>& primitives);
  std::vector<std::string> targetCurves() const;

  bool snapping() const { return snapping_; }

  // Sorted by curve name, then index.
  std::vector<KeyRef> selectedKeys() const;
  void setSelectedKeys(const std::vector<KeyRef>& keys);

  // The visible range, in seconds and curve values.
  QRectF visibleRange() const;
  void setVisibleRange(double t0, double t1, double v0, double v1);
  // (time, value) <-> widget pixels.
  QPointF viewToScreen(QPointF timeValue) const;
  QPointF screenToView(QPointF pixel) const;
  // The graph below the time ruler, in widget pixels.
  QRectF plotRect() const;
  static constexpr int rulerHeight = 22;

  // Where a key's handle knobs are drawn (and can be grabbed): a third of the adjacent segment
  // along its slope. Empty when the handle is not shown (key not selected, segment not Bezier).
  std::optional<QPointF> handlePosition(const KeyRef& key, TangentSide side) const;

  QSize sizeHint() const override { return {640, 320}; }
  QSize minimumSizeHint() const override { return {200, 120}; }

public slots:
  void frameAll();
  void frameSelected(); // frames everything when nothing is selected
  void setSnapping(bool on);
  void selectAll();
  void clearSelection();

  // A key on `primitive` at the playhead with `value` (the curve is created when absent).
  void insertKeyAtPlayhead(const QString& primitive, double value);
  // A key at the playhead on each target curve (see setActiveCurves), at its current value.
  void insertKeysOnTargetCurves();
  void deleteSelectedKeys();
  void copySelectedKeys();
  void pasteKeys(); // at the playhead, onto the curves they were copied from
  void setSelectedInterpolation(mien::model::Interpolation mode);
  void setSelectedHandleType(mien::model::HandleType type);
  // On the target curves.
  void setTargetExtrapolation(mien::model::Extrapolation pre, mien::model::Extrapolation post);

signals:
  // Every edit. All the steps of one mouse drag carry the same nonzero mergeId (a new one per
  // drag, unique in the process); single edits carry 0.
  void clipEdited(const mien::model::Clip& after, const QString& actionName, int mergeId);
  void playheadRequested(double seconds);
  void selectionChanged();
  void snappingChanged(bool on);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  enum class DragMode
  {
    None,
    Pending, // pressed, not yet moved far enough to be a drag
    MoveKeys,
    MoveHandle,
    BoxSelect,
    Pan,
    Playhead
  };
  struct Hit
  {
    enum class Kind
    {
      Nothing,
      Key,
      Handle
    } kind = Kind::Nothing;
    KeyRef key;
    TangentSide side = TangentSide::Out;
  };

  // State and edits (CurveView.cpp).
  void setSelection(std::set<KeyRef> selection);
  void emitEdit(const model::Clip& after, const QString& action, int mergeId);

  // The view transform (CurveViewTransform.cpp). setView goes through setVisibleRange's checks.
  void setView(const CurveViewTransform& view);
  void frame(const std::vector<KeyRef>& keys);

  // Hit testing (CurveViewHitTest.cpp).
  Hit hitTest(QPointF pixel) const;
  std::set<KeyRef> keysInBox(const QRectF& box) const; // of the visible curves, box in pixels

  // The drag state machine (CurveViewDrag.cpp).
  bool draggingEdit() const; // moving keys or a handle
  void endDragIfSuperseded(const model::Clip& clip);
  void cancelDrag();
  double timeAtRuler(double x) const;
  void pressGraph(QPointF pixel, bool shift);
  void beginDrag();
  void dragKeys(QPointF pixel, bool constrain);
  void dragHandle(QPointF pixel);
  void dragBox(QPointF pixel);
  void click(); // a release that never became a drag

  // Painting (CurveViewPaint.cpp).
  void drawGrid(QPainter& p) const;
  std::vector<double> sampleTimes(const model::Curve& curve) const; // where a curve is drawn
  void drawCurve(QPainter& p, const std::string& primitive, const model::Curve& curve) const;
  void drawKeys(QPainter& p, const std::string& primitive, const model::Curve& curve) const;
  void drawRuler(QPainter& p) const;

  model::Clip clip_;
  std::set<KeyRef> selection_;
  std::set<std::string> hidden_;
  std::map<std::string, QColor> colours_;   // the application's choices
  std::map<std::string, QColor> automatic_; // distinct colours for the clip's curves
  std::vector<std::string> active_;
  std::vector<CopiedKey> clipboard_;
  double playhead_ = 0;
  bool snapping_ = true;
  bool framed_ = false; // framed once a clip with keys arrived
  CurveViewTransform view_;

  // The drag in progress. Every step is computed from dragClip_, the clip as it was when the
  // drag began, so the keys follow the mouse exactly.
  DragMode drag_ = DragMode::None;
  DragMode pendingAs_ = DragMode::None;
  QPointF pressPixel_;
  QPointF lastPixel_;
  Hit pressHit_;
  model::Clip dragClip_;
  std::vector<KeyRef> dragKeys_;
  std::optional<model::Clip> lastEmitted_;
  int dragMergeId_ = 0;
  bool toggleOnRelease_ = false;
  bool selectOnlyOnRelease_ = false;
  std::set<KeyRef> selectionBeforeBox_;
  bool boxAdds_ = false;
};

} // namespace mien::gui
