#include "gui/LandmarksPanel.h"

#include "gui/Session.h"
#include "model/generator/DefaultFace.h"
#include "model/mesh/Landmarks.h"
#include "model/transfer/LandmarkGuess.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace mien::gui
{

namespace
{

// Where each landmark goes on the diagram's front view of a face, in a unit box (x to the
// viewer's right, y down). The subject's left is the viewer's right; the crown, jaw angles and
// ears sit on the outline, the neck below the chin.
struct DiagramPlace
{
  const char* name;
  float x;
  float y;
};

constexpr DiagramPlace diagramPlaces[] = {
  {"crown", 0.50f, 0.03f},
  {"forehead", 0.50f, 0.20f},
  {"glabella", 0.50f, 0.345f},
  {"nasion", 0.50f, 0.39f},
  {"nose_tip", 0.50f, 0.575f},
  {"subnasale", 0.50f, 0.625f},
  {"upper_lip_outer", 0.50f, 0.675f},
  {"upper_lip_inner", 0.50f, 0.705f},
  {"lower_lip_inner", 0.50f, 0.72f},
  {"lower_lip_outer", 0.50f, 0.755f},
  {"chin", 0.50f, 0.85f},
  {"menton", 0.50f, 0.905f},
  {"neck", 0.50f, 0.985f},
  {"left_brow_inner", 0.56f, 0.335f},
  {"right_brow_inner", 0.44f, 0.335f},
  {"left_brow_middle", 0.65f, 0.31f},
  {"right_brow_middle", 0.35f, 0.31f},
  {"left_brow_outer", 0.74f, 0.34f},
  {"right_brow_outer", 0.26f, 0.34f},
  {"left_eye_inner", 0.57f, 0.41f},
  {"right_eye_inner", 0.43f, 0.41f},
  {"left_eye_outer", 0.72f, 0.41f},
  {"right_eye_outer", 0.28f, 0.41f},
  {"left_upper_lid", 0.645f, 0.39f},
  {"right_upper_lid", 0.355f, 0.39f},
  {"left_lower_lid", 0.645f, 0.43f},
  {"right_lower_lid", 0.355f, 0.43f},
  {"left_ala", 0.565f, 0.575f},
  {"right_ala", 0.435f, 0.575f},
  {"left_mouth_corner", 0.60f, 0.715f},
  {"right_mouth_corner", 0.40f, 0.715f},
  {"left_cheekbone", 0.71f, 0.50f},
  {"right_cheekbone", 0.29f, 0.50f},
  {"left_jaw_angle", 0.765f, 0.73f},
  {"right_jaw_angle", 0.235f, 0.73f},
  {"left_ear", 0.855f, 0.47f},
  {"right_ear", 0.145f, 0.47f},
};

const DiagramPlace* diagramPlace(const std::string& name)
{
  for (const DiagramPlace& place : diagramPlaces)
  {
    if (name == place.name)
    {
      return &place;
    }
  }
  return nullptr;
}

QString nameOf(const std::string& name)
{
  return QString::fromStdString(name);
}

} // namespace

// A front view of a face drawn with a few curves, the current landmark a red dot on it and the
// placed ones small grey dots.
class LandmarkDiagram : public QWidget
{
public:
  explicit LandmarkDiagram(QWidget* parent = nullptr)
    : QWidget(parent)
  {
    setMinimumSize(140, 170);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
  }
  void setLandmarks(const std::string& current, std::vector<std::string> placed)
  {
    current_ = current;
    placed_ = std::move(placed);
    update();
  }
  QSize sizeHint() const override { return {160, 190}; }

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const qreal side = std::min(width() * 1.0, height() / 1.1);
    const QRectF box((width() - side) / 2.0, (height() - side * 1.05) / 2.0, side, side * 1.05);
    const auto at = [&](float x, float y) {
      return QPointF(box.left() + x * box.width(), box.top() + y * box.height());
    };
    p.fillRect(rect(), palette().base());
    QPen line(palette().text().color(), 1.2);
    p.setPen(line);
    p.setBrush(Qt::NoBrush);
    // Head outline, neck, ears.
    p.drawEllipse(QRectF(at(0.2f, 0.02f), at(0.8f, 0.92f)));
    p.drawLine(at(0.36f, 0.86f), at(0.37f, 1.0f));
    p.drawLine(at(0.64f, 0.86f), at(0.63f, 1.0f));
    p.drawEllipse(QRectF(at(0.13f, 0.40f), at(0.2f, 0.56f)));
    p.drawEllipse(QRectF(at(0.8f, 0.40f), at(0.87f, 0.56f)));
    // Brows, eyes, nose, mouth.
    for (const float mirror : {-1.0f, 1.0f})
    {
      const auto mx = [mirror](float dx) { return 0.5f + mirror * dx; };
      QPainterPath brow(at(mx(0.06f), 0.335f));
      brow.quadTo(at(mx(0.15f), 0.29f), at(mx(0.24f), 0.34f));
      p.drawPath(brow);
      QPainterPath eye(at(mx(0.07f), 0.41f));
      eye.quadTo(at(mx(0.145f), 0.37f), at(mx(0.22f), 0.41f));
      eye.quadTo(at(mx(0.145f), 0.45f), at(mx(0.07f), 0.41f));
      p.drawPath(eye);
    }
    QPainterPath nose(at(0.47f, 0.40f));
    nose.lineTo(at(0.455f, 0.55f));
    nose.quadTo(at(0.42f, 0.6f), at(0.47f, 0.615f));
    nose.lineTo(at(0.53f, 0.615f));
    nose.quadTo(at(0.58f, 0.6f), at(0.545f, 0.55f));
    nose.lineTo(at(0.53f, 0.40f));
    p.drawPath(nose);
    QPainterPath mouth(at(0.40f, 0.715f));
    mouth.quadTo(at(0.5f, 0.66f), at(0.60f, 0.715f));
    mouth.quadTo(at(0.5f, 0.78f), at(0.40f, 0.715f));
    p.drawPath(mouth);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(110, 140, 200));
    for (const std::string& name : placed_)
    {
      if (const DiagramPlace* place = diagramPlace(name); place != nullptr && name != current_)
      {
        p.drawEllipse(at(place->x, place->y), 2.5, 2.5);
      }
    }
    if (const DiagramPlace* place = diagramPlace(current_))
    {
      p.setBrush(QColor(230, 40, 40));
      p.setPen(QPen(Qt::white, 1.5));
      p.drawEllipse(at(place->x, place->y), 5.5, 5.5);
    }
  }

private:
  std::string current_;
  std::vector<std::string> placed_;
};

LandmarksPanel::LandmarksPanel(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
{
  setObjectName("landmarksPanel");
  auto* layout = new QVBoxLayout(this);
  name_ = new QLabel;
  name_->setObjectName("landmarkName");
  QFont big = name_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  name_->setFont(big);
  name_->setWordWrap(true);
  description_ = new QLabel;
  description_->setWordWrap(true);
  diagram_ = new LandmarkDiagram;
  layout->addWidget(name_);
  layout->addWidget(description_);
  layout->addWidget(diagram_);

  auto* modeRow = new QHBoxLayout;
  place_ = new QPushButton(tr("Place"));
  place_->setObjectName("placeLandmarks");
  place_->setCheckable(true);
  place_->setToolTip(tr("Click on the face to place the current landmark; the next one not placed follows"));
  symmetric_ = new QCheckBox(tr("Symmetric"));
  symmetric_->setToolTip(tr("Also place the mirror landmark at the mirrored point (across x = 0)"));
  modeRow->addWidget(place_);
  modeRow->addWidget(symmetric_);
  modeRow->addStretch();
  layout->addLayout(modeRow);

  count_ = new QLabel;
  count_->setWordWrap(true);
  layout->addWidget(count_);
  list_ = new QListWidget;
  list_->setObjectName("landmarkList");
  for (const model::LandmarkDefinition& d : model::landmarkDefinitions())
  {
    auto* item = new QListWidgetItem(list_);
    item->setData(Qt::UserRole, nameOf(std::string(d.name)));
    item->setToolTip(QString::fromUtf8(d.description.data(), static_cast<qsizetype>(d.description.size())));
  }
  layout->addWidget(list_, 1);

  // Two rows of two: the dock is tabbed with the muscle editor and must not widen it.
  auto* buttons = new QGridLayout;
  auto* clear = new QPushButton(tr("Clear"));
  clear->setToolTip(tr("Remove the current landmark"));
  auto* clearAllButton = new QPushButton(tr("Clear all"));
  auto* guess = new QPushButton(tr("Guess all"));
  guess->setToolTip(tr("A first guess at every landmark: the default face fitted over this mesh (upright, looking "
                       "along +z); check each and move those that are wrong"));
  auto* save = new QPushButton(tr("Save…"));
  auto* load = new QPushButton(tr("Load…"));
  buttons->addWidget(clear, 0, 0);
  buttons->addWidget(clearAllButton, 0, 1);
  buttons->addWidget(guess, 1, 0, 1, 2);
  buttons->addWidget(save, 2, 0);
  buttons->addWidget(load, 2, 1);
  layout->addLayout(buttons);
  status_ = new QLabel;
  status_->setObjectName("landmarkStatus");
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);

  connect(place_, &QPushButton::toggled, this, [this](bool on) {
    showCurrent();
    emit placingChanged(on);
  });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0)
    {
      setCurrent(list_->item(row)->data(Qt::UserRole).toString().toStdString());
    }
  });
  connect(clear, &QPushButton::clicked, this, &LandmarksPanel::clearCurrent);
  connect(clearAllButton, &QPushButton::clicked, this, &LandmarksPanel::clearAll);
  connect(guess, &QPushButton::clicked, this, &LandmarksPanel::guessAll);
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save landmarks"), "landmarks.json",
                                                      tr("Landmarks (*.json);;All files (*)"));
    if (!path.isEmpty())
    {
      saveFile(path);
    }
  });
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path =
      QFileDialog::getOpenFileName(this, tr("Load landmarks"), {}, tr("Landmarks (*.json);;All files (*)"));
    if (!path.isEmpty())
    {
      loadFile(path);
    }
  });
  connect(&session_, &Session::landmarksChanged, this, &LandmarksPanel::refresh);
  connect(&session_, &Session::documentReplaced, this, &LandmarksPanel::refresh);

  current_ = std::string(model::landmarkDefinitions().front().name);
  refresh();
}

void LandmarksPanel::setCurrent(const std::string& name)
{
  if (model::findLandmarkDefinition(name) == nullptr || name == current_)
  {
    return;
  }
  current_ = name;
  showCurrent();
}

void LandmarksPanel::setPlacing(bool placing)
{
  place_->setChecked(placing);
}

bool LandmarksPanel::placing() const
{
  return place_->isChecked();
}

void LandmarksPanel::setSymmetric(bool symmetric)
{
  symmetric_->setChecked(symmetric);
}

bool LandmarksPanel::symmetric() const
{
  return symmetric_->isChecked();
}

void LandmarksPanel::placeAt(int vertex)
{
  const model::Face& face = session_.face();
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  if (vertex < 0 || vertex >= rest.cols())
  {
    return;
  }
  const model::LandmarkDefinition* definition = model::findLandmarkDefinition(current_);
  model::Landmarks landmarks = face.landmarks;
  landmarks.set({current_, vertex, Eigen::Vector3f::Zero()});
  QString action = tr("Place landmark %1").arg(nameOf(current_));
  if (symmetric() && definition != nullptr && definition->mirror != definition->name)
  {
    // The mirrored point (across x = 0), snapped to the nearest vertex.
    Eigen::Vector3f mirrored = rest.col(vertex);
    mirrored.x() = -mirrored.x();
    int nearest = -1;
    float best = std::numeric_limits<float>::max();
    for (int v = 0; v < rest.cols(); ++v)
    {
      const float d = (rest.col(v) - mirrored).squaredNorm();
      if (d < best && v != vertex)
      {
        best = d;
        nearest = v;
      }
    }
    if (nearest >= 0)
    {
      landmarks.set({std::string(definition->mirror), nearest, Eigen::Vector3f::Zero()});
      action = tr("Place landmarks %1 and %2").arg(nameOf(current_), nameOf(std::string(definition->mirror)));
    }
  }
  session_.edit(action, DocumentParts::ofLandmarks(std::move(landmarks)));
  showStatus(tr("%1 on vertex %2").arg(nameOf(current_)).arg(vertex), false);
  advance();
}

void LandmarksPanel::advance()
{
  const auto definitions = model::landmarkDefinitions();
  const model::Landmarks& landmarks = session_.face().landmarks;
  size_t at = 0;
  for (size_t i = 0; i < definitions.size(); ++i)
  {
    if (definitions[i].name == current_)
    {
      at = i;
    }
  }
  for (size_t step = 1; step <= definitions.size(); ++step)
  {
    const model::LandmarkDefinition& next = definitions[(at + step) % definitions.size()];
    if (landmarks.find(next.name) == nullptr)
    {
      setCurrent(std::string(next.name));
      return;
    }
  }
  showStatus(tr("All %1 landmarks are placed").arg(definitions.size()), false);
}

void LandmarksPanel::clearCurrent()
{
  model::Landmarks landmarks = session_.face().landmarks;
  if (landmarks.remove(current_))
  {
    session_.edit(tr("Clear landmark %1").arg(nameOf(current_)), DocumentParts::ofLandmarks(std::move(landmarks)));
  }
}

void LandmarksPanel::guessAll()
{
  try
  {
    const model::LandmarkGuess guess = model::guessLandmarks(model::defaultDocument().face, session_.face());
    session_.edit(tr("Guess landmarks"), DocumentParts::ofLandmarks(guess.landmarks));
    QString left;
    for (const std::string& name : guess.left)
    {
      left += (left.isEmpty() ? "" : ", ") + QString::fromStdString(name);
    }
    showStatus(tr("Guessed %1 landmarks (the default face fitted at scale %2, %3 from the mesh): check each%4")
                 .arg(guess.landmarks.size())
                 .arg(guess.scale, 0, 'g', 3)
                 .arg(guess.fitRms, 0, 'g', 3)
                 .arg(left.isEmpty() ? QString() : tr("; place yourself: %1").arg(left)),
               false);
  }
  catch (const std::exception& e)
  {
    showStatus(tr("No guess: %1").arg(QString::fromStdString(e.what())), true);
  }
}

void LandmarksPanel::clearAll()
{
  if (!session_.face().landmarks.empty())
  {
    session_.edit(tr("Clear landmarks"), DocumentParts::ofLandmarks(model::Landmarks{}));
  }
}

bool LandmarksPanel::saveFile(const QString& path)
{
  try
  {
    model::saveLandmarksFile(session_.face().landmarks, path.toStdString());
    showStatus(tr("Saved %1 landmarks to %2").arg(session_.face().landmarks.size()).arg(path), false);
    return true;
  }
  catch (const std::exception& e)
  {
    showStatus(QString::fromStdString(e.what()), true);
    return false;
  }
}

bool LandmarksPanel::loadFile(const QString& path)
{
  try
  {
    model::LandmarkFile file = model::loadLandmarksFile(path.toStdString(), session_.face().mesh.vertexCount());
    const int count = file.landmarks.size();
    session_.edit(tr("Load landmarks"), DocumentParts::ofLandmarks(std::move(file.landmarks)));
    showStatus(tr("Loaded %1 landmarks from %2").arg(count).arg(path), false);
    return true;
  }
  catch (const std::exception& e)
  {
    showStatus(QString::fromStdString(e.what()), true);
    return false;
  }
}

QString LandmarksPanel::statusText() const
{
  return status_->text();
}

void LandmarksPanel::showStatus(const QString& text, bool error)
{
  status_->setText(text);
  status_->setStyleSheet(error ? "color: #c03030;" : QString());
  emit message(text, error);
}

void LandmarksPanel::refresh()
{
  const model::Landmarks& landmarks = session_.face().landmarks;
  const auto definitions = model::landmarkDefinitions();
  int required = 0;
  int requiredPlaced = 0;
  for (int row = 0; row < list_->count(); ++row)
  {
    const model::LandmarkDefinition& d = definitions[static_cast<size_t>(row)];
    const model::Landmark* placed = landmarks.find(d.name);
    QString text = nameOf(std::string(d.name));
    if (d.optional)
    {
      text += tr(" (optional)");
    }
    else
    {
      ++required;
      requiredPlaced += placed != nullptr ? 1 : 0;
    }
    if (placed != nullptr)
    {
      text =
        QStringLiteral("✔ ") + text + (placed->vertex >= 0 ? tr(" — vertex %1").arg(placed->vertex) : tr(" — a point"));
    }
    else
    {
      text = QStringLiteral("   ") + text;
    }
    QListWidgetItem* item = list_->item(row);
    item->setText(text);
    item->setData(Qt::UserRole + 1, placed != nullptr);
    QFont font = item->font();
    font.setItalic(d.optional);
    item->setFont(font);
  }
  count_->setText(tr("%1 of %2 placed (%3 of %4 required)")
                    .arg(landmarks.size())
                    .arg(definitions.size())
                    .arg(requiredPlaced)
                    .arg(required));
  showCurrent();
}

void LandmarksPanel::showCurrent()
{
  const model::LandmarkDefinition* d = model::findLandmarkDefinition(current_);
  if (d == nullptr)
  {
    return;
  }
  const model::Landmarks& landmarks = session_.face().landmarks;
  name_->setText(nameOf(current_) + (d->optional ? tr(" (optional)") : QString()));
  QString description = QString::fromUtf8(d->description.data(), static_cast<qsizetype>(d->description.size()));
  if (placing())
  {
    description += tr(". Click on the face to place it.");
  }
  description_->setText(description);
  std::vector<std::string> placedNames;
  std::vector<Eigen::Vector3f> points;
  int highlighted = -1;
  for (const model::Landmark& l : landmarks.list())
  {
    if (l.name == current_)
    {
      highlighted = static_cast<int>(points.size());
    }
    placedNames.push_back(l.name);
    points.push_back(model::landmarkPosition(l, session_.face().mesh.restPositions()));
  }
  diagram_->setLandmarks(current_, std::move(placedNames));
  const auto definitions = model::landmarkDefinitions();
  for (int row = 0; row < list_->count(); ++row)
  {
    if (definitions[static_cast<size_t>(row)].name == current_ && list_->currentRow() != row)
    {
      const QSignalBlocker block(list_);
      list_->setCurrentRow(row);
    }
  }
  emit pointsChanged(points, highlighted);
}

} // namespace mien::gui
