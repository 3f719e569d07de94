#pragma once
// Debian's Assimp 5.2.5 crashes on some malformed files, a crash no try can catch: found by
// fuzzing (fuzz/assimp.cpp), a DirectX file with an unknown material object (a null pointer) and
// an FBX whose model is connected to itself (endless recursion, a stack overflow). So Assimp
// reads each file first in a child process: if the child dies, the file is refused with a
// message naming the file and the signal, and the program goes on; if it lives, the file is
// read again in this process (the same deterministic reading, so it lives here too). The cost is
// a second read; the benefit, that no file can take the workstation (and the user's unsaved
// work) down with it.

#include <string>

namespace mien::meshes
{

// Reads `path` with Assimp (the importer's flags) in a forked child; throws FileFormatError
// naming `name` when the child is killed by a signal. Returns normally otherwise (whether or not
// Assimp could read the file: the real read reports that, with Assimp's message).
void probeAssimpInChild(const std::string& path, const std::string& name, unsigned flags);

} // namespace mien::meshes
