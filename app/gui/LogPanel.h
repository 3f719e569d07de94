#pragma once
// The Log dock: messages and warnings of this session (file loads, import warnings, plugin
// problems, refused edits), newest last, with the time. Warnings are marked and counted so the
// main window can draw attention to them.

#include <QPlainTextEdit>

namespace mien::gui
{

class LogPanel : public QPlainTextEdit
{
  Q_OBJECT

public:
  explicit LogPanel(QWidget* parent = nullptr);
  int warningCount() const { return warnings_; }

public slots:
  void append(const QString& text, bool warning = false);

signals:
  void warned(const QString& text);

private:
  int warnings_ = 0;
};

} // namespace mien::gui
