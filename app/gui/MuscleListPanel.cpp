// The muscle editor's list of muscles and the selected one's property page (see
// MuscleListPanel.h).

#include "gui/MuscleListPanel.h"

#include "gui/CoordinateFields.h"
#include "gui/MergeId.h"
#include "gui/Session.h"
#include "gui/ToolBarAction.h"
#include "model/document/RigEdits.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLineEdit>
#include <QTableWidget>
#include <QToolBar>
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
  properties_ = makePropertyPage();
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
    addToolBarAction(listTools, this, text, tip, slot);
  };
  add(tr("Add"), tr("A new muscle at the front of the face"), [this] { addMuscle(); });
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

QWidget* MuscleListPanel::makePropertyPage()
{
  // A child of the panel until the editor puts it on its page (which takes it over and shows it).
  auto* panel = new QWidget(this);
  panel->hide();
  auto* form = new QFormLayout(panel);
  form->setContentsMargins(4, 4, 4, 4);
  name_ = new QLineEdit;
  name_->setObjectName("muscleName");
  side_ = new QComboBox;
  side_->addItems({tr("centre"), tr("left"), tr("right")});
  form->addRow(tr("Name"), name_);
  form->addRow(tr("Side"), side_);
  form->addRow(tr("Head (skin)"), vectorRow(head_));
  form->addRow(tr("Tail (bone)"), vectorRow(tail_));
  zone_ = coordinateField(1.0);
  zone_->setRange(0.1, 89.9);
  zone_->setDecimals(1);
  zone_->setSuffix(QStringLiteral("°"));
  falloffStart_ = coordinateField();
  falloffEnd_ = coordinateField();
  scale_ = coordinateField(0.05);
  scale_->setDecimals(3);
  form->addRow(tr("Zone"), zone_);
  form->addRow(tr("Fall-off start"), falloffStart_);
  form->addRow(tr("Fall-off end"), falloffEnd_);
  form->addRow(tr("Scale"), scale_);
  for (auto* box :
       {zone_, falloffStart_, falloffEnd_, scale_, head_[0], head_[1], head_[2], tail_[0], tail_[1], tail_[2]})
  {
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { propertyEdited(); });
  }
  connect(side_, &QComboBox::currentIndexChanged, this, [this] { propertyEdited(); });
  connect(name_, &QLineEdit::editingFinished, this, [this] {
    const int m = selectedMuscle();
    if (m >= 0 && name_->text().toStdString() != session_.face().rig.muscles[static_cast<size_t>(m)].name)
    {
      renameMuscle(name_->text());
    }
  });
  panel->setEnabled(false);
  return panel;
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
    set(2, tr("linear"));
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
  properties_->setEnabled(m >= 0);
  if (m < 0)
  {
    return;
  }
  updating_ = true;
  const model::Muscle& muscle = session_.face().rig.muscles[static_cast<size_t>(m)];
  name_->setText(QString::fromStdString(muscle.name));
  side_->setCurrentIndex(static_cast<int>(muscle.side));
  showVector(head_, muscle.head);
  showVector(tail_, muscle.tail);
  zone_->setValue(muscle.zoneDegrees);
  falloffStart_->setValue(muscle.falloffStart);
  falloffEnd_->setValue(muscle.falloffEnd);
  scale_->setValue(muscle.scale);
  updating_ = false;
}

void MuscleListPanel::propertyEdited()
{
  const int m = selectedMuscle();
  if (updating_ || m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  model::Muscle& muscle = rig.muscles[static_cast<size_t>(m)];
  muscle.side = static_cast<model::Side>(side_->currentIndex());
  muscle.head = vectorOf(head_);
  muscle.tail = vectorOf(tail_);
  muscle.zoneDegrees = static_cast<float>(zone_->value());
  muscle.falloffStart = static_cast<float>(falloffStart_->value());
  muscle.falloffEnd = static_cast<float>(falloffEnd_->value());
  muscle.scale = static_cast<float>(scale_->value());
  if (rig == session_.face().rig)
  {
    return;
  }
  if (symmetric_())
  {
    model::followPartner(rig, m);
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
  if (field != lastField || fieldMergeId_ == 0)
  {
    fieldMergeId_ = newMergeId();
    lastField = field;
  }
  session_.setRig(std::move(rig), tr("Edit muscle %1").arg(QString::fromStdString(muscle.name)), fieldMergeId_);
}

void MuscleListPanel::handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId)
{
  model::Rig rig = session_.face().rig;
  if (muscle < 0 || muscle >= static_cast<int>(rig.muscles.size()))
  {
    return;
  }
  model::Muscle& m = rig.muscles[static_cast<size_t>(muscle)];
  (head ? m.head : m.tail) = position;
  if (symmetric_())
  {
    model::followPartner(rig, muscle);
  }
  const QString what = head ? tr("head") : tr("tail");
  session_.setRig(std::move(rig), tr("Move %1 %2").arg(QString::fromStdString(m.name), what), mergeId);
  if (selectedMuscle() != muscle)
  {
    selectMuscle(muscle);
  }
}

void MuscleListPanel::addMuscle()
{
  model::Rig rig = session_.face().rig;
  const auto& rest = session_.face().mesh.restPositions();
  // At the front of the face, pulling back and up a little: a starting point to drag from.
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
  int n = static_cast<int>(rig.muscles.size()) + 1;
  do
  {
    m.name = "Muscle_" + std::to_string(n++);
  } while (rig.findMuscle(m.name) >= 0 || model::PrimitiveSet::isReservedName(m.name));
  m.head = front;
  m.tail = front + Eigen::Vector3f(0, 0.08f * size, -0.12f * size);
  m.falloffStart = 0.05f * size;
  m.falloffEnd = 0.15f * size;
  m.zoneDegrees = 30;
  rig.muscles.push_back(m);
  session_.setRig(std::move(rig), tr("Add muscle %1").arg(QString::fromStdString(m.name)));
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
  rig.muscles.erase(rig.muscles.begin() + m);
  for (model::Muscle& other : rig.muscles)
  {
    if (other.mirror == name)
    {
      other.mirror.clear();
    }
  }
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
  rig.muscles[static_cast<size_t>(m)].name = to;
  for (model::Muscle& other : rig.muscles)
  {
    if (other.mirror == from)
    {
      other.mirror = to;
    }
  }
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
