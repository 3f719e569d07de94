#include "gui/curves/CurveEditorPanel.h"

#include "gui/ToolBarAction.h"
#include "gui/curves/CurveView.h"
#include "gui/curves/TimelineWidget.h"
#include "gui/curves/TransportBar.h"

#include <QAction>
#include <QColorDialog>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPalette>
#include <QPixmap>
#include <QSignalBlocker>
#include <QSplitter>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace mien::gui
{

namespace
{

QIcon swatch(const QColor& colour)
{
  QPixmap pixmap(12, 12);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setPen(QColor(0x10, 0x10, 0x10));
  p.setBrush(colour);
  p.drawRect(0, 0, 11, 11);
  return QIcon(pixmap);
}

// Item data: the primitive name, so renaming the text (translations, decorations) is harmless.
constexpr int primitiveRole = Qt::UserRole;

} // namespace

CurveEditorPanel::CurveEditorPanel(QWidget* parent)
  : QWidget(parent)
  , view_(new CurveView(this))
  , timeline_(new TimelineWidget(this))
  , transport_(new TransportBar(this))
  , list_(new QTreeWidget(this))
  , toolBar_(new QToolBar(this))
  , typeBar_(new QToolBar(this))
  , pre_(new QComboBox(this))
  , post_(new QComboBox(this))
{
  // Two rows: what acts on keys and the view, then what sets the keys' and curves' types. One
  // row would not fit beside a viewport.
  for (QToolBar* bar : {toolBar_, typeBar_})
  {
    bar->setIconSize(QSize(16, 16));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  }
  buildToolBar();
  buildTypeBar();
  buildList();
  buildLayout();
  connectParts();
  applyDarkPalette();
}

void CurveEditorPanel::buildToolBar()
{
  QToolBar* bar = toolBar_;
  addToolBarAction(bar, this, tr("Frame all"), tr("Show every key (Home)"), [this] { view_->frameAll(); });
  addToolBarAction(bar, this, tr("Frame selected"), tr("Show the selected keys (F)"),
                   [this] { view_->frameSelected(); });
  bar->addSeparator();
  addToolBarAction(bar, this, tr("Insert key"), tr("Key the selected curves at the playhead"),
                   [this] { insertKeys(); });
  addToolBarAction(bar, this, tr("Key pose"), tr("Key every primitive at the playhead"),
                   [this] { emit keyPoseRequested(); });
  addToolBarAction(bar, this, tr("Delete"), tr("Delete the selected keys (Delete)"),
                   [this] { view_->deleteSelectedKeys(); });
  bar->addSeparator();
  QAction* snap = bar->addAction(tr("Snap to frames"));
  snap->setCheckable(true);
  snap->setChecked(view_->snapping());
  snap->setToolTip(tr("Moved keys and the playhead land on whole frames"));
  connect(snap, &QAction::toggled, view_, &CurveView::setSnapping);
  connect(view_, &CurveView::snappingChanged, snap, &QAction::setChecked);
}

void CurveEditorPanel::buildTypeBar()
{
  QToolBar* bar = typeBar_;
  bar->addWidget(new QLabel(tr(" Interpolation "), this));
  addToolBarAction(bar, this, tr("Constant"), tr("Selected keys: hold the value"),
                   [this] { view_->setSelectedInterpolation(model::Interpolation::Constant); });
  addToolBarAction(bar, this, tr("Linear"), tr("Selected keys: straight line to the next key"),
                   [this] { view_->setSelectedInterpolation(model::Interpolation::Linear); });
  addToolBarAction(bar, this, tr("Bezier"), tr("Selected keys: smooth curve with handles"),
                   [this] { view_->setSelectedInterpolation(model::Interpolation::Bezier); });
  bar->addSeparator();
  bar->addWidget(new QLabel(tr(" Handles "), this));
  addToolBarAction(bar, this, tr("Free"), tr("Selected keys: independent handles"),
                   [this] { view_->setSelectedHandleType(model::HandleType::Free); });
  addToolBarAction(bar, this, tr("Aligned"), tr("Selected keys: both handles on one line"),
                   [this] { view_->setSelectedHandleType(model::HandleType::Aligned); });
  addToolBarAction(bar, this, tr("Auto"), tr("Selected keys: smooth automatic handles"),
                   [this] { view_->setSelectedHandleType(model::HandleType::Auto); });
  addToolBarAction(bar, this, tr("Auto clamped"), tr("Selected keys: automatic handles that never overshoot"),
                   [this] { view_->setSelectedHandleType(model::HandleType::AutoClamped); });
  bar->addSeparator();
  for (QComboBox* box : {pre_, post_})
  {
    box->addItem(tr("Constant"), static_cast<int>(model::Extrapolation::Constant));
    box->addItem(tr("Linear"), static_cast<int>(model::Extrapolation::Linear));
    box->addItem(tr("Cycle"), static_cast<int>(model::Extrapolation::Cycle));
    connect(box, &QComboBox::activated, this, [this] { extrapolationChosen(); });
  }
  pre_->setToolTip(tr("Before the first key (selected curves)"));
  post_->setToolTip(tr("After the last key (selected curves)"));
  bar->addWidget(new QLabel(tr(" Before "), this));
  bar->addWidget(pre_);
  bar->addWidget(new QLabel(tr(" After "), this));
  bar->addWidget(post_);
}

void CurveEditorPanel::buildList()
{
  list_->setHeaderHidden(true);
  list_->setRootIsDecorated(false);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->setToolTip(tr("Checked curves are shown; selected ones get new keys. Double-click for "
                       "a colour."));
  list_->setMinimumWidth(120);
  connect(list_, &QTreeWidget::itemSelectionChanged, this, [this] { listSelectionChanged(); });
  connect(list_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item) { listItemChanged(item); });
  connect(list_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) { chooseColour(item); });
}

void CurveEditorPanel::buildLayout()
{
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(list_);
  splitter->addWidget(view_);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({150, 600});

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(toolBar_);
  layout->addWidget(typeBar_);
  layout->addWidget(splitter, 1);
  layout->addWidget(timeline_);
  layout->addWidget(transport_);
}

void CurveEditorPanel::connectParts()
{
  connect(view_, &CurveView::clipEdited, this, &CurveEditorPanel::clipEdited);
  connect(view_, &CurveView::playheadRequested, this, &CurveEditorPanel::playheadRequested);
  connect(view_, &CurveView::selectionChanged, this, [this] { showTargetExtrapolation(); });
  connect(timeline_, &TimelineWidget::playheadRequested, this, &CurveEditorPanel::playheadRequested);
  connect(transport_, &TransportBar::playToggled, this, &CurveEditorPanel::playToggled);
  connect(transport_, &TransportBar::loopToggled, this, &CurveEditorPanel::loopToggled);
  connect(transport_, &TransportBar::fpsEdited, this, &CurveEditorPanel::fpsEdited);
  connect(transport_, &TransportBar::lengthEdited, this, [this](double seconds) {
    timeline_->setLength(seconds);
    transport_->setLength(timeline_->shownEnd()); // never shows less than the clip
  });
}

void CurveEditorPanel::applyDarkPalette()
{
  // A dark theme like Blender's, for the panel only: the graph is dark and the list beside it
  // should not glare. The application may still restyle everything.
  QPalette dark = palette();
  dark.setColor(QPalette::Window, QColor(0x30, 0x30, 0x30));
  dark.setColor(QPalette::WindowText, QColor(0xd8, 0xd8, 0xd8));
  dark.setColor(QPalette::Base, QColor(0x26, 0x26, 0x26));
  dark.setColor(QPalette::AlternateBase, QColor(0x2c, 0x2c, 0x2c));
  dark.setColor(QPalette::Text, QColor(0xd8, 0xd8, 0xd8));
  dark.setColor(QPalette::Button, QColor(0x3c, 0x3c, 0x3c));
  dark.setColor(QPalette::ButtonText, QColor(0xe0, 0xe0, 0xe0));
  dark.setColor(QPalette::Highlight, QColor(0x4c, 0x72, 0xb0));
  dark.setColor(QPalette::HighlightedText, Qt::white);
  dark.setColor(QPalette::ToolTipBase, QColor(0x20, 0x20, 0x20));
  dark.setColor(QPalette::ToolTipText, QColor(0xe0, 0xe0, 0xe0));
  dark.setColor(QPalette::Disabled, QPalette::Text, QColor(0x80, 0x80, 0x80));
  dark.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(0x80, 0x80, 0x80));
  dark.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x80, 0x80, 0x80));
  setPalette(dark);
  setAutoFillBackground(true);
}

void CurveEditorPanel::setClip(const model::Clip& clip)
{
  view_->setClip(clip);
  timeline_->setClip(clip);
  transport_->setFps(clip.fps);
  transport_->setLength(timeline_->shownEnd());
  rebuildList();
  showTargetExtrapolation();
}

const model::Clip& CurveEditorPanel::currentClip() const
{
  return view_->currentClip();
}

double CurveEditorPanel::playbackEnd() const
{
  return timeline_->shownEnd();
}

void CurveEditorPanel::setPlayhead(double seconds)
{
  view_->setPlayhead(seconds);
  timeline_->setTime(seconds);
  transport_->setTime(seconds);
}

void CurveEditorPanel::setPlaying(bool playing)
{
  transport_->setPlaying(playing);
}

void CurveEditorPanel::setLooping(bool looping)
{
  transport_->setLooping(looping);
}

void CurveEditorPanel::insertKeys()
{
  view_->insertKeysOnTargetCurves();
}

void CurveEditorPanel::rebuildList()
{
  // Only when the set of curves changed: rebuilding on every drag step would lose the list's
  // selection and scroll position.
  std::vector<std::string> names;
  for (const auto& [primitive, curve] : view_->currentClip().curves)
  {
    names.push_back(primitive);
  }
  std::vector<std::string> shown;
  for (int i = 0; i < list_->topLevelItemCount(); ++i)
  {
    shown.push_back(list_->topLevelItem(i)->data(0, primitiveRole).toString().toStdString());
  }
  if (names == shown)
  {
    return;
  }
  const QSignalBlocker block(list_);
  std::vector<std::string> active;
  for (QTreeWidgetItem* item : list_->selectedItems())
  {
    active.push_back(item->data(0, primitiveRole).toString().toStdString());
  }
  list_->clear();
  for (const std::string& name : names)
  {
    auto* item = new QTreeWidgetItem(list_, {QString::fromStdString(name)});
    item->setData(0, primitiveRole, QString::fromStdString(name));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, view_->isCurveVisible(name) ? Qt::Checked : Qt::Unchecked);
    item->setIcon(0, swatch(view_->curveColour(name)));
    item->setSelected(std::find(active.begin(), active.end(), name) != active.end());
  }
  listSelectionChanged();
}

void CurveEditorPanel::listSelectionChanged()
{
  std::vector<std::string> active;
  for (QTreeWidgetItem* item : list_->selectedItems())
  {
    active.push_back(item->data(0, primitiveRole).toString().toStdString());
  }
  std::sort(active.begin(), active.end());
  view_->setActiveCurves(active);
  showTargetExtrapolation();
}

void CurveEditorPanel::listItemChanged(QTreeWidgetItem* item)
{
  view_->setCurveVisible(item->data(0, primitiveRole).toString().toStdString(), item->checkState(0) == Qt::Checked);
}

void CurveEditorPanel::chooseColour(QTreeWidgetItem* item)
{
  const std::string name = item->data(0, primitiveRole).toString().toStdString();
  const QColor colour = QColorDialog::getColor(view_->curveColour(name), this, tr("Curve colour"));
  if (colour.isValid())
  {
    view_->setCurveColour(name, colour);
    const QSignalBlocker block(list_);
    item->setIcon(0, swatch(colour));
  }
}

void CurveEditorPanel::showTargetExtrapolation()
{
  // The combos show the first target curve's settings; choosing applies to all targets.
  const auto targets = view_->targetCurves();
  const auto& curves = view_->currentClip().curves;
  const auto it = targets.empty() ? curves.end() : curves.find(targets.front());
  pre_->setEnabled(it != curves.end());
  post_->setEnabled(it != curves.end());
  if (it != curves.end())
  {
    const QSignalBlocker blockPre(pre_), blockPost(post_);
    pre_->setCurrentIndex(pre_->findData(static_cast<int>(it->second.preExtrapolation())));
    post_->setCurrentIndex(post_->findData(static_cast<int>(it->second.postExtrapolation())));
  }
}

void CurveEditorPanel::extrapolationChosen()
{
  view_->setTargetExtrapolation(static_cast<model::Extrapolation>(pre_->currentData().toInt()),
                                static_cast<model::Extrapolation>(post_->currentData().toInt()));
}

} // namespace mien::gui
