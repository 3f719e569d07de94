#include "gui/HeadDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace mien::gui
{

HeadDialog::HeadDialog(const model::HeadParameters& start, QWidget* parent)
  : QDialog(parent)
  , start_(start)
{
  setWindowTitle(tr("New head"));
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel(tr("A new document on the default head, generated with these proportions. The character "
                              "(age, build, masculinity) runs from -1 to 1, the proportions are factors; 0 and 1 are "
                              "the default head. Hair length: 0 the default's short cut, 1 a bob to the jaw."));
  intro->setWordWrap(true);
  layout->addWidget(intro);
  auto* form = new QFormLayout;
  const model::HeadParameters defaults;
  for (const model::HeadParameterInfo& info : model::headParameterTable())
  {
    auto* field = new QDoubleSpinBox;
    const QString name = QString::fromUtf8(info.name.data(), static_cast<int>(info.name.size()));
    field->setObjectName(name);
    field->setDecimals(2);
    field->setSingleStep(0.05);
    field->setRange(info.low, info.high);
    field->setValue(start.*info.field);
    field->setToolTip(QString::fromUtf8(info.description.data(), static_cast<int>(info.description.size())));
    QString label = name;
    label.replace('_', ' ');
    label[0] = label[0].toUpper();
    form->addRow(label + ":", field);
    fields_.push_back(field);
  }
  layout->addLayout(form);
  auto* buttons =
    new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this, defaults] {
    const auto table = model::headParameterTable();
    for (size_t i = 0; i < fields_.size(); ++i)
    {
      fields_[i]->setValue(defaults.*table[i].field);
    }
  });
  layout->addWidget(buttons);
}

model::HeadParameters HeadDialog::parameters() const
{
  model::HeadParameters p = start_;
  const auto table = model::headParameterTable();
  for (size_t i = 0; i < fields_.size(); ++i)
  {
    p.*table[i].field = static_cast<float>(fields_[i]->value());
  }
  return p;
}

QDoubleSpinBox* HeadDialog::field(const QString& name) const
{
  for (QDoubleSpinBox* f : fields_)
  {
    if (f->objectName() == name)
    {
      return f;
    }
  }
  return nullptr;
}

} // namespace mien::gui
