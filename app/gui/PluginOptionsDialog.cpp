#include "gui/PluginOptionsDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include <charconv>
#include <limits>

namespace mien::gui
{

PluginOptionsDialog::PluginOptionsDialog(const QString& title, const std::vector<plugin::OptionSpec>& specs,
                                         QWidget* parent)
  : QDialog(parent)
{
  setWindowTitle(title);
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  for (const plugin::OptionSpec& spec : specs)
  {
    const QString help = QString::fromStdString(spec.help);
    const std::string name = spec.name;
    QWidget* control = nullptr;
    if (spec.type == "bool")
    {
      bool value = false;
      plugin::parseBool(spec.defaultValue, value);
      auto* box = new QCheckBox;
      box->setChecked(value);
      readers_.push_back([box, name] { return std::pair{name, std::string(box->isChecked() ? "true" : "false")}; });
      control = box;
    }
    else if (spec.type == "int")
    {
      long long value = 0;
      plugin::parseInteger(spec.defaultValue, value);
      auto* box = new QSpinBox;
      box->setRange(std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
      box->setValue(static_cast<int>(value));
      readers_.push_back([box, name] { return std::pair{name, std::to_string(box->value())}; });
      control = box;
    }
    else if (spec.type == "float")
    {
      double value = 0.0;
      plugin::parseNumber(spec.defaultValue, value);
      auto* box = new QDoubleSpinBox;
      box->setRange(-1e9, 1e9);
      box->setDecimals(4);
      box->setValue(value);
      readers_.push_back([box, name] {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, box->value()).ptr;
        return std::pair{name, std::string(text, end)};
      });
      control = box;
    }
    else
    {
      auto* line = new QLineEdit(QString::fromStdString(spec.defaultValue));
      readers_.push_back([line, name] { return std::pair{name, line->text().toStdString()}; });
      control = line;
    }
    control->setObjectName(QString::fromStdString("option_" + spec.name));
    control->setToolTip(help);
    form->addRow(QString::fromStdString(spec.name), control);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

plugin::OptionText PluginOptionsDialog::values() const
{
  plugin::OptionText text;
  for (const auto& read : readers_)
  {
    text.insert(read());
  }
  return text;
}

std::optional<plugin::OptionText> PluginOptionsDialog::ask(QWidget* parent, const QString& title,
                                                           const std::vector<plugin::OptionSpec>& specs)
{
  if (specs.empty())
  {
    return plugin::OptionText{};
  }
  PluginOptionsDialog dialog(title, specs, parent);
  if (dialog.exec() != QDialog::Accepted)
  {
    return std::nullopt;
  }
  return dialog.values();
}

} // namespace mien::gui
