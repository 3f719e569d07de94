// The selected muscle's fields, one page per kind (see MusclePropertyPage.h).

#include "gui/MusclePropertyPage.h"

#include "gui/CoordinateFields.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace mien::gui
{

namespace
{

// Extents must stay > 0 (shapeFault refuses the rest): the smallest a field offers.
constexpr double smallestExtent = 1e-4;

} // namespace

MusclePropertyPage::MusclePropertyPage(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* common = new QFormLayout;
  name_ = new QLineEdit;
  name_->setObjectName("muscleName");
  side_ = new QComboBox;
  side_->setObjectName("muscleSide");
  side_->addItems({tr("centre"), tr("left"), tr("right")});
  kind_ = new QLabel;
  kind_->setObjectName("muscleKind");
  scale_ = number([](model::Muscle& m, double v) { m.scale = static_cast<float>(v); }, 0.05);
  scale_->setDecimals(3);
  showers_.push_back([this](const model::Muscle& m) { scale_->setValue(m.scale); });
  common->addRow(tr("Name"), name_);
  common->addRow(tr("Side"), side_);
  common->addRow(tr("Kind"), kind_);
  common->addRow(tr("Scale"), scale_);
  actionUnits_ = new QLabel;
  actionUnits_->setObjectName("muscleActionUnits");
  actionUnits_->setWordWrap(true);
  actionUnits_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred); // wraps, never widens the dock
  actionUnits_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  actionUnits_->setToolTip(tr("The FACS action units whose weights use this muscle (the project's FACS layer, "
                              "docs/vocabularies.md)"));
  common->addRow(tr("Action units"), actionUnits_);
  layout->addLayout(common);
  pages_ = new QStackedWidget;
  pages_->addWidget(linearPage()); // in MuscleKind's order
  pages_->addWidget(sphincterPage());
  pages_->addWidget(sheetPage());
  layout->addWidget(pages_);
  layout->addStretch();

  connect(side_, &QComboBox::currentIndexChanged, this,
          [this](int side) { editShown([side](model::Muscle& m) { m.side = static_cast<model::Side>(side); }); });
  connect(name_, &QLineEdit::editingFinished, this, [this] {
    if (!updating_ && isEnabled() && name_->text().toStdString() != shown_.name)
    {
      emit renameRequested(name_->text());
    }
  });
  setEnabled(false);
}

QDoubleSpinBox* MusclePropertyPage::number(Field apply, double step, double minimum)
{
  QDoubleSpinBox* box = coordinateField(step);
  box->setMinimum(minimum);
  connect(box, &QDoubleSpinBox::valueChanged, this,
          [this, apply](double value) { editShown([&](model::Muscle& m) { apply(m, value); }); });
  return box;
}

QWidget* MusclePropertyPage::vector(const char* name, VectorField field)
{
  auto boxes = std::make_shared<std::array<QDoubleSpinBox*, 3>>();
  QWidget* row = vectorRow(*boxes);
  row->setObjectName(name); // its spin boxes are x, y, z in order
  for (size_t i = 0; i < 3; ++i)
  {
    // One component changed: the other two keep their exact values.
    connect((*boxes)[i], &QDoubleSpinBox::valueChanged, this, [this, field, i](double value) {
      editShown([&](model::Muscle& m) { field(m)[static_cast<Eigen::Index>(i)] = static_cast<float>(value); });
    });
  }
  showers_.push_back([boxes, field](const model::Muscle& m) {
    model::Muscle copy = m;
    showVector(*boxes, field(copy));
  });
  return row;
}

QWidget* MusclePropertyPage::linearPage()
{
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Head (skin)"), vector("linearHead", [](model::Muscle& m) -> Eigen::Vector3f& { return m.head; }));
  form->addRow(tr("Tail (bone)"), vector("linearTail", [](model::Muscle& m) -> Eigen::Vector3f& { return m.tail; }));
  QDoubleSpinBox* zone = number([](model::Muscle& m, double v) { m.zoneDegrees = static_cast<float>(v); }, 1.0);
  zone->setRange(0.1, 89.9);
  zone->setDecimals(1);
  zone->setSuffix(QStringLiteral("°"));
  QDoubleSpinBox* edge = number([](model::Muscle& m, double v) { m.edgeSoftness = static_cast<float>(v); }, 0.05);
  edge->setRange(0.0, 1.0);
  edge->setDecimals(2);
  edge->setToolTip(tr("How far in from the zone's edge the pull eases in smoothly (0: Waters' hard edge, "
                      "which can draw a crease in the skin along it; 1: across the whole zone)"));
  QDoubleSpinBox* endEase = number([](model::Muscle& m, double v) { m.endSoftness = static_cast<float>(v); }, 0.05);
  endEase->setRange(0.0, 1.0);
  endEase->setDecimals(2);
  endEase->setToolTip(tr("Below what share of its full pull the radial fall-off eases to its end with no kink "
                         "(0: Waters' cosine, which ends steeply and can part skin that touches there)"));
  QDoubleSpinBox* tail = number([](model::Muscle& m, double v) { m.tailSoftness = static_cast<float>(v); }, 0.05);
  tail->setRange(0.0, 1.0);
  tail->setDecimals(2);
  tail->setToolTip(tr("Over what share of the muscle's length, from its tail, the pull eases in from nothing "
                      "(0: Waters' full pull up to the tail, which can crease the skin over the muscle's origin)"));
  QDoubleSpinBox* start = number([](model::Muscle& m, double v) { m.falloffStart = static_cast<float>(v); });
  QDoubleSpinBox* end = number([](model::Muscle& m, double v) { m.falloffEnd = static_cast<float>(v); });
  showers_.push_back([=](const model::Muscle& m) {
    zone->setValue(m.zoneDegrees);
    edge->setValue(m.edgeSoftness);
    endEase->setValue(m.endSoftness);
    tail->setValue(m.tailSoftness);
    start->setValue(m.falloffStart);
    end->setValue(m.falloffEnd);
  });
  zone->setObjectName("linearZone");
  edge->setObjectName("linearEdgeSoftness");
  endEase->setObjectName("linearEndSoftness");
  tail->setObjectName("linearTailSoftness");
  start->setObjectName("linearFalloffStart");
  end->setObjectName("linearFalloffEnd");
  form->addRow(tr("Zone"), zone);
  form->addRow(tr("Soft edge"), edge);
  form->addRow(tr("Fall-off start"), start);
  form->addRow(tr("Fall-off end"), end);
  form->addRow(tr("Soft end"), endEase);
  form->addRow(tr("Soft tail"), tail);
  return page;
}

QWidget* MusclePropertyPage::sphincterPage()
{
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Centre"),
               vector("sphincterCentre", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sphincter.centre; }));
  form->addRow(tr("Axis (x)"),
               vector("sphincterAxis", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sphincter.axis; }));
  form->addRow(tr("Normal"),
               vector("sphincterNormal", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sphincter.normal; }));
  QDoubleSpinBox* lx =
    number([](model::Muscle& m, double v) { m.sphincter.semiAxisX = static_cast<float>(v); }, 0.005, smallestExtent);
  QDoubleSpinBox* ly =
    number([](model::Muscle& m, double v) { m.sphincter.semiAxisY = static_cast<float>(v); }, 0.005, smallestExtent);
  QDoubleSpinBox* depth =
    number([](model::Muscle& m, double v) { m.sphincter.depth = static_cast<float>(v); }, 0.005, smallestExtent);
  profile_ = new QComboBox;
  profile_->setObjectName("sphincterProfile");
  profile_->addItems({tr("linear (1 − r)"), tr("cosine")}); // in SphincterProfile's order
  connect(profile_, &QComboBox::currentIndexChanged, this, [this](int profile) {
    editShown([profile](model::Muscle& m) { m.sphincter.profile = static_cast<model::SphincterProfile>(profile); });
  });
  showers_.push_back([=, this](const model::Muscle& m) {
    lx->setValue(m.sphincter.semiAxisX);
    ly->setValue(m.sphincter.semiAxisY);
    depth->setValue(m.sphincter.depth);
    profile_->setCurrentIndex(static_cast<int>(m.sphincter.profile));
  });
  lx->setObjectName("sphincterSemiAxisX");
  ly->setObjectName("sphincterSemiAxisY");
  depth->setObjectName("sphincterDepth");
  form->addRow(tr("Semi-axis x"), lx);
  form->addRow(tr("Semi-axis y"), ly);
  form->addRow(tr("Depth"), depth);
  form->addRow(tr("Fall-off"), profile_);
  return page;
}

QWidget* MusclePropertyPage::sheetPage()
{
  auto* page = new QWidget;
  auto* form = new QFormLayout(page);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Origin (edge)"),
               vector("sheetOrigin", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sheet.origin; }));
  form->addRow(tr("Fibres"), vector("sheetFibre", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sheet.fibre; }));
  form->addRow(tr("Normal"),
               vector("sheetNormal", [](model::Muscle& m) -> Eigen::Vector3f& { return m.sheet.normal; }));
  QDoubleSpinBox* width =
    number([](model::Muscle& m, double v) { m.sheet.width = static_cast<float>(v); }, 0.005, smallestExtent);
  QDoubleSpinBox* length =
    number([](model::Muscle& m, double v) { m.sheet.length = static_cast<float>(v); }, 0.005, smallestExtent);
  QDoubleSpinBox* depth =
    number([](model::Muscle& m, double v) { m.sheet.depth = static_cast<float>(v); }, 0.005, smallestExtent);
  QDoubleSpinBox* along =
    number([](model::Muscle& m, double v) { m.sheet.falloffAlong = static_cast<float>(v); }, 0.005, 0.0);
  QDoubleSpinBox* across =
    number([](model::Muscle& m, double v) { m.sheet.falloffAcross = static_cast<float>(v); }, 0.005, 0.0);
  showers_.push_back([=](const model::Muscle& m) {
    width->setValue(m.sheet.width);
    length->setValue(m.sheet.length);
    depth->setValue(m.sheet.depth);
    along->setValue(m.sheet.falloffAlong);
    across->setValue(m.sheet.falloffAcross);
  });
  width->setObjectName("sheetWidth");
  length->setObjectName("sheetLength");
  depth->setObjectName("sheetDepth");
  along->setObjectName("sheetFalloffAlong");
  across->setObjectName("sheetFalloffAcross");
  form->addRow(tr("Width"), width);
  form->addRow(tr("Length"), length);
  form->addRow(tr("Depth"), depth);
  form->addRow(tr("Fall-off along"), along);
  form->addRow(tr("Fall-off across"), across);
  return page;
}

void MusclePropertyPage::editShown(const std::function<void(model::Muscle&)>& change)
{
  if (updating_ || !isEnabled())
  {
    return;
  }
  model::Muscle m = shown_;
  change(m);
  if (!(m == shown_))
  {
    emit edited(m);
  }
}

void MusclePropertyPage::showActionUnits(const model::Vocabulary* facs, int primitive)
{
  QStringList units;
  if (facs != nullptr && primitive >= 0)
  {
    const std::vector<int> moving = facs->unitsMoving(primitive);
    const auto moves = [&](const std::string& name) {
      const auto u = facs->find(name);
      return u && std::find(moving.begin(), moving.end(), *u) != moving.end();
    };
    for (const int u : moving)
    {
      const model::VocabularyUnit& unit = (*facs)[u];
      if (!unit.bilateral.empty() && moves(unit.bilateral))
      {
        continue; // AU12 says it; AU12L and AU12R are its sides
      }
      units << (unit.label.empty() ? QString::fromStdString(unit.name)
                                   : QStringLiteral("%1 (%2)").arg(QString::fromStdString(unit.name),
                                                                   QString::fromStdString(unit.label)));
    }
  }
  actionUnits_->setText(units.isEmpty() ? tr("none") : units.join(QStringLiteral(", ")));
}

QString MusclePropertyPage::actionUnits() const
{
  return actionUnits_->text();
}

void MusclePropertyPage::showMuscle(const model::Muscle* muscle)
{
  setEnabled(muscle != nullptr);
  if (muscle == nullptr)
  {
    return;
  }
  updating_ = true;
  shown_ = *muscle;
  name_->setText(QString::fromStdString(muscle->name));
  side_->setCurrentIndex(static_cast<int>(muscle->side));
  kind_->setText(model::muscleKindName(muscle->kind));
  pages_->setCurrentIndex(static_cast<int>(muscle->kind));
  for (const auto& show : showers_)
  {
    show(*muscle);
  }
  updating_ = false;
}

} // namespace mien::gui
