#pragma once
// Mien's version, defined once: CMake's project(VERSION) in the top CMakeLists.txt, compiled
// into Version.cpp alone (so a new version rebuilds one file). The program's --version, the
// About box, the built-in plugins' version and the datasets' records all say this.

namespace mien
{

const char* version(); // "0.1.0"

} // namespace mien
