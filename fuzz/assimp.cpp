// The Assimp importer (AssimpImporter.cpp) through its plugin entry point. The first byte of the
// input picks the format (the file's extension, by which Assimp chooses its reader); the rest is
// the file. One target so covers glTF, GLB, COLLADA, FBX, 3DS, DirectX, AC3D and OBJ+MTL (the
// last is ours to read, but `--importer assimp` can force it). What is accepted must save as a
// project and load back the same (MeshFuzz.h).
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
  static const std::array<const char*, 8> extensions = {".gltf", ".glb", ".dae", ".fbx", ".3ds", ".x", ".ac", ".obj"};
  if (size == 0)
  {
    return 0;
  }
  mien::fuzz::importAndCheck(*importer, data + 1, size - 1, extensions[data[0] % extensions.size()]);
  return 0;
}
