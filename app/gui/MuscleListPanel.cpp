// The muscle editor's list of muscles and the selected one's property page (see
// MuscleListPanel.h).

#include "gui/MuscleListPanel.h"

#include "gui/MergeId.h"
#include "gui/MusclePropertyPage.h"
#include "gui/Session.h"
#include "gui/ToolBarAction.h"
#include "model/document/RigEdits.h"

#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace mien::gui
{

MuscleListPanel::MuscleListPanel(Session& session, std::function<bool()> symmetric, QWidget* parent)
  : QWidget(parent)
  , session_(session)
  , symmetric_(std::move(symmetric))
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(makeToolBar());
  layout->addWidget(makeTable(), 1);
  // A child of the panel until the editor puts it on its page (which takes it over and shows it).
  properties_ = new MusclePropertyPage(this);
  properties_->hide();
  connect(properties_, &MusclePropertyPage::edited, this, &MuscleListPanel::propertyEdited);
  connect(properties_, &MusclePropertyPage::renameRequested, this, &MuscleListPanel::renameMuscle);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    showProperties();
    emit selectedMuscleChanged(selectedMuscle());
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int, int) { renameFromDialog(); });
}

QToolBar* MuscleListPanel::makeToolBar()
{
  auto* listTools = new QToolBar;
  listTools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const auto add = [&](const QString& text, const QString& tip, auto slot) {
    return addToolBarAction(listTools, this, text, tip, slot);
  };
  QAction* addAction =
    add(tr("Add"), tr("A new linear muscle at the front of the face (the arrow: more kinds)"), [this] { addMuscle(); });
  auto* kinds = new QMenu(listTools);
  kinds->setObjectName("addMuscleKinds");
  kinds->addAction(tr("Linear muscle"), this, [this] { addMuscle(model::MuscleKind::Linear); });
  kinds->addAction(tr("Sphincter (a ring: lips, eyes)"), this, [this] { addMuscle(model::MuscleKind::Sphincter); });
  kinds->addAction(tr("Sheet (parallel fibres: forehead)"), this, [this] { addMuscle(model::MuscleKind::Sheet); });
  addAction->setMenu(kinds);
  if (auto* button = qobject_cast<QToolButton*>(listTools->widgetForAction(addAction)))
  {
    button->setPopupMode(QToolButton::MenuButtonPopup);
  }
  add(tr("Duplicate"), tr("Copy the selected muscle"), [this] { duplicateMuscle(); });
  add(tr("Delete"), tr("Remove the selected muscle"), [this] { deleteMuscle(); });
  add(tr("Up"), tr("Act earlier (Waters' muscles act in order)"), [this] { moveMuscle(-1); });
  add(tr("Down"), tr("Act later"), [this] { moveMuscle(+1); });
  add(tr("Mirror"), tr("Create or update the partner on the other side"), [this] { mirrorMuscle(); });
  return listTools;
}

QTableWidget* MuscleListPanel::makeTable()
{
  table_ = new QTableWidget(0, 4);
  table_->setObjectName("muscleTable");
  table_->setHorizontalHeaderLabels({tr("Muscle"), tr("Side"), tr("Kind"), tr("Contraction")});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  for (int column = 1; column < 4; ++column)
  {
    table_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
  }
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setMinimumHeight(90);
  return table_;
}

void MuscleListPanel::renameFromDialog()
{
  bool ok = false;
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  const QString name =
    QInputDialog::getText(this, tr("Rename muscle"), tr("New name:"), QLineEdit::Normal,
                          QString::fromStdString(session_.face().rig.muscles[static_cast<size_t>(m)].name), &ok);
  if (ok)
  {
    renameMuscle(name);
  }
}

QWidget* MuscleListPanel::propertyPage() const
{
  return properties_;
}

void MuscleListPanel::refreshList()
{
  updating_ = true;
  const int selected = selectedMuscle();
  const model::Rig& rig = session_.face().rig;
  table_->setRowCount(static_cast<int>(rig.muscles.size()));
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const model::Muscle& m = rig.muscles[i];
    const int row = static_cast<int>(i);
    const auto set = [&](int column, const QString& text) {
      QTableWidgetItem* item = table_->item(row, column);
      if (item == nullptr)
      {
        item = new QTableWidgetItem;
        table_->setItem(row, column, item);
      }
      item->setText(text);
    };
    set(0, QString::fromStdString(m.name));
    set(1, model::sideName(m.side));
    set(2, model::muscleKindName(m.kind));
    set(3, i < pose_.size() ? QString::number(pose_[i], 'f', 2) : QString("0.00"));
  }
  updating_ = false;
  if (selected >= 0 && selected < table_->rowCount())
  {
    table_->selectRow(selected);
  }
  showProperties();
}

void MuscleListPanel::setPose(const model::PrimitiveValues& values)
{
  pose_ = values;
  const int n = std::min<int>(table_->rowCount(), static_cast<int>(values.size()));
  for (int i = 0; i < n; ++i)
  {
    if (QTableWidgetItem* item = table_->item(i, 3))
    {
      item->setText(QString::number(values[static_cast<size_t>(i)], 'f', 2));
    }
  }
}

int MuscleListPanel::selectedMuscle() const
{
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void MuscleListPanel::selectMuscle(int index)
{
  if (index < 0 || index >= table_->rowCount())
  {
    table_->clearSelection();
  }
  else
  {
    table_->selectRow(index);
  }
}

void MuscleListPanel::documentReplaced()
{
  pose_ = session_.poseValues();
  refreshList();
}

void MuscleListPanel::showProperties()
{
  const int m = selectedMuscle();
  properties_->showMuscle(m < 0 ? nullptr : &session_.face().rig.muscles[static_cast<size_t>(m)]);
  if (m >= 0)
  {
    const auto primitive = session_.primitives().find(session_.face().rig.muscles[static_cast<size_t>(m)].name);
    properties_->showActionUnits(session_.vocabularies().find("facs"), primitive ? *primitive : -1);
  }
}

void MuscleListPanel::propertyEdited(const model::Muscle& muscle)
{
  const int m = selectedMuscle();
  if (updating_ || m < 0)
  {
    return;
  }
  // The spin boxes keep extents above zero; what is left (a zero direction, an axis along the
  // normal, a fall-off start outside the sheet) is refused by name, and the page shows the
  // muscle as it was.
  if (const std::optional<model::MuscleFault> fault = model::shapeFault(muscle))
  {
    emit message(tr("%1: %2 must be %3")
                   .arg(QString::fromStdString(muscle.name), QString::fromStdString(fault->field),
                        QString::fromStdString(fault->expected)),
                 true);
    showProperties();
    return;
  }
  // Repeated steps of the same field while it keeps focus are one undo step. "Focus" is the
  // focus within the widget that shows both the list and this page (the muscle editor), as it
  // was when they were one widget.
  QWidget* scope = properties_;
  while (scope->parentWidget() != nullptr && !scope->isAncestorOf(this))
  {
    scope = scope->parentWidget();
  }
  QWidget* field = scope->focusWidget();
  static QWidget* lastField = nullptr;
  if (field == nullptr || field != lastField || fieldMergeId_ == 0) // unfocused: set by a program, a step each
  {
    fieldMergeId_ = newMergeId();
    lastField = field;
  }
  setMuscle(m, muscle, tr("Edit muscle %1").arg(QString::fromStdString(muscle.name)), fieldMergeId_);
}

// One undo step: the muscle (and its partner, when symmetric) replaced.
void MuscleListPanel::setMuscle(int index, const model::Muscle& muscle, const QString& what, int mergeId)
{
  model::Rig rig = session_.face().rig;
  if (index < 0 || index >= static_cast<int>(rig.muscles.size()) || rig.muscles[static_cast<size_t>(index)] == muscle)
  {
    return;
  }
  model::renameMuscle(rig, index, muscle.name); // a new name: its partner's link and wrinkles follow
  rig.muscles[static_cast<size_t>(index)] = muscle;
  if (symmetric_())
  {
    model::followPartner(rig, index);
  }
  session_.setRig(std::move(rig), what, mergeId);
  if (selectedMuscle() != index)
  {
    selectMuscle(index);
  }
}

void MuscleListPanel::handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId)
{
  shapeHandleDragged(muscle, head ? model::MuscleHandle::Head : model::MuscleHandle::Tail, position, mergeId);
}

void MuscleListPanel::shapeHandleDragged(int muscle, model::MuscleHandle handle, const Eigen::Vector3f& position,
                                         int mergeId)
{
  const model::Rig& rig = session_.face().rig;
  if (muscle < 0 || muscle >= static_cast<int>(rig.muscles.size()))
  {
    return;
  }
  const model::Muscle& m = rig.muscles[static_cast<size_t>(muscle)];
  setMuscle(muscle, model::withHandleMoved(m, handle, position),
            tr("Move %1 %2").arg(QString::fromStdString(m.name), tr(model::muscleHandleName(handle))), mergeId);
}

void MuscleListPanel::addMuscle(model::MuscleKind kind)
{
  model::Rig rig = session_.face().rig;
  const auto& rest = session_.face().mesh.restPositions();
  // At the front of the face: a starting point to drag from.
  Eigen::Vector3f front = Eigen::Vector3f::Zero();
  float size = 1.0f;
  if (rest.cols() > 0)
  {
    const Eigen::Vector3f lo = rest.rowwise().minCoeff();
    const Eigen::Vector3f hi = rest.rowwise().maxCoeff();
    size = (hi - lo).norm();
    front = {0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), hi.z()};
  }
  model::Muscle m;
  m.kind = kind;
  int n = static_cast<int>(rig.muscles.size()) + 1;
  const std::string stem = kind == model::MuscleKind::Sphincter ? "Sphincter_"
                           : kind == model::MuscleKind::Sheet   ? "Sheet_"
                                                                : "Muscle_";
  do
  {
    m.name = stem + std::to_string(n++);
  } while (rig.findMuscle(m.name) >= 0 || model::PrimitiveSet::isReservedName(m.name));
  switch (kind)
  {
    case model::MuscleKind::Linear: // pulling back and up a little
      m.head = front;
      m.tail = front + Eigen::Vector3f(0, 0.08f * size, -0.12f * size);
      m.falloffStart = 0.05f * size;
      m.falloffEnd = 0.15f * size;
      m.zoneDegrees = 30;
      break;
    case model::MuscleKind::Sphincter: // a ring facing the viewer, wider than tall, as a mouth's
      m.sphincter.centre = front - Eigen::Vector3f(0, 0, 0.02f * size);
      m.sphincter.axis = Eigen::Vector3f::UnitX();
      m.sphincter.normal = Eigen::Vector3f::UnitZ();
      m.sphincter.semiAxisX = 0.08f * size;
      m.sphincter.semiAxisY = 0.05f * size;
      m.sphincter.depth = 0.06f * size;
      break;
    case model::MuscleKind::Sheet: // attached above, fibres running down, as the frontalis'
      m.sheet.origin = front + Eigen::Vector3f(0, 0.1f * size, -0.02f * size);
      m.sheet.fibre = -Eigen::Vector3f::UnitY();
      m.sheet.normal = Eigen::Vector3f::UnitZ();
      m.sheet.width = 0.15f * size;
      m.sheet.length = 0.1f * size;
      m.sheet.depth = 0.06f * size;
      m.sheet.falloffAlong = 0.6f * m.sheet.length;
      m.sheet.falloffAcross = 0.25f * m.sheet.width;
      break;
  }
  rig.muscles.push_back(m);
  session_.setRig(std::move(rig),
                  tr("Add %1 muscle %2").arg(model::muscleKindName(kind), QString::fromStdString(m.name)));
  selectMuscle(static_cast<int>(session_.face().rig.muscles.size()) - 1);
}

void MuscleListPanel::duplicateMuscle()
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  model::Muscle copy = rig.muscles[static_cast<size_t>(m)];
  const std::string base = copy.name + "_copy";
  copy.name = base;
  for (int n = 2; rig.findMuscle(copy.name) >= 0; ++n)
  {
    copy.name = base + std::to_string(n);
  }
  copy.mirror.clear();
  rig.muscles.insert(rig.muscles.begin() + m + 1, copy);
  session_.setRig(std::move(rig), tr("Duplicate muscle %1").arg(QString::fromStdString(copy.name)));
  selectMuscle(m + 1);
}

void MuscleListPanel::deleteMuscle()
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  const std::string name = rig.muscles[static_cast<size_t>(m)].name;
  model::removeMuscle(rig, m); // with the wrinkles it drove
  // The library and clips keep values for it (reported as unknown on load): deleting a muscle
  // by mistake and undoing it loses nothing either way.
  session_.setRig(std::move(rig), tr("Delete muscle %1").arg(QString::fromStdString(name)));
  selectMuscle(std::min(m, static_cast<int>(session_.face().rig.muscles.size()) - 1));
}

void MuscleListPanel::moveMuscle(int by)
{
  const int m = selectedMuscle();
  model::Rig rig = session_.face().rig;
  const int to = m + by;
  if (m < 0 || to < 0 || to >= static_cast<int>(rig.muscles.size()))
  {
    return;
  }
  std::swap(rig.muscles[static_cast<size_t>(m)], rig.muscles[static_cast<size_t>(to)]);
  session_.setRig(
    std::move(rig),
    tr("Reorder muscle %1").arg(QString::fromStdString(session_.face().rig.muscles[static_cast<size_t>(m)].name)));
  selectMuscle(to);
}

void MuscleListPanel::renameMuscle(const QString& newName)
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  const std::string to = newName.trimmed().toStdString();
  model::Rig rig = session_.face().rig;
  const std::string from = rig.muscles[static_cast<size_t>(m)].name;
  if (to == from)
  {
    return;
  }
  if (to.empty() || rig.findMuscle(to) >= 0 || model::PrimitiveSet::isReservedName(to))
  {
    emit message(tr("Rename: \"%1\" is empty, taken or reserved").arg(newName), true);
    showProperties();
    return;
  }
  DocumentParts parts;
  parts.library = session_.document().library;
  parts.clips = session_.document().clips;
  parts.pose = session_.pose();
  if (!session_.document().vocabularies.empty())
  {
    parts.vocabularies = session_.document().vocabularies.renamed(from, to); // the project's layer weights
  }
  try
  {
    model::renameReferences(from, to, *parts.library, *parts.clips, *parts.pose);
  }
  catch (const std::exception& e)
  {
    emit message(tr("Rename: %1").arg(e.what()), true);
    showProperties();
    return;
  }
  model::renameMuscle(rig, m, to); // its partner's link and its wrinkles too
  parts.rig = std::move(rig);
  // One step: the muscle and every expression, curve and pose value that names it.
  session_.edit(tr("Rename muscle %1 to %2").arg(QString::fromStdString(from), QString::fromStdString(to)),
                std::move(parts));
}

void MuscleListPanel::mirrorMuscle()
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  if (rig.muscles[static_cast<size_t>(m)].side == model::Side::Centre)
  {
    emit message(tr("Mirror: a centre muscle is its own mirror; set its side first"), true);
    return;
  }
  const int partner = mien::model::mirrorMuscle(rig, m);
  const QString name = QString::fromStdString(rig.muscles[static_cast<size_t>(partner)].name);
  session_.setRig(std::move(rig), tr("Mirror muscle to %1").arg(name));
}

} // namespace mien::gui
