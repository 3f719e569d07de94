#pragma once
// VTK's messages (its output window's errors, warnings and text, and its logger) go to a sink of
// ours, never raw to the terminal: VTK's default window prints to stderr with a source path and
// an object address, which a user of the command line or the workstation should not see. Every
// place that makes a VTK object of ours routes them first (FaceScene, OffscreenRenderer, the
// workstation's viewport), so they are routed in every program, the tests included.

#include <functional>
#include <string>
#include <vector>

namespace mien::render
{

enum class VtkMessageKind
{
  error,
  warning,
  text, // debug and plain text: kept, never shown by default
};

struct VtkMessage
{
  VtkMessageKind kind;
  std::string text; // the message itself: "vtkXOpenGLRenderWindow: bad X server connection."
};

// Called from whichever thread VTK reports on.
using VtkMessageSink = std::function<void(const VtkMessage&)>;

// Routes VTK's messages to us (idempotent, thread-safe). Until a sink is set they are kept (the
// last 100), so that none is lost before a program has somewhere to show them.
void routeVtkMessages();
// Routes them to `sink` (empty: keep them again), first handing it those kept so far.
void setVtkMessageSink(VtkMessageSink sink);
// The messages kept while no sink was set (and forgets them).
std::vector<VtkMessage> takeKeptVtkMessages();

// "ERROR: In /build/vtk/Rendering/vtkFoo.cxx, line 12\nvtkFoo (0x55d0): something failed\n\n"
// as "vtkFoo: something failed": what VTK's window text says, without the source location and
// the object's address.
std::string vtkMessageText(const std::string& displayed);

} // namespace mien::render
