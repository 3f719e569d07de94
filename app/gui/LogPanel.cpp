#include "gui/LogPanel.h"

#include <QTime>

namespace mien::gui
{

LogPanel::LogPanel(QWidget* parent)
  : QPlainTextEdit(parent)
{
  setReadOnly(true);
  setObjectName("log");
  setMaximumBlockCount(5000);
  setLineWrapMode(QPlainTextEdit::WidgetWidth);
}

void LogPanel::append(const QString& text, bool warning)
{
  const QString time = QTime::currentTime().toString("HH:mm:ss");
  const QString escaped = text.toHtmlEscaped();
  appendHtml(warning ? QString("<span style='color:#d08020'>%1 warning: %2</span>").arg(time, escaped)
                     : QString("<span>%1 %2</span>").arg(time, escaped));
  if (warning)
  {
    ++warnings_;
    emit warned(text);
  }
}

} // namespace mien::gui
