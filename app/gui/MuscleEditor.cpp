#include "gui/MuscleEditor.h"

#include "gui/MuscleListPanel.h"
#include "gui/PivotPanel.h"
#include "gui/Session.h"
#include "gui/TagPanel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace mien::gui
{

MuscleEditor::MuscleEditor(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(makeToolRow());
  const auto isSymmetric = [this] { return symmetric(); };
  list_ = new MuscleListPanel(session_, isSymmetric, this);
  tags_ = new TagPanel(session_);
  pivots_ = new PivotPanel(session_, isSymmetric);
  layout->addWidget(list_, 2);
  layout->addWidget(makePages(), 3);

  connect(list_, &MuscleListPanel::selectedMuscleChanged, this, &MuscleEditor::selectedMuscleChanged);
  connect(list_, &MuscleListPanel::message, this, &MuscleEditor::message);
  connect(tags_, &TagPanel::brushChanged, this, &MuscleEditor::brushChanged);
  connect(tags_, &TagPanel::message, this, &MuscleEditor::message);
  connectSession();
  list_->refreshList();
  pivots_->showPivots();
  tags_->refreshTagList();
}

QLayout* MuscleEditor::makeToolRow()
{
  // The viewport's tool for this editor.
  auto* tools = new QHBoxLayout;
  auto* toolGroup = new QButtonGroup(this);
  const auto toolButton = [&](const QString& text, const QString& tip, FaceViewport::Tool tool) {
    auto* b = new QToolButton;
    b->setText(text);
    b->setToolTip(tip);
    b->setCheckable(true);
    b->setObjectName(QString("tool:%1").arg(static_cast<int>(tool)));
    toolGroup->addButton(b);
    tools->addWidget(b);
    connect(b, &QToolButton::toggled, this, [this, tool](bool on) {
      if (on)
      {
        emit toolRequested(tool);
      }
    });
    return b;
  };
  toolButton(tr("Camera"), tr("Drags move the camera"), FaceViewport::Tool::Camera)->setChecked(true);
  toolButton(tr("Handles"),
             tr("Drag a muscle's head (on the skin) or tail, the selected sphincter's centre and axes or sheet's edge, "
                "fibre end and corners, or a pivot (green cubes: jaw hinge, lids, neck), in the view"),
             FaceViewport::Tool::Muscles);
  toolButton(tr("Paint tag"), tr("Paint the tag's weights (Ctrl erases, Shift-drag selects a box)"),
             FaceViewport::Tool::TagBrush);
  tools->addStretch();
  symmetric_ = new QCheckBox(tr("Symmetric"));
  symmetric_->setToolTip(tr("Edits move the partner muscle on the other side too"));
  symmetric_->setChecked(true);
  tools->addWidget(symmetric_);
  return tools;
}

QWidget* MuscleEditor::makePages()
{
  auto* tabs = new QTabWidget;
  // Each page scrolls, so the dock fits small screens.
  const auto scrolled = [](QWidget* page) {
    auto* area = new QScrollArea;
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(page);
    return area;
  };
  tabs->addTab(scrolled(list_->propertyPage()), tr("Muscle"));
  tabs->addTab(scrolled(tags_), tr("Tags"));
  tabs->addTab(scrolled(pivots_), tr("Pivots"));
  return tabs;
}

void MuscleEditor::connectSession()
{
  // refreshList reuses the rows' items: a moved handle only resets texts, no widget is rebuilt.
  connect(&session_, &Session::rigChanged, this, [this] {
    list_->refreshList();
    pivots_->showPivots();
  });
  connect(&session_, &Session::tagsChanged, tags_, &TagPanel::refreshTagList);
  connect(&session_, &Session::vocabulariesChanged, list_, &MuscleListPanel::refreshProperties);
  connect(&session_, &Session::documentReplaced, this, [this] {
    list_->documentReplaced();
    pivots_->showPivots();
    tags_->refreshTagList();
    list_->selectMuscle(-1);
  });
}

int MuscleEditor::selectedMuscle() const
{
  return list_->selectedMuscle();
}
void MuscleEditor::selectMuscle(int index)
{
  list_->selectMuscle(index);
}
bool MuscleEditor::symmetric() const
{
  return symmetric_->isChecked();
}
void MuscleEditor::setSymmetric(bool on)
{
  symmetric_->setChecked(on);
}
QString MuscleEditor::activeTag() const
{
  return tags_->activeTag();
}
QTableWidget* MuscleEditor::table() const
{
  return list_->table();
}

void MuscleEditor::addMuscle(model::MuscleKind kind)
{
  list_->addMuscle(kind);
}
void MuscleEditor::duplicateMuscle()
{
  list_->duplicateMuscle();
}
void MuscleEditor::deleteMuscle()
{
  list_->deleteMuscle();
}
void MuscleEditor::moveMuscle(int by)
{
  list_->moveMuscle(by);
}
void MuscleEditor::renameMuscle(const QString& name)
{
  list_->renameMuscle(name);
}
void MuscleEditor::mirrorMuscle()
{
  list_->mirrorMuscle();
}

void MuscleEditor::handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId)
{
  list_->handleDragged(muscle, head, position, mergeId);
}

void MuscleEditor::shapeHandleDragged(int muscle, model::MuscleHandle handle, const Eigen::Vector3f& position,
                                      int mergeId)
{
  list_->shapeHandleDragged(muscle, handle, position, mergeId);
}

void MuscleEditor::pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId)
{
  pivots_->pivotDragged(pivot, position, mergeId);
}

void MuscleEditor::brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase,
                               int mergeId)
{
  tags_->brushStroke(vertices, strength, erase, mergeId);
}

void MuscleEditor::setPose(const model::PrimitiveValues& values)
{
  list_->setPose(values);
}

} // namespace mien::gui
