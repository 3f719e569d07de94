#include "render/VtkMessages.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <deque>
#include <mutex>

namespace mien::render
{
namespace
{

constexpr size_t keptAtMost = 100;

struct Route
{
  std::mutex mutex;
  VtkMessageSink sink;
  std::deque<VtkMessage> kept;
};

Route& route()
{
  static Route r;
  return r;
}

void deliver(VtkMessage message)
{
  Route& r = route();
  VtkMessageSink sink;
  {
    const std::lock_guard lock(r.mutex);
    if (!r.sink)
    {
      r.kept.push_back(std::move(message));
      if (r.kept.size() > keptAtMost)
      {
        r.kept.pop_front();
      }
      return;
    }
    sink = r.sink;
  }
  sink(message); // outside the lock: a sink may itself make VTK report
}

// VTK's output window, replaced: every message VTK displays comes here.
class RoutedOutputWindow : public vtkOutputWindow
{
public:
  static RoutedOutputWindow* New();
  vtkTypeMacro(RoutedOutputWindow, vtkOutputWindow)

  void DisplayText(const char* text) override
  {
    if (text == nullptr)
    {
      return;
    }
    VtkMessageKind kind = VtkMessageKind::text;
    switch (GetCurrentMessageType())
    {
      case MESSAGE_TYPE_ERROR: kind = VtkMessageKind::error; break;
      case MESSAGE_TYPE_WARNING:
      case MESSAGE_TYPE_GENERIC_WARNING: kind = VtkMessageKind::warning; break;
      default: break;
    }
    deliver({kind, vtkMessageText(text)});
  }

protected:
  RoutedOutputWindow() = default;
};
vtkStandardNewMacro(RoutedOutputWindow);

} // namespace

void routeVtkMessages()
{
  static std::once_flag once;
  std::call_once(once, [] {
    // The macros (vtkErrorMacro, ...) also write to VTK's logger, which prints to stderr itself.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    vtkOutputWindow::SetInstance(vtkSmartPointer<RoutedOutputWindow>::New());
  });
}

void setVtkMessageSink(VtkMessageSink sink)
{
  routeVtkMessages();
  std::deque<VtkMessage> kept;
  {
    const std::lock_guard lock(route().mutex);
    route().sink = sink;
    if (sink)
    {
      kept.swap(route().kept);
    }
  }
  for (const VtkMessage& message : kept)
  {
    sink(message);
  }
}

std::vector<VtkMessage> takeKeptVtkMessages()
{
  const std::lock_guard lock(route().mutex);
  std::vector<VtkMessage> messages(route().kept.begin(), route().kept.end());
  route().kept.clear();
  return messages;
}

std::string vtkMessageText(const std::string& displayed)
{
  std::string text = displayed;
  // "ERROR: In FILE, line N\n" (or "Warning: In ..."): the source location goes.
  if (const size_t in = text.find(": In "); in != std::string::npos && in < 20)
  {
    const size_t newline = text.find('\n', in);
    text.erase(0, newline == std::string::npos ? text.size() : newline + 1);
  }
  // "vtkClass (0x55d0c0de): message": the address goes.
  if (const size_t open = text.find(" (0x"); open != std::string::npos)
  {
    const size_t close = text.find("): ", open);
    if (close != std::string::npos && text.find(' ') == open)
    {
      text.erase(open, close + 1 - open);
    }
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

} // namespace mien::render
