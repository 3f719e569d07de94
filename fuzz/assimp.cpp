// The Assimp importer (AssimpImporter.cpp) through its plugin entry point. The first byte of the
// input picks the format (the file's extension, by which Assimp chooses its reader; '0' is the
// first); the rest is the file. One target so covers glTF, GLB, COLLADA, FBX, 3DS, AC3D and OBJ
// (the last is ours to read, but `--importer assimp` can force it). This target found Assimp
// crashing on DirectX .x and on an FBX connected to itself; the importer now reads every file in a
// child process first (AssimpProbe.h), so a crash inside Assimp is a refusal here. What is
// accepted must save as a project and load back the same (MeshFuzz.h).
//
// Debian's Assimp is not instrumented: libFuzzer sees coverage of our code only (the scene
// walk, materials, morph targets), so inside Assimp it mutates blind. scripts/fuzz bounds each
// input's time and memory (-timeout, -rss_limit_mb, -malloc_limit_mb).

#include "MeshFuzz.h"

#include <array>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::makeAssimpImporter();
  // Keep the seeds' first bytes (fuzz/corpus/assimp) in step with this list.
  static const std::array<const char*, 7> extensions = {".gltf", ".glb", ".dae", ".fbx", ".3ds", ".ac", ".obj"};
  if (size == 0)
  {
    return 0;
  }
  const auto format = static_cast<unsigned char>(data[0] - '0') % extensions.size();
  mien::fuzz::importAndCheck(*importer, data + 1, size - 1, extensions[format]);
  return 0;
}
