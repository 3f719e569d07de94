#include "gui/curves/CurveView.h"

#include "gui/curves/CurveColours.h"
#include "gui/curves/GridTicks.h"
#include "gui/MergeId.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace mien::gui
{

namespace
{

// A Blender-like dark theme.
const QColor backgroundColour(0x2e, 0x2e, 0x2e);
const QColor outsideClipColour(0x28, 0x28, 0x28); // before 0 and after the last key
const QColor minorGridColour(0x36, 0x36, 0x36);
const QColor majorGridColour(0x42, 0x42, 0x42);
const QColor zeroLineColour(0x5a, 0x5a, 0x5a);
const QColor rulerColour(0x1e, 0x1e, 0x1e);
const QColor labelColour(0xa8, 0xa8, 0xa8);
const QColor playheadColour(0x4c, 0x8d, 0xff);
const QColor selectedKeyColour(0xff, 0x9f, 0x1c);
const QColor keyColour(0x16, 0x16, 0x16);
const QColor keyOutlineColour(0xd8, 0xd8, 0xd8);

constexpr double keyHitRadius = 7; // pixels
constexpr double handleHitRadius = 7;
constexpr double dragThreshold = 3;   // pixels before a press becomes a drag
constexpr double maxSlope = 1e6;      // keeps a handle dragged onto its key finite

// Blender's colour coding of handle types, so the type is visible at a glance.
QColor handleColour(model::HandleType type)
{
  switch (type)
  {
  case model::HandleType::Free: return {0xd0, 0xd0, 0xd0};
  case model::HandleType::Aligned: return {0xf0, 0x8c, 0xd2};
  case model::HandleType::Auto: return {0xf0, 0xd2, 0x50};
  case model::HandleType::AutoClamped: return {0xf0, 0x8c, 0x5a};
  }
  return Qt::white;
}

// Pixel coordinates far outside the widget overflow QPainter's fixed-point rasteriser.
QPointF clampPixel(QPointF p)
{
  constexpr double limit = 1e5;
  return {std::clamp(p.x(), -limit, limit), std::clamp(p.y(), -limit, limit)};
}

} // namespace

CurveView::CurveView(QWidget* parent) : QWidget(parent)
{
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setAttribute(Qt::WA_OpaquePaintEvent);
}

// ---------------------------------------------------------------------------------------------
// State

void CurveView::setClip(const model::Clip& clip)
{
  // A clip from elsewhere (an undo during the drag, say) ends the drag: its steps were computed
  // from a clip that is no longer the current one.
  if (drag_ == DragMode::MoveKeys || drag_ == DragMode::MoveHandle)
  {
    if (!lastEmitted_ || !(*lastEmitted_ == clip))
    {
      drag_ = DragMode::None;
    }
  }
  const bool otherClip = clip.name != clip_.name;
  clip_ = clip;
  std::vector<std::string> names;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    names.push_back(primitive);
  }
  automatic_ = automaticCurveColours(names);
  std::set<KeyRef> kept;
  for (const KeyRef& ref : selection_)
  {
    if (findKey(clip_, ref) != nullptr)
    {
      kept.insert(ref);
    }
  }
  setSelection(std::move(kept));
  if (otherClip)
  {
    framed_ = false;
  }
  const bool hasKeys = std::any_of(clip_.curves.begin(), clip_.curves.end(),
                                   [](const auto& entry) { return !entry.second.empty(); });
  if (!framed_ && hasKeys)
  {
    frameAll();
    framed_ = true;
  }
  update();
}

void CurveView::setPlayhead(double seconds)
{
  if (std::isfinite(seconds) && seconds != playhead_)
  {
    playhead_ = seconds;
    update();
  }
}

void CurveView::setCurveVisible(const std::string& primitive, bool visible)
{
  if (visible)
  {
    hidden_.erase(primitive);
  }
  else
  {
    hidden_.insert(primitive);
    // Hidden keys cannot be seen, so they must not be edited by accident.
    std::set<KeyRef> kept;
    for (const KeyRef& ref : selection_)
    {
      if (ref.primitive != primitive)
      {
        kept.insert(ref);
      }
    }
    setSelection(std::move(kept));
  }
  update();
}

bool CurveView::isCurveVisible(const std::string& primitive) const
{
  return hidden_.count(primitive) == 0;
}

void CurveView::setCurveColour(const std::string& primitive, const QColor& colour)
{
  if (colour.isValid())
  {
    colours_[primitive] = colour;
  }
  else
  {
    colours_.erase(primitive);
  }
  update();
}

QColor CurveView::curveColour(const std::string& primitive) const
{
  if (const auto it = colours_.find(primitive); it != colours_.end())
  {
    return it->second;
  }
  const auto it = automatic_.find(primitive);
  return it != automatic_.end() ? it->second : automaticCurveColour(primitive);
}

void CurveView::setActiveCurves(const std::vector<std::string>& primitives)
{
  active_ = primitives;
}

std::vector<std::string> CurveView::targetCurves() const
{
  if (!active_.empty())
  {
    return active_;
  }
  std::vector<std::string> targets;
  for (const KeyRef& ref : selection_)
  {
    if (targets.empty() || targets.back() != ref.primitive) // selection_ is sorted by curve
    {
      targets.push_back(ref.primitive);
    }
  }
  if (targets.empty())
  {
    for (const auto& [primitive, curve] : clip_.curves)
    {
      if (isCurveVisible(primitive))
      {
        targets.push_back(primitive);
      }
    }
  }
  return targets;
}

void CurveView::setSnapping(bool on)
{
  if (on != snapping_)
  {
    snapping_ = on;
    emit snappingChanged(on);
  }
}

std::vector<KeyRef> CurveView::selectedKeys() const
{
  return {selection_.begin(), selection_.end()};
}

void CurveView::setSelectedKeys(const std::vector<KeyRef>& keys)
{
  std::set<KeyRef> selection;
  for (const KeyRef& ref : keys)
  {
    if (findKey(clip_, ref) != nullptr && isCurveVisible(ref.primitive))
    {
      selection.insert(ref);
    }
  }
  setSelection(std::move(selection));
}

void CurveView::setSelection(std::set<KeyRef> selection)
{
  if (selection != selection_)
  {
    selection_ = std::move(selection);
    update();
    emit selectionChanged();
  }
}

void CurveView::selectAll()
{
  std::set<KeyRef> all;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      for (std::size_t i = 0; i < curve.size(); ++i)
      {
        all.insert({primitive, i});
      }
    }
  }
  setSelection(std::move(all));
}

void CurveView::clearSelection() { setSelection({}); }

// ---------------------------------------------------------------------------------------------
// Mapping and framing

QRectF CurveView::plotRect() const
{
  return QRectF(0, rulerHeight, std::max(1, width()), std::max(1, height() - rulerHeight));
}

QRectF CurveView::visibleRange() const { return QRectF(t0_, v0_, t1_ - t0_, v1_ - v0_); }

void CurveView::setVisibleRange(double t0, double t1, double v0, double v1)
{
  // Degenerate or absurd ranges would make the mapping singular or the grid meaningless.
  constexpr double minSpan = 1e-6, maxSpan = 1e7;
  if (!(std::isfinite(t0) && std::isfinite(t1) && std::isfinite(v0) && std::isfinite(v1)) ||
      t1 - t0 < minSpan || v1 - v0 < minSpan || t1 - t0 > maxSpan || v1 - v0 > maxSpan)
  {
    return;
  }
  t0_ = t0;
  t1_ = t1;
  v0_ = v0;
  v1_ = v1;
  update();
}

QPointF CurveView::viewToScreen(QPointF tv) const
{
  const QRectF r = plotRect();
  return {r.left() + (tv.x() - t0_) / (t1_ - t0_) * r.width(),
          r.bottom() - (tv.y() - v0_) / (v1_ - v0_) * r.height()};
}

QPointF CurveView::screenToView(QPointF pixel) const
{
  const QRectF r = plotRect();
  return {t0_ + (pixel.x() - r.left()) / r.width() * (t1_ - t0_),
          v0_ + (r.bottom() - pixel.y()) / r.height() * (v1_ - v0_)};
}

void CurveView::frameAll()
{
  std::vector<KeyRef> all;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      for (std::size_t i = 0; i < curve.size(); ++i)
      {
        all.push_back({primitive, i});
      }
    }
  }
  frame(all);
}

void CurveView::frameSelected()
{
  if (selection_.empty())
  {
    frameAll();
    return;
  }
  frame(selectedKeys());
}

void CurveView::frame(const std::vector<KeyRef>& keys)
{
  double tMin = std::numeric_limits<double>::infinity(), tMax = -tMin;
  double vMin = tMin, vMax = -tMin;
  auto include = [&](double t, double v) {
    tMin = std::min(tMin, t);
    tMax = std::max(tMax, t);
    vMin = std::min(vMin, v);
    vMax = std::max(vMax, v);
  };
  std::set<std::string> curves;
  for (const KeyRef& ref : keys)
  {
    if (const model::Key* k = findKey(clip_, ref))
    {
      include(k->time, k->value);
      curves.insert(ref.primitive);
    }
  }
  if (curves.empty())
  {
    setVisibleRange(-0.1, std::max(1.0, clip_.endTime()) + 0.1, -0.1, 1.1);
    return;
  }
  // Bezier segments can overshoot their keys: include the curves between the framed keys.
  const double t0 = tMin, t1 = tMax;
  for (const std::string& primitive : curves)
  {
    const model::Curve& curve = clip_.curves.at(primitive);
    for (int i = 0; i <= 200 && t1 > t0; ++i)
    {
      const double t = t0 + (t1 - t0) * i / 200.0;
      if (t >= curve.startTime() && t <= curve.endTime())
      {
        include(t, curve.evaluate(t));
      }
    }
  }
  double dt = tMax - tMin, dv = vMax - vMin;
  if (dt < 1e-6)
  {
    tMin -= 0.5;
    tMax += 0.5;
    dt = 1;
  }
  if (dv < 1e-6)
  {
    vMin -= 0.5;
    vMax += 0.5;
    dv = 1;
  }
  // Margins; more on the left where the value labels sit.
  setVisibleRange(tMin - 0.12 * dt, tMax + 0.06 * dt, vMin - 0.1 * dv, vMax + 0.1 * dv);
}

std::optional<QPointF> CurveView::handlePosition(const KeyRef& ref, TangentSide side) const
{
  if (selection_.count(ref) == 0 || !isCurveVisible(ref.primitive))
  {
    return std::nullopt;
  }
  const model::Key* k = findKey(clip_, ref);
  if (k == nullptr)
  {
    return std::nullopt;
  }
  const auto& keys = clip_.curves.at(ref.primitive).keys();
  const model::Key* prev = ref.index > 0 ? &keys[ref.index - 1] : nullptr;
  const model::Key* next = ref.index + 1 < keys.size() ? &keys[ref.index + 1] : nullptr;
  // A handle is shown where it shapes a Bezier segment; an end key shows its outer handle too
  // (it sets the linear extrapolation's slope), as long as its inner segment is Bezier.
  const bool outBezier = k->interpolation == model::Interpolation::Bezier;
  const bool inBezier = prev ? prev->interpolation == model::Interpolation::Bezier : outBezier;
  if ((side == TangentSide::Out && !outBezier) || (side == TangentSide::In && !inBezier))
  {
    return std::nullopt;
  }
  const double inSpan = prev ? k->time - prev->time : (next ? next->time - k->time : 1.0);
  const double outSpan = next ? next->time - k->time : inSpan;
  if (side == TangentSide::Out)
  {
    return QPointF(k->time + outSpan / 3, k->value + k->outSlope * outSpan / 3);
  }
  return QPointF(k->time - inSpan / 3, k->value - k->inSlope * inSpan / 3);
}

// ---------------------------------------------------------------------------------------------
// Hit testing

CurveView::Hit CurveView::hitTest(QPointF pixel) const
{
  auto distance = [&](QPointF tv) {
    const QPointF d = viewToScreen(tv) - pixel;
    return std::hypot(d.x(), d.y());
  };
  // Handles first: they sit on top of the keys and are only there when asked for.
  Hit best;
  double bestDistance = handleHitRadius;
  for (const KeyRef& ref : selection_)
  {
    for (TangentSide side : {TangentSide::In, TangentSide::Out})
    {
      if (const auto h = handlePosition(ref, side))
      {
        const double d = distance(*h);
        if (d <= bestDistance)
        {
          best = {Hit::Kind::Handle, ref, side};
          bestDistance = d;
        }
      }
    }
  }
  if (best.kind != Hit::Kind::Nothing)
  {
    return best;
  }
  bestDistance = keyHitRadius;
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (!isCurveVisible(primitive))
    {
      continue;
    }
    for (std::size_t i = 0; i < curve.size(); ++i)
    {
      const model::Key& k = curve.keys()[i];
      const double d = distance({k.time, k.value});
      if (d <= bestDistance)
      {
        best = {Hit::Kind::Key, {primitive, i}, TangentSide::Out};
        bestDistance = d;
      }
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Edits

void CurveView::emitEdit(const model::Clip& after, const QString& action, int mergeId)
{
  lastEmitted_ = after;
  emit clipEdited(after, action, mergeId);
}

void CurveView::insertKeyAtPlayhead(const QString& primitive, double value)
{
  const std::string name = primitive.toStdString();
  std::vector<KeyRef> inserted;
  model::Clip after = insertKeys(clip_, {name}, playhead_, &inserted);
  after = moveKeys(after, inserted, 0, value - findKey(after, inserted.front())->value, 0);
  setSelection({inserted.begin(), inserted.end()});
  emitEdit(after, tr("Insert key"), 0);
}

void CurveView::insertKeysOnTargetCurves()
{
  const std::vector<std::string> targets = targetCurves();
  if (targets.empty())
  {
    return;
  }
  std::vector<KeyRef> inserted;
  const model::Clip after = insertKeys(clip_, targets, playhead_, &inserted);
  setSelection({inserted.begin(), inserted.end()});
  emitEdit(after, targets.size() == 1 ? tr("Insert key") : tr("Insert keys"), 0);
}

void CurveView::deleteSelectedKeys()
{
  if (selection_.empty())
  {
    return;
  }
  const QString action = selection_.size() == 1 ? tr("Delete key") : tr("Delete keys");
  const model::Clip after = removeKeys(clip_, selectedKeys());
  setSelection({});
  emitEdit(after, action, 0);
}

void CurveView::copySelectedKeys()
{
  if (!selection_.empty())
  {
    clipboard_ = copyKeys(clip_, selectedKeys());
  }
}

void CurveView::pasteKeys()
{
  if (clipboard_.empty())
  {
    return;
  }
  std::vector<KeyRef> pasted;
  const model::Clip after = mien::gui::pasteKeys(clip_, clipboard_, playhead_, &pasted);
  setSelection({pasted.begin(), pasted.end()});
  emitEdit(after, tr("Paste keys"), 0);
}

void CurveView::setSelectedInterpolation(model::Interpolation mode)
{
  if (!selection_.empty())
  {
    emitEdit(setInterpolation(clip_, selectedKeys(), mode), tr("Set interpolation"), 0);
  }
}

void CurveView::setSelectedHandleType(model::HandleType type)
{
  if (!selection_.empty())
  {
    emitEdit(setHandleType(clip_, selectedKeys(), type), tr("Set handle type"), 0);
  }
}

void CurveView::setTargetExtrapolation(model::Extrapolation pre, model::Extrapolation post)
{
  const std::vector<std::string> targets = targetCurves();
  const model::Clip after = setExtrapolation(clip_, targets, pre, post);
  if (!(after == clip_))
  {
    emitEdit(after, tr("Set extrapolation"), 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Mouse and keyboard

double CurveView::timeAtRuler(double x) const
{
  const double t = screenToView({x, 0}).x();
  return std::max(0.0, snapping_ ? snapToFrame(t, clip_.fps) : t);
}

void CurveView::mousePressEvent(QMouseEvent* event)
{
  const QPointF pixel = event->position();
  pressPixel_ = lastPixel_ = pixel;
  toggleOnRelease_ = selectOnlyOnRelease_ = false;
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (event->button() == Qt::MiddleButton ||
      (event->button() == Qt::LeftButton && (event->modifiers() & Qt::AltModifier)))
  {
    drag_ = DragMode::Pan;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton)
  {
    QWidget::mousePressEvent(event);
    return;
  }
  if (pixel.y() < rulerHeight)
  {
    drag_ = DragMode::Playhead;
    emit playheadRequested(timeAtRuler(pixel.x()));
    return;
  }
  pressHit_ = hitTest(pixel);
  drag_ = DragMode::Pending;
  switch (pressHit_.kind)
  {
  case Hit::Kind::Handle:
    pendingAs_ = DragMode::MoveHandle;
    break;
  case Hit::Kind::Key:
    pendingAs_ = DragMode::MoveKeys;
    if (selection_.count(pressHit_.key) == 0)
    {
      std::set<KeyRef> selection = shift ? selection_ : std::set<KeyRef>{};
      selection.insert(pressHit_.key);
      setSelection(std::move(selection));
    }
    else
    {
      // Already selected: the press may start moving the whole selection, so what a click
      // means (toggle off / select only this) is decided on release.
      (shift ? toggleOnRelease_ : selectOnlyOnRelease_) = true;
    }
    break;
  case Hit::Kind::Nothing:
    pendingAs_ = DragMode::BoxSelect;
    boxAdds_ = shift;
    break;
  }
}

void CurveView::mouseMoveEvent(QMouseEvent* event)
{
  const QPointF pixel = event->position();
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  if (drag_ == DragMode::Pending)
  {
    const QPointF d = pixel - pressPixel_;
    if (std::hypot(d.x(), d.y()) < dragThreshold)
    {
      return;
    }
    drag_ = pendingAs_;
    dragClip_ = clip_;
    dragKeys_ = selectedKeys();
    dragMergeId_ = newMergeId();
    lastEmitted_.reset();
    selectionBeforeBox_ = boxAdds_ ? selection_ : std::set<KeyRef>{};
  }
  switch (drag_)
  {
  case DragMode::MoveKeys:
    dragKeys(pixel, shift);
    break;
  case DragMode::MoveHandle:
    dragHandle(pixel);
    break;
  case DragMode::BoxSelect: {
    const QRectF box = QRectF(pressPixel_, pixel).normalized();
    std::set<KeyRef> selection = selectionBeforeBox_;
    for (const auto& [primitive, curve] : clip_.curves)
    {
      for (std::size_t i = 0; i < curve.size() && isCurveVisible(primitive); ++i)
      {
        if (box.contains(viewToScreen({curve.keys()[i].time, curve.keys()[i].value})))
        {
          selection.insert({primitive, i});
        }
      }
    }
    setSelection(std::move(selection));
    update();
    break;
  }
  case DragMode::Pan: {
    const QPointF before = screenToView(lastPixel_), after = screenToView(pixel);
    const QPointF shiftBy = before - after;
    setVisibleRange(t0_ + shiftBy.x(), t1_ + shiftBy.x(), v0_ + shiftBy.y(), v1_ + shiftBy.y());
    break;
  }
  case DragMode::Playhead:
    emit playheadRequested(timeAtRuler(pixel.x()));
    break;
  case DragMode::None:
  case DragMode::Pending:
    break;
  }
  lastPixel_ = pixel;
}

void CurveView::dragKeys(QPointF pixel, bool constrain)
{
  QPointF d = pixel - pressPixel_;
  if (constrain)
  {
    (std::abs(d.x()) >= std::abs(d.y()) ? d.ry() : d.rx()) = 0;
  }
  const QRectF r = plotRect();
  const double dt = d.x() / r.width() * (t1_ - t0_);
  const double dv = -d.y() / r.height() * (v1_ - v0_);
  std::vector<KeyRef> moved;
  const model::Clip after = moveKeys(dragClip_, dragKeys_, dt, dv, snapping_ ? clip_.fps : 0, &moved);
  if (lastEmitted_ && *lastEmitted_ == after)
  {
    return; // a step within one frame that snapping swallowed
  }
  setSelection({moved.begin(), moved.end()});
  emitEdit(after, dragKeys_.size() == 1 ? tr("Move key") : tr("Move keys"), dragMergeId_);
}

void CurveView::dragHandle(QPointF pixel)
{
  const model::Key* k = findKey(dragClip_, pressHit_.key);
  if (k == nullptr)
  {
    return;
  }
  const QPointF tv = screenToView(pixel);
  // A handle cannot cross its key in time: the slope is taken from the side it belongs to.
  const double minDt = 1e-6 * (t1_ - t0_);
  const double slope = pressHit_.side == TangentSide::Out
                         ? (tv.y() - k->value) / std::max(tv.x() - k->time, minDt)
                         : (k->value - tv.y()) / std::max(k->time - tv.x(), minDt);
  const model::Clip after =
    setTangent(dragClip_, pressHit_.key, pressHit_.side, std::clamp(slope, -maxSlope, maxSlope));
  if (lastEmitted_ && *lastEmitted_ == after)
  {
    return;
  }
  emitEdit(after, tr("Move handle"), dragMergeId_);
}

void CurveView::mouseReleaseEvent(QMouseEvent* event)
{
  if (drag_ == DragMode::Pending)
  {
    // A click, not a drag.
    if (pendingAs_ == DragMode::MoveKeys)
    {
      if (toggleOnRelease_)
      {
        std::set<KeyRef> selection = selection_;
        selection.erase(pressHit_.key);
        setSelection(std::move(selection));
      }
      else if (selectOnlyOnRelease_)
      {
        setSelection({pressHit_.key});
      }
    }
    else if (pendingAs_ == DragMode::BoxSelect && !boxAdds_)
    {
      setSelection({});
    }
  }
  if (drag_ == DragMode::Pan)
  {
    unsetCursor();
  }
  drag_ = DragMode::None;
  update();
  QWidget::mouseReleaseEvent(event);
}

void CurveView::wheelEvent(QWheelEvent* event)
{
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0)
  {
    event->ignore();
    return;
  }
  const double factor = std::pow(0.85, steps); // < 1 zooms in
  const QPointF anchor = screenToView(event->position());
  const bool timeOnly = event->modifiers() & Qt::ShiftModifier;
  const bool valueOnly = event->modifiers() & Qt::ControlModifier;
  const double ft = valueOnly ? 1.0 : factor, fv = timeOnly ? 1.0 : factor;
  setVisibleRange(anchor.x() - (anchor.x() - t0_) * ft, anchor.x() + (t1_ - anchor.x()) * ft,
                  anchor.y() - (anchor.y() - v0_) * fv, anchor.y() + (v1_ - anchor.y()) * fv);
  event->accept();
}

void CurveView::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Escape &&
      (drag_ == DragMode::MoveKeys || drag_ == DragMode::MoveHandle))
  {
    // Cancel: the clip as it was, under the drag's mergeId, so the undo step nets to nothing.
    if (lastEmitted_ && !(*lastEmitted_ == dragClip_))
    {
      emitEdit(dragClip_, drag_ == DragMode::MoveKeys ? tr("Move keys") : tr("Move handle"),
               dragMergeId_);
    }
    setSelection({dragKeys_.begin(), dragKeys_.end()});
    drag_ = DragMode::None;
    update();
  }
  else if (event->matches(QKeySequence::Copy))
  {
    copySelectedKeys();
  }
  else if (event->matches(QKeySequence::Paste))
  {
    pasteKeys();
  }
  else if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace)
  {
    deleteSelectedKeys();
  }
  else if (event->key() == Qt::Key_A && event->modifiers() == Qt::NoModifier)
  {
    selectAll();
  }
  else if (event->key() == Qt::Key_A && event->modifiers() == Qt::AltModifier)
  {
    clearSelection();
  }
  else if (event->key() == Qt::Key_F)
  {
    frameSelected();
  }
  else if (event->key() == Qt::Key_Home)
  {
    frameAll();
  }
  else
  {
    QWidget::keyPressEvent(event);
  }
}

// ---------------------------------------------------------------------------------------------
// Painting

void CurveView::paintEvent(QPaintEvent*)
{
  QPainter p(this);
  p.fillRect(rect(), backgroundColour);
  const QRectF plot = plotRect();
  p.save();
  p.setClipRect(plot);
  drawGrid(p);
  p.setRenderHint(QPainter::Antialiasing);
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive) && !curve.empty())
    {
      drawCurve(p, primitive, curve);
    }
  }
  for (const auto& [primitive, curve] : clip_.curves)
  {
    if (isCurveVisible(primitive))
    {
      drawKeys(p, primitive, curve);
    }
  }
  p.setRenderHint(QPainter::Antialiasing, false);
  const double x = viewToScreen({playhead_, 0}).x();
  p.setPen(QPen(playheadColour, 2));
  p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  if (drag_ == DragMode::BoxSelect)
  {
    p.setPen(QPen(QColor(255, 255, 255, 180), 1, Qt::DashLine));
    p.setBrush(QColor(255, 255, 255, 24));
    p.drawRect(QRectF(pressPixel_, lastPixel_).normalized());
  }
  p.restore();
  drawRuler(p);
}

void CurveView::drawGrid(QPainter& p) const
{
  const QRectF plot = plotRect();
  const double pxPerSecond = plot.width() / (t1_ - t0_);
  const double pxPerValue = plot.height() / (v1_ - v0_);

  // Outside the clip's time span (0 .. last key) is a shade darker, as Blender dims frames
  // outside the scene range.
  const double left = viewToScreen({0, 0}).x();
  const double right = viewToScreen({std::max(clip_.endTime(), 0.0), 0}).x();
  p.fillRect(QRectF(plot.left(), plot.top(), std::clamp(left - plot.left(), 0.0, plot.width()),
                    plot.height()),
             outsideClipColour);
  if (right < plot.right())
  {
    p.fillRect(QRectF(std::max(right, plot.left()), plot.top(),
                      plot.right() - std::max(right, plot.left()), plot.height()),
               outsideClipColour);
  }

  // Frame lines when frames are far enough apart to tell apart.
  if (clip_.fps > 0 && pxPerSecond / clip_.fps >= 8)
  {
    p.setPen(minorGridColour);
    for (double f : ticksBetween(t0_ * clip_.fps, t1_ * clip_.fps, 1))
    {
      const double x = viewToScreen({f / clip_.fps, 0}).x();
      p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    }
  }
  const double timeStep = niceStep(80 / pxPerSecond);
  p.setPen(majorGridColour);
  for (double t : ticksBetween(t0_, t1_, timeStep))
  {
    const double x = viewToScreen({t, 0}).x();
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
  const double valueStep = niceStep(36 / pxPerValue);
  p.setPen(minorGridColour);
  for (double v : ticksBetween(v0_, v1_, valueStep / 2))
  {
    const double y = viewToScreen({0, v}).y();
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  const std::vector<double> values = ticksBetween(v0_, v1_, valueStep);
  for (double v : values)
  {
    const double y = viewToScreen({0, v}).y();
    p.setPen(v == 0 ? zeroLineColour : majorGridColour);
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
  }
  // Value labels down the left edge, on a strip so curves passing under stay readable.
  QFont font = p.font();
  font.setPointSizeF(8);
  p.setFont(font);
  const double labelWidth = 44;
  p.fillRect(QRectF(plot.left(), plot.top(), labelWidth, plot.height()),
             QColor(0x22, 0x22, 0x22, 200));
  p.setPen(labelColour);
  for (double v : values)
  {
    const double y = viewToScreen({0, v}).y();
    p.drawText(QRectF(plot.left() + 2, y - 8, labelWidth - 6, 16), Qt::AlignRight | Qt::AlignVCenter,
               tickLabel(v, valueStep));
  }
}

void CurveView::drawCurve(QPainter& p, const std::string& primitive, const model::Curve& curve) const
{
  const QRectF plot = plotRect();
  const double start = curve.startTime(), end = curve.endTime();
  const double period = end - start;
  // Samples every two pixels, plus each key time (and a hair before it, for Constant steps)
  // in every visible cycle, so corners and steps are drawn sharp.
  std::vector<double> times;
  const int samples = std::max(2, static_cast<int>(plot.width() / 2));
  for (int i = 0; i <= samples; ++i)
  {
    times.push_back(t0_ + (t1_ - t0_) * i / samples);
  }
  const double hair = (t1_ - t0_) * 1e-6;
  auto addKeyTimes = [&](double offset) {
    for (const model::Key& k : curve.keys())
    {
      const double t = k.time + offset;
      if (t >= t0_ - hair && t <= t1_ + hair)
      {
        times.push_back(t);
        times.push_back(t - hair);
      }
    }
  };
  addKeyTimes(0);
  const bool cycles = (curve.preExtrapolation() == model::Extrapolation::Cycle ||
                       curve.postExtrapolation() == model::Extrapolation::Cycle) &&
                      period > 0 && (t1_ - t0_) / period < 200;
  if (cycles)
  {
    const double first = std::floor((t0_ - start) / period), last = std::ceil((t1_ - start) / period);
    for (double c = first; c <= last; ++c)
    {
      if (c != 0)
      {
        addKeyTimes(c * period);
      }
    }
  }
  times.push_back(start);
  times.push_back(end);
  std::sort(times.begin(), times.end());

  QPainterPath before, inside, after;
  auto extend = [&](QPainterPath& path, double t) {
    const QPointF pt = clampPixel(viewToScreen({t, curve.evaluate(t)}));
    if (path.elementCount() == 0)
    {
      path.moveTo(pt);
    }
    else
    {
      path.lineTo(pt);
    }
  };
  for (double t : times)
  {
    if (t <= start)
    {
      extend(before, t);
    }
    if (t >= start && t <= end)
    {
      extend(inside, t);
    }
    if (t >= end)
    {
      extend(after, t);
    }
  }
  const QColor colour = curveColour(primitive);
  bool hasSelection = false;
  for (const KeyRef& ref : selection_)
  {
    hasSelection = hasSelection || ref.primitive == primitive;
  }
  p.setBrush(Qt::NoBrush);
  QColor dim = colour;
  dim.setAlpha(150);
  QPen dashed(dim, 1.3, Qt::DashLine);
  p.setPen(dashed);
  p.drawPath(before);
  p.drawPath(after);
  p.setPen(QPen(colour, hasSelection ? 2.2 : 1.6));
  p.drawPath(inside);
}

void CurveView::drawKeys(QPainter& p, const std::string& primitive, const model::Curve& curve) const
{
  // Handles under the keys.
  for (std::size_t i = 0; i < curve.size(); ++i)
  {
    const KeyRef ref{primitive, i};
    if (selection_.count(ref) == 0)
    {
      continue;
    }
    const model::Key& k = curve.keys()[i];
    const QPointF keyPixel = viewToScreen({k.time, k.value});
    const QColor colour = handleColour(k.handle);
    for (TangentSide side : {TangentSide::In, TangentSide::Out})
    {
      if (const auto h = handlePosition(ref, side))
      {
        const QPointF knob = clampPixel(viewToScreen(*h));
        p.setPen(QPen(colour, 1.2));
        p.drawLine(keyPixel, knob);
        p.setPen(QPen(QColor(0x10, 0x10, 0x10), 1));
        p.setBrush(colour);
        p.drawEllipse(knob, 3.5, 3.5);
      }
    }
  }
  for (std::size_t i = 0; i < curve.size(); ++i)
  {
    const model::Key& k = curve.keys()[i];
    const QPointF pixel = viewToScreen({k.time, k.value});
    const bool selected = selection_.count({primitive, i}) != 0;
    p.setPen(QPen(selected ? QColor(0xff, 0xf0, 0xd8) : keyOutlineColour, 1.2));
    p.setBrush(selected ? selectedKeyColour : keyColour);
    // Diamonds for keys whose segment is stepped, circles otherwise (as in Natron's editor).
    if (k.interpolation == model::Interpolation::Constant)
    {
      const double r = selected ? 5 : 4.5;
      const QPointF pts[4] = {pixel + QPointF(0, -r), pixel + QPointF(r, 0),
                              pixel + QPointF(0, r), pixel + QPointF(-r, 0)};
      p.drawPolygon(pts, 4);
    }
    else
    {
      const double r = selected ? 4.5 : 3.8;
      p.drawEllipse(pixel, r, r);
    }
  }
}

void CurveView::drawRuler(QPainter& p) const
{
  const QRectF ruler(0, 0, width(), rulerHeight);
  p.fillRect(ruler, rulerColour);
  p.setPen(QColor(0x12, 0x12, 0x12));
  p.drawLine(ruler.bottomLeft(), ruler.bottomRight());
  const QRectF plot = plotRect();
  const double pxPerSecond = plot.width() / (t1_ - t0_);
  QFont font = p.font();
  font.setPointSizeF(8);
  p.setFont(font);
  if (clip_.fps > 0 && pxPerSecond / clip_.fps >= 4)
  {
    p.setPen(QColor(0x55, 0x55, 0x55));
    for (double f : ticksBetween(t0_ * clip_.fps, t1_ * clip_.fps, 1))
    {
      const double x = viewToScreen({f / clip_.fps, 0}).x();
      p.drawLine(QPointF(x, rulerHeight - 4), QPointF(x, rulerHeight - 1));
    }
  }
  const double step = niceStep(80 / pxPerSecond);
  for (double t : ticksBetween(t0_ - step, t1_ + step, step))
  {
    const double x = viewToScreen({t, 0}).x();
    p.setPen(QColor(0x70, 0x70, 0x70));
    p.drawLine(QPointF(x, rulerHeight - 8), QPointF(x, rulerHeight - 1));
    p.setPen(labelColour);
    p.drawText(QRectF(x + 3, 0, 80, rulerHeight - 4), Qt::AlignLeft | Qt::AlignVCenter,
               tickLabel(t, step) + QStringLiteral(" s"));
  }
  // The playhead's badge shows its frame number.
  const double x = viewToScreen({playhead_, 0}).x();
  const QString frame = QString::number(std::llround(playhead_ * clip_.fps));
  const double w = p.fontMetrics().horizontalAdvance(frame) + 10;
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(playheadColour);
  p.drawRoundedRect(QRectF(x - w / 2, 2, w, rulerHeight - 5), 3, 3);
  p.setPen(Qt::white);
  p.drawText(QRectF(x - w / 2, 2, w, rulerHeight - 5), Qt::AlignCenter, frame);
  p.setRenderHint(QPainter::Antialiasing, false);
}

} // namespace mien::gui
