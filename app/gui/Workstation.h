#pragma once
// `mien [FILE]` with no subcommand: the workstation. `--screenshot OUT.png` opens the window at
// a fixed size, waits for the first frame (and the library's thumbnails), saves a grab of the
// whole window and exits — for tests and for anyone writing docs.

namespace mien::gui
{

int runWorkstation(int argc, char** argv);

} // namespace mien::gui
