// mien_fuzz_seeds OUT: writes seed inputs made from the default document into OUT/<target>/
// (scripts/fuzz runs it before fuzzing). Generated rather than kept in the repository: they
// follow the default face and the writers as those change.

#include "DefaultFace.h"
#include "JsonText.h"
#include "ObjFile.h"
#include "ProjectFile.h"

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  using namespace mien;
  namespace fs = std::filesystem;
  if (argc != 2)
  {
    std::cerr << "usage: mien_fuzz_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1];
  const auto write = [&](const char* target, const std::string& name, const std::string& text) {
    fs::create_directories(out / target);
    std::ofstream(out / target / name, std::ios::binary) << text;
  };
  // A coarse head keeps the seed small; libFuzzer's inputs grow no larger than its seeds.
  const Document doc = defaultDocument({.triangles = 200});
  write("project", "default.mien", projectToText(doc));
  Document meshOnly = doc; // the smallest valid project: the skin and an empty rig
  meshOnly.face.rig.muscles.clear();
  meshOnly.face.tags = {};
  meshOnly.face.rig.jaw.tag.clear();
  meshOnly.face.rig.leftEyelid.tag.clear();
  meshOnly.face.rig.rightEyelid.tag.clear();
  meshOnly.face.leftEye = {};
  meshOnly.face.rightEye = {};
  meshOnly.library = {};
  meshOnly.clips.clear();
  write("project", "mesh-only.mien", projectToText(meshOnly));
  write("library", "default.json", libraryToText(doc.library));
  std::ostringstream obj;
  writeObj(obj, {{"skin", &doc.face.mesh.restPositions(), nullptr, &doc.face.mesh.triangles()}});
  write("obj", "default.obj", obj.str());
  for (const Clip& clip : doc.clips)
  {
    for (const auto& [primitive, curve] : clip.curves)
    {
      write("curve", clip.name + "-" + primitive + ".json", toJsonText(nlohmann::ordered_json(toJson(curve))));
    }
  }
  return 0;
}
