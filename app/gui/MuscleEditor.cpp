#include "gui/MuscleEditor.h"

#include "model/document/RigEdits.h"
#include "gui/Session.h"
#include "gui/MergeId.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

namespace mien::gui
{

namespace
{

QDoubleSpinBox* coordinate(double step = 0.005)
{
  auto* box = new QDoubleSpinBox;
  box->setDecimals(4);
  box->setRange(-1e4, 1e4);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  box->setMinimumWidth(64);
  return box;
}

QWidget* vectorRow(std::array<QDoubleSpinBox*, 3>& boxes)
{
  auto* row = new QWidget;
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  h->setSpacing(2);
  for (auto*& box : boxes)
  {
    box = coordinate();
    h->addWidget(box);
  }
  return row;
}

Eigen::Vector3f valueOf(const std::array<QDoubleSpinBox*, 3>& boxes)
{
  return {static_cast<float>(boxes[0]->value()), static_cast<float>(boxes[1]->value()), static_cast<float>(boxes[2]->value())};
}

void showVector(std::array<QDoubleSpinBox*, 3>& boxes, const Eigen::Vector3f& v)
{
  for (int i = 0; i < 3; ++i)
  {
    boxes[static_cast<size_t>(i)]->setValue(v[i]);
  }
}

} // namespace

MuscleEditor::MuscleEditor(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);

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
  toolButton(tr("Handles"), tr("Drag a muscle's head (on the skin) or tail, or a pivot (green cubes: jaw hinge, lids, neck), in the view"),
             FaceViewport::Tool::Muscles);
  toolButton(tr("Paint tag"), tr("Paint the tag's weights (Ctrl erases, Shift-drag selects a box)"), FaceViewport::Tool::TagBrush);
  tools->addStretch();
  symmetric_ = new QCheckBox(tr("Symmetric"));
  symmetric_->setToolTip(tr("Edits move the partner muscle on the other side too"));
  symmetric_->setChecked(true);
  tools->addWidget(symmetric_);
  layout->addLayout(tools);

  auto* listTools = new QToolBar;
  listTools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const auto add = [&](const QString& text, const QString& tip, auto slot) {
    QAction* a = listTools->addAction(text);
    a->setToolTip(tip);
    connect(a, &QAction::triggered, this, slot);
  };
  add(tr("Add"), tr("A new muscle at the front of the face"), [this] { addMuscle(); });
  add(tr("Duplicate"), tr("Copy the selected muscle"), [this] { duplicateMuscle(); });
  add(tr("Delete"), tr("Remove the selected muscle"), [this] { deleteMuscle(); });
  add(tr("Up"), tr("Act earlier (Waters' muscles act in order)"), [this] { moveMuscle(-1); });
  add(tr("Down"), tr("Act later"), [this] { moveMuscle(+1); });
  add(tr("Mirror"), tr("Create or update the partner on the other side"), [this] { mirrorMuscle(); });
  layout->addWidget(listTools);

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
  layout->addWidget(table_, 2);

  auto* tabs = new QTabWidget;
  // Each page scrolls, so the dock fits small screens.
  const auto scrolled = [](QWidget* page) {
    auto* area = new QScrollArea;
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(page);
    return area;
  };
  tabs->addTab(scrolled(makePropertyPanel()), tr("Muscle"));
  tabs->addTab(scrolled(makeTagPanel()), tr("Tags"));
  tabs->addTab(scrolled(makePivotPanel()), tr("Pivots"));
  layout->addWidget(tabs, 3);

  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    showProperties();
    emit selectedMuscleChanged(selectedMuscle());
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int, int) {
    bool ok = false;
    const int m = selectedMuscle();
    if (m < 0)
    {
      return;
    }
    const QString name = QInputDialog::getText(this, tr("Rename muscle"), tr("New name:"), QLineEdit::Normal,
                                               QString::fromStdString(session_.face().rig.muscles[static_cast<size_t>(m)].name), &ok);
    if (ok)
    {
      renameMuscle(name);
    }
  });
  // refreshList reuses the rows' items: a moved handle only resets texts, no widget is rebuilt.
  connect(&session_, &Session::rigChanged, this, [this] {
    refreshList();
    showPivots();
  });
  connect(&session_, &Session::tagsChanged, this, &MuscleEditor::refreshTagList);
  connect(&session_, &Session::documentReplaced, this, [this] {
    pose_ = session_.poseValues();
    refreshList();
    showPivots();
    refreshTagList();
    selectMuscle(-1);
  });
  refreshList();
  showPivots();
  refreshTagList();
}

QWidget* MuscleEditor::makePropertyPanel()
{
  auto* panel = new QWidget;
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
  zone_ = coordinate(1.0);
  zone_->setRange(0.1, 89.9);
  zone_->setDecimals(1);
  zone_->setSuffix(QStringLiteral("°"));
  falloffStart_ = coordinate();
  falloffEnd_ = coordinate();
  scale_ = coordinate(0.05);
  scale_->setDecimals(3);
  form->addRow(tr("Zone"), zone_);
  form->addRow(tr("Fall-off start"), falloffStart_);
  form->addRow(tr("Fall-off end"), falloffEnd_);
  form->addRow(tr("Scale"), scale_);
  for (auto* box : {zone_, falloffStart_, falloffEnd_, scale_, head_[0], head_[1], head_[2], tail_[0], tail_[1], tail_[2]})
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

QWidget* MuscleEditor::makeTagPanel()
{
  auto* panel = new QWidget;
  auto* form = new QFormLayout(panel);
  form->setContentsMargins(4, 4, 4, 4);
  tag_ = new QComboBox;
  tag_->setEditable(true); // a new name makes a new tag when painted
  tag_->setObjectName("activeTag");
  radius_ = new QDoubleSpinBox;
  radius_->setRange(0.005, 0.5);
  radius_->setSingleStep(0.01);
  radius_->setValue(0.06);
  radius_->setToolTip(tr("Brush radius, as a fraction of the face's size"));
  strength_ = new QDoubleSpinBox;
  strength_->setRange(0.01, 1.0);
  strength_->setSingleStep(0.05);
  strength_->setValue(0.5);
  form->addRow(tr("Tag"), tag_);
  form->addRow(tr("Brush radius"), radius_);
  form->addRow(tr("Strength"), strength_);
  auto* buttons = new QHBoxLayout;
  auto* smooth = new QPushButton(tr("Smooth weights"));
  auto* clear = new QPushButton(tr("Clear tag"));
  buttons->addWidget(smooth);
  buttons->addWidget(clear);
  form->addRow(buttons);
  form->addRow(new QLabel(tr("Choose “Paint tag” above, then drag on the face.\nCtrl erases; Shift-drag adds a box.")));
  const auto brush = [this] { emit brushChanged(radius_->value(), strength_->value()); };
  connect(radius_, &QDoubleSpinBox::valueChanged, this, brush);
  connect(strength_, &QDoubleSpinBox::valueChanged, this, brush);
  connect(smooth, &QPushButton::clicked, this, [this] {
    const model::Face& face = session_.face();
    std::vector<std::vector<int>> neighbours(static_cast<size_t>(face.mesh.vertexCount()));
    const auto& tris = face.mesh.triangles();
    for (int t = 0; t < tris.cols(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        auto& n = neighbours[static_cast<size_t>(tris(c, t))];
        for (int o = 1; o < 3; ++o)
        {
          const int other = tris((c + o) % 3, t);
          if (std::find(n.begin(), n.end(), other) == n.end())
          {
            n.push_back(other);
          }
        }
      }
    }
    model::TagSet tags = face.tags;
    model::smoothTag(tags, activeTag().toStdString(), neighbours, 2);
    session_.setTags(std::move(tags), tr("Smooth tag %1").arg(activeTag()));
  });
  connect(clear, &QPushButton::clicked, this, [this] {
    model::TagSet tags = session_.face().tags;
    if (model::Tag* tag = tags.find(activeTag().toStdString()))
    {
      tag->vertices.clear();
      tag->weights.clear();
      session_.setTags(std::move(tags), tr("Clear tag %1").arg(activeTag()));
    }
  });
  return panel;
}

QWidget* MuscleEditor::makePivotPanel()
{
  auto* panel = new QWidget;
  auto* form = new QFormLayout(panel);
  form->setContentsMargins(4, 4, 4, 4);
  for (const model::Pivot pivot : model::allPivots)
  {
    QString label = QString::fromUtf8(model::pivotName(pivot));
    label[0] = label[0].toUpper();
    const size_t i = static_cast<size_t>(pivot);
    form->addRow(label, vectorRow(pivots_[i]));
    for (auto* box : pivots_[i])
    {
      connect(box, &QDoubleSpinBox::valueChanged, this, [this] { pivotEdited(); });
    }
  }
  return panel;
}

void MuscleEditor::refreshList()
{
  updating_ = true;
  const int selected = selectedMuscle();
  const model::Rig& rig = session_.face().rig;
  table_->setRowCount(static_cast<int>(rig.muscles.size()));
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const model::LinearMuscle& m = rig.muscles[i];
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

void MuscleEditor::setPose(const model::PrimitiveValues& values)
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

int MuscleEditor::selectedMuscle() const
{
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void MuscleEditor::selectMuscle(int index)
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
  return tag_->currentText().trimmed();
}

void MuscleEditor::showProperties()
{
  const int m = selectedMuscle();
  QWidget* panel = name_->parentWidget();
  panel->setEnabled(m >= 0);
  if (m < 0)
  {
    return;
  }
  updating_ = true;
  const model::LinearMuscle& muscle = session_.face().rig.muscles[static_cast<size_t>(m)];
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

void MuscleEditor::propertyEdited()
{
  const int m = selectedMuscle();
  if (updating_ || m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  model::LinearMuscle& muscle = rig.muscles[static_cast<size_t>(m)];
  muscle.side = static_cast<model::Side>(side_->currentIndex());
  muscle.head = valueOf(head_);
  muscle.tail = valueOf(tail_);
  muscle.zoneDegrees = static_cast<float>(zone_->value());
  muscle.falloffStart = static_cast<float>(falloffStart_->value());
  muscle.falloffEnd = static_cast<float>(falloffEnd_->value());
  muscle.scale = static_cast<float>(scale_->value());
  if (rig == session_.face().rig)
  {
    return;
  }
  if (symmetric())
  {
    model::followPartner(rig, m);
  }
  // Repeated steps of the same field while it keeps focus are one undo step.
  QWidget* field = focusWidget();
  static QWidget* lastField = nullptr;
  if (field != lastField || fieldMergeId_ == 0)
  {
    fieldMergeId_ = newMergeId();
    lastField = field;
  }
  session_.setRig(std::move(rig), tr("Edit muscle %1").arg(QString::fromStdString(muscle.name)), fieldMergeId_);
}

void MuscleEditor::handleDragged(int muscle, bool head, const Eigen::Vector3f& position, int mergeId)
{
  model::Rig rig = session_.face().rig;
  if (muscle < 0 || muscle >= static_cast<int>(rig.muscles.size()))
  {
    return;
  }
  model::LinearMuscle& m = rig.muscles[static_cast<size_t>(muscle)];
  (head ? m.head : m.tail) = position;
  if (symmetric())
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

void MuscleEditor::pivotDragged(model::Pivot pivot, const Eigen::Vector3f& position, int mergeId)
{
  model::Rig rig = session_.face().rig;
  rig.pivot(pivot) = position;
  // Symmetric editing keeps the left and right pivots mirrored across x = 0.
  if (const model::Pivot partner = model::mirroredPivot(pivot); symmetric() && partner != pivot)
  {
    rig.pivot(partner) = {-position.x(), position.y(), position.z()};
  }
  session_.setRig(std::move(rig), tr("Move %1").arg(QString::fromUtf8(model::pivotName(pivot))), mergeId);
}

void MuscleEditor::brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase, int mergeId)
{
  const QString tag = activeTag();
  if (tag.isEmpty())
  {
    emit message(tr("Paint: name a tag first"), true);
    return;
  }
  model::TagSet tags = session_.face().tags;
  model::paintTag(tags, tag.toStdString(), vertices, strength, erase);
  session_.setTags(std::move(tags), erase ? tr("Erase tag %1").arg(tag) : tr("Paint tag %1").arg(tag), mergeId);
  refreshTagList();
}

void MuscleEditor::addMuscle()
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
  model::LinearMuscle m;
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

void MuscleEditor::duplicateMuscle()
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  model::LinearMuscle copy = rig.muscles[static_cast<size_t>(m)];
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

void MuscleEditor::deleteMuscle()
{
  const int m = selectedMuscle();
  if (m < 0)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  const std::string name = rig.muscles[static_cast<size_t>(m)].name;
  rig.muscles.erase(rig.muscles.begin() + m);
  for (model::LinearMuscle& other : rig.muscles)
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

void MuscleEditor::moveMuscle(int by)
{
  const int m = selectedMuscle();
  model::Rig rig = session_.face().rig;
  const int to = m + by;
  if (m < 0 || to < 0 || to >= static_cast<int>(rig.muscles.size()))
  {
    return;
  }
  std::swap(rig.muscles[static_cast<size_t>(m)], rig.muscles[static_cast<size_t>(to)]);
  session_.setRig(std::move(rig), tr("Reorder muscle %1").arg(QString::fromStdString(session_.face().rig.muscles[static_cast<size_t>(m)].name)));
  selectMuscle(to);
}

void MuscleEditor::renameMuscle(const QString& newName)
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
  for (model::LinearMuscle& other : rig.muscles)
  {
    if (other.mirror == from)
    {
      other.mirror = to;
    }
  }
  parts.rig = std::move(rig);
  // One step: the muscle and every expression, curve and pose value that names it.
  session_.edit(tr("Rename muscle %1 to %2").arg(QString::fromStdString(from), QString::fromStdString(to)), std::move(parts));
}

void MuscleEditor::mirrorMuscle()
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

void MuscleEditor::showPivots()
{
  updating_ = true;
  const model::Rig& rig = session_.face().rig;
  for (const model::Pivot pivot : model::allPivots)
  {
    showVector(pivots_[static_cast<size_t>(pivot)], rig.pivot(pivot));
  }
  updating_ = false;
}

void MuscleEditor::pivotEdited()
{
  if (updating_)
  {
    return;
  }
  model::Rig rig = session_.face().rig;
  for (const model::Pivot pivot : model::allPivots)
  {
    rig.pivot(pivot) = valueOf(pivots_[static_cast<size_t>(pivot)]);
  }
  if (rig != session_.face().rig)
  {
    session_.setRig(std::move(rig), tr("Move pivots"));
  }
}

void MuscleEditor::refreshTagList()
{
  const QString current = activeTag();
  QStringList names;
  for (const model::Tag& t : session_.face().tags.tags())
  {
    names << QString::fromStdString(t.name);
  }
  for (const char* known : {model::tagnames::jaw, model::tagnames::leftEyelid, model::tagnames::rightEyelid})
  {
    if (!names.contains(known))
    {
      names << known;
    }
  }
  QStringList shown;
  for (int i = 0; i < tag_->count(); ++i)
  {
    shown << tag_->itemText(i);
  }
  if (shown != names)
  {
    tag_->clear();
    tag_->addItems(names);
  }
  tag_->setCurrentText(current.isEmpty() ? names.front() : current);
}

} // namespace mien::gui
