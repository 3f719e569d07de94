#pragma once
// The controls of an importer's or exporter's options, generated from their declaration
// (plugin::OptionSpec): a check box for a bool, spin boxes for numbers, a line for text. The
// values come back as text, checked by the plugin interface like the command line's.

#include "plugin/Options.h"

#include <QDialog>

#include <functional>
#include <optional>
#include <vector>

namespace mien::gui
{

class PluginOptionsDialog : public QDialog
{
  Q_OBJECT

public:
  PluginOptionsDialog(const QString& title, const std::vector<plugin::OptionSpec>& specs, QWidget* parent = nullptr);
  // What the controls hold, by option name.
  plugin::OptionText values() const;

  // No options: empty text, no dialog. Otherwise the dialog; nullopt when the user cancels.
  static std::optional<plugin::OptionText> ask(QWidget* parent, const QString& title,
                                               const std::vector<plugin::OptionSpec>& specs);

private:
  std::vector<std::function<std::pair<std::string, std::string>()>> readers_;
};

} // namespace mien::gui
